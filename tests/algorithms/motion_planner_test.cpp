// The bimodal motion planner end to end (issue 5, "Bimodal motion planning"; Sec. VI, Supp. 2):
// plans on hand-built maps, every trajectory sampled densely and checked against the map and
// the vehicle's limits (motion_worlds.hpp).

#include "algorithms/motion/motion_planner.hpp"

#include <gtest/gtest.h>

#include <string>

#include "algorithms/motion_checks.hpp"

namespace tabv::test {
namespace {

using algorithms::MotionStatus;
using algorithms::to_string;

const double kMargin = MotionPlannerOptions{}.edge_margin_m;

/// Index of the first / last sample in modality m (-1 if none).
int first_in(const Sampled& x, Modality m) {
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x.s[i].modality == m) return static_cast<int>(i);
  return -1;
}
int last_in(const Sampled& x, Modality m) {
  for (std::size_t i = x.size(); i-- > 0;)
    if (x.s[i].modality == m) return static_cast<int>(i);
  return -1;
}

/// The trajectory ends at rest at `body` with `yaw`, in modality m.
void expect_ends_at(const Sampled& x, const Eigen::Vector3d& body, double yaw, Modality m,
                    double tol = 1e-6) {
  const TrajectorySample& e = x.s.back();
  EXPECT_LE((e.position - body).norm(), tol)
      << e.position.transpose() << " vs " << body.transpose();
  EXPECT_NEAR(angle_diff(e.yaw, yaw), 0.0, 1e-9);
  EXPECT_EQ(e.modality, m);
  EXPECT_EQ(e.velocity.norm(), 0.0);
}

TEST(MotionPartitionTest, GoalBehindThePartitionWallFliesOverIt) {
  const auto w = partition_world();
  const auto plan = w->planner().plan(w->rolling({10, 15, 1}), w->ground_goal({30, 15, 1}, 1.0));
  ASSERT_TRUE(plan.ok()) << to_string(plan.status);
  EXPECT_GT(plan.expansions, 0);
  const Sampled x = sample_all(*plan.trajectory, Modality::kTerrestrial);
  ASSERT_TRUE(x.any(Modality::kAerial)) << "the wall cannot be driven through";
  EXPECT_EQ(x.switches(), 2);  // one take-off, one landing
  const int up = first_in(x, Modality::kAerial), down = last_in(x, Modality::kAerial);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Eigen::Vector3d& p = x.s[i].position;
    if (p.x() > 1.95 && p.x() < 2.15) {  // over the wall (x = 2.0 .. 2.1 m, 1.0 m tall)
      EXPECT_EQ(x.s[i].modality, Modality::kAerial) << "t=" << x.t[i];
      EXPECT_GT(p.z(), 1.0 + 0.3) << "t=" << x.t[i];
    }
    if (x.s[i].modality != Modality::kTerrestrial) continue;
    // No terrestrial sample crosses the wall: start side before the flight, goal side after.
    if (static_cast<int>(i) < up) {
      EXPECT_LT(p.x(), 2.0 - 0.3) << "t=" << x.t[i];
    }
    if (static_cast<int>(i) > down) {
      EXPECT_GT(p.x(), 2.1 + 0.3) << "t=" << x.t[i];
    }
  }
  EXPECT_TRUE(stays_safe(x, *w, kMargin));
  EXPECT_TRUE(respects_limits(x, w->params()));
  expect_ends_at(x, w->rest_on({30, 15, 1}), 1.0, Modality::kTerrestrial);
}

TEST(MotionPartitionTest, GoalOnTheSameSideIsPurelyTerrestrial) {
  const auto w = partition_world();
  const auto plan =
      w->planner().plan(w->rolling({10, 15, 1}, 2.0), w->ground_goal({5, 25, 1}, -1.0));
  ASSERT_TRUE(plan.ok()) << to_string(plan.status);
  const Sampled x = sample_all(*plan.trajectory, Modality::kTerrestrial);
  EXPECT_FALSE(x.any(Modality::kAerial));
  EXPECT_TRUE(stays_safe(x, *w, kMargin));
  EXPECT_TRUE(respects_limits(x, w->params()));
  expect_ends_at(x, w->rest_on({5, 25, 1}), -1.0, Modality::kTerrestrial);
  // A straight, clear line: one drive, one turn to the goal's yaw (no detours through cell
  // centres; the start heading is 2 deg off the line: the tracker takes that out, no turn).
  const auto* pw = dynamic_cast<const algorithms::PiecewiseTrajectory*>(plan.trajectory.get());
  ASSERT_NE(pw, nullptr);
  EXPECT_EQ(pw->pieces().size(), 2u);
}

