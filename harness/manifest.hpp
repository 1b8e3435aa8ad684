#pragma once
// DIR/manifest.json of a sweep (issue 6): the spec, the build, the host, the expected run
// list, start and end times. It is what makes a folder resumable, and what `report` checks
// shard folders against.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "harness/experiment_spec.hpp"

namespace tabv::harness {

/// The identity of this build, recorded in manifests (git commit, build type).
struct BuildInfo {
  std::string commit;
  std::string build_type;
};
[[nodiscard]] BuildInfo this_build();

struct Manifest {
  nlohmann::json json;
  std::filesystem::path file_name = "manifest.json";  ///< per shard: manifest.shard-K-of-N.json
};

/// The manifest's file name for a shard (K/N = 1/1: "manifest.json").
[[nodiscard]] std::string manifest_file_name(int shard_k, int shard_n);

[[nodiscard]] Manifest make_manifest(const ExperimentSpec& spec, const BuildInfo& build,
                                     const std::vector<RunParams>& runs, int shard_k, int shard_n);
/// Written atomically; a resumed sweep keeps the first start time.
void write_manifest(const std::filesystem::path& out, Manifest& manifest);
/// Records the end time.
void finish_manifest(const std::filesystem::path& out, Manifest& manifest);

/// Throws scenarios::InputError (exit 2) if `out` holds a different experiment (another name or
/// spec text) or, unless `allow_mixed_builds`, results of another build.
void check_resumable(const std::filesystem::path& out, const ExperimentSpec& spec,
                     const BuildInfo& build, bool allow_mixed_builds, int shard_k, int shard_n);

/// Every manifest in `out` (all shards), parsed.
[[nodiscard]] std::vector<nlohmann::json> read_manifests(const std::filesystem::path& out);
/// One manifest from its text, checked for the shape every reader relies on; throws
/// scenarios::InputError naming `file` and the key (the fuzz target's entry point).
[[nodiscard]] nlohmann::json parse_manifest(const std::string& text,
                                            const std::filesystem::path& file);

}  // namespace tabv::harness
