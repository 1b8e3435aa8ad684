#pragma once
// A FUEL-like aerial planner (Supp. 8.1; Zhou et al., FUEL, RA-L 2021): a global tour over the
// clusters minimising time, then a local refinement of the next few viewpoints. No energy or
// time awareness: it explores until the budget runs out.

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <string_view>
#include <tuple>

#include "algorithms/planner/planner.hpp"
#include "algorithms/planner/planner_options.hpp"

namespace tabv::algorithms {

/// Defaults: FUEL's (refined_num 7, refined_radius 5 m).
struct FuelOptions {
  int refine_count = 7;          ///< clusters of the tour's head refined at most
  double refine_radius_m = 5.0;  ///< only clusters within this distance are refined, m
  /// FUEL's cost matrix (FrontierFinder::updateFrontierCostMatrix): a path search on the map
  /// (PathEstimator::lattice_length, FUEL's ViewNode::searchPath) for every pair of cluster
  /// viewpoints, kept per pair until either cluster changes, and for every move from the
  /// robot. false: the path estimator's estimates (Supp. 3.2), as the other planners price.
  bool pairwise_search = true;

  /// Throws std::invalid_argument naming a value out of range.
  void validate() const;

  template <class Visitor>
  void visit(Visitor&& v) {
    v("refine_count", refine_count, "clusters of the tour's head refined at most");
    v("refine_radius_m", refine_radius_m, "only clusters within this distance are refined, m");
    v("pairwise_search", pairwise_search,
      "FUEL's cost matrix: a map search between every pair of viewpoints (false: estimates)");
  }
};

/// Aerial viewpoints only (AS). Global tour: an open path from the robot over each cluster's
/// first AS viewpoint (the greedy's most informative), edge cost FUEL's
/// max(length / v_A, |dyaw| / omega_A), no return leg. The lengths come from FUEL's pairwise
/// search (FuelOptions::pairwise_search): between clusters, searched once per pair of
/// cluster ids and viewpoints, as FUEL keeps each frontier's cost list until it changes.
/// Refinement: over the first clusters of
/// the tour within refine_radius_m (at least one), one viewpoint per cluster among its AS set,
/// the choice of least total time to the next tour cluster (a layered shortest path). Returns
/// home only when no clusters remain; budgets are never checked (the episode stops it when
/// energy runs out).
class FuelPlanner final : public Planner {
 public:
  FuelPlanner(const PlannerCommonOptions& common, const FuelOptions& options);

  [[nodiscard]] std::string_view name() const override { return "fuel"; }
  [[nodiscard]] Decision decide(const ExplorationState& state, const Budget& remaining) override;

 private:
  /// Flight length between two cluster viewpoints: FUEL's search, once per pair.
  [[nodiscard]] double pair_length(int cluster_a, const Eigen::Vector3d& a, int cluster_b,
                                   const Eigen::Vector3d& b, const ExplorationState& state);

  PlannerCommonOptions common_;
  FuelOptions options_;
  /// FUEL's per-frontier cost lists: (cluster ids, viewpoints) -> length, m. Pairs whose
  /// cluster is gone are dropped at every decision.
  using PairKey = std::tuple<int, int, double, double, double, double, double, double>;
  std::map<PairKey, double> pair_lengths_;
};

}  // namespace tabv::algorithms
