#pragma once
// `tabvbench run` (CONTRACTS.md): one seeded episode, written to DIR: summary.csv (one row,
// every column), trajectory.csv, decisions.csv, final.png, map.bt.

#include <filesystem>

#include "harness/episode.hpp"

namespace tabv::harness {

struct RunCommandOptions {
  EpisodeOptions episode;
  std::filesystem::path out;
  bool render = true;  ///< write final.png
};

/// The run's id, as `sweep` derives it from the same parameters.
[[nodiscard]] std::string run_id_of(const EpisodeOptions& episode);

/// Writes the episode's files atomically into `dir` (created if needed).
void write_episode_files(const EpisodeResult& result, const std::filesystem::path& dir, bool render);

/// Runs and writes. Returns 0, or 1 when the episode failed (status "failed").
int run_run_command(const RunCommandOptions& options);

}  // namespace tabv::harness
