#pragma once
// `tabvbench regress --baseline A --current B [--out FILE.md]` (issue 6): pairs runs of two
// sweeps by their parameters (same run_id = same parameters, same seed), and per cell and
// metric asks a paired Wilcoxon signed-rank test (Holm-corrected over cells) AND an effect-size
// threshold; a change is a regression only when both say so. Runs that became failures are
// their own category. Because runs are deterministic, every run whose results changed at all
// is listed too (a zero-noise tripwire), apart from the statistical verdict.
//
// With across_options, runs pair by their parameters without their [options] (the option
// overrides in the run id): a variant sweep (the same spec with an [options] table added)
// against its baseline, seed by seed. The report then also gives, per metric, the mean paired
// difference over every pair with its 95% confidence interval: the figure that says whether a
// change helps buildings in general (harness/experiments/every_scene.toml).

#include <filesystem>
#include <string>
#include <vector>

namespace tabv::harness {

/// A metric the verdict looks at, and which way is better.
struct VerdictMetric {
  std::string name;
  bool higher_is_better = true;
  double min_effect = 0.02;  ///< |mean change| must exceed this (absolute, in the metric's unit)
};

struct RegressOptions {
  std::filesystem::path baseline;
  std::filesystem::path current;
  std::filesystem::path out;  ///< Markdown report; default <current>/regress.md
  double alpha = 0.05;        ///< family-wise level after Holm's correction
  std::vector<VerdictMetric> metrics = {
      {"coverage", true, 0.02}, {"returned_home", true, 0.1}, {"collisions", false, 1.0}};
  /// Pair runs that differ only in their options (see above). false: by run id.
  bool across_options = false;
};

/// One metric over every pair of the comparison: the paired difference current - baseline.
struct OverallChange {
  std::string metric;
  std::size_t pairs = 0;
  double baseline_mean = 0, current_mean = 0;
  double difference_mean = 0, ci95_low = 0, ci95_high = 0;  ///< Student t over the pairs
};

struct CellChange {
  std::string cell;
  std::string metric;
  std::size_t pairs = 0;
  double baseline_mean = 0, current_mean = 0;
  double p_value = 1, p_holm = 1;
  bool significant = false, large = false;
  bool regression = false, improvement = false;
};

struct RegressResult {
  std::vector<CellChange> changes;          ///< every cell x metric with >= 1 pair
  std::vector<OverallChange> overall;       ///< every verdict metric with >= 1 pair
  std::vector<std::string> new_failures;    ///< ok in baseline, failed/timeout/missing now
  std::vector<std::string> fixed_failures;  ///< failed in baseline, ok now
  std::vector<std::string> changed_runs;    ///< tripwire: any deterministic column differs
  std::vector<std::string> unpaired;        ///< run ids present in only one sweep
  int paired = 0;                           ///< run ids present in both sweeps
  [[nodiscard]] bool regressed() const;
};

/// Compares the sweeps (no files written). With across_options, throws scenarios::InputError
/// naming the sweep when two of its runs differ only in their options (a pair must be unique).
[[nodiscard]] RegressResult compare_sweeps(const RegressOptions& options);

/// Writes the Markdown report (and its plots beside it). Returns 1 on regression, else 0.
/// Throws scenarios::InputError (exit 2, nothing written) when no run pairs: nothing compared.
int run_regress(const RegressOptions& options);

}  // namespace tabv::harness
