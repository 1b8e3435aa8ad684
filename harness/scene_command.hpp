#pragma once
// `tabvbench scene`: generate a scene and write scene.obj, scene.json, scene.png (CONTRACTS.md).

#include <cstdint>
#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "scenarios/scene.hpp"
#include "scenarios/truth.hpp"

namespace tabv::harness {

struct SceneCommandOptions {
  std::string scene;  ///< built-in name or path to a .toml spec
  std::uint64_t seed = 1;
  std::filesystem::path out;
  double resolution_m = 0.1;  ///< ground-truth voxel edge (issue 2 default)
  bool render = true;         ///< write scene.png
};

/// scene.json's content: bbox, explorable volume (m^3), triangle count, floors, home, sensor.
[[nodiscard]] nlohmann::json scene_summary_json(const scenarios::Scene& scene,
                                                const scenarios::GroundTruth& truth);

/// Builds the scene and its ground truth, then writes the three files atomically.
/// Bad input throws scenarios::InputError before anything is written. Returns the exit status.
int run_scene_command(const SceneCommandOptions& options);

}  // namespace tabv::harness
