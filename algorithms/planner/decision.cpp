#include "algorithms/planner/decision.hpp"

namespace tabv::algorithms {

const char* to_string(DecisionReason r) {
  switch (r) {
    case DecisionReason::kExplore:
      return "explore";
    case DecisionReason::kNoClusters:
      return "no_clusters";
    case DecisionReason::kNoValidNode:
      return "no_valid_node";
    case DecisionReason::kBudgetReturn:
      return "budget_return";
  }
  return "?";
}

const char* to_string(DecisionKind k) { return k == DecisionKind::kGoto ? "goto" : "return_home"; }

}  // namespace tabv::algorithms
