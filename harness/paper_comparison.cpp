#include "harness/paper_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "harness/ceiling_markdown.hpp"
#include "harness/claim_table.hpp"
#include "harness/claims.hpp"
#include "harness/csv.hpp"
#include "harness/decision_comparison.hpp"
#include "harness/markdown_text.hpp"
#include "harness/paper_figures.hpp"
#include "harness/paper_rows.hpp"
#include "harness/plot.hpp"
#include "harness/run_traces.hpp"
#include "harness/summary_row.hpp"

namespace tabv::harness {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string slurp(const fs::path& p) { return read_text(p); }

// One row of report/cells.csv: parameters, run counts, metric means.
struct CellView {
  std::map<std::string, std::string> params;
  int expected = 0, ok = 0, failed = 0, timeout = 0, missing = 0;
  std::map<std::string, double> mean;
  std::map<std::string, int> n;

  [[nodiscard]] std::string p(const std::string& k) const {
    const auto it = params.find(k);
    return it == params.end() ? std::string() : it->second;
  }
  [[nodiscard]] double num(const std::string& k) const {
    const std::string v = p(k);
    return v.empty() ? kNaN : std::stod(v);
  }
  [[nodiscard]] double m(const std::string& metric) const {
    const auto it = mean.find(metric);
    const auto c = n.find(metric);
    return it == mean.end() || c == n.end() || c->second == 0 ? kNaN : it->second;
  }
  /// modality_ratio with "all ground" (ok runs but none flew) as +infinity.
  [[nodiscard]] double ratio() const {
    const double r = m("modality_ratio");
    return std::isnan(r) && ok > 0 ? kInf : r;
  }
};

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::vector<CellView> read_cells(const fs::path& file) {
  const auto table = parse_csv(slurp(file));
  static const std::set<std::string> kParams = {"scene", "scene_seed", "planner", "energy",
                                                "time",  "iterations", "sensor",  "sensor_engine"};
  std::vector<CellView> cells;
  for (const auto& row : table.rows) {
    CellView c;
    for (std::size_t i = 0; i < table.header.size() && i < row.size(); ++i) {
      const std::string& h = table.header[i];
      const std::string& v = row[i];
      if (kParams.contains(h))
        c.params[h] = v;
      else if (h == "expected")
        c.expected = std::stoi(v);
      else if (h == "ok")
        c.ok = std::stoi(v);
      else if (h == "failed")
        c.failed = std::stoi(v);
      else if (h == "timeout")
        c.timeout = std::stoi(v);
      else if (h == "missing")
        c.missing = std::stoi(v);
      else if (ends_with(h, "_mean"))
        c.mean[h.substr(0, h.size() - 5)] = v.empty() ? kNaN : std::stod(v);
      else if (ends_with(h, "_n"))
        c.n[h.substr(0, h.size() - 2)] = v.empty() ? 0 : std::stoi(v);
    }
    cells.push_back(std::move(c));
  }
  return cells;
}

std::vector<SummaryRow> read_rows(const fs::path& file) {
  std::vector<SummaryRow> rows;
  if (!fs::exists(file)) return rows;
  const auto table = parse_csv(slurp(file));
  for (const auto& r : table.rows) rows.push_back(parse_summary_row(table.header, r));
  return rows;
}

std::string f(double v, int decimals = 1) { return fixed(v, decimals); }


bool same(double a, double b) { return std::abs(a - b) < 1e-9; }

/// Coverage of the ok runs of one planner and budget.
std::vector<double> coverages(const std::vector<SummaryRow>& rows, const std::string& planner,
                              double energy, double time_s) {
  std::vector<double> out;
  for (const auto& r : rows)
    if (r.status == "ok" && r.planner == planner && std::abs(r.energy_budget - energy) < 1e-9 &&
        std::abs(r.time_budget - time_s) < 1e-9)
      out.push_back(r.coverage);
  return out;
}

/// The ceiling of a scene and budget from report_dir/ceiling.csv (its "ceiling" route).
std::optional<double> ceiling_of(const fs::path& report_dir, const std::string& scene,
                                 double energy, double time_s) {
  const fs::path file = report_dir / "ceiling.csv";
  if (!fs::exists(file)) return std::nullopt;
  const CsvTable t = parse_csv(slurp(file));
  const int sc = t.column("scene"), e = t.column("energy_budget"), tm = t.column("time_budget"),
            route = t.column("route"), cov = t.column("coverage");
  if (sc < 0 || e < 0 || tm < 0 || route < 0 || cov < 0) return std::nullopt;
  for (const auto& r : t.rows)
    if (r[sc] == scene && r[route] == "ceiling" && std::abs(std::stod(r[e]) - energy) < 1e-9 &&
        std::abs(std::stod(r[tm]) - time_s) < 1e-9)
      return std::stod(r[cov]);
  return std::nullopt;
}

// Per-run table: the columns a phase-style experiment (fig7, s7, s6) is judged by.
void run_table(std::ostringstream& md, const std::vector<const SummaryRow*>& rows) {
  md << "| run | scene | coverage % | time used s | E left | T left s | ground s | air s | "
        "switches | returned home | exit |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto* r : rows)
    md << "| " << r->run_id << " | " << r->scene << " | " << f(100 * r->coverage) << " | "
       << f(r->time_used) << " | " << f(r->energy_remaining) << " | " << f(r->time_remaining)
       << " | " << f(r->ground_time) << " | " << f(r->air_time) << " | " << r->mode_switches
       << " | " << (r->returned_home ? "yes" : "no") << " | " << r->exit_reason << " |\n";
  if (rows.empty()) md << "| (no ok runs) |||||||||||\n";
}

void table12(std::ostringstream& md, const std::vector<CellView>& cells,
             const std::vector<SummaryRow>& rows, const fs::path& report_dir) {
  md << "\n## Tables 1-2: coverage, energy used, time taken\n\n"
        "| case | planner | coverage % (paper) | coverage % (ours) | energy used (paper) | energy "
        "used "
        "(ours) | time taken s (paper) | time taken s (ours) | runs ok / expected |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  auto find = [&](const std::string& planner, double e, double t) -> const CellView* {
    for (const auto& c : cells)
      if (c.p("planner") == planner && same(c.num("energy"), e) && same(c.num("time"), t))
        return &c;
    return nullptr;
  };
  for (const auto& pe : paper_tables_1_2()) {
    const CellView* c = find(pe.planner, pe.energy_budget, pe.time_budget);
    auto paper_val = [](const std::optional<double>& v, bool used_up) {
      return v ? f(*v, 0) + (used_up ? "*" : "") : std::string("not given");
    };
    auto ours_val = [&](const std::string& metric, double budget) {
      if (!c) return std::string("not run");
      const double v = c->m(metric);
      return f(v, 0) + (!std::isnan(v) && v >= 0.95 * budget ? "*" : "");
    };
    md << "| E" << f(pe.energy_budget, 0) << ", T" << f(pe.time_budget, 0) << " | " << pe.planner
       << " | " << f(pe.coverage_pct) << (pe.note.empty() ? "" : " (" + pe.note + ")") << " | "
       << (c ? f(100 * c->m("coverage")) : "not run") << " | "
       << paper_val(pe.energy_used, pe.energy_used_up) << " | "
       << ours_val("energy_used", pe.energy_budget) << " | "
       << paper_val(pe.time_taken_s, pe.time_used_up)
       << (pe.time_in_table_1_s ? " (Table 1: " + f(*pe.time_in_table_1_s, 0) + ")" : "") << " | "
       << ours_val("time_used", pe.time_budget) << " | "
       << (c ? std::to_string(c->ok) + " / " + std::to_string(c->expected) : "–") << " |\n";
  }
  md << "\nOurs: mean over the cell's ok runs; * = at least 95% of the budget used (the paper's * "
        "marks a resource used up).\n";

