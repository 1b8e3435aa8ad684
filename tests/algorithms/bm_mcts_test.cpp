// BM-MCTS (Sec. V) on small synthetic instances with unambiguous answers.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include "algorithms/cost/euclidean_path_estimator.hpp"
#include "algorithms/planner/bm_mcts_planner.hpp"
#include "algorithms/planner/bm_mcts_tree.hpp"
#include "algorithms/planner/decision_context.hpp"
#include "planner_fixtures.hpp"

namespace tabv::algorithms {
namespace {

using test::aerial;
using test::ground;
using test::group;

constexpr int kSeeds = 100;

Decision decide_once(const std::vector<ViewpointGroup>& groups, const PathEstimator& paths,
                     const Budget& total, const Budget& remaining, int iterations,
                     std::uint64_t seed, ModalitySet set = ModalitySet::kBimodal) {
  BmMctsOptions o;
  o.iterations = iterations;
  // Sec. V-A's tree whatever binds: these tests check its rules (the regime rule has its own).
  o.aerial_when_energy_cannot_bind = false;
  BmMctsPlanner planner("bm-mcts", PlannerCommonOptions{}, o, set, seed);
  return planner.decide(test::state_of(groups, paths, ViewPose{}, total), remaining);
}

TEST(BmMctsTest, PicksAMuchRicherGroupAtEqualCostForAlmostEverySeed) {
  // Two aerial groups 4 m either side of the robot, one ten times richer, two more 8 m out;
  // the costs to the two near ones are identical. With 90 energy left a branch holds one near
  // group at most: there is 4.27 m flown (29.9), the other one 8 m further flown (56) leaves
  // less than rolling home from it (8.5), so it is pruned (Sec. V-E). The order matters and
  // richer-first is the better branch.
  const std::vector<ViewpointGroup> groups = {
      group(1, {aerial(-4, 0, 1.5, 40)}, {}),
      group(2, {aerial(4, 0, 1.5, 400)}, {}),
      group(3, {aerial(0, 8, 1.5, 100)}, {}),
      group(4, {aerial(0, -8, 1.5, 100)}, {}),
  };
  const EuclideanPathEstimator paths;
  for (int iterations : {10, 50, 500}) {
    int rich = 0;
    for (int seed = 1; seed <= kSeeds; ++seed) {
      const Decision d = decide_once(groups, paths, {200, 600}, {90, 600}, iterations, seed);
      ASSERT_TRUE(d.is_goto());
      rich += d.goal().cluster_id == 2;
    }
    EXPECT_GE(rich, 95) << "the richer group chosen for " << rich << " of " << kSeeds
                        << " seeds at " << iterations << " iterations";
  }
}

TEST(BmMctsTest, AvoidsABranchThatCannotGetHome) {
  // A rich aerial-only group 8 m away: 57 energy there, 57 back, but only 100 left. A poor
  // ground group 8 m the other way costs 16 each way.
  const std::vector<ViewpointGroup> groups = {
      group(1, {aerial(8, 0, 1.5, 500)}, {}),
      group(2, {aerial(-8, 0, 1.5, 50)}, {ground(-8, 0, 50)}),
  };
  const EuclideanPathEstimator paths;
  int safe = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Decision d = decide_once(groups, paths, {1000, 600}, {100, 600}, 20, seed);
    ASSERT_TRUE(d.is_goto());
    safe += d.goal().cluster_id == 2 && d.goal().travel_modality == vehicle::Modality::kTerrestrial;
  }
  EXPECT_GE(safe, 95);
}

TEST(BmMctsTest, FullyExpandedTreeDoesNotChangeWithMoreIterations) {
  // Three groups, each with one AS and one HS viewpoint, all within the 6 m threshold of
  // each other: a branch picks a group and a strategy at each level, so the tree has
  // 6 + 6*4 + 6*4*2 = 78 nodes below the root.
  const std::vector<ViewpointGroup> groups = {
      group(1, {aerial(2, 0, 1.5, 80)}, {ground(2, 0.5, 60)}),
      group(2, {aerial(0, 2, 1.5, 70)}, {ground(0.5, 2, 50)}),
      group(3, {aerial(-2, 0, 1.5, 90)}, {ground(-2, -0.5, 40)}),
  };
  const EuclideanPathEstimator paths;
  const PlannerCommonOptions common;
  const ExplorationState state = test::state_of(groups, paths, ViewPose{}, {1000, 600});
  const DecisionContext ctx(state, {1000, 600}, common, ModalitySet::kBimodal,
                            ReturnModel::kRecorded);
  BmMctsOptions o;
  o.terrestrial_subtrees_when_energy_binds = false;  // the count is Sec. V-A's tree
  std::mt19937_64 rng_a(3);
  BmMctsTree a(ctx, o, rng_a);
  const int ran = a.search(500);
  EXPECT_TRUE(a.fully_expanded());
  EXPECT_EQ(a.size() - 1, 78);
  EXPECT_LT(ran, 500);
  std::mt19937_64 rng_b(3);
  BmMctsTree b(ctx, o, rng_b);
  EXPECT_EQ(b.search(5000), ran);
  ASSERT_EQ(a.size(), b.size());
  for (int i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.node(i).candidate, b.node(i).candidate);
    EXPECT_EQ(a.node(i).visits, b.node(i).visits);
    EXPECT_DOUBLE_EQ(a.node(i).ig, b.node(i).ig);
    EXPECT_DOUBLE_EQ(a.node(i).kappa_energy, b.node(i).kappa_energy);
  }
  EXPECT_EQ(a.best_branch(), b.best_branch());
  // Every full branch visits each group once, with one strategy.
  EXPECT_EQ(a.best_branch().size(), 3u);
}

