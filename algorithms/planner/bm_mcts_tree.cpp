#include "algorithms/planner/bm_mcts_tree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "algorithms/planner/ucb.hpp"

namespace tabv::algorithms {

void BmMctsOptions::validate() const {
  if (iterations < 0) {
    throw std::invalid_argument("bm-mcts iterations must be >= 0, got " +
                                std::to_string(iterations));
  }
  if (!(gamma_ig > 0.0 && gamma_ig <= 1.0)) {
    throw std::invalid_argument("bm-mcts gamma_ig must be in (0, 1], got " +
                                std::to_string(gamma_ig));
  }
  if (!(goal_keep_margin >= 0.0) || !std::isfinite(goal_keep_margin)) {
    throw std::invalid_argument("bm-mcts goal_keep_margin must be finite and >= 0, got " +
                                std::to_string(goal_keep_margin));
  }
  if (!(goal_keep_radius_m >= 0.0) || !std::isfinite(goal_keep_radius_m)) {
    throw std::invalid_argument("bm-mcts goal_keep_radius_m must be finite and >= 0, got " +
                                std::to_string(goal_keep_radius_m));
  }
  if (!(child_distance_m > 0.0)) {
    throw std::invalid_argument("bm-mcts child_distance_m must be > 0, got " +
                                std::to_string(child_distance_m));
  }
}

BmMctsTree::BmMctsTree(const DecisionContext& ctx, const BmMctsOptions& options,
                       std::mt19937_64& rng, std::span<const int> previous_order)
    : ctx_(ctx),
      options_(options),
      rng_(rng),
      previous_order_(previous_order.begin(), previous_order.end()) {
  options_.validate();
  TreeNode root;
  root.pose = ctx.state().robot;
  root.energy_at_arrival = ctx.remaining().energy;
  root.time_at_arrival_s = ctx.remaining().time_s;
  root.visits = 1;
  root.n_ig = 1.0;
  nodes_.push_back(std::move(root));
  candidate_mark_.assign(ctx.candidates().size(), 0);
  group_mark_.assign(ctx.state().groups.size(), 0);
  group_strategy_.assign(ctx.state().groups.size(), Strategy::kAerial);
  terrestrial_subtrees_ = options_.terrestrial_subtrees_when_energy_binds && ctx.energy_can_bind();
  if (ctx.modality_set() == ModalitySet::kBimodal) {
    if (options_.aerial_when_energy_cannot_bind && !ctx.energy_can_bind())
      only_ = CostModality::kAerial;
    else if (options_.terrestrial_when_time_cannot_bind && !ctx.time_can_bind())
      only_ = CostModality::kTerrestrial;
  }
}

int BmMctsTree::search(int iterations) {
  int it = 0;
  for (; it < iterations; ++it) {
    if (nodes_[0].exhausted) break;
    const int selected = select();
    const int leaf = expand(selected);
    if (leaf < 0) {
      mark_exhausted(selected);
      continue;
    }
    backpropagate(selected, leaf);
  }
  return it;
}

// Selection (Sec. V-B): descend by the minimum U of eq. (6) while a node has no unexpanded
// potential child (paper-gaps: so every compared child has n >= 1); fully explored subtrees
// are skipped so that the search never stalls on them.
int BmMctsTree::select() const {
  int v = 0;
  while (true) {
    const TreeNode& n = nodes_[v];
    if (!n.potentials_ready || !n.unexpanded.empty()) return v;
    const std::vector<double> g = child_scores(v);
    int n_s = 0;
    for (int c : n.children) n_s += nodes_[c].visits;
    int best = -1;
    double best_u = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < n.children.size(); ++k) {
      const TreeNode& child = nodes_[n.children[k]];
      if (child.exhausted) continue;
      const double u = ucb_score(g[k], n_s, child.visits);
      if (u < best_u) {
        best_u = u;
        best = n.children[k];
      }
    }
    if (best < 0) return v;
    v = best;
  }
}

void BmMctsTree::load_branch(int node) {
  ++stamp_;
  const auto candidates = ctx_.candidates();
  for (int v = node; v > 0; v = nodes_[v].parent) {
    const CandidateViewpoint& c = candidates[nodes_[v].candidate];
    candidate_mark_[nodes_[v].candidate] = stamp_;
    group_mark_[c.group] = stamp_;
    group_strategy_[c.group] = c.strategy;
  }
}

