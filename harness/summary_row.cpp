#include "harness/summary_row.hpp"

#include <charconv>
#include <functional>
#include <stdexcept>

#include "harness/csv.hpp"

namespace tabv::harness {
namespace {

std::string num(double v) { return csv_number(v); }
std::string integer(long long v) { return std::to_string(v); }

double parse_double(const std::string& s, const std::string& column) {
  double v = 0;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  if (res.ec != std::errc() || res.ptr != s.data() + s.size())
    throw std::invalid_argument("column " + column + ": not a number: '" + s + "'");
  return v;
}

long long parse_integer(const std::string& s, const std::string& column) {
  long long v = 0;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  if (res.ec != std::errc() || res.ptr != s.data() + s.size())
    throw std::invalid_argument("column " + column + ": not an integer: '" + s + "'");
  return v;
}

bool parse_bool(const std::string& s, const std::string& column) {
  if (s == "true") return true;
  if (s == "false") return false;
  throw std::invalid_argument("column " + column + ": not true/false: '" + s + "'");
}

}  // namespace

const std::vector<std::string>& summary_columns() {
  static const std::vector<std::string> kColumns = {"run_id",
                                                    "scene",
                                                    "scene_seed",
                                                    "planner",
                                                    "seed",
                                                    "sensor",
                                                    "iterations",
                                                    "energy_budget",
                                                    "time_budget",
                                                    "coverage",
                                                    "energy_used",
                                                    "time_used",
                                                    "energy_remaining",
                                                    "time_remaining",
                                                    "ground_time",
                                                    "air_time",
                                                    "modality_ratio",
                                                    "mode_switches",
                                                    "returned_home",
                                                    "exit_reason",
                                                    "collisions",
                                                    "plan_calls",
                                                    "plan_ms_mean",
                                                    "plan_ms_p95",
                                                    "sim_time",
                                                    "wall_s",
                                                    "status",
                                                    "error"};
  return kColumns;
}

bool is_wall_clock_column(const std::string& column) {
  return column == "wall_s" || column == "plan_ms_mean" || column == "plan_ms_p95";
}

std::vector<std::string> to_fields(const SummaryRow& r) {
  return {csv_field(r.run_id), csv_field(r.scene), integer(r.scene_seed), csv_field(r.planner),
          integer(r.seed), csv_field(r.sensor), integer(r.iterations), num(r.energy_budget),
          num(r.time_budget), num(r.coverage), num(r.energy_used), num(r.time_used),
          num(r.energy_remaining), num(r.time_remaining), num(r.ground_time), num(r.air_time),
          r.modality_ratio ? num(*r.modality_ratio) : std::string(), integer(r.mode_switches),
          r.returned_home ? "true" : "false", csv_field(r.exit_reason), integer(r.collisions),
          integer(r.plan_calls), num(r.plan_ms_mean), num(r.plan_ms_p95), num(r.sim_time),
          num(r.wall_s), csv_field(r.status),
          // CONTRACTS.md: the error message is always quoted.
          "\"" +
              [&] {
                std::string e;
                for (char c : r.error) e += (c == '"') ? std::string("\"\"") : std::string(1, c);
                return e;
              }() +
              "\""};
}

std::string summary_csv(const std::vector<SummaryRow>& rows,
                        const std::vector<std::string>& extra_columns,
                        const std::vector<std::vector<std::string>>& extra_values) {
  std::vector<std::string> header = summary_columns();
  header.insert(header.end(), extra_columns.begin(), extra_columns.end());
  std::string text = csv_line(header) + "\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::vector<std::string> fields = to_fields(rows[i]);
    if (!extra_columns.empty()) {
      for (const auto& v : extra_values.at(i)) fields.push_back(csv_field(v));
    }
    text += csv_line(fields) + "\n";
  }
  return text;
}

SummaryRow parse_summary_row(const std::vector<std::string>& header,
                             const std::vector<std::string>& fields) {
  auto get = [&](const std::string& name) -> const std::string& {
    for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i)
      if (header[i] == name) return fields[i];
    throw std::invalid_argument("summary row lacks column " + name);
  };
  SummaryRow r;
  r.run_id = get("run_id");
  r.scene = get("scene");
  r.scene_seed = parse_integer(get("scene_seed"), "scene_seed");
  r.planner = get("planner");
  r.seed = parse_integer(get("seed"), "seed");
  r.sensor = get("sensor");
  r.iterations = static_cast<int>(parse_integer(get("iterations"), "iterations"));
  const std::vector<std::pair<const char*, double SummaryRow::*>> doubles = {
      {"energy_budget", &SummaryRow::energy_budget},
      {"time_budget", &SummaryRow::time_budget},
      {"coverage", &SummaryRow::coverage},
      {"energy_used", &SummaryRow::energy_used},
      {"time_used", &SummaryRow::time_used},
      {"energy_remaining", &SummaryRow::energy_remaining},
      {"time_remaining", &SummaryRow::time_remaining},
      {"ground_time", &SummaryRow::ground_time},
      {"air_time", &SummaryRow::air_time},
      {"plan_ms_mean", &SummaryRow::plan_ms_mean},
      {"plan_ms_p95", &SummaryRow::plan_ms_p95},
      {"sim_time", &SummaryRow::sim_time},
      {"wall_s", &SummaryRow::wall_s}};
  for (const auto& [name, member] : doubles) {
    const auto& s = get(name);
    r.*member = s.empty() ? 0.0 : parse_double(s, name);
  }
  if (const auto& s = get("modality_ratio"); !s.empty())
    r.modality_ratio = parse_double(s, "modality_ratio");
  r.mode_switches = static_cast<int>(parse_integer(get("mode_switches"), "mode_switches"));
  r.returned_home = parse_bool(get("returned_home"), "returned_home");
  r.exit_reason = get("exit_reason");
  r.collisions = static_cast<int>(parse_integer(get("collisions"), "collisions"));
  r.plan_calls = static_cast<int>(parse_integer(get("plan_calls"), "plan_calls"));
  r.status = get("status");
  r.error = get("error");
  return r;
}

}  // namespace tabv::harness
