#include "algorithms/planner/ugv_cross_planner.hpp"

#include <limits>

#include "algorithms/planner/bm_mcts_planner.hpp"
#include "algorithms/planner/decision_context.hpp"
#include "algorithms/planner/exit_check.hpp"

namespace tabv::algorithms {

UgvCrossPlanner::UgvCrossPlanner(const PlannerCommonOptions& common, const BmMctsOptions& options,
                                 std::uint64_t seed)
    : common_(common), options_(options), rng_(seed) {
  common_.validate();
  options_.validate();
}

Decision UgvCrossPlanner::decide(const ExplorationState& state, const Budget& remaining) {
  const DecisionContext all(state, remaining, common_, ModalitySet::kBimodal,
                            ReturnModel::kRecorded);
  if (const auto reason = exit_before_search(all)) return return_home_decision(all, *reason);
  const DecisionContext ground(state, remaining, common_, ModalitySet::kTerrestrialOnly,
                               ReturnModel::kRecorded);
  Decision rolled = bm_mcts_decide(ground, options_, rng_);
  if (rolled.is_goto()) return rolled;

  // Nothing reachable on the ground: fly to the nearest viewpoint that needs flight.
  int best = -1;
  Cost best_move;
  best_move.time_s = std::numeric_limits<double>::infinity();
  const auto candidates = all.candidates();
  for (int c = 0; c < static_cast<int>(candidates.size()); ++c) {
    const CandidateViewpoint& cand = candidates[c];
    const Eigen::Vector3d& p = cand.viewpoint->position;
    const bool needs_flight = cand.travel == CostModality::kAerial ||
                              !is_feasible_length(state.paths->length(state.robot.position, p,
                                                                      CostModality::kTerrestrial));
    if (!needs_flight) continue;
    const Cost move = all.move(state.robot, cand.viewpoint->pose(), CostModality::kAerial);
    if (remaining.energy - move.energy - all.group_return(cand.group).energy < 0.0) {
      ++rolled.diagnostics.pruned;  // eq. (9)
      continue;
    }
    if (move.time_s < best_move.time_s) {
      best_move = move;
      best = c;
    }
  }
  if (best < 0) {
    Decision d = return_home_decision(all, DecisionReason::kNoValidNode);
    d.diagnostics = rolled.diagnostics;
    return d;
  }
  Decision d;
  d.kind = DecisionKind::kGoto;
  d.reason = DecisionReason::kExplore;
  d.home_cost = all.robot_return();
  d.diagnostics = rolled.diagnostics;
  d.branch.push_back(planned_step(all, candidates[best], remaining.energy - best_move.energy,
                                  remaining.time_s - best_move.time_s, CostModality::kAerial));
  return d;
}

}  // namespace tabv::algorithms
