// DecisionContext (algorithms/planner/decision_context.hpp): what every planner derives from one
// ExplorationState before it decides, checked by hand against eq. (3)-(4) and Supp. 9.1.
#include <gtest/gtest.h>

#include <vector>

#include "algorithms/cost/euclidean_path_estimator.hpp"
#include "algorithms/cost/penalty.hpp"
#include "algorithms/planner/decision_context.hpp"
#include "planner_fixtures.hpp"

namespace tabv::algorithms {
namespace {

using test::aerial;
using test::group;


// A yaw-free sensor (PlannerCommonOptions::yaw_free, the 360 deg LiDAR): eq. (3) charges no
// turn, so a move costs its length at the modality's speed whatever the two yaws are; with a
// yaw that matters the turn can dominate a short move (max(length / v, dyaw / omega)).
TEST(DecisionContextTest, YawFreeSensorChargesNoTurn) {
  const std::vector<ViewpointGroup> groups = {group(1, {aerial(0.5, 0, 1.0, 10)}, {})};
  const EuclideanPathEstimator paths;
  const ExplorationState state = test::state_of(groups, paths, ViewPose{}, {1000, 600});
  PlannerCommonOptions common;
  const ViewPose from{Eigen::Vector3d(0, 0, 1.0), 0.0};
  const ViewPose to{Eigen::Vector3d(0.5, 0, 1.0), 3.0};  // half a metre, a 3 rad turn
  const DecisionContext with_yaw(state, {1000, 600}, common, ModalitySet::kBimodal, ReturnModel::kRecorded);
  EXPECT_NEAR(with_yaw.move(from, to, CostModality::kAerial).time_s, 3.0, 1e-9);
  common.yaw_free = true;
  const DecisionContext free(state, {1000, 600}, common, ModalitySet::kBimodal, ReturnModel::kRecorded);
  EXPECT_NEAR(free.move(from, to, CostModality::kAerial).time_s, 0.5, 1e-9);
  EXPECT_NEAR(free.move(from, to, CostModality::kAerial).energy, 3.5, 1e-9);
}

// PlannerCommonOptions::switch_time_s: a change of modality costs that long at P_A; none
// without a change, and none at the paper's default of 0.
TEST(DecisionContextTest, ModalitySwitchCostsItsTimeAtAerialPower) {
  const std::vector<ViewpointGroup> groups = {group(1, {aerial(0.5, 0, 1.0, 10)}, {})};
  const EuclideanPathEstimator paths;
  const ExplorationState state = test::state_of(groups, paths, ViewPose{}, {1000, 600});
  PlannerCommonOptions common;
  const DecisionContext paper(state, {1000, 600}, common, ModalitySet::kBimodal, ReturnModel::kRecorded);
  EXPECT_EQ(paper.switch_cost(CostModality::kTerrestrial, CostModality::kAerial).energy, 0.0);
  common.switch_time_s = 2.0;
  const DecisionContext ctx(state, {1000, 600}, common, ModalitySet::kBimodal, ReturnModel::kRecorded);
  const Cost up = ctx.switch_cost(CostModality::kTerrestrial, CostModality::kAerial);
  EXPECT_NEAR(up.time_s, 2.0, 1e-12);
  EXPECT_NEAR(up.energy, 14.0, 1e-12);
  EXPECT_NEAR(ctx.switch_cost(CostModality::kAerial, CostModality::kTerrestrial).energy, 14.0, 1e-12);
  EXPECT_EQ(ctx.switch_cost(CostModality::kAerial, CostModality::kAerial).energy, 0.0);
}

// PlannerCommonOptions::resource_floor: the remainders the penalties see are raised to what
// physics allows from the remaining budget (E_R - P_max T_R, T_R - E_R / P_min over the set's
// modalities), checked against Supp. 9.1's formula (algorithms/cost/penalty.hpp) by hand.
TEST(DecisionContextTest, AResourceFloorHoldsEachPenaltyAtWhatPhysicsAllows) {
  const std::vector<ViewpointGroup> groups = {group(1, {aerial(0.5, 0, 1.0, 10)}, {})};
  const EuclideanPathEstimator paths;
  const ExplorationState state = test::state_of(groups, paths, ViewPose{}, {800, 100});
  PlannerCommonOptions common;
  const auto raw_e = [](double x) { return kappa_energy(x, 800.0); };
  const auto raw_t = [](double x) { return kappa_time(x, 100.0); };
  const DecisionContext paper(state, {800, 100}, common, ModalitySet::kBimodal, ReturnModel::kRecorded);
  EXPECT_EQ(paper.kappa_energy(-500.0), raw_e(-500.0));  // off: eq. (5b) as it comes
  EXPECT_EQ(paper.kappa_time(-700.0), raw_t(-700.0));
  common.resource_floor = true;
  // Flying all of the 100 s left draws 700 of the 800: at least 100 is left whatever happens.
  const DecisionContext both(state, {800, 100}, common, ModalitySet::kBimodal, ReturnModel::kRecorded);
  EXPECT_NEAR(both.energy_floor(), 100.0, 1e-12);
  EXPECT_EQ(both.kappa_energy(-500.0), raw_e(100.0));
  EXPECT_EQ(both.kappa_energy(50.0), raw_e(100.0));
  EXPECT_EQ(both.kappa_energy(300.0), raw_e(300.0));  // above the floor: unchanged
  // Rolling at P_T = 1 the 800 would last 800 s: time binds, its penalty is not floored.
  EXPECT_NEAR(both.time_floor_s(), -700.0, 1e-12);
  EXPECT_EQ(both.kappa_time(-50.0), raw_t(-50.0));
  // A vehicle that only flies spends at least P_A = 7 a second: 800 lasts 114.3 s at most.
  const DecisionContext uav(state, {800, 100}, common, ModalitySet::kAerialOnly, ReturnModel::kAerial);
  EXPECT_NEAR(uav.time_floor_s(), 100.0 - 800.0 / 7.0, 1e-12);
  // One that only rolls spends at most P_T = 1 a second: 700 of the 800 is left at least.
  const DecisionContext ugv(state, {800, 100}, common, ModalitySet::kTerrestrialOnly,
                            ReturnModel::kTerrestrial);
  EXPECT_NEAR(ugv.energy_floor(), 700.0, 1e-12);
  EXPECT_EQ(ugv.kappa_energy(0.0), raw_e(700.0));
  // An energy-tight budget (E300/T400): 300 at P_T lasts 300 s, so at least 100 s are left.
  const ExplorationState tight_state = test::state_of(groups, paths, ViewPose{}, {300, 400});
  const DecisionContext tight(tight_state, {300, 400}, common, ModalitySet::kBimodal,
                              ReturnModel::kRecorded);
  EXPECT_NEAR(tight.time_floor_s(), 100.0, 1e-12);
  EXPECT_EQ(tight.kappa_time(-20.0), kappa_time(100.0, 400.0));
  EXPECT_EQ(tight.kappa_energy(-20.0), kappa_energy(-20.0, 300.0));
}

TEST(DecisionContextTest, TheUnseenVolumeLowersBothRemaindersByItsCostAtTheGuidanceModality) {
  const std::vector<ViewpointGroup> groups = {group(1, {aerial(0.5, 0, 1.0, 10)}, {})};
  const EuclideanPathEstimator paths;
  ExplorationState state = test::state_of(groups, paths, ViewPose{}, {300, 400});
  state.unknown_volume_m3 = 600.0;
  PlannerCommonOptions common;
  const DecisionContext off(state, {300, 400}, common, ModalitySet::kBimodal, ReturnModel::kRecorded);
  EXPECT_EQ(off.kappa_energy(120.0), kappa_energy(120.0, 300.0));  // off: eq. (8)'s tour only
  common.unexplored_rate_m3_per_m = 10.0;
  // 600 m^3 at 10 m^3 per metre: 60 m at (T+A)/2, 0.75 m/s and 4 a second: 80 s and 320.
  const DecisionContext bimodal(state, {300, 400}, common, ModalitySet::kBimodal,
                                ReturnModel::kRecorded);
  EXPECT_NEAR(bimodal.unexplored().time_s, 80.0, 1e-9);
  EXPECT_NEAR(bimodal.unexplored().energy, 320.0, 1e-9);
  EXPECT_NEAR(bimodal.kappa_energy(120.0), kappa_energy(120.0 - 320.0, 300.0), 1e-9);
  EXPECT_NEAR(bimodal.kappa_time(200.0), kappa_time(200.0 - 80.0, 400.0), 1e-9);
  // Each penalty is steepened by one factor, exp(a E_f / E_all), whatever the remainder.
  EXPECT_NEAR(bimodal.kappa_energy(0.0) / kappa_energy(0.0, 300.0),
              bimodal.kappa_energy(250.0) / kappa_energy(250.0, 300.0), 1e-9);
  // A vehicle that only rolls sees it at v_T = 0.5 m/s and P_T = 1: 120 s and 120.
  const DecisionContext ugv(state, {300, 400}, common, ModalitySet::kTerrestrialOnly,
                            ReturnModel::kTerrestrial);
  EXPECT_NEAR(ugv.unexplored().time_s, 120.0, 1e-9);
  EXPECT_NEAR(ugv.unexplored().energy, 120.0, 1e-9);
  // Nothing left unseen: nothing priced.
  state.unknown_volume_m3 = 0.0;
  const DecisionContext seen(state, {300, 400}, common, ModalitySet::kBimodal, ReturnModel::kRecorded);
  EXPECT_EQ(seen.kappa_energy(120.0), kappa_energy(120.0, 300.0));
}

// ReturnSafety::fly_where_faster: the recorded route home, rolled where the robot rolled, is also
// priced flown end to end (eq. 3-4 at v_A and P_A), and the variant that strains the tighter
// budget less is the estimate: flown where time binds, rolled where energy does.
TEST(DecisionContextTest, AWayHomeRolledOutIsPricedFlownWhereTimeBinds) {
  const std::vector<ViewpointGroup> groups = {group(1, {aerial(0.5, 0, 1.0, 10)}, {})};
  const EuclideanPathEstimator paths;  // home at the origin, the straight line rolled
  const Eigen::Vector3d p(10.0, 0.0, 0.0);
  PlannerCommonOptions common;
  common.switch_time_s = 2.0;
  auto home_from = [&](Budget left) {
    const ExplorationState state = test::state_of(groups, paths, ViewPose{}, left);
    return DecisionContext(state, left, common, ModalitySet::kBimodal, ReturnModel::kRecorded)
        .return_from(p);
  };
  // Off: the recorded 10 m rolled, 20 s and 20 energy, whatever binds.
  EXPECT_NEAR(home_from({800, 15}).time_s, 20.0, 1e-9);
  common.return_safety.fly_where_faster = true;
  // 800 energy, 15 s: rolled strains time 20 / 15, flown (10 s plus a take-off and a landing
  // of 2 s, 70 + 28 energy) 14 / 15.
  const Cost flown = home_from({800, 15});
  EXPECT_NEAR(flown.time_s, 14.0, 1e-9);
  EXPECT_NEAR(flown.energy, 98.0, 1e-9);
  // 60 energy, 600 s: flown strains energy 98 / 60, rolled 20 / 60: the rolled route stays.
  EXPECT_NEAR(home_from({60, 600}).time_s, 20.0, 1e-9);
  // A vehicle that only rolls is never priced flown.
  const ExplorationState state = test::state_of(groups, paths, ViewPose{}, {800, 15});
  EXPECT_NEAR(DecisionContext(state, {800, 15}, common, ModalitySet::kTerrestrialOnly,
                              ReturnModel::kRecorded)
                  .return_from(p)
                  .time_s,
              20.0, 1e-9);
}

}  // namespace
}  // namespace tabv::algorithms
