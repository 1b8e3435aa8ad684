#pragma once
// What a planner decides (issue 4 "One interface"): the next goal viewpoint with its
// modality and the planned branch, or "return home" with the reason (Supp. 4).

#include <cstdint>
#include <limits>
#include <vector>

#include "algorithms/cost/cost_model.hpp"
#include "algorithms/viewpoint/viewpoint.hpp"
#include "vehicle/model.hpp"

namespace tabv::algorithms {

/// Remaining (or total) energy and time. Energy in the cost model's units, time in s.
struct Budget {
  double energy = 0.0;
  double time_s = 0.0;
};

enum class DecisionKind : std::uint8_t { kGoto, kReturnHome };

/// Why a planner decided what it did. The return reasons are the `exit_reason` words of
/// CONTRACTS.md (Supp. 4 exit mechanism).
enum class DecisionReason : std::uint8_t {
  kExplore,       ///< a goal to go to (not an exit)
  kNoClusters,    ///< no frontier clusters remain (Supp. 4 iii)
  kNoValidNode,   ///< every candidate was pruned: none can be visited and still get home (i)
  kBudgetReturn,  ///< remaining E <= E(G_i, p_H) or remaining T <= T(G_i, p_H) (ii)
};

/// "explore", "no_clusters", "no_valid_node", "budget_return".
[[nodiscard]] const char* to_string(DecisionReason r);
[[nodiscard]] const char* to_string(DecisionKind k);  // "goto", "return_home"

/// One viewpoint of a planned sequence.
struct PlannedStep {
  int group_index = -1;  ///< index into ExplorationState::groups
  int cluster_id = -1;
  Strategy strategy = Strategy::kAerial;
  int viewpoint_index = -1;  ///< index into the group's strategy set
  Viewpoint viewpoint;       ///< carries the modality it is sensed in
  /// The modality of the move into this viewpoint (eq. 7: the latter viewpoint's).
  vehicle::Modality travel_modality = vehicle::Modality::kAerial;
  double energy_at_arrival = 0.0;  ///< E_R: estimated energy left on arrival (eq. 7)
  double time_at_arrival_s = 0.0;  ///< T_R: estimated time left on arrival (eq. 7), s
};

/// What a decision cost and saw. Wall time is measured by the caller (plan_ms in
/// CONTRACTS.md), never inside the algorithms (determinism).
struct DecisionDiagnostics {
  int iterations = 0;           ///< search iterations run (BM-MCTS)
  int nodes = 0;                ///< tree nodes (BM-MCTS, excluding the root) or candidates scored
  int pruned = 0;               ///< candidates rejected by the prune of Sec. V-E
  long long assignments = 0;    ///< AS/HS assignments enumerated (tsp)
  bool truncated = false;       ///< tsp: only the `cap` nearest clusters were enumerated
  bool fully_expanded = false;  ///< BM-MCTS: the tree holds every valid branch
  /// Fig. 7(e): mean reward of the root's aerial children minus that of its terrestrial
  /// children, reward = -G of eq. (6b); NaN unless both kinds exist.
  double aerial_minus_terrestrial_reward = std::numeric_limits<double>::quiet_NaN();
  /// The planner's estimate of E_r and T_r for the chosen goal (eq. 8, or the baseline's
  /// own estimate); NaN for return decisions.
  double expected_energy_remaining = std::numeric_limits<double>::quiet_NaN();
  double expected_time_remaining_s = std::numeric_limits<double>::quiet_NaN();
};

struct Decision {
  DecisionKind kind = DecisionKind::kReturnHome;
  DecisionReason reason = DecisionReason::kNoClusters;
  /// The planned sequence; front() is the goal (empty for return decisions).
  std::vector<PlannedStep> branch;
  /// The conservative cost home from the robot's pose (Supp. 4 ii), in the modality the
  /// planner's return model uses.
  Cost home_cost;
  DecisionDiagnostics diagnostics;

  [[nodiscard]] bool is_goto() const { return kind == DecisionKind::kGoto; }
  /// The goal; precondition: is_goto().
  [[nodiscard]] const PlannedStep& goal() const { return branch.front(); }
};

}  // namespace tabv::algorithms