// With the executive guarding the way home (ExplorationState::home_guarded: the real way home
// is planned before the robot could miss it), eq. (9) prices each group's way home as
// estimated, without ReturnSafety's factor; the robot's own way home is the planned one.
TEST(BmMctsTest, AGuardedWayHomePricesTheGroupsWithoutTheSafetyFactor) {
  const std::vector<ViewpointGroup> groups = {group(1, {aerial(4, 0, 1.0, 50)}, {ground(4, 0, 30)})};
  const EuclideanPathEstimator paths;
  const ExplorationState state = test::state_of(groups, paths, ViewPose{}, {700, 300});
  PlannerCommonOptions common;
  common.return_safety.factor = 1.25;  // the explorer's default (return.factor)
  common.switch_time_s = 2.0;          // a take-off and a landing per flight on the way home
  for (const ReturnModel model : {ReturnModel::kRecorded, ReturnModel::kAerial}) {
    const DecisionContext plain(state, {700, 300}, common, ModalitySet::kBimodal, model);
    ExplorationState guarded_state = state;
    guarded_state.home_guarded = true;
    guarded_state.home_planned = Cost{.time_s = 12.5, .energy = 40.0};
    const DecisionContext guarded(guarded_state, {700, 300}, common, ModalitySet::kBimodal, model);
    // The route's part scales by the factor; the transitions (4 s per flight) do not.
    const double transitions = model == ReturnModel::kAerial ? 4.0 : 0.0;
    EXPECT_NEAR(plain.group_return(0).time_s - transitions,
                1.25 * (guarded.group_return(0).time_s - transitions), 1e-9);
    EXPECT_GT(plain.group_return(0).time_s, guarded.group_return(0).time_s);
    EXPECT_DOUBLE_EQ(guarded.robot_return().time_s, 12.5);
    EXPECT_DOUBLE_EQ(guarded.robot_return().energy, 40.0);
  }
}

TEST(BmMctsTest, NoReturnedBranchLeavesLessEnergyThanTheCostHome) {
  const CostModel model;
  std::mt19937_64 gen(77);
  std::uniform_real_distribution<double> xy(-12, 12);
  std::uniform_int_distribution<int> ig(20, 300);
  EuclideanPathOptions po;
  po.terrestrial_blocked.emplace_back(Eigen::Vector2d(3, 3), Eigen::Vector2d(7, 7));
  const EuclideanPathEstimator paths(po);
  int checked_steps = 0;
  for (int instance = 0; instance < 30; ++instance) {
    std::vector<ViewpointGroup> groups;
    for (int g = 0; g < 8; ++g) {
      const double x = xy(gen), y = xy(gen);
      groups.push_back(group(g, {aerial(x, y, 1.5, ig(gen))}, {ground(x + 0.5, y, ig(gen))}));
    }
    const double energy = 60.0 + 4.0 * instance;
    const Decision d = decide_once(groups, paths, {300, 300}, {energy, 300}, 200, instance + 1);
    if (!d.is_goto()) continue;
    // Recompute the branch independently: eq. (3)-(4) along it, and the conservative way home
    // from each step's group (its mean pose) over the estimator's recorded stretches.
    double e = energy;
    ViewPose at;
    for (const PlannedStep& s : d.branch) {
      const CostModality m = to_cost_modality(s.travel_modality);
      e -= model
               .move(paths.length(at.position, s.viewpoint.position, m),
                     yaw_difference(at.yaw_rad, s.viewpoint.yaw_rad), m)
               .energy;
      EXPECT_NEAR(e, s.energy_at_arrival, 1e-9);
      const ViewpointGroup& g = groups[s.group_index];
      std::vector<Viewpoint> all = g.as;
      all.insert(all.end(), g.hs.begin(), g.hs.end());
      const Cost home = return_cost(paths.return_home(mean_pose(all).position), model);
      EXPECT_GE(e - home.energy, 0.0) << "instance " << instance;
      at = s.viewpoint.pose();
      ++checked_steps;
    }
  }
  EXPECT_GT(checked_steps, 30);
}

