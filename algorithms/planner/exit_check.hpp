#pragma once
// The replanning triggers and exit mechanism of Supp. 4.

#include <optional>

#include "algorithms/planner/decision.hpp"
#include "algorithms/planner/decision_context.hpp"

namespace tabv::algorithms {

/// Exit conditions that hold before any search (Supp. 4): iii) no frontier clusters remain;
/// ii) remaining E <= E(G_i, p_H) or remaining T <= T(G_i, p_H), the conservative costs home
/// from the robot's pose. Condition i) (no valid node) is the search's own outcome.
[[nodiscard]] std::optional<DecisionReason> exit_before_search(const DecisionContext& ctx);

/// A return-home decision for `reason`, carrying the conservative cost home.
[[nodiscard]] Decision return_home_decision(const DecisionContext& ctx, DecisionReason reason);

/// Replanning (Supp. 4). The interval is not given by the paper: 2 s of simulated time
/// (several decisions per metre flown at v_A = 1 m/s).
struct ReplanOptions {
  double goal_covered_fraction = 0.5;  ///< i) the goal's cluster is more than this covered
  double interval_s = 2.0;             ///< iii) a fixed interval, s (not given; chosen)

  template <class Visitor>
  void visit(Visitor&& v) {
    v("goal_covered_fraction", goal_covered_fraction);
    v("interval_s", interval_s);
  }
};

enum class ReplanTrigger : std::uint8_t {
  kNone,
  kGoalCovered,         ///< i) the goal's cluster covered > 50% (or gone)
  kTrajectoryFinished,  ///< ii) the planned trajectory was fully executed
  kInterval,            ///< iii) the interval elapsed
};

/// What the episode knows about the current goal.
struct ReplanInputs {
  double goal_cluster_covered_fraction = 0.0;  ///< 0..1 (frontier cluster's covered fraction)
  bool goal_cluster_gone = false;              ///< the cluster no longer exists
  bool trajectory_finished = false;
  double time_since_plan_s = 0.0;  ///< simulated time since the last decision
};

/// The first trigger that holds, in the order of Supp. 4.
[[nodiscard]] ReplanTrigger replan_trigger(const ReplanInputs& in, const ReplanOptions& options);

}  // namespace tabv::algorithms