  // The paper's claims (Sec. VII-B, Tables 1-2), at 5 seeds per cell: case 1 BM-MCTS covers
  // the most (93.2 vs at most 92.1: "at least as much", within 0.03); case 2 BM-MCTS and
  // UAV-only tie (94.6) with FUEL close (95.4: "about equal", within 0.05) and both ground
  // planners far behind (61.5, 66.4: "more", by at least 0.10); each case's level within 10
  // points of the paper's (of the ceiling where the paper's is above it); every run home.
  ClaimTable claims;
  const std::string scene = kPaperTablesScene;
  for (const auto& [e, t] : {std::pair{300.0, 400.0}, {800.0, 100.0}}) {
    const std::string label = "case E" + f(e, 0) + ", T" + f(t, 0) + ": ";
    const auto bm = coverages(rows, "bm-mcts", e, t);
    if (e == 300.0) {
      for (const char* rival : {"fuel", "uav-only", "ugv-only", "ugv-cross"})
        claims.add(label + "BM-MCTS covers at least as much as " + std::string(rival) +
                       " (93.2 vs at most 92.1)",
                   claim_not_less(bm, coverages(rows, rival, e, t), 0.03));
      claims.add(label + "BM-MCTS covers 93.2 %",
                 claim_level(bm, 0.932, 0.10, ceiling_of(report_dir, scene, e, t)));
    } else {
      claims.add(label + "BM-MCTS and UAV-only cover about the same (94.6 vs 94.6)",
                 claim_equivalent(bm, coverages(rows, "uav-only", e, t), 0.05));
      claims.add(label + "BM-MCTS and FUEL cover about the same (94.6 vs 95.4)",
                 claim_equivalent(bm, coverages(rows, "fuel", e, t), 0.05));
      for (const char* rival : {"ugv-only", "ugv-cross"})
        claims.add(label + "BM-MCTS covers more than " + std::string(rival) + " (94.6 vs " +
                       (std::string(rival) == "ugv-only" ? "61.5" : "66.4") + ")",
                   claim_greater(bm, coverages(rows, rival, e, t), 0.10));
      claims.add(label + "BM-MCTS covers 94.6 %",
                 claim_level(bm, 0.946, 0.10, ceiling_of(report_dir, scene, e, t)));
    }
    std::size_t home = 0, runs = 0;
    for (const auto& r : rows)
      if (r.status == "ok" && r.planner == "bm-mcts" && same(r.energy_budget, e) &&
          same(r.time_budget, t)) {
        ++runs;
        home += r.returned_home;
      }
    claims.add(label + "BM-MCTS returns home", claim_all(home, runs, "home"));
  }
  md << claims.markdown();
}

