#pragma once
// One episode's row of summary.csv, columns in CONTRACTS.md's order. `run` writes one,
// `sweep` gathers them from the run folders, `report` and `regress` read them back.

#include <optional>
#include <string>
#include <vector>

namespace tabv::harness {

struct SummaryRow {
  // Run parameters.
  std::string run_id;
  std::string scene;
  long long scene_seed = 0;
  std::string planner;
  long long seed = 0;
  std::string sensor;
  int iterations = 0;
  double energy_budget = 0;
  double time_budget = 0;
  // Outcome (metered by the simulation, CONTRACTS.md).
  double coverage = 0;  ///< observed fraction of the ground truth's explorable volume
  double energy_used = 0;
  double time_used = 0;
  double energy_remaining = 0;
  double time_remaining = 0;  ///< negative when the return overran the (soft) time budget
  double ground_time = 0;
  double air_time = 0;
  std::optional<double> modality_ratio;  ///< ground_time / air_time; empty when air_time is 0
  int mode_switches = 0;
  bool returned_home = false;
  std::string exit_reason;  ///< no_clusters, no_valid_node, budget_return, budget_exhausted,
                            ///< sim_time_limit, error
  int collisions = 0;
  int plan_calls = 0;
  double plan_ms_mean = 0;
  double plan_ms_p95 = 0;
  double sim_time = 0;
  double wall_s = 0;
  std::string status = "ok";  ///< ok, failed, timeout
  std::string error;
};

/// The header, in order.
[[nodiscard]] const std::vector<std::string>& summary_columns();
/// Columns that measure the machine, not the algorithm (ignored by determinism checks).
[[nodiscard]] bool is_wall_clock_column(const std::string& column);

/// The row's fields, formatted (CONTRACTS.md: '.' decimals, true/false, error quoted).
[[nodiscard]] std::vector<std::string> to_fields(const SummaryRow& row);
/// A whole summary.csv text with the given rows; `extra_columns` (a sweep's swept options)
/// follow CONTRACTS.md's columns, row i's values in extra_values[i].
[[nodiscard]] std::string summary_csv(
    const std::vector<SummaryRow>& rows, const std::vector<std::string>& extra_columns = {},
    const std::vector<std::vector<std::string>>& extra_values = {});
/// Parses fields named by `header` back into a row. Throws std::invalid_argument naming the
/// column for a missing column or a malformed number.
[[nodiscard]] SummaryRow parse_summary_row(const std::vector<std::string>& header,
                                           const std::vector<std::string>& fields);

}  // namespace tabv::harness