TEST(BmMctsTest, ReturnsHomeWithTheReasonOfSupp4) {
  const EuclideanPathEstimator paths;
  // No clusters.
  EXPECT_EQ(decide_once({}, paths, {700, 300}, {700, 300}, 10, 1).reason,
            DecisionReason::kNoClusters);
  // Every group pruned: 30 m away aerial-only, 20 energy left (the robot is at home).
  const std::vector<ViewpointGroup> far = {group(1, {aerial(30, 0, 1, 100)}, {})};
  const Decision pruned = decide_once(far, paths, {700, 300}, {20, 300}, 10, 1);
  EXPECT_EQ(pruned.kind, DecisionKind::kReturnHome);
  EXPECT_EQ(pruned.reason, DecisionReason::kNoValidNode);
  EXPECT_GT(pruned.diagnostics.pruned, 0);
  // Energy to spare but 40 s: the 30 m flight leaves under 10 s for a way home of 30 m or more,
  // so Supp. 4 (i) prunes it on time; eq. (9) alone (prune_time false) would go.
  EXPECT_EQ(decide_once(far, paths, {700, 300}, {700, 40}, 10, 1).reason,
            DecisionReason::kNoValidNode);
  BmMctsOptions literal;
  literal.iterations = 10;
  literal.prune_time = false;
  BmMctsPlanner energy_only("bm-mcts", PlannerCommonOptions{}, literal, ModalitySet::kBimodal, 1);
  EXPECT_TRUE(energy_only.decide(test::state_of(far, paths, ViewPose{}, {700, 300}), {700, 40})
                  .is_goto());
  // Remaining energy not above the cost home from the robot's pose.
  BmMctsPlanner planner("bm-mcts", PlannerCommonOptions{}, BmMctsOptions{}, ModalitySet::kBimodal,
                        1);
  ExplorationState away = test::state_of(far, paths, ViewPose{{10, 0, 0.25}, 0}, {700, 300});
  // Home is 10 m rolled: 20 energy, 20 s.
  EXPECT_EQ(planner.decide(away, {20, 300}).reason, DecisionReason::kBudgetReturn);
  EXPECT_EQ(planner.decide(away, {300, 20}).reason, DecisionReason::kBudgetReturn);
  EXPECT_EQ(planner.decide(away, {300, 300}).kind, DecisionKind::kGoto);
}

TEST(BmMctsTest, RestrictedModalitySetsStayInTheirModality) {
  std::vector<ViewpointGroup> groups;
  for (int g = 0; g < 6; ++g)
    groups.push_back(group(g, {aerial(2.0 * g - 5, 3, 1.5, 80)}, {ground(2.0 * g - 5, 2, 60)}));
  const EuclideanPathEstimator paths;
  for (int seed = 1; seed <= 5; ++seed) {
    const Decision air =
        decide_once(groups, paths, {1000, 600}, {1000, 600}, 100, seed, ModalitySet::kAerialOnly);
    const Decision rolled = decide_once(groups, paths, {1000, 600}, {1000, 600}, 100, seed,
                                        ModalitySet::kTerrestrialOnly);
    ASSERT_TRUE(air.is_goto());
    ASSERT_TRUE(rolled.is_goto());
    for (const PlannedStep& s : air.branch) {
      EXPECT_EQ(s.travel_modality, vehicle::Modality::kAerial);
      EXPECT_EQ(s.strategy, Strategy::kAerial);
    }
    for (const PlannedStep& s : rolled.branch) {
      EXPECT_EQ(s.travel_modality, vehicle::Modality::kTerrestrial);
      EXPECT_EQ(s.viewpoint.modality, vehicle::Modality::kTerrestrial);
    }
  }
}

