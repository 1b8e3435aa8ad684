#include "algorithms/planner/fuel_planner.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "algorithms/planner/decision_context.hpp"
#include "algorithms/planner/exit_check.hpp"
#include "algorithms/planner/guidance_path.hpp"

namespace tabv::algorithms {

void FuelOptions::validate() const {
  if (refine_count < 1) {
    throw std::invalid_argument("fuel refine_count must be >= 1, got " +
                                std::to_string(refine_count));
  }
  if (!(refine_radius_m >= 0.0)) {
    throw std::invalid_argument("fuel refine_radius_m must be >= 0, got " +
                                std::to_string(refine_radius_m));
  }
}

FuelPlanner::FuelPlanner(const PlannerCommonOptions& common, const FuelOptions& options)
    : common_(common), options_(options) {
  common_.validate();
  options_.validate();
}

Decision FuelPlanner::decide(const ExplorationState& state, const Budget& remaining) {
  const DecisionContext ctx(state, remaining, common_, ModalitySet::kAerialOnly,
                            ReturnModel::kAerial);
  const auto active = ctx.active_groups();
  if (active.empty()) return return_home_decision(ctx, DecisionReason::kNoClusters);
  const auto candidates = ctx.candidates();
  const int n = static_cast<int>(active.size());
  // Per cluster: its AS candidates in the greedy's order; the first represents it.
  std::vector<std::vector<int>> members(state.groups.size());
  for (int c = 0; c < static_cast<int>(candidates.size()); ++c)
    members[candidates[c].group].push_back(c);
  auto rep = [&](int i) { return candidates[members[active[i]].front()].viewpoint->pose(); };
  // FUEL's computeCost: max(length / v_A, |dyaw| / omega_A).
  auto flight_time = [&](double length, const ViewPose& a, const ViewPose& b) {
    return ctx.model().time_s(length, ctx.turn(a.yaw_rad, b.yaw_rad), CostModality::kAerial);
  };
  // Over FUEL's searchPath (or the estimator's length, pairwise_search off).
  auto time = [&](const ViewPose& a, const ViewPose& b) {
    if (!options_.pairwise_search) return ctx.move(a, b, CostModality::kAerial).time_s;
    return flight_time(state.paths->lattice_length(a.position, b.position), a, b);
  };
  // Between two clusters: the same, each pair searched once (FUEL's cost lists).
  auto between = [&](int i, int j) {
    const ViewPose pi = rep(i), pj = rep(j);
    if (!options_.pairwise_search) return time(pi, pj);
    return flight_time(pair_length(state.groups[active[i]].cluster_id, pi.position,
                                   state.groups[active[j]].cluster_id, pj.position, state),
                       pi, pj);
  };
  if (options_.pairwise_search) {  // FUEL drops the cost lists of removed frontiers
    std::vector<int> present;
    for (const ViewpointGroup& g : state.groups) present.push_back(g.cluster_id);
    std::sort(present.begin(), present.end());
    std::erase_if(pair_lengths_, [&](const auto& e) {
      return !std::binary_search(present.begin(), present.end(), std::get<0>(e.first)) ||
             !std::binary_search(present.begin(), present.end(), std::get<1>(e.first));
    });
  }

  // Global tour: open (home costs 0), minimising time.
  GuidanceCosts costs;
  costs.n = n;
  costs.between.assign(static_cast<std::size_t>(n) * n, 0.0);
  costs.home.assign(n, 0.0);
  std::vector<double> start_to(n);
  for (int i = 0; i < n; ++i) start_to[i] = time(state.robot, rep(i));
  // Pairs by the smaller cluster id, whose point starts the search (pair_length): a start's
  // searches in a row reuse what the lattice search read (the lengths are the same in any order).
  std::vector<int> by_id(n);
  for (int i = 0; i < n; ++i) by_id[i] = i;
  std::sort(by_id.begin(), by_id.end(), [&](int x, int y) {
    return state.groups[active[x]].cluster_id < state.groups[active[y]].cluster_id;
  });
  for (int x = 0; x < n; ++x)
    for (int y = x + 1; y < n; ++y) {
      const int i = by_id[x], j = by_id[y];
      const double t = between(i, j);
      costs.between[i * n + j] = t;
      costs.between[j * n + i] = t;
    }
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  const GuidancePath tour =
      solve_guidance_path(costs, GuidanceStart{start_to, 0.0}, all, common_.guidance);

  // Local refinement: layers = the tour's first clusters within the radius (at least one).
  std::vector<int> layers;
  for (int i : tour.order) {
    const bool near = (rep(i).position - state.robot.position).norm() <= options_.refine_radius_m;
    if (static_cast<int>(layers.size()) >= options_.refine_count || (!layers.empty() && !near))
      break;
    layers.push_back(i);
  }
  const bool has_next = layers.size() < tour.order.size();
  const ViewPose next = has_next ? rep(tour.order[layers.size()]) : ViewPose{};
  // Layered shortest path: best[l][v] = least time from the robot to viewpoint v of layer l.
  std::vector<std::vector<double>> best(layers.size());
  std::vector<std::vector<int>> from(layers.size());
  std::vector<double> step;  // step[u * |vs| + v]: time from u of layer l - 1 to v of layer l
  for (std::size_t l = 0; l < layers.size(); ++l) {
    const std::vector<int>& vs = members[active[layers[l]]];
    best[l].assign(vs.size(), std::numeric_limits<double>::infinity());
    from[l].assign(vs.size(), -1);
    if (l > 0) {
      // Each u's searches in a row: they share their start, so the lattice search reuses what
      // it read of the map (lattice_astar.hpp); the times are the same in any order.
      const std::vector<int>& us = members[active[layers[l - 1]]];
      step.assign(us.size() * vs.size(), 0.0);
      for (std::size_t u = 0; u < us.size(); ++u)
        for (std::size_t v = 0; v < vs.size(); ++v)
          step[u * vs.size() + v] =
              time(candidates[us[u]].viewpoint->pose(), candidates[vs[v]].viewpoint->pose());
    }
    for (std::size_t v = 0; v < vs.size(); ++v) {
      const ViewPose pv = candidates[vs[v]].viewpoint->pose();
      if (l == 0) {
        best[l][v] = time(state.robot, pv);
        continue;
      }
      const std::vector<int>& us = members[active[layers[l - 1]]];
      for (std::size_t u = 0; u < us.size(); ++u) {
        const double t = best[l - 1][u] + step[u * vs.size() + v];
        if (t < best[l][v]) {
          best[l][v] = t;
          from[l][v] = static_cast<int>(u);
        }
      }
    }
  }
  const std::size_t last = layers.size() - 1;
  const std::vector<int>& end_vs = members[active[layers[last]]];
  int pick = 0;
  double pick_t = std::numeric_limits<double>::infinity();
  for (std::size_t v = 0; v < end_vs.size(); ++v) {
    const double t =
        best[last][v] + (has_next ? time(candidates[end_vs[v]].viewpoint->pose(), next) : 0.0);
    if (t < pick_t) {
      pick_t = t;
      pick = static_cast<int>(v);
    }
  }
  std::vector<int> chosen(layers.size());
  for (std::size_t l = layers.size(); l-- > 0;) {
    chosen[l] = members[active[layers[l]]][pick];
    pick = from[l][pick];
  }
  for (std::size_t t = layers.size(); t < tour.order.size(); ++t)
    chosen.push_back(members[active[tour.order[t]]].front());

  Decision d;
  d.kind = DecisionKind::kGoto;
  d.reason = DecisionReason::kExplore;
  d.home_cost = ctx.robot_return();
  d.diagnostics.nodes = n;
  Budget left = remaining;
  ViewPose at = state.robot;
  for (int c : chosen) {
    const Cost step = ctx.move(at, candidates[c]);
    left.energy -= step.energy;
    left.time_s -= step.time_s;
    d.branch.push_back(
        planned_step(ctx, candidates[c], left.energy, left.time_s, CostModality::kAerial));
    at = candidates[c].viewpoint->pose();
  }
  return d;
}

double FuelPlanner::pair_length(int cluster_a, const Eigen::Vector3d& a, int cluster_b,
                                const Eigen::Vector3d& b, const ExplorationState& state) {
  // One entry per unordered pair: the smaller cluster id first (its point with it).
  const bool swap = cluster_b < cluster_a;
  const Eigen::Vector3d& p = swap ? b : a;
  const Eigen::Vector3d& q = swap ? a : b;
  const PairKey key{swap ? cluster_b : cluster_a, swap ? cluster_a : cluster_b,
                    p.x(), p.y(), p.z(), q.x(), q.y(), q.z()};
  if (const auto it = pair_lengths_.find(key); it != pair_lengths_.end()) return it->second;
  const double length = state.paths->lattice_length(p, q);
  pair_lengths_.emplace(key, length);
  return length;
}

}  // namespace tabv::algorithms
