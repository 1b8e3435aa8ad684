#pragma once
// The experiment spec of `sweep` (CONTRACTS.md "Experiment spec"): a TOML file whose [grid]
// lists expand, as a Cartesian product in a stable order, into runs. Every unknown key,
// empty list, negative budget, unknown planner or scene is an InputError (exit 2).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "harness/run_params.hpp"

namespace tabv::harness {

struct ExperimentLimits {
  double run_wall_s = 900;         ///< per-run wall-time limit: SIGTERM, then SIGKILL
  long long run_memory_mb = 2048;  ///< per-run address-space limit (RLIMIT_AS)
};

/// One [[cases]] entry: an (energy, time) pair, run on one scene of grid.scene or, without a
/// scene, on every scene.
struct BudgetCase {
  double energy = 0.0;
  double time = 0.0;
  std::string scene;  ///< empty: every scene
};

struct ExperimentSpec {
  std::string name;
  std::filesystem::path file;
  std::string text;  ///< the spec as read (recorded in the manifest)
  std::vector<std::string> scenes;
  std::vector<long long> scene_seeds{1};
  std::vector<std::string> planners;
  std::vector<double> energies;
  std::vector<double> times;
  /// [[cases]]: (energy, time) pairs run instead of the energies x times product (the paper's
  /// budget cases, e.g. Table 2's (300, 400) and (800, 100)); empty: the product. A case with a
  /// scene lets one spec hold each scene's own cells (harness/experiments/every_scene.toml).
  std::vector<BudgetCase> budget_cases;
  std::vector<int> iterations{0};
  std::vector<std::string> sensors{""};
  std::vector<std::string> sensor_engines{""};
  std::vector<long long> seeds;
  /// One entry per cell of the option axes ([options] plus one value of each option axis of
  /// [grid]), validated: the options that differ from their defaults. One empty cell when
  /// nothing is set.
  std::vector<OptionOverrides> option_cells;
  std::vector<std::string> swept_options;  ///< the [grid] axes that are options, in order
  ExperimentLimits limits;

  /// The runs, in a stable order: scene, scene_seed, planner, energy, time (or the case),
  /// iterations, sensor, sensor_engine, option cell, seed (the last varies fastest).
  [[nodiscard]] std::vector<RunParams> expand() const;
  /// The budget cells the runs use: budget_cases, or every energy with every time (on every
  /// scene).
  [[nodiscard]] std::vector<BudgetCase> cells() const;
  /// cells() as (energy, time) pairs.
  [[nodiscard]] std::vector<std::pair<double, double>> budgets() const;
};

/// What a spec may name; checked while loading so a bad name fails before any run starts.
struct ExperimentVocabulary {
  std::vector<std::string> planners;
  std::vector<std::string> builtin_scenes;
  std::vector<std::string> sensors{"depth", "lidar", "livox"};
  std::vector<std::string> sensor_engines{"bullet", "gl"};
};

/// Reads and validates a spec. Throws scenarios::InputError(file, key, problem).
[[nodiscard]] ExperimentSpec load_experiment_spec(const std::filesystem::path& file,
                                                  const ExperimentVocabulary& vocabulary);
/// The same from the spec's text; `file` names it in messages and scene paths resolve against
/// its folder (the fuzz target's entry point).
[[nodiscard]] ExperimentSpec parse_experiment_spec(std::string text,
                                                   const std::filesystem::path& file,
                                                   const ExperimentVocabulary& vocabulary);

/// Whether two spec texts say the same: equal text, or the same TOML once parsed (comments,
/// blank lines, key order and spacing do not matter). A text that does not parse compares by
/// text alone. A resumed sweep needs the spec its folder was made from (check_resumable).
[[nodiscard]] bool same_spec_content(const std::string& a, const std::string& b);

/// The n-th of `count` deterministic shards (`--shard K/N`, 1-based K): runs whose position
/// in the expanded list is congruent to K-1 modulo N.
[[nodiscard]] std::vector<RunParams> shard(const std::vector<RunParams>& runs, int k, int n);

}  // namespace tabv::harness