// BmMctsOptions::carry_guidance_order: the guidance order over every group (beyond the exact
// solver's size) is reported by FrontierCluster::track, and a decision warm-started from it on
// the same frontiers, regrown under new cluster ids and listed in another order, lays the same
// path by track; a previous order already at a local optimum of the heuristic is kept as it is.
TEST(BmMctsTest, TheGuidanceOrderCarriedByTrackSurvivesTheClustersNewIds) {
  std::vector<ViewpointGroup> groups;
  for (int k = 0; k < 8; ++k) {
    const double a = 0.7 * k;  // a spiral of 8 groups: an order that is not the index order
    groups.push_back(group(k + 1, {aerial((2 + k) * std::cos(a), (2 + k) * std::sin(a), 1.0, 50)}, {}));
    groups.back().cluster_track = 100 + k;
  }
  const EuclideanPathEstimator paths;
  PlannerCommonOptions common;
  common.guidance.exact_max_groups = 3;  // the heuristic, whose start matters
  BmMctsOptions o;
  o.carry_guidance_order = true;
  auto order_of = [&](const std::vector<ViewpointGroup>& gs, const std::vector<int>& previous) {
    const ExplorationState state = test::state_of(gs, paths, ViewPose{}, {2000, 900});
    const DecisionContext ctx(state, {2000, 900}, common, ModalitySet::kBimodal,
                              ReturnModel::kRecorded);
    std::mt19937_64 rng(3);
    BmMctsTree tree(ctx, o, rng, previous);
    tree.search(20);
    return tree.guidance_track_order();
  };
  const std::vector<int> first = order_of(groups, {});
  ASSERT_EQ(first.size(), 8u);
  for (int t : first) EXPECT_TRUE(t >= 100 && t < 108) << "orders are reported by track";
  std::vector<ViewpointGroup> regrown(groups.rbegin(), groups.rend());
  for (std::size_t k = 0; k < regrown.size(); ++k) regrown[k].cluster_id = 50 + static_cast<int>(k);
  EXPECT_EQ(order_of(regrown, first), first);
  EXPECT_EQ(order_of(groups, first), first);
}

// Goal hysteresis (BmMctsOptions::goal_keep_margin). Two aerial groups 4 m either side of
// the robot at identical cost, one with twice the IG; with two groups the tree is complete
// after a few iterations and symmetric, so the kappas of eq. (5b) are equal and N of
// Supp. 9.2 maps the two children to eps = 0.05 and 1: G differs by exactly 0.95. A margin
// keeps the poorer group only when it continues the current goal (same modality, within
// goal_keep_radius_m) and the margin exceeds 0.95.
TEST(BmMctsTest, TheCurrentGoalIsKeptOnlyWithinTheMargin) {
  const std::vector<ViewpointGroup> groups = {
      group(1, {aerial(-4, 0, 1.5, 100)}, {}),
      group(2, {aerial(4, 0, 1.5, 200)}, {}),
  };
  const EuclideanPathEstimator paths;
  auto chosen = [&](double margin, std::optional<Viewpoint> goal, std::uint64_t seed) {
    BmMctsOptions o;
    o.iterations = 50;
    o.goal_keep_margin = margin;
    BmMctsPlanner planner("bm-mcts", PlannerCommonOptions{}, o, ModalitySet::kBimodal, seed);
    ExplorationState state = test::state_of(groups, paths, ViewPose{}, {500, 600});
    state.current_goal = goal;
    const Decision d = planner.decide(state, {500, 600});
    EXPECT_TRUE(d.is_goto());
    return d.is_goto() ? d.goal().cluster_id : -1;
  };
  const Viewpoint near_poor = aerial(-3.5, 0.5, 1.5, 100);  // 0.71 m from group 1's viewpoint
  Viewpoint rolled = near_poor;
  rolled.modality = vehicle::Modality::kTerrestrial;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    EXPECT_EQ(chosen(0.0, near_poor, seed), 2) << "no margin: the richer group";
    EXPECT_EQ(chosen(0.9, near_poor, seed), 2) << "a margin under 0.95 does not keep it";
    EXPECT_EQ(chosen(1.0, near_poor, seed), 1) << "a margin over 0.95 keeps the goal";
    EXPECT_EQ(chosen(1.0, std::nullopt, seed), 2) << "no goal under way";
    EXPECT_EQ(chosen(1.0, rolled, seed), 2) << "another modality does not continue it";
    EXPECT_EQ(chosen(1.0, aerial(-2.0, 0, 1.5, 100), seed), 2) << "2 m off does not either";
  }
}

