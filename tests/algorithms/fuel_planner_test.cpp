// The FUEL-like baseline (Supp. 8.1): time-minimising tour, local refinement, no budget.
#include "algorithms/planner/fuel_planner.hpp"

#include <gtest/gtest.h>

#include "algorithms/cost/euclidean_path_estimator.hpp"
#include "planner_fixtures.hpp"

namespace tabv::algorithms {
namespace {

using test::aerial;
using test::ground;
using test::group;

TEST(FuelPlannerTest, FollowsTheShortestTourAndRefinesTheViewpointOnTheWay) {
  // Clusters along +x. The first has two AS viewpoints: its first (the greedy's best) lies
  // off to the side, the second on the way to the next cluster; refinement takes the second.
  const std::vector<ViewpointGroup> groups = {
      group(3, {aerial(6, 0, 1, 50)}, {}),
      group(1, {aerial(2, 3, 1, 90), aerial(2, 0, 1, 40)}, {}),
      group(2, {aerial(4, 0, 1, 50)}, {}),
  };
  const EuclideanPathEstimator paths;
  FuelPlanner fuel(PlannerCommonOptions{}, FuelOptions{});
  const Decision d = fuel.decide(test::state_of(groups, paths, ViewPose{}, {700, 300}), {700, 300});
  ASSERT_TRUE(d.is_goto());
  ASSERT_EQ(d.branch.size(), 3u);
  EXPECT_EQ(d.branch[0].cluster_id, 1);
  EXPECT_EQ(d.branch[0].viewpoint_index, 1);
  EXPECT_EQ(d.branch[1].cluster_id, 2);
  EXPECT_EQ(d.branch[2].cluster_id, 3);
  for (const PlannedStep& s : d.branch) EXPECT_EQ(s.travel_modality, vehicle::Modality::kAerial);
}

TEST(FuelPlannerTest, IgnoresTheBudgetAndTerrestrialViewpoints) {
  const std::vector<ViewpointGroup> groups = {group(1, {}, {ground(1, 0, 100)}),
                                              group(2, {aerial(20, 0, 1, 10)}, {})};
  const EuclideanPathEstimator paths;
  FuelPlanner fuel(PlannerCommonOptions{}, FuelOptions{});
  // One energy unit left: still goes (the episode stops it when energy runs out).
  const Decision d = fuel.decide(test::state_of(groups, paths, ViewPose{}, {700, 300}), {1, 1});
  ASSERT_TRUE(d.is_goto());
  EXPECT_EQ(d.goal().cluster_id, 2);
  // Only terrestrial viewpoints left: nothing for an aerial explorer.
  const std::vector<ViewpointGroup> ground_only = {group(1, {}, {ground(1, 0, 100)})};
  const Decision none =
      fuel.decide(test::state_of(ground_only, paths, ViewPose{}, {700, 300}), {700, 300});
  EXPECT_EQ(none.reason, DecisionReason::kNoClusters);
}

}  // namespace
}  // namespace tabv::algorithms
