// Planners by name (CONTRACTS.md `--planner`), and the UGV-cross rule (Supp. 8.2).
#include "algorithms/planner/planner_registry.hpp"

#include <gtest/gtest.h>

#include "algorithms/cost/euclidean_path_estimator.hpp"
#include "planner_fixtures.hpp"

namespace tabv::algorithms {
namespace {

using test::aerial;
using test::ground;
using test::group;

TEST(PlannerRegistryTest, MakesEveryContractPlannerByName) {
  const std::vector<std::string> expected = {"bm-mcts",  "nbv",       "tsp", "uav-only",
                                             "ugv-only", "ugv-cross", "fuel"};
  EXPECT_EQ(planner_names(), expected);
  const std::vector<ViewpointGroup> groups = {
      group(1, {aerial(3, 0, 1.5, 80)}, {ground(3, 0.5, 60)}),
      group(2, {aerial(-3, 2, 1.5, 50)}, {ground(-3, 2.5, 40)})};
  const EuclideanPathEstimator paths;
  for (const std::string& name : expected) {
    auto planner = make_planner(name);
    EXPECT_EQ(planner->name(), name);
    const Decision d =
        planner->decide(test::state_of(groups, paths, ViewPose{}, {700, 300}), {700, 300});
    EXPECT_TRUE(d.is_goto()) << name;
  }
}

TEST(PlannerRegistryTest, UnknownNamesAreRejectedListingTheKnownOnes) {
  try {
    (void)make_planner("astar");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("astar"), std::string::npos);
    EXPECT_NE(what.find("bm-mcts"), std::string::npos);
  }
}

TEST(PlannerRegistryTest, ExitReasonsAreTheContractWords) {
  EXPECT_STREQ(to_string(DecisionReason::kNoClusters), "no_clusters");
  EXPECT_STREQ(to_string(DecisionReason::kNoValidNode), "no_valid_node");
  EXPECT_STREQ(to_string(DecisionReason::kBudgetReturn), "budget_return");
}

TEST(UgvCrossTest, RollsWhileItCanAndFliesOnlyWhenNothingIsReachableOnTheGround) {
  EuclideanPathOptions po;
  po.terrestrial_blocked.emplace_back(Eigen::Vector2d(4, -10), Eigen::Vector2d(6, 10));
  const EuclideanPathEstimator paths(po);
  auto cross = make_planner("ugv-cross");
  // A ground viewpoint on this side, a richer aerial one and a ground one behind the wall.
  std::vector<ViewpointGroup> groups = {group(1, {aerial(8, 0, 1.5, 300)}, {ground(8, 0, 200)}),
                                        group(2, {}, {ground(-3, 0, 30)})};
  Decision d = cross->decide(test::state_of(groups, paths, ViewPose{}, {700, 300}), {700, 300});
  ASSERT_TRUE(d.is_goto());
  EXPECT_EQ(d.goal().cluster_id, 2);
  EXPECT_EQ(d.goal().travel_modality, vehicle::Modality::kTerrestrial);
  // Once only the far side is left: fly, to the nearest viewpoint that needs flight.
  groups.erase(groups.begin() + 1);
  groups.push_back(group(3, {aerial(12, 0, 1.5, 10)}, {}));
  d = cross->decide(test::state_of(groups, paths, ViewPose{}, {700, 300}), {700, 300});
  ASSERT_TRUE(d.is_goto());
  EXPECT_EQ(d.goal().cluster_id, 1);
  EXPECT_EQ(d.goal().travel_modality, vehicle::Modality::kAerial);
}

}  // namespace
}  // namespace tabv::algorithms