// BmMctsOptions::goal_keep_track: with it, the goal's whole frontier continues the goal (its
// cluster regrown elsewhere keeps the track), at any distance; without it only a viewpoint
// within goal_keep_radius_m does. The setup of the test above: G differs by exactly 0.95.
TEST(BmMctsTest, WithTrackedGoalsTheGoalsFrontierContinuesItAtAnyDistance) {
  std::vector<ViewpointGroup> groups = {
      group(1, {aerial(-4, 0, 1.5, 100)}, {}),
      group(2, {aerial(4, 0, 1.5, 200)}, {}),
  };
  groups[0].cluster_track = 7;  // group 1 continues the goal's frontier, track 7
  groups[1].cluster_track = 2;
  const EuclideanPathEstimator paths;
  auto chosen = [&](bool by_track, int goal_track, std::uint64_t seed) {
    BmMctsOptions o;
    o.iterations = 50;
    o.goal_keep_margin = 1.0;
    o.goal_keep_track = by_track;
    BmMctsPlanner planner("bm-mcts", PlannerCommonOptions{}, o, ModalitySet::kBimodal, seed);
    ExplorationState state = test::state_of(groups, paths, ViewPose{}, {500, 600});
    state.current_goal = aerial(-1.0, 0, 1.5, 100);  // 3 m from group 1's viewpoint
    state.current_goal_track = goal_track;
    const Decision d = planner.decide(state, {500, 600});
    EXPECT_TRUE(d.is_goto());
    return d.is_goto() ? d.goal().cluster_id : -1;
  };
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    EXPECT_EQ(chosen(false, 7, seed), 2) << "by position: 3 m off does not continue it";
    EXPECT_EQ(chosen(true, 7, seed), 1) << "by track: the goal's frontier continues it";
    EXPECT_EQ(chosen(true, 5, seed), 2) << "another frontier does not";
    EXPECT_EQ(chosen(true, -1, seed), 2) << "no track known: by position, 3 m off";
  }
}

// A ground cluster the wheels cannot reach (inside a region closed to the terrestrial modality,
// e.g. behind a door too narrow for the vehicle) and two reachable ones, one with twice the IG.
// For a planner that only rolls, the unreachable group has no feasible way home (nor a path
// from the robot in the guidance path's modality): it takes no part in the decision (PlannerCommonOptions::skip_unreachable_groups), which is then exactly
// the decision without it. Left in, its infeasible legs are part of every guidance path and
// saturate kappa_E for every child: no branch is expected to get home.
TEST(BmMctsTest, AGroupWithNoWayHomeTakesNoPartInTheDecision) {
  const std::vector<ViewpointGroup> reachable = {
      group(1, {}, {ground(-4, 0, 100)}),
      group(2, {}, {ground(4, 0, 200)}),
  };
  std::vector<ViewpointGroup> with_closed = reachable;
  with_closed.push_back(group(3, {}, {ground(0, 10, 150)}));
  EuclideanPathOptions po;
  po.terrestrial_blocked.emplace_back(Eigen::Vector2d(-1, 9), Eigen::Vector2d(1, 11));
  const EuclideanPathEstimator paths(po);
  auto decide = [&](const std::vector<ViewpointGroup>& groups, bool skip, std::uint64_t seed) {
    PlannerCommonOptions common;
    common.skip_unreachable_groups = skip;
    BmMctsOptions o;
    o.iterations = 50;
    BmMctsPlanner planner("ugv-only", common, o, ModalitySet::kTerrestrialOnly, seed);
    return planner.decide(test::state_of(groups, paths, ViewPose{}, {300, 400}), {300, 400});
  };
  const ExplorationState state = test::state_of(with_closed, paths, ViewPose{}, {300, 400});
  const DecisionContext ctx(state, {300, 400}, PlannerCommonOptions{},
                            ModalitySet::kTerrestrialOnly, ReturnModel::kTerrestrial);
  ASSERT_EQ(ctx.active_groups().size(), 2u);
  for (const CandidateViewpoint& c : ctx.candidates()) EXPECT_NE(c.group, 2);
  // ugv-cross's ground decision may fly home (the recorded return flies the closed stretch),
  // but cannot roll there: out as well. A bimodal decision can fly there: in.
  const DecisionContext rolled_flown_home(state, {300, 400}, PlannerCommonOptions{},
                                          ModalitySet::kTerrestrialOnly, ReturnModel::kRecorded);
  EXPECT_EQ(rolled_flown_home.active_groups().size(), 2u);
  const DecisionContext bimodal(state, {300, 400}, PlannerCommonOptions{}, ModalitySet::kBimodal,
                                ReturnModel::kRecorded);
  EXPECT_EQ(bimodal.active_groups().size(), 3u);
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Decision with = decide(with_closed, true, seed);
    const Decision without = decide(reachable, true, seed);
    ASSERT_TRUE(with.is_goto());
    ASSERT_TRUE(without.is_goto());
    EXPECT_EQ(with.goal().cluster_id, 2) << "the richer reachable group";
    ASSERT_EQ(with.branch.size(), without.branch.size());
    for (std::size_t k = 0; k < with.branch.size(); ++k)
      EXPECT_EQ(with.branch[k].cluster_id, without.branch[k].cluster_id);
    EXPECT_DOUBLE_EQ(with.diagnostics.expected_energy_remaining,
                     without.diagnostics.expected_energy_remaining);
    const Decision poisoned = decide(with_closed, false, seed);
    ASSERT_TRUE(poisoned.is_goto());
    EXPECT_LT(poisoned.diagnostics.expected_energy_remaining, -1e5)
        << "the guidance path over the closed group is infeasible";
  }
}