// Potential children (Sec. V-A, Fig. 4): 1) not on the branch; 2) closer than the distance
// threshold, relaxed to any distance when nothing qualifies; 3) a group already started on
// the branch keeps its strategy (AS or HS); 4) with terrestrial_subtrees_when_energy_binds, a
// rolling node's are rolling ones while energy can bind; 5) with aerial_when_energy_cannot_bind,
// aerial ones only while energy cannot bind (terrestrial_when_time_cannot_bind: terrestrial
// ones while time cannot), as long as one is left.
void BmMctsTree::compute_potentials(int node) {
  load_branch(node);
  const auto candidates = ctx_.candidates();
  const Eigen::Vector3d from = nodes_[node].pose.position;
  const bool rolling_only = terrestrial_subtrees_ && node > 0 &&
                            candidates[nodes_[node].candidate].travel == CostModality::kTerrestrial;
  std::vector<int> near;
  std::vector<int> any;
  // 5) applies while it leaves a child: a frontier only the other modality sees is still visited.
  for (const bool one_modality : {only_.has_value(), false}) {
    for (int c = 0; c < static_cast<int>(candidates.size()); ++c) {
      if (candidate_mark_[c] == stamp_) continue;
      const CandidateViewpoint& cand = candidates[c];
      if (group_mark_[cand.group] == stamp_ && group_strategy_[cand.group] != cand.strategy) continue;
      if (rolling_only && cand.travel != CostModality::kTerrestrial) continue;
      if (one_modality && cand.travel != *only_) continue;
      any.push_back(c);
      if ((cand.viewpoint->position - from).norm() < options_.child_distance_m) near.push_back(c);
    }
    if (!any.empty() || !one_modality) break;
  }
  TreeNode& n = nodes_[node];
  n.unexpanded = near.empty() ? std::move(any) : std::move(near);
  n.potentials_ready = true;
}

// Eq. (7): the move in the child's modality; from the air, a rolling viewpoint that no rolling
// path reaches is flown to (BmMctsOptions::fly_to_ground_out_of_reach).
Cost BmMctsTree::move_cost(const ViewPose& from, CostModality here,
                           const CandidateViewpoint& cand) const {
  const Cost move = ctx_.move(from, cand);
  if (!options_.fly_to_ground_out_of_reach || here != CostModality::kAerial ||
      cand.travel != CostModality::kTerrestrial || ctx_.modality_set() != ModalitySet::kBimodal)
    return move;
  // No rolling path: the estimate's length was kInfeasibleLength (is_feasible_length's bound,
  // read off the move's time rather than asking the estimator again).
  const double infeasible_s = ctx_.model().time_s(0.5 * kInfeasibleLength, 0.0, CostModality::kTerrestrial);
  if (move.time_s < infeasible_s) return move;
  return ctx_.move(from, cand.viewpoint->pose(), CostModality::kAerial);
}

// Expansion (Sec. V-B): a random unexpanded potential child; E_R, T_R by eq. (7) with the
// child's modality; children with E_R - E(G_i, p_H) < 0 (or T_R - T(G_i, p_H) < 0: Supp. 4 i)
// are pruned (Sec. V-E) and never become nodes, so the draw continues until a valid child or
// none is left.
int BmMctsTree::expand(int node) {
  if (!nodes_[node].potentials_ready) compute_potentials(node);
  const auto candidates = ctx_.candidates();
  while (!nodes_[node].unexpanded.empty()) {
    std::vector<int>& open = nodes_[node].unexpanded;
    std::uniform_int_distribution<std::size_t> pick(0, open.size() - 1);
    const std::size_t k = pick(rng_);
    const int c = open[k];
    open[k] = open.back();
    open.pop_back();
    const CandidateViewpoint& cand = candidates[c];
    // The modality the vehicle is in at the parent: the robot's at the root.
    const CostModality here = nodes_[node].candidate < 0
                                  ? to_cost_modality(ctx_.state().robot_modality)
                                  : candidates[nodes_[node].candidate].travel;
    Cost move = move_cost(nodes_[node].pose, here, cand);
    if (options_.price_switches) move = move + ctx_.switch_cost(here, cand.travel);
    const double energy = nodes_[node].energy_at_arrival - move.energy;
    const double time = nodes_[node].time_at_arrival_s - move.time_s;
    const Cost& back = ctx_.group_return(cand.group);
    if (energy - back.energy < 0.0 ||                           // eq. (9)
        (options_.prune_time && time - back.time_s < 0.0)) {  // Supp. 4 (i): and time
      ++pruned_;
      continue;
    }
    TreeNode child;
    child.parent = node;
    child.candidate = c;
    child.depth = nodes_[node].depth + 1;
    child.pose = cand.viewpoint->pose();
    child.energy_at_arrival = energy;
    child.time_at_arrival_s = time;
    child.ig = cand.ig;  // a new leaf: n = 1, n_IG = 1, IG = its IG (paper-gaps)
    child.n_ig = 1.0;
    child.visits = 1;
    const int id = static_cast<int>(nodes_.size());
    nodes_.push_back(std::move(child));
    nodes_[node].children.push_back(id);
    simulate(id);
    return id;
  }
  return -1;
}