void fig8_budgets(std::ostringstream& md, const std::vector<CellView>& all,
                  const std::vector<SummaryRow>& rows) {
  std::vector<CellView> cells;
  for (const auto& c : all)
    if (c.p("planner") == "bm-mcts" && c.ok > 0) cells.push_back(c);
  std::set<double> es, ts;
  for (const auto& c : cells) es.insert(c.num("energy")), ts.insert(c.num("time"));
  auto at = [&](double e, double t) -> const CellView* {
    for (const auto& c : cells)
      if (same(c.num("energy"), e) && same(c.num("time"), t)) return &c;
    return nullptr;
  };
  auto matrix = [&](const std::string& title, const std::function<double(const CellView&)>& v,
                    int dec) {
    md << "\n### " << title << " (rows E, columns T)\n\n| E \\ T |";
    for (double t : ts) md << " " << f(t, 0) << " |";
    md << "\n|---|";
    for (std::size_t i = 0; i < ts.size(); ++i) md << "---|";
    md << "\n";
    for (double e : es) {
      md << "| " << f(e, 0) << " |";
      for (double t : ts) {
        const CellView* c = at(e, t);
        md << " " << (c ? f(v(*c), dec) : "–") << " |";
      }
      md << "\n";
    }
  };
  md << "\n## Fig. 8(a)-(b): BM-MCTS over the budget grid\n\nThe paper gives these as heatmaps, "
        "not numbers; its trends are checked below. Means over each cell's ok runs.\n";
  matrix(
      "(a) modality ratio = ground time / air time", [](const CellView& c) { return c.ratio(); },
      2);
  matrix(
      "(b) energy remaining", [](const CellView& c) { return c.m("energy_remaining"); }, 0);
  matrix(
      "(b) time remaining, s", [](const CellView& c) { return c.m("time_remaining"); }, 0);

  // Each trend (Sec. VII-A, Fig. 8): over the varying budget, with the other one fixed, each
  // pair of neighbouring cells is a one-sided test over their runs that the later cell is
  // higher (or lower); the trend holds when every pair does (README, "Verdicts").
  using Metric = std::function<double(const SummaryRow&)>;
  auto runs = [&](double e, double t, const Metric& v) {
    std::vector<double> out;
    for (const auto& r : rows)
      if (r.status == "ok" && r.planner == "bm-mcts" && same(r.energy_budget, e) &&
          same(r.time_budget, t) && !std::isnan(v(r)))
        out.push_back(v(r));
    return out;
  };
  auto trend = [&](bool vary_time, const Metric& v, bool falling) {
    std::vector<std::pair<std::string, Verdict>> parts;
    for (double fixed : vary_time ? es : ts) {
      std::vector<double> xs(vary_time ? ts.begin() : es.begin(), vary_time ? ts.end() : es.end());
      for (std::size_t i = 1; i < xs.size(); ++i) {
        const auto lo = vary_time ? runs(fixed, xs[i - 1], v) : runs(xs[i - 1], fixed, v);
        const auto hi = vary_time ? runs(fixed, xs[i], v) : runs(xs[i], fixed, v);
        if (lo.empty() && hi.empty()) continue;
        std::string label(vary_time ? "E" : "T");  // appended: GCC 12 misreads a + chain
        label.append(f(fixed, 0)).append(": ").append(vary_time ? "T" : "E");
        label.append(f(xs[i - 1], 0)).append(" -> ").append(f(xs[i], 0));
        const auto saturated = [](const std::vector<double>& x) {
          return !x.empty() && std::all_of(x.begin(), x.end(), [](double y) { return std::isinf(y); });
        };
        Verdict verdict = falling ? claim_greater(lo, hi, 0.0) : claim_greater(hi, lo, 0.0);
        if (saturated(lo) && saturated(hi)) {  // neither cell ever flew: nothing to order
          verdict.outcome = ClaimOutcome::kInconclusive;
          verdict.too_few = true;
          verdict.reason = "both cells saturated (no run flew)";
        }
        parts.emplace_back(label, std::move(verdict));
      }
    }
    return parts;
  };
  // Ground time / air time per run; +inf for a run that never flew.
  const Metric ratio = [](const SummaryRow& r) {
    if (r.modality_ratio) return *r.modality_ratio;
    return r.ground_time > 0 ? kInf : kNaN;
  };
  ClaimTable claims;
  claims.add_group("modality ratio rises as T grows", "same E, next larger T: higher ratio",
                   trend(true, ratio, false));
  claims.add_group("modality ratio rises as E shrinks", "same T, next smaller E: higher ratio",
                   trend(false, ratio, true));
  claims.add_group("same E: larger T -> more E left", "same E, next larger T: more energy remaining",
                   trend(true, [](const SummaryRow& r) { return r.energy_remaining; }, false));
  claims.add_group("same T: larger E -> more T left", "same T, next larger E: more time remaining",
                   trend(false, [](const SummaryRow& r) { return r.time_remaining; }, false));
  md << claims.markdown()
     << "\nA run that never flew has ratio ∞; two neighbouring cells in which no run flew are "
        "inconclusive (saturated), not a rise.\n";
}