TEST(BmMctsTest, SameSeedSameDecision) {
  std::vector<ViewpointGroup> groups;
  std::mt19937_64 gen(5);
  std::uniform_real_distribution<double> xy(-10, 10);
  for (int g = 0; g < 20; ++g) {
    const double x = xy(gen), y = xy(gen);
    groups.push_back(group(g, {aerial(x, y, 1.5, 50 + g)}, {ground(x, y + 0.5, 30 + 2 * g)}));
  }
  const EuclideanPathEstimator paths;
  const Decision a = decide_once(groups, paths, {700, 300}, {700, 300}, 300, 42);
  const Decision b = decide_once(groups, paths, {700, 300}, {700, 300}, 300, 42);
  ASSERT_EQ(a.branch.size(), b.branch.size());
  for (std::size_t i = 0; i < a.branch.size(); ++i) {
    EXPECT_EQ(a.branch[i].cluster_id, b.branch[i].cluster_id);
    EXPECT_EQ(a.branch[i].viewpoint_index, b.branch[i].viewpoint_index);
  }
  EXPECT_EQ(a.diagnostics.nodes, b.diagnostics.nodes);
  EXPECT_EQ(a.diagnostics.iterations, 300);
}

TEST(BmMctsTest, RewardDifferenceFavoursFlyingWhenTimeIsShortAndRollingWhenEnergyIs) {
  // Fig. 7(e): one group with an aerial and a terrestrial viewpoint, 10 m away.
  const std::vector<ViewpointGroup> groups = {
      group(1, {aerial(10, 0, 1.0, 100)}, {ground(10, 0, 100)})};
  const EuclideanPathEstimator paths;
  // Plenty of energy, little time: rolling there (20 s) and back (20 s) eats 40 of 50 s.
  const Decision hurry = decide_once(groups, paths, {1000, 50}, {1000, 50}, 10, 1);
  // Plenty of time, little energy: flying there costs 70 of 150.
  const Decision thrifty = decide_once(groups, paths, {150, 1000}, {150, 1000}, 10, 1);
  EXPECT_GT(hurry.diagnostics.aerial_minus_terrestrial_reward, 0.0);
  EXPECT_LT(thrifty.diagnostics.aerial_minus_terrestrial_reward, 0.0);
  EXPECT_EQ(hurry.goal().travel_modality, vehicle::Modality::kAerial);
  EXPECT_EQ(thrifty.goal().travel_modality, vehicle::Modality::kTerrestrial);
}