void BmMctsTree::build_guidance() {
  const auto active = ctx_.active_groups();
  const int a = static_cast<int>(active.size());
  const PathEstimator& paths = *ctx_.state().paths;
  const CostModel& model = ctx_.model();
  const CostModality m = ctx_.guidance_modality();
  local_of_group_.assign(ctx_.state().groups.size(), -1);
  GuidanceCosts costs;
  costs.n = a;
  costs.between.assign(static_cast<std::size_t>(a) * a, 0.0);
  costs.home.resize(a);
  for (int i = 0; i < a; ++i) {
    local_of_group_[active[i]] = i;
    const ViewPose& pi = ctx_.group_pose(active[i]);
    costs.home[i] = ctx_.group_return(active[i]).time_s;
    for (int j = i + 1; j < a; ++j) {
      const ViewPose& pj = ctx_.group_pose(active[j]);
      const double length =
          paths.group_length(ctx_.state().groups[active[i]].cluster_id, pi.position,
                             ctx_.state().groups[active[j]].cluster_id, pj.position, m);
      // T(G_i, G_j, M) of eq. (3), the guidance path's edge cost (Fig. 5(c)).
      const double t = model.time_s(length, ctx_.turn(pi.yaw_rad, pj.yaw_rad), m);
      costs.between[static_cast<std::size_t>(i) * a + j] = t;
      costs.between[static_cast<std::size_t>(j) * a + i] = t;
    }
  }
  guidance_.emplace(std::move(costs), ctx_.options().guidance);
  if (!guidance_->exact()) {
    // One careful path from the robot over every group: the warm start of every query.
    std::vector<double> from_robot(a);
    for (int i = 0; i < a; ++i)
      from_robot[i] = ctx_.move(nodes_[0].pose, ctx_.group_pose(active[i]), m).time_s;
    std::vector<int> all(a);
    for (int i = 0; i < a; ++i) all[i] = i;
    const GuidanceStart start{from_robot, ctx_.robot_return().time_s};
    // The previous decision's order, its groups found by track, the new ones after (by index).
    std::vector<int> warm;
    if (options_.carry_guidance_order && !previous_order_.empty()) {
      std::vector<std::pair<std::size_t, int>> ranked;  // (place in the previous order, group)
      for (int i = 0; i < a; ++i) {
        const int track = ctx_.state().groups[active[i]].cluster_track;
        const auto at = std::find(previous_order_.begin(), previous_order_.end(), track);
        ranked.emplace_back(track >= 0 && at != previous_order_.end()
                                ? static_cast<std::size_t>(at - previous_order_.begin())
                                : previous_order_.size() + static_cast<std::size_t>(i),
                            i);
      }
      std::sort(ranked.begin(), ranked.end());
      for (const auto& [place, i] : ranked) warm.push_back(i);
    }
    root_order_ =
        solve_guidance_path(guidance_->costs(), start, all, ctx_.options().guidance, warm).order;
  }
}