void fig8_iterations(std::ostringstream& md, const std::vector<CellView>& all,
                     const std::vector<SummaryRow>& rows) {
  std::vector<const CellView*> cells;
  for (const auto& c : all)
    if (c.p("planner") == "bm-mcts") cells.push_back(&c);
  std::sort(cells.begin(), cells.end(), [](const CellView* a, const CellView* b) {
    return a->num("iterations") < b->num("iterations");
  });
  auto imbalance = [](const CellView& c) {
    return std::abs(c.m("energy_remaining") / c.num("energy") -
                    c.m("time_remaining") / c.num("time"));
  };
  md << "\n## Fig. 8(c): remaining E/T and compute against iterations\n\nThe paper plots these; "
        "its trends are checked below. Imbalance = |E_r / E_all − T_r / T_all|.\n\n"
        "| iterations | runs ok / expected | decision ms (mean) | E remaining | T remaining s | "
        "imbalance | coverage % |\n|---|---|---|---|---|---|---|\n";
  for (const auto* c : cells) {
    const double it = c->num("iterations");
    md << "| " << (it == 0 ? std::string("default") : f(it, 0)) << " | " << c->ok << " / "
       << c->expected << " | " << f(c->m("plan_ms_mean"), 2) << " | " << f(c->m("energy_remaining"))
       << " | " << f(c->m("time_remaining")) << " | " << f(imbalance(*c), 3) << " | "
       << f(100 * c->m("coverage")) << " |\n";
  }
  // Each trend: neighbouring iteration counts as a one-sided test over their runs.
  std::set<int> counts;
  for (const auto& r : rows)
    if (r.status == "ok" && r.planner == "bm-mcts") counts.insert(r.iterations);
  auto runs = [&](int it, const std::function<double(const SummaryRow&)>& v) {
    std::vector<double> out;
    for (const auto& r : rows)
      if (r.status == "ok" && r.planner == "bm-mcts" && r.iterations == it) out.push_back(v(r));
    return out;
  };
  auto trend = [&](const std::function<double(const SummaryRow&)>& v, bool falling) {
    std::vector<std::pair<std::string, Verdict>> parts;
    const std::vector<int> its(counts.begin(), counts.end());
    for (std::size_t i = 1; i < its.size(); ++i) {
      const auto lo = runs(its[i - 1], v), hi = runs(its[i], v);
      parts.emplace_back(std::to_string(its[i - 1]) + " -> " + std::to_string(its[i]),
                         falling ? claim_greater(lo, hi, 0.0) : claim_greater(hi, lo, 0.0));
    }
    return parts;
  };
  ClaimTable claims;
  claims.add_group("more iterations -> more compute",
                   "next larger iteration count: higher mean decision ms",
                   trend([](const SummaryRow& r) { return r.plan_ms_mean; }, false));
  claims.add_group("more iterations -> E_r and T_r more balanced",
                   "next larger iteration count: smaller imbalance",
                   trend(
                       [](const SummaryRow& r) {
                         return std::abs(r.energy_remaining / r.energy_budget -
                                         r.time_remaining / r.time_budget);
                       },
                       true));
  md << claims.markdown();
}

