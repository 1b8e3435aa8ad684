#pragma once
// `tabvbench reproduce TARGET [--quick] [--jobs N] --out DIR` (CONTRACTS.md): one experiment of
// the paper (an id of PARAMETERS.md "Experiments to reproduce"), or `all`. For each id it runs the
// checked-in spec harness/experiments/reproduce/<id>.toml (--quick: <id>.quick.toml) with
// run_sweep into DIR/<id>/ (same layout and resume behaviour as `sweep`), reports into
// DIR/<id>/report/ (run_report) and writes DIR/<id>/paper.md (the paper's figures next to ours).
// `all` also writes DIR/index.md.
//
// s8.3-compute runs no episodes: it is mapped to the decision-time benchmark bench_planner
// (tests/bench/bench_planner.cpp), looked for beside the tabvbench executable; its JSON goes to
// DIR/s8.3-compute/bench_planner.json. Without that binary, `reproduce s8.3-compute` fails
// (exit 1) and `all` skips it with a message.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace tabv::harness {

struct ReproduceOptions {
  std::string target;               ///< an id of reproduce_ids() or "all"
  bool quick = false;               ///< the <id>.quick.toml specs
  bool allow_mixed_builds = false;  ///< as SweepOptions: resume into folders of another build
  int jobs = 0;                     ///< parallel runs per sweep; 0: the number of cores
  std::filesystem::path out;
  std::filesystem::path executable;  ///< tabvbench: runs' children, and where specs are looked for
  /// As SweepOptions::run_in_fork.
  std::function<int(const std::vector<std::string>&)> run_in_fork;
  std::filesystem::path experiments_dir;  ///< empty: experiments_dir_for(executable)
};

/// The experiment ids of PARAMETERS.md, in its order (s8.3-compute included).
[[nodiscard]] const std::vector<std::string>& reproduce_ids();

/// The folder holding reproduce/<id>.toml: $TABV_EXPERIMENTS_DIR if set; else the first of
/// <exe dir>/../harness/experiments (a build folder inside the source tree, e.g. build/) and
/// <built-in scene spec dir>/../../harness/experiments (the source tree the build was configured
/// from) that has a reproduce/ folder. Throws std::runtime_error naming the places tried.
[[nodiscard]] std::filesystem::path experiments_dir_for(const std::filesystem::path& executable);

/// <dir>/reproduce/<id>.toml, or <id>.quick.toml.
[[nodiscard]] std::filesystem::path reproduce_spec(const std::filesystem::path& experiments_dir,
                                                   const std::string& id, bool quick);

/// Runs the experiment(s). An unknown target or a bad spec throws scenarios::InputError before
/// anything is written. Returns 0 when every sweep completed (runs that failed are reported, not
/// fatal), 1 when an experiment could not run.
int run_reproduce(const ReproduceOptions& options);

}  // namespace tabv::harness