TEST(MotionPartitionTest, DoorInTheWallIsDrivenThroughInsteadOfFlown) {
  const auto w = partition_world(Wall::kWithDoor);
  const auto plan = w->planner().plan(w->rolling({10, 5, 1}), w->ground_goal({30, 5, 1}));
  ASSERT_TRUE(plan.ok()) << to_string(plan.status);
  const Sampled x = sample_all(*plan.trajectory, Modality::kTerrestrial);
  EXPECT_FALSE(x.any(Modality::kAerial)) << "a detour through the door is far cheaper than flying";
  bool through_door = false;
  for (const auto& s : x.s)
    through_door = through_door || (s.position.x() > 2.0 && s.position.x() < 2.1 &&
                                    s.position.y() > 1.0 && s.position.y() < 2.0);
  EXPECT_TRUE(through_door);
  EXPECT_TRUE(stays_safe(x, *w, kMargin));
  EXPECT_TRUE(respects_limits(x, w->params()));
}

// A vehicle that only flies (`uav-only`, `fuel`; ModalitySet::kAerialOnly): where the door
// lets a bimodal one roll the whole way, it takes off at once, flies, and lands only on the
// goal; an aerial goal is never touched down on the way either.
TEST(MotionPartitionTest, AnAerialOnlyVehicleTakesOffAtOnceAndLandsOnlyOnTheGoal) {
  const auto w = partition_world(Wall::kWithDoor);
  MotionPlannerOptions o;
  o.modalities = algorithms::ModalitySet::kAerialOnly;
  const auto plan = w->planner(o).plan(w->rolling({10, 5, 1}), w->ground_goal({30, 5, 1}));
  ASSERT_TRUE(plan.ok()) << to_string(plan.status);
  const Sampled x = sample_all(*plan.trajectory, Modality::kTerrestrial);
  // The take-off is the first piece (samples from t = 0 are aerial), the landing the last.
  EXPECT_EQ(x.s.front().modality, Modality::kAerial);
  EXPECT_EQ(x.switches(), 1);
  const int up = first_in(x, Modality::kAerial), down = last_in(x, Modality::kAerial);
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x.s[i].modality != Modality::kTerrestrial) continue;
    // Rolling only before the take-off (still at the start) and after the landing (at the goal).
    const Eigen::Vector3d at =
        static_cast<int>(i) < up ? w->rest_on({10, 5, 1}) : w->rest_on({30, 5, 1});
    EXPECT_TRUE(static_cast<int>(i) < up || static_cast<int>(i) > down) << "t=" << x.t[i];
    EXPECT_LT((x.s[i].position - at).head<2>().norm(), 0.05) << "rolled at t=" << x.t[i];
  }
  EXPECT_TRUE(stays_safe(x, *w, kMargin));
  expect_ends_at(x, w->rest_on({30, 5, 1}), 0.0, Modality::kTerrestrial);
}

TEST(MotionStairTest, GoingUpTheStairFliesAndNeverRollsOnTheTreads) {
  const auto w = stair_world();
  const auto plan = w->planner().plan(w->rolling({8, 10, 1}), w->ground_goal({40, 10, 11}));
  ASSERT_TRUE(plan.ok()) << to_string(plan.status);
  const Sampled x = sample_all(*plan.trajectory, Modality::kTerrestrial);
  ASSERT_TRUE(x.any(Modality::kAerial)) << "treads rise more than the step limit";
  EXPECT_EQ(x.switches(), 2);
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x.s[i].modality != Modality::kTerrestrial) continue;
    const Eigen::Vector3d& p = x.s[i].position;
    EXPECT_FALSE(p.x() > 2.0 - 0.15 && p.x() < 2.8 + 0.15)
        << "rolling on the stair at t=" << x.t[i];
  }
  // Take-off from the lower floor, landing on the platform.
  const int up = first_in(x, Modality::kAerial), down = last_in(x, Modality::kAerial);
  EXPECT_NEAR(x.s[up].position.z(), 0.2, 1e-6);
  EXPECT_LT(x.s[up].position.x(), 2.0);
  EXPECT_GT(x.s[down + 1].position.x(), 2.8);
  EXPECT_TRUE(stays_safe(x, *w, kMargin));
  EXPECT_TRUE(respects_limits(x, w->params()));
  expect_ends_at(x, w->rest_on({40, 10, 11}), 0.0, Modality::kTerrestrial);
}