void s6_extreme(std::ostringstream& md, const std::vector<SummaryRow>& rows,
                const fs::path& report_dir) {
  const auto paper = paper_s6_extreme();
  const auto ok = ok_rows(rows, [](const SummaryRow&) { return true; });
  md << "\n## Supp. 6: extreme budgets\n\n| | E | T | E remaining | T remaining s | returned home "
        "| "
        "coverage % |\n|---|---|---|---|---|---|---|\n| paper | "
     << f(paper.energy_budget, 0) << " | " << f(paper.time_budget, 0) << " | "
     << f(paper.energy_remaining, 0) << " | " << f(paper.time_remaining_s, 0)
     << " | yes | not given |\n";
  for (const auto* r : ok)
    md << "| ours: " << r->run_id << " | " << f(r->energy_budget, 0) << " | "
       << f(r->time_budget, 0) << " | " << f(r->energy_remaining) << " | " << f(r->time_remaining)
       << " | " << (r->returned_home ? "yes" : "no") << " (" << r->exit_reason << ") | "
       << f(100 * r->coverage, 2) << " |\n";
  // The paper's robot leaves, explores a portion and comes back with E_r 5, T_r 10: a robot
  // that never leaves the pad must not pass (issue 13). How far each run went comes from its
  // trajectory.csv in the sweep folder beside the report (runs/<id>/).
  Checks checks;
  int home = 0, left_home = 0, near_paper = 0, traced = 0;
  for (const auto* r : ok) {
    home += r->returned_home;
    const auto far = farthest_from_start(report_dir.parent_path() / "runs" / r->run_id);
    traced += far.has_value();
    left_home += r->returned_home && far && *far >= 1.0;
    near_paper += r->returned_home && r->energy_remaining >= paper.energy_remaining / 2 &&
                  r->energy_remaining <= paper.energy_remaining * 2 &&
                  r->time_remaining >= paper.time_remaining_s / 2 &&
                  r->time_remaining <= paper.time_remaining_s * 2;
  }
  const int n = static_cast<int>(ok.size());
  checks.add("returns home", "ok runs that ended at home", home, n);
  checks.add("leaves home, explores and comes back",
             "ok runs that went at least 1 m from their start (trajectory.csv; " +
                 std::to_string(traced) + " of " + std::to_string(n) + " found) and ended home",
             left_home, n);
  checks.add("returns with E_r = 5, T_r = 10", "ok runs home with E_r in [2.5, 10] and T_r in [5, 20] (within 2x)",
             near_paper, n);
  md << checks.markdown();
}

