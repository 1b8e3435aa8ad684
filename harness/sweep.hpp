#pragma once
// `tabvbench sweep EXPERIMENT.toml [--jobs N] [--shard K/N] --out DIR` (CONTRACTS.md, issue 6):
// runs every episode of the grid in a child process (a worker process that runs one run after
// another, harness/run_worker.hpp, or an exec'd process per run), several at once, each into
// DIR/runs/<run_id>/ atomically (a temp folder renamed into place, its completion marker
// written last), then rebuilds DIR/summary.csv from the run folders. A second sweep into the
// same DIR skips complete runs and re-runs missing or failed ones.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "harness/experiment_spec.hpp"
#include "harness/summary_row.hpp"

namespace tabv::harness {

struct SweepOptions {
  std::filesystem::path spec;
  std::filesystem::path out;
  int jobs = 0;                      ///< 0: the number of cores
  int shard_k = 1, shard_n = 1;      ///< --shard K/N
  bool dry_run = false;              ///< list the runs, run nothing, write nothing
  bool allow_mixed_builds = false;   ///< resume into a folder made by another build
  std::filesystem::path executable;  ///< the tabvbench binary the children run
  /// When set, runs execute in forked worker processes (harness/run_worker.hpp) that call
  /// this with each run's command line (argv[0] included), instead of exec'ing `executable`
  /// once per run.
  std::function<int(const std::vector<std::string>&)> run_in_fork;
};

/// The vocabulary a spec is checked against: registered planners and built-in scenes.
[[nodiscard]] ExperimentVocabulary default_vocabulary();

/// Reads DIR/runs/<id>/summary.csv for each expected run that has finished (in `runs` order).
[[nodiscard]] std::vector<SummaryRow> collect_rows(const std::filesystem::path& out,
                                                   const std::vector<RunParams>& runs);

/// Runs the sweep. Bad input throws scenarios::InputError before anything is written.
/// Returns 0 when every run is ok, 1 when some failed or timed out.
int run_sweep(const SweepOptions& options);

}  // namespace tabv::harness
