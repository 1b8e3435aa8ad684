#pragma once
// A FUEL-like aerial planner (Supp. 8.1; Zhou et al., FUEL, RA-L 2021): a global tour over the
// clusters minimising time, then a local refinement of the next few viewpoints. No energy or
// time awareness: it explores until the budget runs out.

#include <string_view>

#include "algorithms/planner/planner.hpp"
#include "algorithms/planner/planner_options.hpp"

namespace tabv::algorithms {

/// Defaults: FUEL's (refined_num 7, refined_radius 5 m).
struct FuelOptions {
  int refine_count = 7;          ///< clusters of the tour's head refined at most
  double refine_radius_m = 5.0;  ///< only clusters within this distance are refined, m

  /// Throws std::invalid_argument naming a value out of range.
  void validate() const;

  template <class Visitor>
  void visit(Visitor&& v) {
    v("refine_count", refine_count, "clusters of the tour's head refined at most");
    v("refine_radius_m", refine_radius_m, "only clusters within this distance are refined, m");
  }
};

/// Aerial viewpoints only (AS). Global tour: an open path from the robot over each cluster's
/// first AS viewpoint (the greedy's most informative), edge cost FUEL's
/// max(length / v_A, |dyaw| / omega_A), no return leg. Refinement: over the first clusters of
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
  PlannerCommonOptions common_;
  FuelOptions options_;
};

}  // namespace tabv::algorithms