TEST(MotionStairTest, GoingDownTakesOffBeforeThePlatformEdge) {
  // Supp. 2, Fig. 4 (T -> T down): the vehicle takes off before the edge instead of rolling off.
  const auto w = stair_world();
  const auto plan = w->planner().plan(w->rolling({40, 10, 11}, 3.0), w->ground_goal({8, 10, 1}));
  ASSERT_TRUE(plan.ok()) << to_string(plan.status);
  const Sampled x = sample_all(*plan.trajectory, Modality::kTerrestrial);
  ASSERT_TRUE(x.any(Modality::kAerial));
  const int up = first_in(x, Modality::kAerial);
  const Eigen::Vector3d takeoff = x.s[up].position;
  EXPECT_NEAR(takeoff.z(), 1.2,
              1e-4);  // still on the platform (first aerial sample: a 10 ms climb)
  const std::int32_t cell = stand_cell(*w, takeoff);
  ASSERT_GE(cell, 0);
  EXPECT_GE(w->ground().edge_distance(cell), kMargin);
  EXPECT_GE(takeoff.x(), 2.8 + kMargin);  // the platform's edge is at x = 2.8 m
  EXPECT_TRUE(stays_safe(x, *w, kMargin));
  EXPECT_TRUE(respects_limits(x, w->params()));
  expect_ends_at(x, w->rest_on({8, 10, 1}), 0.0, Modality::kTerrestrial);
}

TEST(MotionStairTest, LargerEdgeMarginTakesOffFartherFromTheEdge) {
  const auto w = stair_world();
  MotionPlannerOptions o;
  o.edge_margin_m = 0.45;
  const auto plan = w->planner(o).plan(w->rolling({40, 10, 11}, 3.0), w->ground_goal({8, 10, 1}));
  ASSERT_TRUE(plan.ok()) << to_string(plan.status);
  const Sampled x = sample_all(*plan.trajectory, Modality::kTerrestrial);
  const int up = first_in(x, Modality::kAerial);
  ASSERT_GE(up, 0);
  EXPECT_GE(x.s[up].position.x(), 2.8 + 0.45);
  EXPECT_TRUE(stays_safe(x, *w, 0.45));
}

TEST(MotionStairTest, RollingOnATreadTakesOffFromWhereItIs) {
  // The treads are too small to be ground: a vehicle that ended up on one (a landing, a
  // shrunk segment) cannot roll anywhere, so its plan starts with a take-off on the spot.
  const auto w = stair_world();
  const MotionStart start = w->rolling({22, 10, 5}, 0.5);
  ASSERT_FALSE(w->ground().is_ground(w->index({22, 10, 5})));
  const auto plan = w->planner().plan(start, w->ground_goal({40, 10, 11}));
  ASSERT_TRUE(plan.ok()) << to_string(plan.status);
  const Sampled x = sample_all(*plan.trajectory, Modality::kTerrestrial);
  EXPECT_EQ(x.s.front().modality, Modality::kAerial);  // a take-off first
  EXPECT_TRUE(x.hold.front());
  EXPECT_EQ(x.switches(), 1);  // then only the landing on the platform
  EXPECT_TRUE(stays_safe(x, *w, kMargin));
  EXPECT_TRUE(respects_limits(x, w->params()));
  expect_ends_at(x, w->rest_on({40, 10, 11}), 0.0, Modality::kTerrestrial);
}

void expect_aerial_only_after_takeoff(const MotionWorld& w, const MotionStart& start,
                                      const MotionGoal& goal) {
  const auto plan = w.planner().plan(start, goal);
  ASSERT_TRUE(plan.ok()) << to_string(plan.status);
  const Sampled x = sample_all(*plan.trajectory, start.modality);
  const int up = first_in(x, Modality::kAerial);
  ASSERT_GE(up, 0);
  for (int i = 0; i < up; ++i) {  // before the take-off: not a move, not a turn
    EXPECT_EQ((x.s[i].position - start.position).norm(), 0.0) << "t=" << x.t[i];
    EXPECT_NEAR(angle_diff(x.s[i].yaw, start.yaw), 0.0, 1e-12) << "t=" << x.t[i];
  }
  for (std::size_t i = up; i < x.size(); ++i)
    EXPECT_EQ(x.s[i].modality, Modality::kAerial) << "t=" << x.t[i];
  // One take-off from the ground (the very first sample may already be it), none from the air.
  EXPECT_EQ(x.switches() + (x.s.front().modality != start.modality),
            start.modality == Modality::kTerrestrial);
  EXPECT_TRUE(stays_safe(x, w, kMargin));
  EXPECT_TRUE(respects_limits(x, w.params()));
  // Ends at the viewpoint's body cell centre, facing the viewpoint's yaw.
  const Eigen::Vector3d body =
      goal.sensor_position - Eigen::Vector3d(0, 0, w.params().sensor_mount_z_m());
  expect_ends_at(x, w.grid().index_to_coord(*w.grid().coord_to_index(body)), goal.yaw,
                 Modality::kAerial);
}

