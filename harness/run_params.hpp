#pragma once
// The parameters of one episode (CONTRACTS.md `run`): one struct, one visit list, which drives
// the `run` command's flags, the run id, the arguments a sweep gives its runs, and the
// summary's parameter columns.

#include <string>
#include <vector>

#include "harness/run_options.hpp"

namespace tabv::harness {

struct RunParams {
  std::string scene;       ///< as written in the spec (or on the command line)
  std::string scene_path;  ///< what `run --scene` receives (a path resolved against the spec)
  long long scene_seed = 1;
  std::string planner = "bm-mcts";
  double energy = 0;
  double time = 0;
  int iterations = 0;         ///< 0: the planner's default (the paper's)
  std::string sensor;         ///< empty: the scene's default sensor
  std::string sensor_engine;  ///< empty: the sensor's default engine
  long long seed = 1;
  double sim_time_limit_s = 0;  ///< 0: 2 x time budget + 300 s
  /// The options that differ from their defaults, canonical and in visit order
  /// (apply_options): part of the run id and passed on as `--set`.
  OptionOverrides options;
  /// The id a sweep gave the run (its folder's); empty: derived from the parameters.
  std::string given_run_id;

  /// Calls v(name, field, flag, help) for every parameter of the id and the command line, in
  /// the id's order. `flag` is the `run` option ("--scene"); scene_path, options and the
  /// given id are not in the list (derived, or flags of their own).
  template <class Visitor>
  void visit(Visitor&& v) {
    v("scene", scene, "--scene", "Built-in scene name or path to a scene spec (.toml)");
    v("scene_seed", scene_seed, "--scene-seed", "Seed of the scene's variable parts");
    v("planner", planner, "--planner", "bm-mcts, nbv, tsp, uav-only, ugv-only, ugv-cross, fuel");
    v("energy", energy, "--energy", "Energy budget E_all (energy units)");
    v("time", time, "--time", "Time budget T_all (s)");
    v("iterations", iterations, "--iterations",
      "BM-MCTS iterations (default: 100; the paper's comparisons use 10)");
    v("sensor", sensor, "--sensor", "depth, lidar or livox (default: the scene's)");
    v("sensor_engine", sensor_engine, "--sensor-engine", "bullet or gl (default: gl)");
    v("seed", seed, "--seed", "Seed of the run (planner and everything random)");
    v("sim_time_limit", sim_time_limit_s, "--sim-time-limit",
      "Sim-time limit in s (default 2 x time budget + 300)");
  }

  /// Throws scenarios::InputError(file, key, ...) for a value outside the input limits
  /// (harness/input_limits.hpp); `file` names where the value came from ("command line" or the
  /// experiment spec), `prefix` goes before each key ("--" or "grid.").
  void validate(const std::string& file, const std::string& prefix) const;

  /// The run's id: the given one, else derived from the parameters alone (not from the grid
  /// position or the machine), so a re-run of the same spec finds its finished runs:
  /// <scene>_<planner>_e<E>_t<T>_s<seed>_<hash>.
  [[nodiscard]] std::string run_id() const;
  /// The canonical text the id hashes: every parameter in visit order (a sim-time limit only
  /// when set), then every option that differs from its default.
  [[nodiscard]] std::string canonical() const;
  /// Arguments of `tabvbench run` for this run (without the program and --out), --run-id
  /// included so the run's summary carries its folder's id.
  [[nodiscard]] std::vector<std::string> run_arguments() const;
};

}  // namespace tabv::harness
