#pragma once
// The exit mechanism of Supp. 4 as the planners see it (the replanning triggers are the
// explorer's: algorithms/exploration/explorer.hpp).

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

}  // namespace tabv::algorithms