TEST(MotionAerialTest, AerialTargetFromTheGroundTakesOffThenOnlyFlies) {
  const auto w = partition_world();
  const MotionGoal goal = w->air_goal({3.05, 1.55, 1.55}, 2.0);
  expect_aerial_only_after_takeoff(*w, w->rolling({10, 15, 1}, 0.3), goal);
  // Off a cell centre: still no creeping to the centre before the take-off.
  MotionStart off = w->rolling({10, 15, 1}, -2.5);
  off.position += Eigen::Vector3d(-0.03, 0.04, 0.0);
  expect_aerial_only_after_takeoff(*w, off, goal);
}

// A vehicle pushed into the inflation (tracking error in a corner: wall and floor) is in free
// space but on no flyable cell within the goal snap (0.3 m; the nearest is 0.3 m from both
// surfaces, 0.42 m away): the plan still starts, and leads out, instead of failing
// start_blocked every time, the way home included.
TEST(MotionAerialTest, AStartInsideTheInflationInACornerStillPlans) {
  const auto w = partition_world();  // the wall: x 2.0-2.1 m, up to 1.1 m; the floor below 0.1 m
  const auto start = w->flying({1.95, 1.5, 0.15}, 0.0);
  const auto plan = w->planner().plan(start, w->air_goal({0.8, 1.5, 1.0}, 0.0));
  ASSERT_TRUE(plan.ok()) << to_string(plan.status);
  const Sampled x = sample_all(*plan.trajectory, Modality::kAerial);
  EXPECT_TRUE(respects_limits(x, w->params()));
}

// A body cannot be inside a solid: a flying start whose cell the map holds occupied is a body
// touching a surface (tracking error under a slab: large_two_story E1200/T400, uav-only seed 3,
// hovered start_blocked until its energy was gone). It snaps as a start inside the inflation
// does, and the plan leads out.
TEST(MotionAerialTest, AStartInAnOccupiedCellBesideFreeSpaceStillPlans) {
  const auto w = partition_world();  // the wall: x 2.0-2.1 m, up to 1.1 m
  const auto start = w->flying({2.01, 1.5, 0.6}, 0.0);
  ASSERT_EQ(w->grid().state(*w->grid().coord_to_index(start.position)), algorithms::CellState::kOccupied);
  for (const double goal_x : {0.8, 3.3}) {  // on the body's side of the wall, and beyond it
    const auto plan = w->planner().plan(start, w->air_goal({goal_x, 1.5, 1.0}, 0.0));
    ASSERT_TRUE(plan.ok()) << to_string(plan.status);
    const Sampled x = sample_all(*plan.trajectory, Modality::kAerial);
    EXPECT_TRUE(respects_limits(x, w->params()));
    // It leaves on its own side (x < 2.0 m), never through the wall: until it is above the
    // wall's top (1.1 m), it stays on the body's side.
    for (const auto& p : x.s) {
      if (p.position.z() > 1.1) break;
      EXPECT_LE(p.position.x(), 2.01 + 1e-6) << goal_x;
    }
  }
}