TEST(BmMctsTest, WhileEnergyCanBindRollingBranchesContinueOnTheGround) {
  // Three groups, each with an aerial (AS) and a rolled (HS) viewpoint, all within the children's
  // distance: the full tree mixes modalities at every depth, unless the option keeps a rolling
  // node's children on the ground, which it does only while E_R < P_A T_R.
  std::vector<ViewpointGroup> groups;
  for (int i = 0; i < 3; ++i)
    groups.push_back(group(i + 1, {aerial(1.0 + i, 1.0, 1.0, 40)}, {ground(1.0 + i, -1.0, 30)}));
  const EuclideanPathEstimator paths;
  // Whether some rolling node other than the root has an aerial child, and whether some aerial
  // node has a rolling one, after a search that expands everything.
  const auto mixes = [&](const Budget& budget, bool option) {
    const ExplorationState state = test::state_of(groups, paths, ViewPose{}, budget);
    const DecisionContext ctx(state, budget, PlannerCommonOptions{}, ModalitySet::kBimodal,
                              ReturnModel::kRecorded);
    BmMctsOptions o;
    o.terrestrial_subtrees_when_energy_binds = option;
    o.aerial_when_energy_cannot_bind = false;  // Sec. V-A's tree where energy cannot bind
    std::mt19937_64 rng(3);
    BmMctsTree tree(ctx, o, rng);
    tree.search(5000);
    EXPECT_TRUE(tree.fully_expanded());
    std::pair<bool, bool> found{false, false};
    for (int v = 1; v < tree.size(); ++v) {
      const auto travel = [&](int n) { return ctx.candidates()[tree.node(n).candidate].travel; };
      for (int c : tree.node(v).children) {
        if (travel(v) == CostModality::kTerrestrial && travel(c) == CostModality::kAerial)
          found.first = true;
        if (travel(v) == CostModality::kAerial && travel(c) == CostModality::kTerrestrial)
          found.second = true;
      }
    }
    return found;
  };
  // Energy can bind: 300 cannot pay for flying 400 s. Rolling branches stay on the ground,
  // aerial ones may still land.
  EXPECT_EQ(mixes({300, 400}, true), std::make_pair(false, true));
  EXPECT_EQ(mixes({300, 400}, false), std::make_pair(true, true));
  // Energy cannot bind (800 >= 7 x 100): the tree is Sec. V-A's with or without the option.
  EXPECT_EQ(mixes({800, 100}, true), std::make_pair(true, true));
}

// Three groups with an aerial (AS) and a rolled (HS) viewpoint each, and one group only the
// other modality sees. The modality a fully expanded tree's nodes may not take, counted: how many
// nodes take it, and how many of those have a sibling of the preferred modality (none may, with
// the option: a node takes it only where nothing else was left to expand).
struct ModalityCount {
  int nodes = 0;
  int beside_preferred = 0;
  bool operator==(const ModalityCount&) const = default;
};
ModalityCount count_tree(const std::vector<ViewpointGroup>& groups, const Budget& budget,
                         const BmMctsOptions& o, CostModality avoided) {
  const EuclideanPathEstimator paths;
  const ExplorationState state = test::state_of(groups, paths, ViewPose{}, budget);
  const DecisionContext ctx(state, budget, PlannerCommonOptions{}, ModalitySet::kBimodal,
                            ReturnModel::kRecorded);
  std::mt19937_64 rng(3);
  BmMctsTree tree(ctx, o, rng);
  tree.search(20000);
  EXPECT_TRUE(tree.fully_expanded());
  ModalityCount out;
  const auto travel = [&](int n) { return ctx.candidates()[tree.node(n).candidate].travel; };
  for (int v = 1; v < tree.size(); ++v) {
    if (travel(v) != avoided) continue;
    ++out.nodes;
    for (int c : tree.node(tree.node(v).parent).children)
      if (travel(c) != avoided) ++out.beside_preferred;
  }
  return out;
}

std::vector<ViewpointGroup> three_mixed_groups_and(ViewpointGroup last) {
  std::vector<ViewpointGroup> groups;
  for (int i = 0; i < 3; ++i)
    groups.push_back(group(i + 1, {aerial(1.0 + i, 1.0, 1.0, 40)}, {ground(1.0 + i, -1.0, 30)}));
  groups.push_back(std::move(last));
  return groups;
}

// With the option (`on`) and the budget where it applies, the avoided modality is still taken
// (the fourth group needs it) but never beside the preferred one, and less than without it; at
// the budget where it does not apply, the tree is the same with or without it.
void expect_avoided_only_where_nothing_else_is_left(const std::vector<ViewpointGroup>& groups,
                                                    const BmMctsOptions& on, const BmMctsOptions& off,
                                                    CostModality avoided, const Budget& applies,
                                                    const Budget& does_not) {
  const ModalityCount with = count_tree(groups, applies, on, avoided);
  const ModalityCount without = count_tree(groups, applies, off, avoided);
  EXPECT_GT(with.nodes, 0) << "group 4 is still visited";
  EXPECT_EQ(with.beside_preferred, 0) << "the avoided modality only where nothing else was left";
  EXPECT_GT(without.nodes, with.nodes);
  EXPECT_GT(without.beside_preferred, 0);
  EXPECT_EQ(count_tree(groups, does_not, on, avoided), count_tree(groups, does_not, off, avoided));
}

