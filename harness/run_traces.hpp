#pragma once
// What paper.md reads from a run's own files beside its summary (issue 13): how far the robot
// went (s6-extreme: did it leave home?) and its phases, the stretches flown and rolled
// (fig7-house against the paper's fly, roll, fly, roll, fly), from trajectory.csv; one metric
// of metrics.csv (s8.3-decision: elevated_coverage).

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tabv::harness {

/// The farthest the run's trajectory.csv went (xy) from its first sample, m; nullopt without
/// a readable trajectory.
[[nodiscard]] std::optional<double> farthest_from_start(const std::filesystem::path& run_dir);

/// The value of `metric` in the run's metrics.csv; nullopt without the file or the row.
[[nodiscard]] std::optional<double> run_metric(const std::filesystem::path& run_dir,
                                               const std::string& metric);

/// Every row of the run's metrics.csv (name, value), in the file's order; empty without the
/// file. A value that does not parse is left out.
[[nodiscard]] std::vector<std::pair<std::string, double>> run_metrics(
    const std::filesystem::path& run_dir);

/// A stretch in one modality: consecutive trajectory samples with the same `mode` (air or
/// ground), from its first sample to the first sample of the next stretch.
struct Phase {
  bool air = false;
  double t0 = 0, t1 = 0;
};
/// The run's phases; nullopt without a readable trajectory.csv.
[[nodiscard]] std::optional<std::vector<Phase>> phases_of(const std::filesystem::path& run_dir);

/// "roll 0-14 s, fly 14-60 s, ...": every phase, the rolls at home included.
[[nodiscard]] std::string describe(const std::vector<Phase>& phases);

/// Whether the phases hold the paper's Fig. 7 pattern fly, roll, fly, roll, fly (Sec. VII-A's
/// phases 01-04: fly in, roll the platform, fly up, roll the upper floor, fly the hall and
/// home) as consecutive phases.
[[nodiscard]] bool has_fig7_pattern(const std::vector<Phase>& phases);

}  // namespace tabv::harness