// A plan from the air starts from the vehicle's state (MotionPlannerOptions::brake_first): moving
// at 0.9 m/s away from its goal, the vehicle first brakes to rest along its velocity (v^2 / 2a
// = 0.2 m on) and flies back from there; the trajectory's first setpoint has the vehicle's
// velocity, its acceleration is within the limits and every sample is flyable. Off, as the
// control, the plan starts at rest where the vehicle is: the 0.9 m/s are dropped, which the
// controller cannot follow. Moving toward the goal, the plan keeps the speed and does not brake.
TEST(MotionAerialTest, AFlightThatTurnsBackBrakesToRestFirst) {
  const auto w = partition_world();
  MotionStart start = w->flying({1.05, 1.55, 1.55});
  start.velocity = Eigen::Vector3d(0.9, 0.0, 0.0);
  const MotionGoal back = w->air_goal({0.45, 1.55, 1.55}, 0.0);
  MotionPlannerOptions on;
  on.brake_first = true;
  const auto plan = w->planner(on).plan(start, back);
  ASSERT_TRUE(plan.ok()) << to_string(plan.status);
  const Sampled x = sample_all(*plan.trajectory, Modality::kAerial);
  EXPECT_LE((x.s.front().velocity - start.velocity).norm(), 1e-9);
  EXPECT_TRUE(respects_limits(x, w->params()));
  EXPECT_TRUE(stays_safe(x, *w, kMargin));
  double farthest = 0.0;
  for (const auto& s : x.s) farthest = std::max(farthest, s.position.x());
  const double a = w->params().max_accel_aerial_mps2;
  EXPECT_NEAR(farthest, 1.05 + 0.9 * 0.9 / (2.0 * a), 1e-6);
  expect_ends_at(x, back.sensor_position - Eigen::Vector3d(0, 0, w->params().sensor_mount_z_m()),
                 0.0, Modality::kAerial, 0.06);

  MotionPlannerOptions off;
  off.brake_first = false;
  const auto dropped = w->planner(off).plan(start, back);
  ASSERT_TRUE(dropped.ok());
  EXPECT_GT((dropped.trajectory->sample(0.0).velocity - start.velocity).norm(), 0.5);

  // Toward the goal: the speed along the first leg is kept, the same plan either way.
  const MotionGoal ahead = w->air_goal({1.85, 1.55, 1.55}, 0.0);
  const auto on_way = w->planner(on).plan(start, ahead);
  const auto on_way_off = w->planner(off).plan(start, ahead);
  ASSERT_TRUE(on_way.ok() && on_way_off.ok());
  EXPECT_LE((on_way.trajectory->sample(0.0).velocity - start.velocity).norm(), 1e-9);
  EXPECT_EQ(on_way.trajectory->duration(), on_way_off.trajectory->duration());
}

TEST(MotionAerialTest, AerialTargetFromTheAirNeverTouchesDown) {
  const auto w = stair_world();
  const auto start = w->flying({0.85, 1.05, 1.05}, 1.0);
  const auto goal = w->air_goal({4.05, 0.95, 1.85}, -2.0);
  expect_aerial_only_after_takeoff(*w, start, goal);
  const auto plan = w->planner().plan(start, goal);
  ASSERT_TRUE(plan.ok());
  const Sampled x = sample_all(*plan.trajectory, Modality::kAerial);
  EXPECT_FALSE(x.any(Modality::kTerrestrial));
  // In the air the turn is spread over the flight: the yaw rate never needs more time than
  // the flight already takes, so the trajectory is no longer than flying without turning.
  const auto still = w->planner().plan(w->flying({0.85, 1.05, 1.05}, -2.0), goal);
  ASSERT_TRUE(still.ok());
  EXPECT_NEAR(plan.trajectory->duration(), still.trajectory->duration(), 1e-9);
}

TEST(MotionAerialTest, TerrestrialTargetFromTheAirLandsThenDrives) {
  const auto w = partition_world();
  const auto plan = w->planner().plan(w->flying({1.05, 1.55, 1.05}), w->ground_goal({30, 15, 1}));
  ASSERT_TRUE(plan.ok()) << to_string(plan.status);
  const Sampled x = sample_all(*plan.trajectory, Modality::kAerial);
  EXPECT_EQ(x.switches(), 1);  // one landing, on the goal's side of the wall
  const int down = last_in(x, Modality::kAerial);
  EXPECT_GT(x.s[down + 1].position.x(), 2.1 + 0.3);
  EXPECT_TRUE(stays_safe(x, *w, kMargin));
  EXPECT_TRUE(respects_limits(x, w->params()));
  expect_ends_at(x, w->rest_on({30, 15, 1}), 0.0, Modality::kTerrestrial);
}

