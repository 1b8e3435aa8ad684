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

/// Straight-line lengths, except FUEL's search (lattice_length), which it counts and which
/// sees a detour of +10 m on every pair touching cluster 3's viewpoint at x = 1.
class CountingLattice final : public PathEstimator {
 public:
  [[nodiscard]] double length(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                              CostModality m) const override {
    return straight.length(a, b, m);
  }
  [[nodiscard]] ReturnLegs return_home(const Eigen::Vector3d& from) const override {
    return straight.return_home(from);
  }
  [[nodiscard]] double lattice_length(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const override {
    ++calls;
    const bool detour = std::abs(a.x() - 1.0) < 1e-9 || std::abs(b.x() - 1.0) < 1e-9;
    return (a - b).norm() + (detour ? 10.0 : 0.0);
  }
  EuclideanPathEstimator straight;
  mutable int calls = 0;
};

TEST(FuelPlannerTest, PricesTheTourByItsOwnSearchOncePerClusterPairAsFuelKeepsItsCostLists) {
  // In straight lines the tour from the origin is 3, 1, 2 (3 at (1, 1) is nearest); FUEL's
  // search finds 3 10 m further from everything: it comes last.
  const std::vector<ViewpointGroup> groups = {
      group(3, {aerial(1, 1, 1, 50)}, {}), group(1, {aerial(3, 0, 1, 50)}, {}),
      group(2, {aerial(5, 0, 1, 50)}, {})};
  const CountingLattice paths;
  FuelPlanner fuel(PlannerCommonOptions{}, FuelOptions{});
  const ExplorationState s = test::state_of(groups, paths, ViewPose{}, {700, 300});
  const Decision d = fuel.decide(s, {700, 300});
  ASSERT_TRUE(d.is_goto());
  ASSERT_EQ(d.branch.size(), 3u);
  EXPECT_EQ(d.branch.back().cluster_id, 3);
  // Three pairs between clusters, searched once; the next decision on the same clusters
  // searches only the robot's own moves again.
  const int first = paths.calls;
  EXPECT_GE(first, 3 + 3);  // the pairs and the moves from the robot
  (void)fuel.decide(s, {700, 300});
  EXPECT_EQ(paths.calls - first, first - 3);
  // pairwise_search off: the estimator's lengths, no search at all.
  FuelOptions estimates;
  estimates.pairwise_search = false;
  FuelPlanner plain(PlannerCommonOptions{}, estimates);
  const int before = paths.calls;
  EXPECT_EQ(plain.decide(s, {700, 300}).goal().cluster_id, 3);
  EXPECT_EQ(paths.calls, before);
}

}  // namespace
}  // namespace tabv::algorithms