TEST(BmMctsTest, WhereEnergyCannotBindTheTreeFliesUnlessOnlyRollingSeesAFrontier) {
  BmMctsOptions on, off;
  on.aerial_when_energy_cannot_bind = true;
  off.aerial_when_energy_cannot_bind = false;
  // 800 >= 7 x 100: energy cannot bind; 300 < 7 x 400: it can.
  expect_avoided_only_where_nothing_else_is_left(
      three_mixed_groups_and(group(4, {}, {ground(2.0, -2.0, 30)})), on, off,
      CostModality::kTerrestrial, {800, 100}, {300, 400});
}

TEST(BmMctsTest, WhereTimeCannotBindTheTreeRollsUnlessOnlyFlyingSeesAFrontier) {
  // Rule 4 (terrestrial_subtrees_when_energy_binds) would keep a rolling node's children on the
  // ground whatever is left; off here, so that rule 5 alone decides below the root.
  BmMctsOptions on, off;
  on.terrestrial_subtrees_when_energy_binds = off.terrestrial_subtrees_when_energy_binds = false;
  on.aerial_when_energy_cannot_bind = off.aerial_when_energy_cannot_bind = false;
  on.terrestrial_when_time_cannot_bind = true;
  // Rolling all of 400 s would take 400 of the 300 energy: time cannot bind; 800 > 1 x 100: it can.
  expect_avoided_only_where_nothing_else_is_left(
      three_mixed_groups_and(group(4, {aerial(2.0, 2.0, 2.0, 30)}, {})), on, off,
      CostModality::kAerial, {300, 400}, {800, 100});
}

// BmMctsOptions::fly_to_ground_out_of_reach: a robot in the air 2 m up, a rolling viewpoint 3 m
// away behind a strip no rolling path crosses (EuclideanPathOptions::terrestrial_blocked). Eq. (7)
// prices the move there in the child's modality: no rolling path, so the child is always pruned
// and the tree never lands there. With the option the move is the flight the motion planner
// would make, priced on the aerial estimate: the child is in the tree, at the flight's cost.
TEST(BmMctsTest, FromTheAirARollingViewpointNoRollingPathReachesIsPricedAsAFlight) {
  EuclideanPathOptions po;
  po.terrestrial_blocked.push_back(Eigen::AlignedBox2d(Eigen::Vector2d(1.0, -1.0), Eigen::Vector2d(2.0, 1.0)));
  const EuclideanPathEstimator paths(po);
  const std::vector<ViewpointGroup> groups = {group(1, {}, {ground(3.0, 0.0, 30)}),
                                              group(2, {aerial(0.0, 3.0, 2.0, 20)}, {})};
  ExplorationState state = test::state_of(groups, paths, ViewPose{Eigen::Vector3d(0, 0, 2.0), 0.0}, {1000, 600});
  state.robot_modality = vehicle::Modality::kAerial;
  const DecisionContext ctx(state, {1000, 600}, PlannerCommonOptions{}, ModalitySet::kBimodal,
                            ReturnModel::kRecorded);
  auto root_ground_children = [&](bool on) {
    BmMctsOptions o;
    o.fly_to_ground_out_of_reach = on;
    std::mt19937_64 rng(3);
    BmMctsTree tree(ctx, o, rng);
    tree.search(100);
    std::vector<double> energies;
    for (int c : tree.node(0).children)
      if (ctx.candidates()[tree.node(c).candidate].travel == CostModality::kTerrestrial)
        energies.push_back(tree.node(c).energy_at_arrival);
    return energies;
  };
  EXPECT_TRUE(root_ground_children(false).empty()) << "eq. (7) alone: pruned";
  const std::vector<double> flown = root_ground_children(true);
  ASSERT_EQ(flown.size(), 1u);
  // 3.47 m from (0, 0, 2) to (3, 0, 0.25) at v_A = 1 m/s and P_A = 7 (no switch time here).
  EXPECT_NEAR(flown[0], 1000.0 - 7.0 * std::hypot(3.0, 1.75), 1e-6);
}

}  // namespace
}  // namespace tabv::algorithms
