#pragma once
// The guidance path of the BM-MCTS simulation (Sec. V-C, Fig. 5): a grouped TSP from a start
// over the remaining viewpoint groups, ending at the home station. Exact Held-Karp for few
// groups, nearest neighbour + 2-opt + Or-opt beyond; one entry point for each use.

#include <optional>
#include <span>
#include <vector>

#include "algorithms/planner/guidance_costs.hpp"
#include "algorithms/planner/held_karp.hpp"
#include "algorithms/planner/tour_search.hpp"

namespace tabv::algorithms {

/// One-off query: the best path from `start` over every group of `groups` to home. Exact
/// (Held-Karp over the subset) when |groups| <= options.exact_max_groups, else the heuristic,
/// from `warm_start` (reordered to the given groups) when one is given, else from a nearest
/// neighbour order.
[[nodiscard]] GuidancePath solve_guidance_path(const GuidanceCosts& costs,
                                               const GuidanceStart& start,
                                               std::span<const int> groups,
                                               const GuidanceOptions& options = {},
                                               std::span<const int> warm_start = {});

/// Many queries over one cost matrix (one BM-MCTS search). When the matrix has at most
/// options.exact_max_groups groups, one Held-Karp table serves every start and subset exactly
/// in O(n) per query; otherwise each query runs the heuristic with neighbour lists, which is
/// linear in the path length per pass, from a warm start.
class GuidanceSolver {
 public:
  /// Throws std::invalid_argument for inconsistent costs or options.
  GuidanceSolver(GuidanceCosts costs, const GuidanceOptions& options);

  [[nodiscard]] GuidancePath solve(const GuidanceStart& start, std::span<const int> groups,
                                   std::span<const int> warm_start = {}) const;

  [[nodiscard]] const GuidanceCosts& costs() const { return costs_; }
  [[nodiscard]] bool exact() const { return table_.has_value(); }

 private:
  GuidanceCosts costs_;
  GuidanceOptions options_;
  std::optional<HeldKarpTable> table_;
  NeighbourLists lists_;
};

}  // namespace tabv::algorithms