// Simulation (Sec. V-C, eq. 8): a guidance path from the node's group over the groups not yet
// started on the branch, ending at home, at the guidance modality's speed and power; its last
// leg is the conservative return E(G_k, p_H). Eq. (8) starts the sum at G_i, the node's group,
// whose row of the cached group matrix avoids a path query per simulation (Supp. 5).
void BmMctsTree::simulate(int node) {
  if (!guidance_) build_guidance();
  load_branch(node);
  const auto active = ctx_.active_groups();
  remaining_scratch_.clear();
  for (int i = 0; i < static_cast<int>(active.size()); ++i)
    if (group_mark_[active[i]] != stamp_) remaining_scratch_.push_back(i);
  const CandidateViewpoint& cand = ctx_.candidates()[nodes_[node].candidate];
  const int local = local_of_group_[cand.group];
  const GuidanceCosts& costs = guidance_->costs();
  const GuidanceStart start{
      std::span<const double>(costs.between.data() + static_cast<std::size_t>(local) * costs.n,
                              static_cast<std::size_t>(costs.n)),
      costs.home[local]};
  const GuidancePath path = guidance_->solve(start, remaining_scratch_, root_order_);
  const int last = path.order.empty() ? cand.group : active[path.order.back()];
  const Cost& back = ctx_.group_return(last);
  const double legs_s = path.cost - back.time_s;
  const double legs_energy = ctx_.model().energy_for(legs_s, ctx_.guidance_modality());
  TreeNode& n = nodes_[node];
  n.energy_after_return = n.energy_at_arrival - legs_energy - back.energy;
  n.time_after_return_s = n.time_at_arrival_s - legs_s - back.time_s;
  n.kappa_energy = ctx_.kappa_energy(n.energy_after_return);
  n.kappa_time = ctx_.kappa_time(n.time_after_return_s);
  n.leaf_count = 1;
  n.leaf_kappa_energy_sum = n.kappa_energy;
  n.leaf_kappa_time_sum = n.kappa_time;
  n.energy_mean = n.leaf_energy_sum = n.energy_after_return;
  n.time_mean_s = n.leaf_time_sum_s = n.time_after_return_s;
}

// Backpropagation, Alg. 2: n += 1, n_IG += gamma, IG += gamma IG(child), kappas = mean over
// the children, then the same for the parent. The other readings of IG and n_IG
// (BackpropagationRule) change only those two lines.
void BmMctsTree::backpropagate(int parent, int leaf) {
  const double gamma = options_.gamma_ig;
  const BackpropagationRule rule = options_.backpropagation;
  double leaf_share = gamma * nodes_[leaf].ig;
  double weight = gamma;  // the new leaf's weight gamma^d at d levels above it
  // Sec. V-A's leaf average: the new leaf joins every ancestor's leaf set; a parent that was a
  // leaf itself (not the root, which stands for the robot) leaves those sets.
  const TreeNode& p = nodes_[parent];
  const bool parent_was_leaf = parent > 0 && p.children.size() == 1;
  const int count_delta = parent_was_leaf ? 0 : 1;
  const double energy_delta =
      nodes_[leaf].kappa_energy - (parent_was_leaf ? p.leaf_kappa_energy_sum : 0.0);
  const double time_delta =
      nodes_[leaf].kappa_time - (parent_was_leaf ? p.leaf_kappa_time_sum : 0.0);
  const double remainder_e_delta =
      nodes_[leaf].energy_after_return - (parent_was_leaf ? p.leaf_energy_sum : 0.0);
  const double remainder_t_delta =
      nodes_[leaf].time_after_return_s - (parent_was_leaf ? p.leaf_time_sum_s : 0.0);
  const bool of_mean = options_.terminal_cost_of_mean_remainder;
  int child = leaf;
  for (int v = parent; v >= 0; v = nodes_[v].parent) {
    TreeNode& n = nodes_[v];
    n.visits += 1;
    n.n_ig += rule == BackpropagationRule::kDiscountedAverage ? weight : gamma;
    n.ig += rule == BackpropagationRule::kAlgorithm2 ? gamma * nodes_[child].ig : leaf_share;
    weight *= gamma;
    if (options_.terminal_cost_over_leaves) {
      n.leaf_count += count_delta;
      n.leaf_kappa_energy_sum += energy_delta;
      n.leaf_kappa_time_sum += time_delta;
      n.kappa_energy = n.leaf_kappa_energy_sum / static_cast<double>(n.leaf_count);
      n.kappa_time = n.leaf_kappa_time_sum / static_cast<double>(n.leaf_count);
      n.leaf_energy_sum += remainder_e_delta;
      n.leaf_time_sum_s += remainder_t_delta;
      n.energy_mean = n.leaf_energy_sum / static_cast<double>(n.leaf_count);
      n.time_mean_s = n.leaf_time_sum_s / static_cast<double>(n.leaf_count);
    } else {
      double ke = 0.0, kt = 0.0, re = 0.0, rt = 0.0;
      for (int c : n.children) {
        ke += nodes_[c].kappa_energy;
        kt += nodes_[c].kappa_time;
        re += nodes_[c].energy_mean;
        rt += nodes_[c].time_mean_s;
      }
      const auto k = static_cast<double>(n.children.size());
      n.kappa_energy = ke / k;
      n.kappa_time = kt / k;
      n.energy_mean = re / k;
      n.time_mean_s = rt / k;
    }
    if (of_mean && v > 0) {  // the root's R_t is never read
      n.kappa_energy = ctx_.kappa_energy(n.energy_mean);
      n.kappa_time = ctx_.kappa_time(n.time_mean_s);
    }
    leaf_share *= gamma;
    child = v;
  }
}

