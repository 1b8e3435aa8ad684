#pragma once
// The guidance path heuristic for many groups (Sec. V-C): nearest neighbour, then 2-opt and
// Or-opt local search on an open path with a fixed start and home as its fixed end.
// Handles asymmetric costs exactly (prefix sums of both directions).

#include <span>
#include <vector>

#include "algorithms/planner/guidance_costs.hpp"

namespace tabv::algorithms {

/// For each group id, its k cheapest other groups among a set (by cost there and back);
/// -1 pads rows of groups outside the set or with fewer than k others.
struct NeighbourLists {
  int k = 0;
  std::vector<int> ids;  ///< n * k

  [[nodiscard]] std::span<const int> of(int group) const {
    return {ids.data() + static_cast<std::size_t>(group) * k, static_cast<std::size_t>(k)};
  }
};

/// Neighbour lists over `groups` (ids of `costs`). O(m^2 log k).
[[nodiscard]] NeighbourLists nearest_neighbours(const GuidanceCosts& costs,
                                                std::span<const int> groups, int k);

/// Greedy order: from the start always to the cheapest unvisited group. O(m^2).
[[nodiscard]] std::vector<int> nearest_neighbour_order(const GuidanceCosts& costs,
                                                       const GuidanceStart& start,
                                                       std::span<const int> groups);

/// Marks the start in a `dirty` list of improve_order().
inline constexpr int kDirtyStart = -1;

/// Local search with 2-opt (segment reversal) and Or-opt (moving 1-3 consecutive groups,
/// either way round) until no move improves (bounded by options.max_passes times the number
/// of groups node examinations). With `lists`, moves are tried only towards listed neighbours
/// (plus the start and home edges), so examining a node costs O(k); without, every pair is
/// tried. Don't-look bits: only `dirty` nodes (group ids, kDirtyStart for the start; empty =
/// all) are examined at first, and the ends of every changed edge after a move. Returns the
/// cost.
double improve_order(const GuidanceCosts& costs, const GuidanceStart& start,
                     std::vector<int>& order, const NeighbourLists* lists,
                     const GuidanceOptions& options, std::span<const int> dirty = {});

}  // namespace tabv::algorithms
