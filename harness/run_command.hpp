#pragma once
// `tabvbench run` (CONTRACTS.md): one seeded episode, written to DIR: summary.csv (one row,
// every column), trajectory.csv, decisions.csv, final.png, map.bt, options.json.

#include <filesystem>

#include "harness/episode.hpp"

namespace tabv::harness {

struct RunCommandOptions {
  RunParams params;
  std::vector<std::string> sets;  ///< `--set KEY=VALUE`, in order
  std::filesystem::path out;
  bool render = true;  ///< write final.png
};

/// The episode of a `run` command line: its parameters and its options (`--set` applied and
/// validated; InputError naming the key otherwise).
[[nodiscard]] EpisodeOptions episode_options(const RunCommandOptions& options);

/// Writes the episode's files atomically into `dir` (created if needed).
void write_episode_files(const EpisodeResult& result, const std::filesystem::path& dir,
                         bool render);

/// Runs and writes. Returns 0, or 1 when the episode failed (status "failed").
int run_run_command(const RunCommandOptions& options);

/// `tabvbench options`: every option with its type, default and source (or options.json's
/// form of the defaults). Returns 0.
int print_options(bool as_json);

}  // namespace tabv::harness
