#include "algorithms/planner/exit_check.hpp"

namespace tabv::algorithms {

std::optional<DecisionReason> exit_before_search(const DecisionContext& ctx) {
  if (ctx.no_clusters()) return DecisionReason::kNoClusters;
  const Cost& home = ctx.robot_return();
  if (ctx.remaining().energy <= home.energy || ctx.remaining().time_s <= home.time_s) {
    return DecisionReason::kBudgetReturn;
  }
  return std::nullopt;
}

Decision return_home_decision(const DecisionContext& ctx, DecisionReason reason) {
  Decision d;
  d.kind = DecisionKind::kReturnHome;
  d.reason = reason;
  d.home_cost = ctx.robot_return();
  return d;
}

}  // namespace tabv::algorithms