// A vehicle that never flies (`ugv-only`) in the air all the same (a scene's preset flight
// ends there) comes down without climbing, lands once near where it is and rolls the rest;
// where only a flight over the wall would reach the goal, it finds no way.
TEST(MotionAerialTest, ATerrestrialOnlyVehicleInTheAirComesDownLandsAndRolls) {
  MotionPlannerOptions o;
  o.modalities = algorithms::ModalitySet::kTerrestrialOnly;
  const auto door = partition_world(Wall::kWithDoor);
  const Eigen::Vector3d start(1.05, 0.55, 1.05);  // over cell (10, 5), 1 m up
  const auto plan = door->planner(o).plan(door->flying(start), door->ground_goal({30, 5, 1}));
  ASSERT_TRUE(plan.ok()) << to_string(plan.status);
  const Sampled x = sample_all(*plan.trajectory, Modality::kAerial);
  EXPECT_EQ(x.switches(), 1);  // the landing, and no take-off after it
  const int down = last_in(x, Modality::kAerial);
  for (int i = 0; i <= down; ++i) EXPECT_LE(x.s[i].position.z(), start.z() + 1e-6) << "t=" << x.t[i];
  EXPECT_LT((x.s[down + 1].position - start).head<2>().norm(), 1.0);
  EXPECT_TRUE(stays_safe(x, *door, kMargin));
  expect_ends_at(x, door->rest_on({30, 5, 1}), 0.0, Modality::kTerrestrial);

  const auto wall = partition_world();
  EXPECT_FALSE(wall->planner(o).plan(wall->flying(start), wall->ground_goal({30, 5, 1})).ok());
}

// Below the take-off height (a landing cut short by a new decision) it may not climb back to
// where landings start: it lands from where it is.
TEST(MotionAerialTest, ATerrestrialOnlyVehicleBelowTheTakeOffHeightLandsFromWhereItIs) {
  MotionPlannerOptions o;
  o.modalities = algorithms::ModalitySet::kTerrestrialOnly;
  const auto door = partition_world(Wall::kWithDoor);
  const Eigen::Vector3d start(1.05, 0.55, 0.45);  // over cell (10, 5), under the take-off cell
  const auto plan = door->planner(o).plan(door->flying(start), door->ground_goal({30, 5, 1}));
  ASSERT_TRUE(plan.ok()) << to_string(plan.status);
  // Its first piece is the landing, straight down from the start's cell; nothing flies after.
  const auto* pw = dynamic_cast<const algorithms::PiecewiseTrajectory*>(plan.trajectory.get());
  ASSERT_NE(pw, nullptr);
  const auto& landing = pw->pieces().front();
  EXPECT_EQ(landing.modality, Modality::kTerrestrial);
  EXPECT_LT((landing.p0 - start).head<2>().norm(), 0.1);
  EXPECT_LT((landing.p1 - landing.p0).head<2>().norm(), 1e-9);
  EXPECT_LT(landing.p1.z(), landing.p0.z());
  for (const auto& piece : pw->pieces()) EXPECT_EQ(piece.modality, Modality::kTerrestrial);
  const Sampled x = sample_all(*plan.trajectory, Modality::kAerial);
  EXPECT_TRUE(stays_safe(x, *door, kMargin));
  expect_ends_at(x, door->rest_on({30, 5, 1}), 0.0, Modality::kTerrestrial);
}

TEST(MotionHoldTest, TransitionsHoldStillForTheControllersTakeOffAndLanding) {
  const auto w = partition_world();
  const MotionPlannerOptions o;
  const auto plan = w->planner(o).plan(w->rolling({10, 15, 1}), w->ground_goal({30, 15, 1}));
  ASSERT_TRUE(plan.ok());
  const auto* pw = dynamic_cast<const algorithms::PiecewiseTrajectory*>(plan.trajectory.get());
  ASSERT_NE(pw, nullptr);
  int takeoffs = 0, landings = 0;
  Modality before = Modality::kTerrestrial;
  for (const auto& piece : pw->pieces()) {
    if (piece.modality != before) {
      // Vertical, between rest on the ground and the take-off height above it.
      EXPECT_LT((piece.p1 - piece.p0).head<2>().norm(), 1e-9);
      const bool up = piece.modality == Modality::kAerial;
      (up ? takeoffs : landings)++;
      EXPECT_GE(piece.duration, up ? w->params().takeoff_time_s : w->params().landing_time_s);
      const double rise = up ? piece.p1.z() - piece.p0.z() : piece.p0.z() - piece.p1.z();
      EXPECT_NEAR(rise, o.takeoff_height_m + 0.05 - w->params().rest_height_m(), 1e-6);
      EXPECT_NEAR(angle_diff(piece.yaw1, piece.yaw0), 0.0, 1e-12);  // no turn meanwhile
    }
    before = piece.modality;
  }
  EXPECT_EQ(takeoffs, 1);
  EXPECT_EQ(landings, 1);
}

}  // namespace
}  // namespace tabv::test
