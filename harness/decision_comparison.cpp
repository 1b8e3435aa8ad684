#include "harness/decision_comparison.hpp"

#include <limits>
#include <string>

#include "harness/claim_table.hpp"
#include "harness/markdown_text.hpp"
#include "harness/paper_rows.hpp"
#include "harness/run_traces.hpp"

namespace tabv::harness {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string f(double v, int decimals = 1) { return fixed(v, decimals); }

// Supp. 8.3's "covered": the elevated region observed to this share at the end (metrics.csv
// elevated_coverage). Our choice: the paper marks 92.1% and up as "almost covered" and
// 66.4% as not; 0.9 sits below the lowest mark it gives.
constexpr double kElevatedCovered = 0.9;

}  // namespace

void s8_3_decision(std::ostringstream& md, const std::vector<SummaryRow>& rows,
                   const fs::path& report_dir) {
  md << "\n## Supp. 8.3: NBV vs TSP-2^n vs BM-MCTS\n\n| planner | runs ok | returned home | exits "
        "| coverage % | elevated region % | E remaining | T remaining s |\n"
        "|---|---|---|---|---|---|---|---|\n";
  auto of = [&](const std::string& planner) {
    return ok_rows(rows, [&](const SummaryRow& r) { return r.planner == planner; });
  };
  auto mean = [](const std::vector<const SummaryRow*>& v, double SummaryRow::*field) {
    if (v.empty()) return kNaN;
    double s = 0;
    for (const auto* r : v) s += r->*field;
    return s / static_cast<double>(v.size());
  };
  // The elevated region's observed share per run (metrics.csv in the sweep folder).
  const fs::path runs_dir = report_dir.parent_path() / "runs";
  auto elevated = [&](const SummaryRow& r) { return run_metric(runs_dir / r.run_id, "elevated_coverage"); };
  auto mean_elevated = [&](const std::vector<const SummaryRow*>& v) {
    double s = 0;
    int n = 0;
    for (const auto* r : v)
      if (const auto e = elevated(*r)) s += *e, ++n;
    return n ? s / n : kNaN;
  };
  for (const char* planner : {"nbv", "tsp", "bm-mcts"}) {
    const auto v = of(planner);
    int home = 0;
    for (const auto* r : v) home += r->returned_home;
    md << "| " << planner << " | " << v.size() << " | " << home << " | " << exit_reasons(v) << " | "
       << f(100 * mean(v, &SummaryRow::coverage)) << " | " << f(100 * mean_elevated(v)) << " | "
       << f(mean(v, &SummaryRow::energy_remaining)) << " | "
       << f(mean(v, &SummaryRow::time_remaining)) << " |\n";
  }
  Checks checks;
  // Out of energy: the budget ended the exploration (exhausted, or a forced return) and energy,
  // not time, was the scarcer resource.
  const auto nbv = of("nbv");
  int short_of_energy = 0;
  for (const auto* r : nbv)
    short_of_energy +=
        (r->exit_reason == "budget_exhausted" || r->exit_reason == "budget_return") &&
        r->energy_remaining / r->energy_budget <= r->time_remaining / r->time_budget;
  checks.add(
      "NBV runs out of energy",
      "NBV runs ended by the budget (exhausted or forced return) with energy the scarcer share",
      short_of_energy, static_cast<int>(nbv.size()));
  for (const char* planner : {"tsp", "bm-mcts"}) {
    const auto v = of(planner);
    int covered = 0, finished = 0;
    for (const auto* r : v) {
      const auto e = elevated(*r);
      covered += e && *e >= kElevatedCovered && r->returned_home;
      finished += r->exit_reason == "no_clusters" && r->returned_home;
    }
    std::string how = "runs home with at least ";  // appended: GCC 12 misreads a + chain
    how.append(f(100 * kElevatedCovered, 0))
        .append("% of the elevated region observed (metrics.csv elevated_coverage)");
    checks.add(std::string(planner) + " covers the elevated region and gets home", how, covered,
               static_cast<int>(v.size()));
    checks.add(std::string(planner) + " finishes", "runs with exit no_clusters and home", finished,
               static_cast<int>(v.size()));
  }
  md << checks.markdown();
}

}  // namespace tabv::harness
