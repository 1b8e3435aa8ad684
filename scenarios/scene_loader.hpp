#pragma once
// The one entry point from a scene name to a built Scene (CONTRACTS.md: `--scene S`).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "scenarios/scene.hpp"

namespace tabv::scenarios {

/// `scene` is a built-in name (see builtin_scene_names()) or a path to a .toml spec. Builds the
/// mesh for `seed` (a TOML spec's variable parts; an imported mesh ignores it). Throws
/// InputError(file, key, problem) for any bad input. Built-in specs are read from the directory
/// in env var TABV_SPEC_DIR if set, else from the compile definition TABV_SPEC_DIR.
[[nodiscard]] Scene load_scene(const std::string& scene, std::uint64_t seed);

/// two_story_house, office_partition, one_way, large_two_story, single_path_elevated,
/// parking_garage (PARAMETERS.md "Experiments to reproduce").
[[nodiscard]] std::vector<std::string> builtin_scene_names();

/// Where built-in specs are read from (TABV_SPEC_DIR env var, else the compiled-in folder).
[[nodiscard]] std::filesystem::path builtin_spec_dir();

}  // namespace tabv::scenarios
