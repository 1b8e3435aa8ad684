#pragma once
// The cost matrix of the grouped guidance TSP (Sec. V-C, Fig. 5(c)): paths that start at a
// given point, visit a set of viewpoint groups and end at the home station p_H.

#include <cstdint>
#include <span>
#include <vector>

namespace tabv::algorithms {

/// Costs among n groups, and from each group home. Costs are "time" in the paper's guidance
/// path (T(G_i, G_j, (T+A)/2), s) but any non-negative additive cost works; the matrix may be
/// asymmetric. Home is the fixed final destination (Fig. 5(c): no edge leaves it).
struct GuidanceCosts {
  int n = 0;
  std::vector<double> between;  ///< n * n, row-major: between[i * n + j] = cost of i -> j
  std::vector<double> home;     ///< n: cost of i -> p_H

  [[nodiscard]] double at(int i, int j) const {
    return between[static_cast<std::size_t>(i) * n + j];
  }
  /// Throws std::invalid_argument when the sizes do not match n.
  void validate() const;
};

/// Where a guidance path starts: its cost to each of the n groups, and straight home.
struct GuidanceStart {
  std::span<const double> cost_to;  ///< n entries, indexed like GuidanceCosts
  double cost_home = 0.0;           ///< used when no group remains
};

/// An open path start -> order... -> home and its total cost.
struct GuidancePath {
  std::vector<int> order;  ///< group ids, in visiting order
  double cost = 0.0;       ///< start leg + legs between groups + leg home
  bool exact = false;      ///< true: proven optimal (Held-Karp)
};

/// Options of the guidance TSP solver (Sec. V-C: exact DP for few groups, a heuristic beyond).
struct GuidanceOptions {
  /// Held-Karp DP up to this many groups (issue 4: "about 12"; memory 2^n n entries, so at
  /// most 16); nearest neighbour + 2-opt + Or-opt beyond.
  int exact_max_groups = 12;
  /// Moves of the heuristic are tried towards each group's this many nearest groups.
  int neighbours = 8;
  /// Bound on local-search passes per query (each pass is linear in the path length).
  int max_passes = 50;
  /// Queries without a warm start: after the local search, this many double-bridge kicks
  /// (iterated local search), each kept only when it improves. A seeded generator picks the
  /// cut points, so results are reproducible.
  int kicks = 24;
  std::uint64_t kick_seed = 1;

  /// Throws std::invalid_argument naming a value out of range.
  void validate() const;

  template <class Visitor>
  void visit(Visitor&& v) {
    v("exact_max_groups", exact_max_groups, "guidance TSP solved exactly (Held-Karp) up to this many groups (Sec. V-C; chosen)");
    v("neighbours", neighbours, "guidance TSP local search: nearest groups tried per move (chosen)");
    v("max_passes", max_passes, "guidance TSP local search: passes per query (chosen)");
    v("kicks", kicks, "guidance TSP: perturbation restarts without a warm start (chosen)");
  }
};

/// Cost of start -> order -> home.
[[nodiscard]] double path_cost(const GuidanceCosts& costs, const GuidanceStart& start,
                               std::span<const int> order);

}  // namespace tabv::algorithms
