#include "harness/regress.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "harness/atomic_file.hpp"
#include "harness/csv.hpp"
#include "harness/plot.hpp"
#include "harness/report.hpp"
#include "harness/run_params.hpp"
#include "harness/stats.hpp"
#include "scenarios/input_error.hpp"

namespace tabv::harness {
namespace {

namespace fs = std::filesystem;

double value(const SummaryRow& r, const std::string& metric) {
  if (metric == "returned_home") return r.returned_home ? 1.0 : 0.0;
  return metric_value(r, metric);
}

// Every column but the wall-clock ones (tripwire: deterministic runs reproduce these exactly),
// and but the run id when the pair's ids differ by their options.
bool deterministic_fields_equal(const SummaryRow& a, const SummaryRow& b, bool ignore_run_id) {
  const auto fa = to_fields(a), fb = to_fields(b);
  const auto& cols = summary_columns();
  for (std::size_t i = 0; i < cols.size(); ++i) {
    if (is_wall_clock_column(cols[i]) || (ignore_run_id && cols[i] == "run_id")) continue;
    if (fa[i] != fb[i]) return false;
  }
  return true;
}

// The run parameters of a run id (RunParams::visit's names); the rest of a run's params are
// its option overrides.
const std::set<std::string>& run_parameter_names() {
  static const std::set<std::string> names = [] {
    std::set<std::string> n;
    RunParams p;
    p.visit([&](const char* name, const auto&, const char*, const char*) { n.insert(name); });
    return n;
  }();
  return names;
}

std::map<std::string, std::string> without_options(const std::map<std::string, std::string>& params) {
  std::map<std::string, std::string> out;
  for (const auto& [k, v] : params)
    if (run_parameter_names().count(k)) out.emplace(k, v);
  return out;
}

// What pairs a run with its counterpart: its id, or (across options) its parameters alone.
std::string pairing_key(const ExpectedRun& e, bool across_options) {
  if (!across_options) return e.run_id;
  std::string key;
  for (const auto& [k, v] : without_options(e.params)) key += k + "=" + v + ";";
  return key;
}

std::map<std::string, const ExpectedRun*> by_pairing_key(const std::vector<ExpectedRun>& runs,
                                                         const fs::path& folder,
                                                         bool across_options, const char* flag) {
  std::map<std::string, const ExpectedRun*> out;
  for (const auto& e : runs) {
    const auto [it, fresh] = out.emplace(pairing_key(e, across_options), &e);
    // By id a repeated run is the same run (a merged manifest lists it once per folder).
    if (!fresh && across_options)
      throw scenarios::InputError("command line", flag,
                                  folder.string() + ": runs " + it->second->run_id + " and " +
                                      e.run_id +
                                      " differ only in their options: --across-options pairs "
                                      "one run per parameter set");
  }
  return out;
}

}  // namespace

bool RegressResult::regressed() const {
  if (!new_failures.empty()) return true;
  for (const auto& c : changes)
    if (c.regression) return true;
  return false;
}

RegressResult compare_sweeps(const RegressOptions& o) {
  auto base_expected = expected_runs({o.baseline});
  auto cur_expected = expected_runs({o.current});
  const auto base_rows = read_rows(base_expected);
  const auto cur_rows = read_rows(cur_expected);
  RegressResult result;

  const bool across = o.across_options;
  const auto cur_by_key = by_pairing_key(cur_expected, o.current, across, "--current");
  const auto base_by_key = by_pairing_key(base_expected, o.baseline, across, "--baseline");
  // cell -> metric -> paired values
  std::map<std::string, std::map<std::string, std::pair<std::vector<double>, std::vector<double>>>>
      pairs;
  for (const auto& e : base_expected) {
    const auto partner = cur_by_key.find(pairing_key(e, across));
    if (partner == cur_by_key.end()) {
      result.unpaired.push_back(e.run_id);
      continue;
    }
    ++result.paired;
    const std::string& cur_id = partner->second->run_id;
    const auto b = base_rows.find(e.run_id);
    const auto c = cur_rows.find(cur_id);
    const bool b_ok = b != base_rows.end() && b->second.status == "ok";
    const bool c_ok = c != cur_rows.end() && c->second.status == "ok";
    if (b_ok && !c_ok) result.new_failures.push_back(e.run_id);
    if (!b_ok && c_ok) result.fixed_failures.push_back(e.run_id);
    if (!b_ok || !c_ok) continue;
    if (!deterministic_fields_equal(b->second, c->second, across)) result.changed_runs.push_back(e.run_id);
    auto params = across ? without_options(e.params) : e.params;
    params.erase("seed");
    const auto cell = cell_key(params);
    for (const auto& m : o.metrics) {
      const double vb = value(b->second, m.name), vc = value(c->second, m.name);
      if (std::isnan(vb) || std::isnan(vc)) continue;
      pairs[cell][m.name].first.push_back(vb);
      pairs[cell][m.name].second.push_back(vc);
    }
  }
  for (const auto& e : cur_expected)
    if (!base_by_key.count(pairing_key(e, across))) result.unpaired.push_back(e.run_id);

  for (const auto& m : o.metrics) {
    OverallChange all{.metric = m.name};
    std::vector<double> before_all, after_all, differences;
    for (const auto& [cell, by_metric] : pairs) {
      const auto it = by_metric.find(m.name);
      if (it == by_metric.end()) continue;
      const auto& [before, after] = it->second;
      for (std::size_t i = 0; i < before.size(); ++i) {
        before_all.push_back(before[i]);
        after_all.push_back(after[i]);
        differences.push_back(after[i] - before[i]);
      }
    }
    if (differences.empty()) continue;
    const Summary d = summarize(differences);
    all.pairs = differences.size();
    all.baseline_mean = summarize(before_all).mean;
    all.current_mean = summarize(after_all).mean;
    all.difference_mean = d.mean;
    all.ci95_low = d.ci95_low;
    all.ci95_high = d.ci95_high;
    result.overall.push_back(all);
  }

  for (const auto& m : o.metrics) {
    std::vector<std::size_t> idx;
    std::vector<double> ps;
    for (const auto& [cell, by_metric] : pairs) {
      const auto it = by_metric.find(m.name);
      if (it == by_metric.end()) continue;
      const auto& [before, after] = it->second;
      CellChange ch{.cell = cell, .metric = m.name, .pairs = before.size()};
      ch.baseline_mean = summarize(before).mean;
      ch.current_mean = summarize(after).mean;
      ch.p_value = wilcoxon_signed_rank(before, after).p_value;
      idx.push_back(result.changes.size());
      ps.push_back(ch.p_value);
      result.changes.push_back(ch);
    }
    const auto adjusted = holm_adjust(ps);
    for (std::size_t i = 0; i < idx.size(); ++i) {
      auto& ch = result.changes[idx[i]];
      ch.p_holm = adjusted[i];
      ch.significant = ch.p_holm < o.alpha;
      const double delta = ch.current_mean - ch.baseline_mean;
      ch.large = std::abs(delta) > m.min_effect;
      const bool worse = m.higher_is_better ? delta < 0 : delta > 0;
      ch.regression = ch.significant && ch.large && worse;
      ch.improvement = ch.significant && ch.large && !worse;
    }
  }
  return result;
}

int run_regress(const RegressOptions& options) {
  const auto r = compare_sweeps(options);
  if (r.paired == 0) {
    throw scenarios::InputError(
        "command line", "--current",
        "no run of " + options.current.string() + " pairs with one of " +
            options.baseline.string() + " (" + std::to_string(r.unpaired.size()) +
            " unpaired runs): nothing was compared");
  }
  const fs::path out = options.out.empty() ? options.current / "regress.md" : options.out;
  if (out.has_parent_path()) fs::create_directories(out.parent_path());
  std::ostringstream md;
  md << "# Regression report\n\nBaseline `" << options.baseline.string() << "`, current `"
     << options.current.string()
     << "`.\n\n**Verdict: " << (r.regressed() ? "REGRESSION" : "no regression")
     << "** (paired Wilcoxon signed-rank, Holm-corrected over cells at alpha = " << options.alpha
     << ", and an effect-size threshold; both must agree).\n\n";
  if (options.across_options)
    md << "Runs paired by their parameters, their options left out (--across-options).\n\n";
  md << "## Over every pair\n\n| metric | pairs | baseline | current | difference | 95% CI |\n"
        "|---|---|---|---|---|---|\n";
  for (const auto& a : r.overall)
    md << "| " << a.metric << " | " << a.pairs << " | " << csv_number(a.baseline_mean) << " | "
       << csv_number(a.current_mean) << " | " << csv_number(a.difference_mean) << " | "
       << csv_number(a.ci95_low) << " .. " << csv_number(a.ci95_high) << " |\n";
  md << "\n## New failures (" << r.new_failures.size() << ")\n\n";
  for (const auto& id : r.new_failures) md << "- `" << id << "`\n";
  md << "\n## Cells that changed\n\n| cell | metric | pairs | baseline | current | p | p (Holm) | "
        "verdict |\n"
        "|---|---|---|---|---|---|---|---|\n";
  std::vector<const CellChange*> shown;
  for (const auto& c : r.changes)
    if (c.baseline_mean != c.current_mean) shown.push_back(&c);
  for (const auto* c : shown)
    md << "| " << c->cell << " | " << c->metric << " | " << c->pairs << " | "
       << csv_number(c->baseline_mean) << " | " << csv_number(c->current_mean) << " | "
       << csv_number(c->p_value) << " | " << csv_number(c->p_holm) << " | "
       << (c->regression    ? "regression"
           : c->improvement ? "improvement"
                            : "within noise")
       << " |\n";
  md << "\n## Zero-noise tripwire: runs whose results changed at all (" << r.changed_runs.size()
     << ")\n\n"
     << "Runs are deterministic, so any difference here is a real change of behaviour, "
        "whatever the statistical verdict says.\n\n";
  for (const auto& id : r.changed_runs) md << "- `" << id << "`\n";
  md << "\n## Fixed failures (" << r.fixed_failures.size() << ")\n\n";
  for (const auto& id : r.fixed_failures) md << "- `" << id << "`\n";
  md << "\n## Unpaired runs (" << r.unpaired.size() << ")\n\n";
  for (const auto& id : r.unpaired) md << "- `" << id << "`\n";

  // Before/after plot per verdict metric over the changed cells.
  for (const auto& m : options.metrics) {
    Series before{.title = "baseline"}, after{.title = "current"};
    int i = 0;
    for (const auto* c : shown)
      if (c->metric == m.name) {
        before.x.push_back(i);
        before.y.push_back(c->baseline_mean);
        after.x.push_back(i++);
        after.y.push_back(c->current_mean);
      }
    if (before.x.empty()) continue;
    const auto png = fs::path(out).replace_filename(out.stem().string() + "_" + m.name + ".png");
    if (plot_lines({.title = m.name + ": baseline vs current per changed cell",
                    .xlabel = "changed cell #",
                    .ylabel = m.name,
                    .series = {before, after}},
                   png))
      md << "\n![" << m.name << "](" << png.filename().string() << ")\n";
  }
  write_file_atomically(out, md.str());
  spdlog::info("regress: {} ({} new failures, {} changed runs) -> {}",
               r.regressed() ? "REGRESSION" : "no regression", r.new_failures.size(),
               r.changed_runs.size(), out.string());
  return r.regressed() ? 1 : 0;
}

}  // namespace tabv::harness
