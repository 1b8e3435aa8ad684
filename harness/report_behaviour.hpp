#pragma once
// The report's behaviour table (issue 12: "measure it, per run"): each run's metrics.csv (how
// the robot decided and moved: goal abandon and frontier switch rates, low-gain time, rolling
// speed, turning in place, ...; run_command.cpp) summarised per cell over its ok runs, as
// behaviour.csv and a section of report.md, so that a variant's effect on behaviour is read
// beside its coverage instead of from each run's folder.

#include <map>
#include <string>
#include <vector>

#include "harness/report.hpp"
#include "harness/stats.hpp"

namespace tabv::harness {

struct BehaviourTable {
  /// Every metric any ok run of any cell wrote, in the order first met (cells in order).
  std::vector<std::string> metrics;
  /// Per cell (the order of `cells`): each metric over the ok runs that wrote it.
  std::vector<std::map<std::string, Summary>> per_cell;
};

/// Reads every ok run's metrics.csv (Cell::ok_folders); a run without one adds nothing.
[[nodiscard]] BehaviourTable behaviour_table(const std::vector<Cell>& cells);

/// behaviour.csv: the cell's parameters (`param_cols`), then per metric n, mean, ci95_low,
/// ci95_high.
[[nodiscard]] std::string behaviour_csv(const std::vector<Cell>& cells, const BehaviourTable& t,
                                        const std::vector<std::string>& param_cols);

/// "## Behaviour" for report.md: one row per cell (scene, planner, E, T and the `extra`
/// parameters), mean +- the CI's half-width per metric; empty when no run wrote metrics.
[[nodiscard]] std::string behaviour_markdown(const std::vector<Cell>& cells,
                                             const BehaviourTable& t,
                                             const std::vector<std::string>& extra);

}  // namespace tabv::harness
