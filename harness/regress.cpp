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
#include "harness/stats.hpp"
#include "scenarios/input_error.hpp"

namespace tabv::harness {
namespace {

namespace fs = std::filesystem;

double value(const SummaryRow& r, const std::string& metric) {
  if (metric == "returned_home") return r.returned_home ? 1.0 : 0.0;
  return metric_value(r, metric);
}

// Every column but the wall-clock ones (tripwire: deterministic runs reproduce these exactly).
bool deterministic_fields_equal(const SummaryRow& a, const SummaryRow& b) {
  const auto fa = to_fields(a), fb = to_fields(b);
  const auto& cols = summary_columns();
  for (std::size_t i = 0; i < cols.size(); ++i)
    if (!is_wall_clock_column(cols[i]) && fa[i] != fb[i]) return false;
  return true;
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

  std::map<std::string, const ExpectedRun*> cur_by_id;
  for (const auto& e : cur_expected) cur_by_id[e.run_id] = &e;
  std::set<std::string> base_ids;
  // cell -> metric -> paired values
  std::map<std::string, std::map<std::string, std::pair<std::vector<double>, std::vector<double>>>>
      pairs;
  for (const auto& e : base_expected) {
    base_ids.insert(e.run_id);
    if (!cur_by_id.count(e.run_id)) {
      result.unpaired.push_back(e.run_id);
      continue;
    }
    ++result.paired;
    const auto b = base_rows.find(e.run_id);
    const auto c = cur_rows.find(e.run_id);
    const bool b_ok = b != base_rows.end() && b->second.status == "ok";
    const bool c_ok = c != cur_rows.end() && c->second.status == "ok";
    if (b_ok && !c_ok) result.new_failures.push_back(e.run_id);
    if (!b_ok && c_ok) result.fixed_failures.push_back(e.run_id);
    if (!b_ok || !c_ok) continue;
    if (!deterministic_fields_equal(b->second, c->second)) result.changed_runs.push_back(e.run_id);
    auto params = e.params;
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
    if (!base_ids.count(e.run_id)) result.unpaired.push_back(e.run_id);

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
  md << "## New failures (" << r.new_failures.size() << ")\n\n";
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
