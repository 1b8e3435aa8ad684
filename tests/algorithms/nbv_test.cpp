// The NBV baseline (Supp. 8.3, Supp. eq. 1) against hand-computed scores.
#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/cost/euclidean_path_estimator.hpp"
#include "algorithms/cost/normalization.hpp"
#include "algorithms/cost/penalty.hpp"
#include "algorithms/planner/nbv_planner.hpp"
#include "planner_fixtures.hpp"

namespace tabv::algorithms {
namespace {

using test::aerial;
using test::ground;
using test::group;

TEST(NbvTest, PicksTheMinimumOfSuppEquationOne) {
  // From home: an aerial viewpoint 8 m away seeing 100 voxels, a terrestrial one 8 m the
  // other way seeing 60. By hand (E_all 700, T_all 300):
  //   aerial: E_r = 700 - 56, T_r = 300 - 8: G = -1 + kE(644) + kT(292)
  //   ground: E_r = 700 - 16, T_r = 300 - 16: G = -0.05 + kE(684) + kT(284)
  const std::vector<ViewpointGroup> groups = {group(1, {aerial(8, 0, 0.25, 100)}, {}),
                                              group(2, {}, {ground(-8, 0, 60)})};
  const double g_air = -1.0 + kappa_energy(644, 700) + kappa_time(292, 300);
  const double g_ground = -0.05 + kappa_energy(684, 700) + kappa_time(284, 300);
  ASSERT_LT(g_air, g_ground);  // the hand numbers say: fly
  const EuclideanPathEstimator paths;
  NbvPlanner nbv{PlannerCommonOptions{}};
  const ViewPose home{{0, 0, 0.25}, 0.0};
  const Decision d = nbv.decide(test::state_of(groups, paths, home, {700, 300}), {700, 300});
  ASSERT_TRUE(d.is_goto());
  EXPECT_EQ(d.goal().cluster_id, 1);
  EXPECT_NEAR(d.diagnostics.expected_energy_remaining, 644.0, 1e-9);
  EXPECT_NEAR(d.diagnostics.expected_time_remaining_s, 292.0, 1e-9);
  // With little energy left the penalty flips the choice: E 100 -> kE(44) vs kE(84).
  const Decision low = nbv.decide(test::state_of(groups, paths, home, {700, 300}), {100, 300});
  const double low_air = -1.0 + kappa_energy(44, 700) + kappa_time(292, 300);
  const double low_ground = -0.05 + kappa_energy(84, 700) + kappa_time(284, 300);
  EXPECT_EQ(low.goal().cluster_id, low_air < low_ground ? 1 : 2);
}

TEST(NbvTest, SkipsViewpointsWithoutAPathAndScoresNoReturnLeg) {
  EuclideanPathOptions po;
  po.terrestrial_blocked.emplace_back(Eigen::Vector2d(3, -1), Eigen::Vector2d(5, 1));
  const EuclideanPathEstimator paths(po);
  // The terrestrial viewpoint behind the blocked box has no terrestrial path.
  const std::vector<ViewpointGroup> groups = {group(1, {}, {ground(8, 0, 500)}),
                                              group(2, {}, {ground(0, 6, 20)})};
  NbvPlanner nbv{PlannerCommonOptions{}};
  const Decision d = nbv.decide(test::state_of(groups, paths, ViewPose{}, {700, 300}), {700, 300});
  ASSERT_TRUE(d.is_goto());
  EXPECT_EQ(d.goal().cluster_id, 2);
  EXPECT_EQ(d.diagnostics.nodes, 1);
}

}  // namespace
}  // namespace tabv::algorithms
