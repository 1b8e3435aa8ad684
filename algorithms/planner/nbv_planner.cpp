#include "algorithms/planner/nbv_planner.hpp"

#include <limits>
#include <vector>

#include "algorithms/cost/normalization.hpp"
#include "algorithms/planner/decision_context.hpp"
#include "algorithms/planner/exit_check.hpp"
#include "algorithms/planner/ucb.hpp"

namespace tabv::algorithms {

NbvPlanner::NbvPlanner(const PlannerCommonOptions& common) : common_(common) { common_.validate(); }

Decision NbvPlanner::decide(const ExplorationState& state, const Budget& remaining) {
  const DecisionContext ctx(state, remaining, common_, ModalitySet::kBimodal,
                            ReturnModel::kRecorded);
  if (const auto reason = exit_before_search(ctx)) return return_home_decision(ctx, *reason);
  struct Scored {
    int candidate;
    Cost move;
  };
  std::vector<Scored> valid;
  std::vector<double> igs;
  const auto candidates = ctx.candidates();
  for (int c = 0; c < static_cast<int>(candidates.size()); ++c) {
    const CandidateViewpoint& cand = candidates[c];
    const double length =
        state.paths->length(state.robot.position, cand.viewpoint->position, cand.travel);
    if (!is_feasible_length(length)) continue;
    const double dyaw = ctx.turn(state.robot.yaw_rad, cand.viewpoint->yaw_rad);
    valid.push_back({c, ctx.model().move(length, dyaw, cand.travel) +
                            ctx.switch_cost(to_cost_modality(state.robot_modality), cand.travel)});
    igs.push_back(cand.ig);
  }
  if (valid.empty()) return return_home_decision(ctx, DecisionReason::kNoValidNode);
  const Normalizer normalize = Normalizer::over(igs, common_.normalization);
  int best = -1;
  double best_g = std::numeric_limits<double>::infinity();
  for (int k = 0; k < static_cast<int>(valid.size()); ++k) {
    const double e_r = remaining.energy - valid[k].move.energy;
    const double t_r = remaining.time_s - valid[k].move.time_s;
    const double g = g_score(normalize(igs[k]), ctx.kappa_energy(e_r) + ctx.kappa_time(t_r));
    if (g < best_g) {
      best_g = g;
      best = k;
    }
  }
  const CandidateViewpoint& goal = candidates[valid[best].candidate];
  Decision d;
  d.kind = DecisionKind::kGoto;
  d.reason = DecisionReason::kExplore;
  d.home_cost = ctx.robot_return();
  const double e_r = remaining.energy - valid[best].move.energy;
  const double t_r = remaining.time_s - valid[best].move.time_s;
  d.branch.push_back(planned_step(ctx, goal, e_r, t_r, goal.travel));
  d.diagnostics.nodes = static_cast<int>(valid.size());
  d.diagnostics.expected_energy_remaining = e_r;
  d.diagnostics.expected_time_remaining_s = t_r;
  return d;
}

}  // namespace tabv::algorithms