void BmMctsTree::mark_exhausted(int node) {
  for (int v = node; v >= 0; v = nodes_[v].parent) {
    TreeNode& n = nodes_[v];
    if (!n.potentials_ready || !n.unexpanded.empty()) return;
    for (int c : n.children)
      if (!nodes_[c].exhausted) return;
    n.exhausted = true;
  }
}

std::vector<double> BmMctsTree::child_scores(int parent) const {
  const TreeNode& n = nodes_[parent];
  std::vector<double> rp(n.children.size());
  for (std::size_t k = 0; k < rp.size(); ++k) rp[k] = nodes_[n.children[k]].process_gain();
  const Normalizer normalize = Normalizer::over(rp, ctx_.options().normalization);
  std::vector<double> g(rp.size());
  for (std::size_t k = 0; k < rp.size(); ++k)
    g[k] = g_score(normalize(rp[k]), nodes_[n.children[k]].terminal_cost());
  return g;
}

bool BmMctsTree::continues_goal(int node) const {
  const auto& goal = ctx_.state().current_goal;
  if (!goal) return false;
  const CandidateViewpoint& c = ctx_.candidates()[nodes_[node].candidate];
  const Viewpoint& v = *c.viewpoint;
  if (options_.goal_keep_track && ctx_.state().current_goal_track >= 0)
    return v.modality == goal->modality &&
           ctx_.state().groups[c.group].cluster_track == ctx_.state().current_goal_track;
  return v.modality == goal->modality &&
         (v.position - goal->position).norm() <= options_.goal_keep_radius_m;
}

// The decision (paper-gaps): the child with the smallest G, no exploration term; ties go to
// the more visited child, then to the earlier one. At the root, a child continuing the current
// goal wins unless another is better by goal_keep_margin (BmMctsOptions).
int BmMctsTree::best_child(int parent) const {
  const TreeNode& n = nodes_[parent];
  std::vector<double> g = child_scores(parent);
  if (parent == 0 && options_.goal_keep_margin > 0.0) {
    for (std::size_t k = 0; k < g.size(); ++k)
      if (continues_goal(n.children[k])) g[k] -= options_.goal_keep_margin;
  }
  int best = -1;
  for (std::size_t k = 0; k < n.children.size(); ++k) {
    const int c = n.children[k];
    if (best < 0) {
      best = static_cast<int>(k);
      continue;
    }
    const int b = n.children[best];
    if (g[k] < g[best] || (g[k] == g[best] && nodes_[c].visits > nodes_[b].visits))
      best = static_cast<int>(k);
  }
  return best < 0 ? -1 : n.children[best];
}

std::vector<int> BmMctsTree::best_branch() const {
  std::vector<int> branch;
  for (int v = best_child(0); v >= 0; v = best_child(v)) branch.push_back(v);
  return branch;
}

std::vector<int> BmMctsTree::guidance_track_order() const {
  std::vector<int> tracks;
  for (const int local : root_order_)
    tracks.push_back(ctx_.state().groups[ctx_.active_groups()[local]].cluster_track);
  return tracks;
}

double BmMctsTree::aerial_minus_terrestrial_reward() const {
  const TreeNode& root = nodes_[0];
  const std::vector<double> g = child_scores(0);
  double sum[2] = {0.0, 0.0};
  int count[2] = {0, 0};
  for (std::size_t k = 0; k < root.children.size(); ++k) {
    const CandidateViewpoint& c = ctx_.candidates()[nodes_[root.children[k]].candidate];
    const int aerial = c.viewpoint->modality == vehicle::Modality::kAerial ? 1 : 0;
    sum[aerial] += -g[k];
    ++count[aerial];
  }
  if (count[0] == 0 || count[1] == 0) return std::numeric_limits<double>::quiet_NaN();
  return sum[1] / count[1] - sum[0] / count[0];
}

}  // namespace tabv::algorithms