void s7_large_house(std::ostringstream& md, const std::vector<SummaryRow>& rows) {
  const auto ok = ok_rows(rows, [](const SummaryRow&) { return true; });
  md << "\n## Supp. 7: the large two-story house\n\nPaper: completed in "
     << f(kPaperS7CompletionS, 0) << " s (E = T = 900). Ours, per run:\n\n";
  run_table(md, ok);
  Checks checks;
  int done = 0, fast = 0;
  for (const auto* r : ok) {
    const bool complete = r->returned_home && r->exit_reason == "no_clusters";
    done += complete;
    fast += complete && r->time_used <= kPaperS7CompletionS;
  }
  checks.add("completes the exploration and returns home", "ok runs with exit no_clusters and home",
             done, static_cast<int>(ok.size()));
  checks.add("completed in 243 s", "ok runs complete within 243 s", fast,
             static_cast<int>(ok.size()));
  md << checks.markdown();
}

void fig7_house(std::ostringstream& md, const std::vector<SummaryRow>& rows,
                const fs::path& report_dir) {
  const auto ok = ok_rows(rows, [](const SummaryRow&) { return true; });
  md << "\n## Fig. 7: the two-story house\n\nThe paper shows the phases and curves of one run (no "
        "table); coverage and remaining E/T over time are plotted in [report/](report/report.md). "
        "Ours, per run:\n\n";
  run_table(md, ok);
  // The phases of each run (trajectory.csv in the sweep folder beside the report) against the
  // paper's list, and Fig. 7(e): the aerial minus terrestrial children's mean reward at each
  // decision (decisions.csv, reward_diff), over time.
  const fs::path runs_dir = report_dir.parent_path() / "runs";
  md << "\nPhases (from trajectory.csv; the paper: fly, roll the first-floor platform, fly up, roll "
        "the second floor, fly the hall and home):\n\n| run | phases |\n|---|---|\n";
  int pattern = 0, traced = 0;
  LinePlot reward{.title = "Fig. 7(e): mean reward of aerial minus terrestrial root children",
                  .xlabel = "t (s)",
                  .ylabel = "reward difference"};
  for (const auto* r : ok) {
    const auto phases = phases_of(runs_dir / r->run_id);
    traced += phases.has_value();
    pattern += phases && has_fig7_pattern(*phases);
    md << "| " << r->run_id << " | " << (phases ? describe(*phases) : "no trajectory.csv") << " |\n";
    const fs::path decisions = runs_dir / r->run_id / "decisions.csv";
    if (!fs::exists(decisions)) continue;
    try {
      const CsvTable d = parse_csv(slurp(decisions));
      const int tc = d.column("t"), rc = d.column("reward_diff");
      if (tc < 0 || rc < 0) continue;
      Series line{.title = "seed " + std::to_string(r->seed)};
      for (const auto& row : d.rows)
        if (!row[rc].empty()) {
          line.x.push_back(std::stod(row[tc]));
          line.y.push_back(std::stod(row[rc]));
        }
      if (!line.x.empty()) reward.series.push_back(std::move(line));
    } catch (const std::exception&) {
    }
  }
  if (!reward.series.empty() && plot_lines(reward, report_dir / "fig7e_reward_difference.png"))
    md << "\n![Fig. 7(e)](report/fig7e_reward_difference.png)\n";
  Checks checks;
  int both = 0, switches = 0, home = 0;
  for (const auto* r : ok) {
    both += r->ground_time > 0 && r->air_time > 0;
    switches += r->mode_switches >= 4;
    home += r->returned_home;
  }
  const int n = static_cast<int>(ok.size());
  checks.add("both modalities are used", "ok runs with ground and air time", both, n);
  checks.add("phases fly, roll, fly, roll, fly",
             "ok runs whose trajectory.csv holds the five phases in that order (" +
                 std::to_string(traced) + " of " + std::to_string(n) + " found)",
             pattern, n);
  checks.add("at least 4 mode switches", "ok runs with at least 4 modality switches", switches, n);
  checks.add("returns home", "ok runs that ended at home", home, n);
  md << checks.markdown();
}

}  // namespace

