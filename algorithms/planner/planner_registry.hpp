#pragma once
// Planners by name (issue 4, CONTRACTS.md `--planner`): adding one is one file and one line
// in planner_registry.cpp.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "algorithms/cost/modality_set.hpp"
#include "algorithms/planner/bm_mcts_tree.hpp"
#include "algorithms/planner/fuel_planner.hpp"
#include "algorithms/planner/planner.hpp"
#include "algorithms/planner/planner_options.hpp"
#include "algorithms/planner/tsp_planner.hpp"

namespace tabv::algorithms {

/// Everything any registered planner may be configured with.
struct PlannerOptions {
  std::uint64_t seed = 1;  ///< seeds the planner's generator (the run's seed)
  PlannerCommonOptions common;
  BmMctsOptions bm_mcts;  ///< also `uav-only`, `ugv-only`, `ugv-cross`
  TspOptions tsp;
  FuelOptions fuel;
};

/// The named planner. Throws std::invalid_argument for an unknown name (listing the known
/// ones) or bad options.
[[nodiscard]] std::unique_ptr<Planner> make_planner(std::string_view name,
                                                    const PlannerOptions& options = {});

/// What the explorer needs to know of a planner besides its decisions.
struct PlannerTraits {
  /// The modalities the planner may use: its viewpoints and, through the explorer, its motion
  /// (`uav-only` and `fuel` fly, `ugv-only` rolls, the others both).
  ModalitySet modalities = ModalitySet::kBimodal;
  /// Whether it plans within the budgets. FUEL does not (Supp. 8.2; the paper's FUEL explores
  /// until a resource is used up: 300* and 100* in Table 1): the explorer's return rule leaves
  /// it alone and the episode ends when either budget is spent.
  bool budget_aware = true;
  /// Whether it follows a global tour recomputed at every decision (FUEL, Supp. 8.2): its own
  /// FSM replans as soon as the goal's frontier is covered, so the explorer applies
  /// ReplanOptions::tour_goal_covered_min_s to it instead of goal_covered_min_s.
  bool tour_follower = false;
};

/// The named planner's traits. Throws std::invalid_argument for an unknown name.
[[nodiscard]] PlannerTraits planner_traits(std::string_view name);

/// The registered names, in registration order.
[[nodiscard]] std::vector<std::string> planner_names();

}  // namespace tabv::algorithms
