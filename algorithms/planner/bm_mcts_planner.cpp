#include "algorithms/planner/bm_mcts_planner.hpp"

#include "algorithms/planner/exit_check.hpp"

namespace tabv::algorithms {

ReturnModel return_model_for(ModalitySet set) {
  switch (set) {
    case ModalitySet::kBimodal:
      return ReturnModel::kRecorded;
    case ModalitySet::kAerialOnly:
      return ReturnModel::kAerial;
    case ModalitySet::kTerrestrialOnly:
      return ReturnModel::kTerrestrial;
  }
  return ReturnModel::kRecorded;
}

Decision bm_mcts_decide(const DecisionContext& ctx, const BmMctsOptions& options,
                        std::mt19937_64& rng, std::vector<int>* guidance_order) {
  if (const auto reason = exit_before_search(ctx)) return return_home_decision(ctx, *reason);
  BmMctsTree tree(ctx, options, rng,
                  guidance_order ? std::span<const int>(*guidance_order) : std::span<const int>());
  const int iterations = tree.search(options.iterations);
  if (guidance_order && options.carry_guidance_order)
    if (std::vector<int> order = tree.guidance_track_order(); !order.empty())
      *guidance_order = std::move(order);
  const std::vector<int> branch = tree.best_branch();
  Decision d =
      branch.empty() ? return_home_decision(ctx, DecisionReason::kNoValidNode) : Decision{};
  d.diagnostics.iterations = iterations;
  d.diagnostics.nodes = tree.size() - 1;
  d.diagnostics.pruned = tree.pruned();
  d.diagnostics.fully_expanded = tree.fully_expanded();
  if (branch.empty()) return d;
  d.kind = DecisionKind::kGoto;
  d.reason = DecisionReason::kExplore;
  d.home_cost = ctx.robot_return();
  for (int v : branch) {
    const TreeNode& n = tree.node(v);
    const CandidateViewpoint& c = ctx.candidates()[n.candidate];
    d.branch.push_back(planned_step(ctx, c, n.energy_at_arrival, n.time_at_arrival_s, c.travel));
  }
  const TreeNode& goal = tree.node(branch.front());
  d.diagnostics.expected_energy_remaining = goal.energy_after_return;
  d.diagnostics.expected_time_remaining_s = goal.time_after_return_s;
  d.diagnostics.aerial_minus_terrestrial_reward = tree.aerial_minus_terrestrial_reward();
  return d;
}

BmMctsPlanner::BmMctsPlanner(std::string name, const PlannerCommonOptions& common,
                             const BmMctsOptions& options, ModalitySet set, std::uint64_t seed)
    : name_(std::move(name)), common_(common), options_(options), set_(set), rng_(seed) {
  common_.validate();
  options_.validate();
}

Decision BmMctsPlanner::decide(const ExplorationState& state, const Budget& remaining) {
  const DecisionContext ctx(state, remaining, common_, set_, return_model_for(set_));
  return bm_mcts_decide(ctx, options_, rng_, &guidance_order_);
}

}  // namespace tabv::algorithms
