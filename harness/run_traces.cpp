#include "harness/run_traces.hpp"

#include <algorithm>
#include <cmath>
#include <exception>

#include "harness/csv.hpp"
#include "harness/markdown_text.hpp"

namespace tabv::harness {

namespace fs = std::filesystem;

namespace {

/// The run's own CSV file `name`, parsed; nullopt when it is missing or unreadable.
std::optional<CsvTable> read_run_csv(const fs::path& run_dir, const char* name) {
  const fs::path file = run_dir / name;
  if (!fs::exists(file)) return std::nullopt;
  try {
    return parse_csv(read_text(file));
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace

std::optional<double> farthest_from_start(const fs::path& run_dir) {
  const auto table = read_run_csv(run_dir, "trajectory.csv");
  if (!table) return std::nullopt;
  try {
    const CsvTable& t = *table;
    const int x = t.column("x"), y = t.column("y");
    if (x < 0 || y < 0 || t.rows.empty()) return std::nullopt;
    const double x0 = std::stod(t.rows.front()[x]), y0 = std::stod(t.rows.front()[y]);
    double far = 0;
    for (const auto& r : t.rows)
      far = std::max(far, std::hypot(std::stod(r[x]) - x0, std::stod(r[y]) - y0));
    return far;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::vector<std::pair<std::string, double>> run_metrics(const fs::path& run_dir) {
  std::vector<std::pair<std::string, double>> out;
  const auto table = read_run_csv(run_dir, "metrics.csv");
  if (!table) return out;
  const int name = table->column("metric"), value = table->column("value");
  if (name < 0 || value < 0) return out;
  for (const auto& r : table->rows) {
    try {
      out.emplace_back(r[name], std::stod(r[value]));
    } catch (const std::exception&) {
    }
  }
  return out;
}

std::optional<double> run_metric(const fs::path& run_dir, const std::string& metric) {
  for (const auto& [name, v] : run_metrics(run_dir))
    if (name == metric) return v;
  return std::nullopt;
}

std::optional<std::vector<Phase>> phases_of(const fs::path& run_dir) {
  const auto table = read_run_csv(run_dir, "trajectory.csv");
  if (!table) return std::nullopt;
  try {
    const CsvTable& t = *table;
    const int tc = t.column("t"), mc = t.column("mode");
    if (tc < 0 || mc < 0) return std::nullopt;
    std::vector<Phase> out;
    for (const auto& r : t.rows) {
      const bool air = r[mc] == "air";
      const double time = std::stod(r[tc]);
      // A phase lasts until the first sample of the next one.
      if (out.empty() || out.back().air != air) out.push_back({air, time, time});
      out.back().t1 = time;
      if (out.size() > 1) out[out.size() - 2].t1 = std::max(out[out.size() - 2].t1, out.back().t0);
    }
    return out;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::string describe(const std::vector<Phase>& phases) {
  std::string s;
  for (const Phase& p : phases)
    s += (s.empty() ? "" : ", ") + std::string(p.air ? "fly " : "roll ") + fixed(p.t0, 0) + "-" +
         fixed(p.t1, 0) + " s";
  return s.empty() ? "-" : s;
}

bool has_fig7_pattern(const std::vector<Phase>& phases) {
  const bool pattern[5] = {true, false, true, false, true};
  for (std::size_t i = 0; i + 5 <= phases.size(); ++i) {
    bool match = true;
    for (int k = 0; k < 5; ++k) match = match && phases[i + k].air == pattern[k];
    if (match) return true;
  }
  return false;
}

}  // namespace tabv::harness
