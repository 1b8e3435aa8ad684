#include "harness/report.hpp"
#include "harness/report_behaviour.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <thread>

#include "harness/atomic_file.hpp"
#include "harness/ceiling.hpp"
#include "harness/ceiling_markdown.hpp"
#include "harness/csv.hpp"
#include "harness/manifest.hpp"
#include "harness/report_plots.hpp"
#include "harness/input_limits.hpp"
#include "harness/run_folder.hpp"
#include "scenarios/input_error.hpp"

namespace tabv::harness {
namespace {

namespace fs = std::filesystem;

std::map<std::string, std::string> parse_canonical(const std::string& canonical) {
  std::map<std::string, std::string> out;
  std::stringstream ss(canonical);
  std::string item;
  while (std::getline(ss, item, ';')) {
    const auto eq = item.find('=');
    if (eq != std::string::npos) out[item.substr(0, eq)] = item.substr(eq + 1);
  }
  return out;
}

}  // namespace

std::string report_number(double v) {
  if (std::isnan(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.4g", v);
  return buf;
}

std::vector<ExpectedRun> expected_runs(const std::vector<fs::path>& folders) {
  std::vector<ExpectedRun> runs;
  std::map<std::string, std::size_t> seen;  // run_id -> index in runs
  std::string experiment;
  for (const auto& folder : folders) {
    const auto manifests = read_manifests(folder);
    if (manifests.empty())
      throw scenarios::InputError(folder.string(), "manifest.json",
                                  "not a sweep folder (no manifest)");
    for (const auto& m : manifests) {
      const std::string name = m.value("experiment", "");
      if (experiment.empty()) experiment = name;
      if (name != experiment)
        throw scenarios::InputError(folder.string(), "experiment",
                                    "'" + name + "' differs from '" + experiment + "'");
      for (const auto& r : m["runs"]) {
        ExpectedRun e;
        e.run_id = r["run_id"].get<std::string>();
        if (const auto it = seen.find(e.run_id); it != seen.end()) {  // listed by two shards
          if (runs[it->second].folder != folder) runs[it->second].also_in.push_back(folder);
          continue;
        }
        seen[e.run_id] = runs.size();
        e.params = parse_canonical(r["params"].get<std::string>());
        e.folder = folder;
        runs.push_back(std::move(e));
      }
    }
  }
  return runs;
}

const std::vector<std::string>& report_metrics() {
  static const std::vector<std::string> kMetrics = {
      "coverage",       "energy_used",    "time_used",    "energy_remaining",
      "time_remaining", "modality_ratio", "plan_ms_mean", "wall_s"};
  return kMetrics;
}

double metric_value(const SummaryRow& r, const std::string& m) {
  if (m == "coverage") return r.coverage;
  if (m == "energy_used") return r.energy_used;
  if (m == "time_used") return r.time_used;
  if (m == "energy_remaining") return r.energy_remaining;
  if (m == "time_remaining") return r.time_remaining;
  if (m == "modality_ratio") return r.modality_ratio ? *r.modality_ratio : std::nan("");
  if (m == "plan_ms_mean") return r.plan_ms_mean;
  if (m == "plan_ms_p95") return r.plan_ms_p95;
  if (m == "wall_s") return r.wall_s;
  if (m == "mode_switches") return r.mode_switches;
  if (m == "collisions") return r.collisions;
  if (m == "ground_time") return r.ground_time;
  if (m == "air_time") return r.air_time;
  if (m == "sim_time") return r.sim_time;
  throw std::invalid_argument("unknown metric " + m);
}

std::string cell_key(const std::map<std::string, std::string>& params) {
  std::string key;
  for (const auto& [k, v] : params)
    if (k != "seed") key += k + "=" + v + ";";
  return key;
}

std::map<std::string, SummaryRow> read_rows(std::vector<ExpectedRun>& expected) {
  std::map<std::string, SummaryRow> rows;
  for (auto& e : expected) {
    std::vector<fs::path> order{e.folder};
    order.insert(order.end(), e.also_in.begin(), e.also_in.end());
    for (const auto& folder : order) {
      const auto dir = folder / "runs" / e.run_id;
      const RunFolder f = read_run_folder(dir, e.run_id);
      if (!f.finished) continue;
      if (f.damaged())
        throw scenarios::InputError((dir / "summary.csv").string(), "(file)",
                                    "damaged: " + f.damage + " (re-run the sweep to repair it)");
      rows[e.run_id] = *f.row;
      e.folder = folder;
      break;
    }
  }
  return rows;
}

std::vector<Cell> build_cells(const std::vector<ExpectedRun>& expected,
                              const std::map<std::string, SummaryRow>& rows) {
  std::vector<Cell> cells;
  std::map<std::string, std::size_t> index;
  for (const auto& e : expected) {
    auto params = e.params;
    params.erase("seed");
    const auto key = cell_key(params);
    auto [it, fresh] = index.try_emplace(key, cells.size());
    if (fresh) cells.push_back(Cell{.params = params});
    Cell& cell = cells[it->second];
    ++cell.expected;
    const auto row = rows.find(e.run_id);
    if (row == rows.end())
      ++cell.missing;
    else if (row->second.status == "ok") {
      cell.ok_rows.push_back(row->second);
      cell.ok_folders.push_back(e.folder / "runs" / e.run_id);
    } else if (row->second.status == "timeout")
      ++cell.timeout;
    else
      ++cell.failed;
  }
  for (auto& cell : cells)
    for (const auto& m : report_metrics()) {
      std::vector<double> v;
      for (const auto& r : cell.ok_rows)
        if (const double x = metric_value(r, m); !std::isnan(x)) v.push_back(x);
      cell.metrics[m] = summarize(v);
    }
  return cells;
}

int run_report(const ReportOptions& options) {
  if (options.folders.empty())
    throw scenarios::InputError("command line", "DIR", "name at least one sweep folder");
  const fs::path out = options.out.empty() ? options.folders.front() / "report" : options.out;
  require_output_folder(out, "--out");
  auto expected = expected_runs(options.folders);
  const auto rows = read_rows(expected);
  const auto cells = build_cells(expected, rows);
  fs::create_directories(out);

  std::vector<std::string> param_cols = {"scene", "scene_seed", "planner", "energy",
                                         "time",  "iterations", "sensor",  "sensor_engine"};
  // Any other parameter of a cell (a sim-time limit, an option set or swept) is a column too.
  std::set<std::string> extra;
  for (const auto& cell : cells)
    for (const auto& [k, v] : cell.params)
      if (std::find(param_cols.begin(), param_cols.end(), k) == param_cols.end()) extra.insert(k);
  param_cols.insert(param_cols.end(), extra.begin(), extra.end());
  // cells.csv: one row per cell, every metric's n/mean/std/CI.
  std::vector<std::string> header = param_cols;
  for (const char* c : {"expected", "ok", "failed", "timeout", "missing"}) header.emplace_back(c);
  for (const auto& m : report_metrics())
    for (const char* s : {"_n", "_mean", "_std", "_ci95_low", "_ci95_high"})
      header.push_back(m + s);
  std::string csv = csv_line(header) + "\n";
  for (const auto& cell : cells) {
    std::vector<std::string> f;
    for (const auto& p : param_cols)
      f.push_back(csv_field(cell.params.count(p) ? cell.params.at(p) : ""));
    for (int n : {cell.expected, static_cast<int>(cell.ok_rows.size()), cell.failed, cell.timeout,
                  cell.missing})
      f.push_back(std::to_string(n));
    for (const auto& m : report_metrics()) {
      const auto& s = cell.metrics.at(m);
      f.push_back(std::to_string(s.n));
      for (double v : {s.mean, s.std, s.ci95_low, s.ci95_high})
        f.push_back(s.n ? csv_number(v) : "");
    }
    csv += csv_line(f) + "\n";
  }
  write_file_atomically(out / "cells.csv", csv);
  // Every finished run's row, merged over the folders (shards), in expected order.
  std::vector<SummaryRow> merged;
  for (const auto& e : expected)
    if (const auto it = rows.find(e.run_id); it != rows.end()) merged.push_back(it->second);
  write_file_atomically(out / "summary.csv", summary_csv(merged));

  // report.md: the same, readable; mean +- CI half-width.
  std::ostringstream md;
  md << "# Report\n\nFolders: ";
  for (const auto& f : options.folders) md << "`" << f.string() << "` ";
  md << "\n\n" << expected.size() << " expected runs, " << rows.size() << " finished.\n\n";
  md << "| scene | planner | E | T | iter | sensor |";
  for (const auto& k : extra) md << " " << k << " |";
  md << " n ok | failed | timeout | missing |";
  for (const auto& m : report_metrics()) md << " " << m << " |";
  md << "\n|---|---|---|---|---|---|---|---|---|---|";
  for (std::size_t i = 0; i < extra.size(); ++i) md << "---|";
  for (std::size_t i = 0; i < report_metrics().size(); ++i) md << "---|";
  md << "\n";
  bool incomplete = false;
  for (const auto& cell : cells) {
    auto p = [&](const char* k) {
      return cell.params.count(k) ? cell.params.at(k) : std::string();
    };
    md << "| " << p("scene") << " | " << p("planner") << " | " << p("energy") << " | " << p("time")
       << " | " << (p("iterations") == "0" ? "default" : p("iterations")) << " | "
       << (p("sensor").empty() ? "default" : p("sensor")) << " | ";
    for (const auto& k : extra) md << p(k.c_str()) << " | ";
    md << cell.ok_rows.size() << " | " << cell.failed << " | " << cell.timeout << " | "
       << cell.missing << " |";
    incomplete |= cell.failed || cell.timeout || cell.missing;
    for (const auto& m : report_metrics()) {
      const auto& s = cell.metrics.at(m);
      const std::string half = s.n > 1 ? " ± " + report_number(s.ci95_high - s.mean) : "";
      md << " " << (s.n ? report_number(s.mean) + half : "–")
         << " |";
    }
    md << "\n";
  }
  md << "\nValues: mean ± half-width of the 95% confidence interval (Student t) over the ok runs "
        "of each cell; failed, timed-out and missing runs are counted, not averaged.\n";
  // What each run's metrics.csv says, per cell (report_behaviour.hpp).
  const BehaviourTable behaviour = behaviour_table(cells);
  if (!behaviour.metrics.empty()) {
    write_file_atomically(out / "behaviour.csv", behaviour_csv(cells, behaviour, param_cols));
    md << behaviour_markdown(cells, behaviour, std::vector<std::string>(extra.begin(), extra.end()));
  }
  if (options.ceiling) {
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    write_ceilings(out, options.jobs > 0 ? options.jobs : static_cast<int>(cores));
    md << ceiling_markdown(out);
  }
  const auto plots = write_report_plots(cells, out);
  if (!plots.empty()) {
    md << "\n## Plots\n\n";
    for (const auto& p : plots)
      md << "![" << p.stem().string() << "](" << p.filename().string() << ")\n\n";
  }
  write_file_atomically(out / "report.md", md.str());
  spdlog::info("report: {} cells, {} plots in {}", cells.size(), plots.size(), out.string());
  return incomplete ? 1 : 0;
}

}  // namespace tabv::harness
