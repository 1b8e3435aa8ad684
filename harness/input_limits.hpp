#pragma once
// The input limits of the README's "Input limits" (issue 15), enforced before any work starts:
// a value outside them is bad input (exit 2, one line naming the file and key). Each is far
// beyond what the paper's experiments use, and close enough that nothing downstream overflows,
// allocates without bound or runs for ever (a budget of 1e308 made the sim-time limit infinite).

#include <cstdint>
#include <filesystem>
#include <string>

namespace tabv::harness {

/// Energy and time budgets: finite, > 0, at most this (energy units; s). The paper's largest is
/// E 5000, T 900.
inline constexpr double kMaxBudget = 1.0e6;
/// An explicit sim-time limit: finite, > 0, at most this, s (0 = the default 2 T + 300).
inline constexpr double kMaxSimTimeLimitS = 1.0e7;
/// Seeds (planner and scene): 0 .. 2^53, so that a seed survives a round trip through a double
/// (CSV readers, JSON) unchanged.
inline constexpr long long kMaxSeed = 1LL << 53;
/// BM-MCTS iterations per decision.
inline constexpr int kMaxIterations = 1000000;
/// Runs in one experiment grid, and the largest `seeds = N` count.
inline constexpr long long kMaxGridRuns = 1000000;
/// [limits]: run_memory_mb at most 1 TiB, run_wall_s at most ~11.6 days.
inline constexpr long long kMaxRunMemoryMb = 1LL << 20;
inline constexpr double kMaxRunWallS = 1.0e6;

/// Throws scenarios::InputError(file, key, ...) unless `v` is finite and in (0, max].
void require_positive_at_most(double v, double max, const std::string& file,
                              const std::string& key);
/// Throws scenarios::InputError(file, key, ...) unless 0 <= seed <= kMaxSeed.
void require_seed(long long seed, const std::string& file, const std::string& key);
/// Throws scenarios::InputError("command line", key, ...) when `folder` exists and is not a
/// directory (an output folder on an existing file), before any work starts.
void require_output_folder(const std::filesystem::path& folder, const std::string& key);

}  // namespace tabv::harness