std::string paper_markdown(const std::string& id, const fs::path& report_dir,
                           const std::string& spec_label) {
  const auto cells = read_cells(report_dir / "cells.csv");
  const auto rows = read_rows(report_dir / "summary.csv");
  int expected = 0, ok = 0, failed = 0, timeout = 0, missing = 0;
  for (const auto& c : cells) {
    expected += c.expected;
    ok += c.ok;
    failed += c.failed;
    timeout += c.timeout;
    missing += c.missing;
  }
  std::ostringstream md;
  md << "# " << id << ": the paper's figures next to ours\n\n"
     << "Spec: `" << spec_label << "`. Runs: " << expected << " expected, " << ok << " ok, "
     << failed << " failed, " << timeout << " timed out, " << missing
     << " missing. Full tables and plots: "
     << "[report/report.md](report/report.md).\n\n"
     << "**Paper** (PARAMETERS.md): " << paper_claim(id) << "\n";
  if (id == "table1-2")
    table12(md, cells, rows, report_dir);
  else if (id == "fig8-budgets")
    fig8_budgets(md, cells, rows);
  else if (id == "fig8-iterations")
    fig8_iterations(md, cells, rows);
  else if (id == "s6-extreme")
    s6_extreme(md, rows, report_dir);
  else if (id == "s7-large-house")
    s7_large_house(md, rows);
  else if (id == "fig7-house")
    fig7_house(md, rows, report_dir);
  else if (id == "s8.3-decision")
    s8_3_decision(md, rows, report_dir);
  else
    throw std::invalid_argument("paper_markdown: no comparison for experiment '" + id + "'");
  md << ceiling_markdown(report_dir);
  if (failed + timeout + missing > 0)
    md << "\nFailed, timed-out and missing runs are left out of every figure and check above; "
          "report.md lists them per cell.\n";
  return md.str();
}

}  // namespace tabv::harness
