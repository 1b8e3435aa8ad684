#include "algorithms/planner/tsp_planner.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "algorithms/cost/normalization.hpp"
#include "algorithms/planner/assignment_held_karp.hpp"
#include "algorithms/planner/decision_context.hpp"
#include "algorithms/planner/exit_check.hpp"
#include "algorithms/planner/guidance_path.hpp"
#include "algorithms/planner/ucb.hpp"

namespace tabv::algorithms {
namespace {

constexpr int kMaxTspClusters = 20;

/// One cluster under one strategy: where tour legs enter it and what visiting it costs.
struct Option {
  bool valid = false;
  std::vector<int> candidates;  ///< candidate ids in the strategy's order
  ViewPose pose;                ///< the strategy's mean pose
  CostModality entry = CostModality::kAerial;
  Cost inside;  ///< moves between its viewpoints, each in the latter's modality
  Cost home;    ///< conservative return from its pose
  Cost from_robot;
};

/// One scored assignment.
struct Scored {
  std::uint32_t mask = 0;
  std::vector<int> order;  ///< local cluster ids
  double ig_d = 0.0;
  double energy_remaining = 0.0;
  double time_remaining_s = 0.0;
};

}  // namespace

void TspOptions::validate() const {
  if (max_clusters < 1 || max_clusters > kMaxTspClusters) {
    throw std::invalid_argument("tsp max_clusters must be in [1, " +
                                std::to_string(kMaxTspClusters) + "], got " +
                                std::to_string(max_clusters));
  }
}

TspPlanner::TspPlanner(const PlannerCommonOptions& common, const TspOptions& options,
                       double gamma_ig)
    : common_(common), options_(options), gamma_ig_(gamma_ig) {
  common_.validate();
  options_.validate();
}

Decision TspPlanner::decide(const ExplorationState& state, const Budget& remaining) {
  const DecisionContext ctx(state, remaining, common_, ModalitySet::kBimodal,
                            ReturnModel::kRecorded);
  if (const auto reason = exit_before_search(ctx)) return return_home_decision(ctx, *reason);
  Decision d;
  // The clusters planned over: all, or the max_clusters nearest (ties by index).
  std::vector<int> clusters(ctx.active_groups().begin(), ctx.active_groups().end());
  if (static_cast<int>(clusters.size()) > options_.max_clusters) {
    auto dist = [&](int g) { return (ctx.group_pose(g).position - state.robot.position).norm(); };
    std::stable_sort(clusters.begin(), clusters.end(),
                     [&](int a, int b) { return dist(a) < dist(b); });
    clusters.resize(options_.max_clusters);
    d.diagnostics.truncated = true;
  }
  const int k = static_cast<int>(clusters.size());
  // options[i][s]: cluster i under strategy s (0 = AS, 1 = HS).
  std::vector<std::array<Option, 2>> options(k);
  std::vector<int> local(state.groups.size(), -1);
  for (int i = 0; i < k; ++i) local[clusters[i]] = i;
  const auto candidates = ctx.candidates();
  for (int c = 0; c < static_cast<int>(candidates.size()); ++c) {
    const int i = local[candidates[c].group];
    if (i >= 0) options[i][candidates[c].strategy == Strategy::kHybrid].candidates.push_back(c);
  }
  for (int i = 0; i < k; ++i) {
    for (Option& o : options[i]) {
      if (o.candidates.empty()) continue;
      o.valid = true;
      std::vector<Viewpoint> vps;
      for (int c : o.candidates) vps.push_back(*candidates[c].viewpoint);
      o.pose = mean_pose(vps);
      o.entry = candidates[o.candidates.front()].travel;
      for (std::size_t t = 1; t < o.candidates.size(); ++t)
        o.inside += ctx.move(vps[t - 1].pose(), candidates[o.candidates[t]]);
      o.home = ctx.return_from(o.pose.position);
      o.from_robot = ctx.move(state.robot, o.pose, o.entry);
    }
  }
  // Legs between every pair of options: leg[(i, s), (j, t)] in (j, t)'s entry modality.
  auto slot = [](int i, int s) { return 2 * i + s; };
  std::vector<Cost> leg(static_cast<std::size_t>(4) * k * k);
  for (int i = 0; i < k; ++i)
    for (int s = 0; s < 2; ++s)
      for (int j = 0; j < k; ++j)
        for (int t = 0; t < 2; ++t)
          if (i != j && options[i][s].valid && options[j][t].valid)
            leg[slot(i, s) * 2 * k + slot(j, t)] =
                ctx.move(options[i][s].pose, options[j][t].pose, options[j][t].entry);

  // Up to the exact size, every assignment's Held-Karp tour comes from one shared table (the
  // same tours as a table per assignment, in a tenth of the work at k = 10).
  const bool shared_exact = k <= std::min(common_.guidance.exact_max_groups,
                                          AssignmentHeldKarp::kMaxGroups);
  std::optional<AssignmentHeldKarp> exact;
  if (shared_exact) {
    std::vector<double> between(leg.size(), 0.0), home(static_cast<std::size_t>(2) * k, 0.0);
    for (int j = 0; j < k; ++j)
      for (int t = 0; t < 2; ++t) {
        if (!options[j][t].valid) continue;
        home[slot(j, t)] = options[j][t].home.time_s;
        for (int i = 0; i < k; ++i)
          for (int s = 0; s < 2; ++s)
            if (i != j && options[i][s].valid)
              between[slot(i, s) * 2 * k + slot(j, t)] =
                  leg[slot(i, s) * 2 * k + slot(j, t)].time_s + options[j][t].inside.time_s;
      }
    exact.emplace(k, between, home);
  }

  // Every assignment: bit i of the mask set = cluster i under HS.
  std::vector<Scored> scored;
  GuidanceCosts costs;
  costs.n = k;
  costs.between.assign(static_cast<std::size_t>(k) * k, 0.0);
  costs.home.assign(k, 0.0);
  std::vector<double> start_to(k);
  std::vector<int> all(k);
  std::iota(all.begin(), all.end(), 0);
  const std::uint64_t assignments = std::uint64_t{1} << k;
  for (std::uint64_t m = 0; m < assignments; ++m) {
    const auto mask = static_cast<std::uint32_t>(m);
    auto s_of = [&](int i) { return static_cast<int>((mask >> i) & 1u); };
    bool ok = true;
    for (int i = 0; i < k && ok; ++i) ok = options[i][s_of(i)].valid;
    if (!ok) continue;
    ++d.diagnostics.assignments;
    for (int j = 0; j < k; ++j) {
      const Option& oj = options[j][s_of(j)];
      start_to[j] = oj.from_robot.time_s + oj.inside.time_s;
      if (shared_exact) continue;
      costs.home[j] = oj.home.time_s;
      for (int i = 0; i < k; ++i)
        if (i != j)
          costs.between[i * k + j] =
              leg[slot(i, s_of(i)) * 2 * k + slot(j, s_of(j))].time_s + oj.inside.time_s;
    }
    const GuidanceStart start{start_to, ctx.robot_return().time_s};
    GuidancePath tour = shared_exact ? exact->best_path(mask, start)
                                     : solve_guidance_path(costs, start, all, common_.guidance);
    // Energy and time along the tour, and IG_d of its viewpoint sequence (Supp. eq. 3).
    Cost used;
    double ig_sum = 0.0;
    double weight_sum = 0.0;
    double weight = 1.0;
    for (std::size_t t = 0; t < tour.order.size(); ++t) {
      const int j = tour.order[t];
      const Option& oj = options[j][s_of(j)];
      used +=
          t == 0 ? oj.from_robot
                 : leg[slot(tour.order[t - 1], s_of(tour.order[t - 1])) * 2 * k + slot(j, s_of(j))];
      used += oj.inside;
      for (int c : oj.candidates) {
        ig_sum += weight * candidates[c].ig;
        weight_sum += weight;
        weight *= gamma_ig_;
      }
    }
    used += tour.order.empty() ? ctx.robot_return()
                               : options[tour.order.back()][s_of(tour.order.back())].home;
    scored.push_back({mask, std::move(tour.order), weight_sum > 0 ? ig_sum / weight_sum : 0.0,
                      remaining.energy - used.energy, remaining.time_s - used.time_s});
  }
  if (scored.empty()) return return_home_decision(ctx, DecisionReason::kNoValidNode);

  std::vector<double> igs(scored.size());
  for (std::size_t t = 0; t < scored.size(); ++t) igs[t] = scored[t].ig_d;
  const Normalizer normalize = Normalizer::over(igs, common_.normalization);
  std::size_t best = 0;
  double best_g = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < scored.size(); ++t) {
    const double g =
        g_score(normalize(scored[t].ig_d), ctx.kappa_energy(scored[t].energy_remaining) +
                                               ctx.kappa_time(scored[t].time_remaining_s));
    if (g < best_g) {
      best_g = g;
      best = t;
    }
  }
  const Scored& win = scored[best];
  d.kind = DecisionKind::kGoto;
  d.reason = DecisionReason::kExplore;
  d.home_cost = ctx.robot_return();
  d.diagnostics.nodes = static_cast<int>(scored.size());
  d.diagnostics.expected_energy_remaining = win.energy_remaining;
  d.diagnostics.expected_time_remaining_s = win.time_remaining_s;
  // The planned sequence: every viewpoint of the tour, with E_R and T_R on arrival.
  Budget left = remaining;
  ViewPose at = state.robot;
  for (std::size_t t = 0; t < win.order.size(); ++t) {
    const int j = win.order[t];
    const Option& oj = options[j][(win.mask >> j) & 1u];
    for (std::size_t v = 0; v < oj.candidates.size(); ++v) {
      const CandidateViewpoint& c = candidates[oj.candidates[v]];
      const CostModality travel = v == 0 ? oj.entry : c.travel;
      const Cost step = ctx.move(at, c.viewpoint->pose(), travel);
      left.energy -= step.energy;
      left.time_s -= step.time_s;
      d.branch.push_back(planned_step(ctx, c, left.energy, left.time_s, travel));
      at = c.viewpoint->pose();
    }
  }
  return d;
}

}  // namespace tabv::algorithms
