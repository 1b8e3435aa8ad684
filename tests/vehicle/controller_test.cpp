// Tests of vehicle/controller (with the body, through vehicle/tabv): nonholonomic ground
// tracking, speed and yaw-rate limits, walls that stop the vehicle at every commanded speed,
// steps that block rolling, a ledge it falls from, take-off and landing, aerial setpoints and
// yaw tracking. Answers are geometric (wall planes, step heights, setpoints), never timing.

#include "vehicle/controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "scenarios/world.hpp"
#include "vehicle/tabv.hpp"
#include "vehicle/vehicle_rooms.hpp"
#include "vehicle/wheel_drive.hpp"

namespace tabv::vehicle {
namespace {

using CommandAt = std::function<Command(double t)>;
using Observer = std::function<void(const Tabv&)>;

/// Steps `tabv` for `duration_s` with command(t), calling `observe` after every step.
void follow(
    Tabv& tabv, const CommandAt& command, double duration_s,
    const Observer& observe = [](const Tabv&) {}) {
  const double t0 = tabv.time_s();
  while (tabv.time_s() - t0 < duration_s - 1e-9) {
    tabv.step(command(tabv.time_s() - t0));
    observe(tabv);
  }
}

/// A terrestrial reference moving along +x from `start` at `speed`.
CommandAt straight_line(const Eigen::Vector3d& start, double speed) {
  return [start, speed](double t) {
    Command c;
    c.mode = Modality::kTerrestrial;
    c.position = start + Eigen::Vector3d(speed * t, 0, 0);
    c.velocity = Eigen::Vector3d(speed, 0, 0);
    return c;
  };
}

double speed_of(const Tabv& t) { return t.state().body.linear_velocity.norm(); }

TEST(ControllerTest, RejectsAnInitialPhaseOtherThanRollingOrFlying) {
  EXPECT_THROW(Controller({}, {}, Phase::kLanding, {}), std::invalid_argument);
  ControllerOptions o;
  o.transitions.settle_s = -1;
  EXPECT_THROW(Controller({}, o, Phase::kRolling, {}), std::invalid_argument);
}

TEST(ControllerTest, PhasesMapToTheRealModality) {
  EXPECT_EQ(modality_of(Phase::kRolling), Modality::kTerrestrial);
  for (Phase p : {Phase::kTakingOff, Phase::kFlying, Phase::kLanding, Phase::kFalling})
    EXPECT_EQ(modality_of(p), Modality::kAerial) << to_string(p);
}

TEST(WheelDriveTest, PushesAlongTheFloorWithinTheGripAndCancelsSideSlip) {
  const VehicleParams p;
  ContactReport floor;
  ContactPoint c;
  c.normal = Eigen::Vector3d::UnitZ();
  c.normal_force_n = p.mass_kg * 9.81;
  c.height_m = -p.wheel_radius_m;
  floor.points.push_back(c);
  RigidState s;  // heading +x, sliding sideways at 0.02 m/s
  s.linear_velocity = {0.0, 0.02, 0.0};
  const WheelDriveGains g;
  const double dt = 1.0 / 240;
  DriveSetpoint sp;
  sp.speed_mps = 0.05;
  WheelForces f = wheel_forces(floor, s, sp, p, g, dt);
  EXPECT_NEAR(f.force.x(), p.mass_kg * g.speed_gain_per_s * 0.05, 1e-9);
  EXPECT_NEAR(f.force.y(), -p.mass_kg * 0.02 / dt, 1e-6);  // cancels the slip in one step
  EXPECT_NEAR(f.force.z(), 0.0, 1e-12);                    // tangential only
  EXPECT_FALSE(f.traction_limited);
  sp.speed_mps = 5.0;  // far beyond the grip: mu N
  f = wheel_forces(floor, s, sp, p, g, dt);
  EXPECT_NEAR(f.force.x(), p.wheel_friction * c.normal_force_n, 1e-9);
  EXPECT_TRUE(f.traction_limited);
  s.linear_velocity.y() = 0.5;  // a slide the grip cannot stop in one step: at most mu N
  f = wheel_forces(floor, s, sp, p, g, dt);
  EXPECT_NEAR(f.force.y(), -p.wheel_friction * c.normal_force_n, 1e-9);
  EXPECT_EQ(wheel_forces({}, s, sp, p, g, dt).force, Eigen::Vector3d::Zero());  // in the air
}

TEST(GroundDriveTest, SensorSitsAQuarterMetreAboveTheGroundWhileRolling) {
  scenarios::World world(test::long_room());
  Tabv tabv(world, Tabv::on_ground({1, 0, 0}, 0.3));
  tabv.run_for(Command::hold(Modality::kTerrestrial, {1, 0, 0.1}, 0.3), 0.5);
  const Eigen::Isometry3d sensor = tabv.sensor_pose();
  EXPECT_NEAR(sensor.translation().z(), 0.25, 0.005);
  const Eigen::Vector3d forward = sensor.linear() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(std::atan2(forward.y(), forward.x()), 0.3, 1e-3);
}

TEST(GroundDriveTest, TracksAStraightLineAtTheSpeedLimitOnItsWheels) {
  scenarios::World world(test::long_room());
  Tabv tabv(world, Tabv::on_ground({0, 0, 0}, 0.0));
  double max_speed = 0.0, max_y = 0.0, max_dz = 0.0;
  follow(tabv, straight_line({0, 0, 0.1}, 0.5), 20.0, [&](const Tabv& t) {
    max_speed = std::max(max_speed, speed_of(t));
    max_y = std::max(max_y, std::abs(t.state().body.position.y()));
    max_dz = std::max(max_dz, std::abs(t.state().body.position.z() - 0.1));
    ASSERT_EQ(t.phase(), Phase::kRolling);
  });
  const Eigen::Vector3d p = tabv.state().body.position;
  // 0.5 s ramp at 1 m/s^2 costs 0.125 m of lag, which the tracker cannot win back at v_max.
  EXPECT_NEAR(p.x(), 10.0 - 0.125, 0.05);
  EXPECT_LT(max_speed, 0.5 * 1.01);
  EXPECT_LT(max_y, 0.01);
  EXPECT_LT(max_dz, 0.005);
  EXPECT_EQ(tabv.meter().falls, 0);
  EXPECT_EQ(tabv.meter().collisions, 0);
}

TEST(GroundDriveTest, SpeedAndYawRateAreClippedToTheTerrestrialLimits) {
  scenarios::World world(test::long_room());
  Tabv tabv(world, Tabv::on_ground({0, 0, 0}, 0.0));
  double max_speed = 0.0, max_rate = 0.0;
  follow(
      tabv,
      [](double) {
        return Command::move(Modality::kTerrestrial, {3, 0, 0}, 4.0);
      },
      6.0,
      [&](const Tabv& t) {
        max_speed = std::max(max_speed, speed_of(t));
        max_rate = std::max(max_rate, std::abs(t.state().body.angular_velocity.z()));
      });
  EXPECT_LT(max_speed, 0.5 * 1.01);
  EXPECT_GT(max_speed, 0.5 * 0.98);
  EXPECT_LT(max_rate, 1.0 * 1.02);
  EXPECT_GT(max_rate, 1.0 * 0.98);
}

TEST(GroundDriveTest, WheelsCancelSidewaysMotion) {
  scenarios::World world(test::long_room());
  Tabv tabv(world, Tabv::on_ground({0, 0, 0}, 0.0));
  const Command hold = Command::hold(Modality::kTerrestrial, {0, 0, 0.1}, 0.0);
  tabv.run_for(hold, 0.5);
  tabv.body().set_velocity({0, 0.4, 0}, Eigen::Vector3d::Zero());  // a sideways shove
  tabv.run_for(hold, 0.05);
  EXPECT_LT(std::abs(tabv.state().body.linear_velocity.y()), 1e-3);
  EXPECT_LT(std::abs(tabv.state().body.position.y()), 0.01);  // one step's worth at most
}

TEST(GroundDriveTest, TurnsInPlaceToTheCommandedYaw) {
  scenarios::World world(test::long_room());
  Tabv tabv(world, Tabv::on_ground({1, 0, 0}, 0.0));
  double max_rate = 0.0;
  follow(
      tabv,
      [](double) {
        return Command::hold(Modality::kTerrestrial, {1, 0, 0.1}, 2.0);
      },
      6.0,
      [&](const Tabv& t) {
        max_rate = std::max(max_rate, std::abs(t.state().body.angular_velocity.z()));
      });
  EXPECT_NEAR(tabv.state().body.yaw(), 2.0, 0.03);
  EXPECT_LT((tabv.state().body.position - Eigen::Vector3d(1, 0, 0.1)).norm(), 0.03);
  EXPECT_LT(max_rate, 1.02);
}

TEST(GroundDriveTest, TracksACircleNonholonomically) {
  scenarios::World world(test::long_room());
  const double r = 1.5, v = 0.4, w = v / r;
  const Eigen::Vector3d centre(5, 0, 0.1);
  Tabv tabv(world, Tabv::on_ground({5, -r, 0}, 0.0));
  const CommandAt circle = [&](double t) {
    const double a = -std::numbers::pi / 2 + w * t;
    Command c;
    c.position = centre + r * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
    c.velocity = v * Eigen::Vector3d(-std::sin(a), std::cos(a), 0);
    c.acceleration = -v * w * Eigen::Vector3d(std::cos(a), std::sin(a), 0);  // centripetal
    c.yaw = 0.0;  // ignored while moving: the heading follows the velocity
    return c;
  };
  double worst = 0.0;
  follow(tabv, circle, 30.0, [&](const Tabv& t) {
    if (t.time_s() < 8.0) return;  // the start-up lag has been absorbed
    const Eigen::Vector3d d = t.state().body.position - centre;
    worst = std::max(worst, std::abs(d.head<2>().norm() - r));
  });
  EXPECT_LT(worst, 0.05);
}

TEST(GroundDriveTest, DrivesBackwardWhenTheCommandFacesAwayFromItsMotion) {
  // The reference moves along -x while facing +x (yaw 0): the vehicle rolls backward on its
  // wheels without turning round.
  scenarios::World world(test::long_room());
  Tabv tabv(world, Tabv::on_ground({8, 0, 0}, 0.0));
  const double v = 0.4;
  double worst_yaw = 0.0, worst_y = 0.0;
  follow(
      tabv,
      [&](double t) {
        Command c;
        c.mode = Modality::kTerrestrial;
        c.position = Eigen::Vector3d(8 - v * t, 0, 0.1);
        c.velocity = Eigen::Vector3d(-v, 0, 0);
        c.yaw = 0.0;
        c.backward = true;
        return c;
      },
      10.0,
      [&](const Tabv& t) {
        worst_yaw = std::max(worst_yaw, std::abs(t.state().body.yaw()));
        worst_y = std::max(worst_y, std::abs(t.state().body.position.y()));
      });
  EXPECT_NEAR(tabv.state().body.position.x(), 8 - v * 10, 0.02);  // below v_max: no lag left
  EXPECT_LT(worst_yaw, 0.02);
  EXPECT_LT(worst_y, 0.01);
  EXPECT_EQ(tabv.meter().collisions, 0);
}

class GroundWallTest : public ::testing::TestWithParam<double> {};

TEST_P(GroundWallTest, StopsAtTheWallWithoutCrossingIt) {
  scenarios::TriangleMesh mesh = test::long_room();
  test::add_solid_box(mesh, {6.0, -3, 0}, {6.1, 3, 3});
  scenarios::World world(mesh);
  const VehicleParams p;
  Tabv tabv(world, Tabv::on_ground({3, 0, 0}, 0.0));
  double max_x = -1e9;
  follow(tabv, straight_line({3, 0, 0.1}, GetParam()), 4.0 / GetParam() + 4.0,
         [&](const Tabv& t) { max_x = std::max(max_x, t.state().body.position.x()); });
  // The cage's front is one wheel radius ahead of the centre.
  EXPECT_LT(max_x + p.wheel_radius_m, 6.0 + 0.01);
  EXPECT_GT(max_x + p.wheel_radius_m, 6.0 - 0.02);  // it did reach the wall
  EXPECT_EQ(tabv.phase(), Phase::kRolling);
  EXPECT_EQ(tabv.meter().collisions, 1);
  test::expect_energy_invariant(tabv.meter(), p, tabv.time_s());
}

INSTANTIATE_TEST_SUITE_P(UpToTerrestrialMax, GroundWallTest, ::testing::Values(0.1, 0.25, 0.5));

class AerialWallTest : public ::testing::TestWithParam<double> {};

TEST_P(AerialWallTest, StopsAtTheWallWithoutCrossingIt) {
  scenarios::TriangleMesh mesh = test::long_room();
  test::add_solid_box(mesh, {6.0, -3, 0}, {6.1, 3, 3});
  scenarios::World world(mesh);
  const VehicleParams p;
  const double v = GetParam();
  Tabv tabv(world, Tabv::in_air({3, 0, 1.5}, 0.0));
  double max_x = -1e9;
  follow(
      tabv,
      [v](double t) {
        Command c = Command::hold(Modality::kAerial, {3 + v * t, 0, 1.5}, 0.0);
        c.velocity = {v, 0, 0};
        return c;
      },
      3.0 / v + 4.0, [&](const Tabv& t) { max_x = std::max(max_x, t.state().body.position.x()); });
  // Level, the cage's front is a wheel radius ahead; allow a few degrees of pitch.
  EXPECT_LT(max_x + p.wheel_radius_m, 6.0 + 0.02);
  EXPECT_GT(max_x + p.wheel_radius_m, 6.0 - 0.05);
  EXPECT_EQ(tabv.phase(), Phase::kFlying);
  EXPECT_EQ(tabv.meter().collisions, 1);
  test::expect_energy_invariant(tabv.meter(), p, tabv.time_s());
}

INSTANTIATE_TEST_SUITE_P(UpToAerialMax, AerialWallTest, ::testing::Values(0.25, 0.5, 1.0));

TEST(AerialTest, SpeedIsClippedToTheAerialLimit) {
  scenarios::World world(test::long_room());
  Tabv tabv(world, Tabv::in_air({0, 0, 1.5}, 0.0));
  double max_speed = 0.0;
  follow(
      tabv,
      [](double) {
        return Command::move(Modality::kAerial, {3, 0, 0});
      },
      8.0, [&](const Tabv& t) { max_speed = std::max(max_speed, speed_of(t)); });
  EXPECT_LT(max_speed, 1.0 * 1.02);
  EXPECT_GT(max_speed, 1.0 * 0.98);
  EXPECT_NEAR(tabv.state().body.position.z(), 1.5, 0.05);
}

TEST(AerialTest, ReachesAndHoldsASetpointWithinTenCentimetres) {
  scenarios::World world(test::long_room());
  Tabv tabv(world, Tabv::in_air({1, 0, 1}, 0.0));
  const Eigen::Vector3d goal(4, 1.5, 2);
  const Command hold = Command::hold(Modality::kAerial, goal, 0.0);
  tabv.run_for(hold, 10.0);
  double worst = 0.0;
  follow(
      tabv, [&](double) { return hold; }, 5.0,
      [&](const Tabv& t) { worst = std::max(worst, (t.state().body.position - goal).norm()); });
  EXPECT_LT(worst, 0.1);
  EXPECT_EQ(tabv.phase(), Phase::kFlying);
}

TEST(AerialTest, TracksYawAtNoMoreThanTheYawRateLimit) {
  scenarios::World world(test::long_room());
  Tabv tabv(world, Tabv::in_air({2, 0, 1.5}, 0.0));
  double max_rate = 0.0;
  follow(
      tabv,
      [](double) {
        return Command::hold(Modality::kAerial, {2, 0, 1.5}, 2.5);
      },
      5.0,
      [&](const Tabv& t) {
        max_rate = std::max(max_rate, std::abs(t.state().body.angular_velocity.z()));
      });
  EXPECT_NEAR(tabv.state().body.yaw(), 2.5, 0.03);
  EXPECT_LT(max_rate, 1.0 * 1.05);
  EXPECT_LT((tabv.state().body.position - Eigen::Vector3d(2, 0, 1.5)).norm(), 0.05);
}

class StepTest : public ::testing::TestWithParam<double> {};

TEST_P(StepTest, AStepHigherThanHalfTheWheelRadiusBlocksRolling) {
  const double h = GetParam();
  scenarios::TriangleMesh mesh = test::long_room();
  test::add_solid_box(mesh, {4, -3, 0}, {6, 3, h});
  scenarios::World world(mesh);
  const VehicleParams p;
  Tabv tabv(world, Tabv::on_ground({2, 0, 0}, 0.0));
  double max_x = -1e9;
  follow(tabv, straight_line({2, 0, 0.1}, 0.5), 12.0,
         [&](const Tabv& t) { max_x = std::max(max_x, t.state().body.position.x()); });
  // The wheel meets the step's face at centre height (h >= r) or its edge at the horizontal
  // distance sqrt(r^2 - (r - h)^2) ahead of the centre.
  const double r = p.wheel_radius_m;
  const double reach = h >= r ? r : std::sqrt(r * r - (r - h) * (r - h));
  EXPECT_LT(max_x, 4.0 - reach + 0.01);
  EXPECT_NEAR(tabv.state().body.position.z(), p.wheel_radius_m, 0.01);
  EXPECT_EQ(tabv.phase(), Phase::kRolling);
  EXPECT_EQ(tabv.meter().falls, 0);
}

// 1.0 m: the office's partition wall; 0.17 m: a stair riser; 0.06 m: just above r / 2.
INSTANTIATE_TEST_SUITE_P(Heights, StepTest, ::testing::Values(1.0, 0.3, 0.17, 0.06));

TEST(StepClimbTest, ALowThresholdIsClimbed) {
  scenarios::TriangleMesh mesh = test::long_room();
  test::add_solid_box(mesh, {4, -3, 0}, {6, 3, 0.02});
  scenarios::World world(mesh);
  Tabv tabv(world, Tabv::on_ground({2, 0, 0}, 0.0));
  follow(tabv, straight_line({2, 0, 0.1}, 0.5), 6.0);
  const Eigen::Vector3d p = tabv.state().body.position;
  EXPECT_GT(p.x(), 4.5);
  EXPECT_NEAR(p.z(), 0.12, 0.01);
  EXPECT_EQ(tabv.phase(), Phase::kRolling);
}

TEST(LedgeTest, RollingOffALedgeFallsAndIsRecorded) {
  scenarios::TriangleMesh mesh = test::long_room();
  test::add_solid_box(mesh, {-2, -3, 0}, {4, 3, 1.0});  // a 1 m platform ending at x = 4
  scenarios::World world(mesh);
  Tabv tabv(world, Tabv::on_ground({2, 0, 1.0}, 0.0));
  bool fell = false;
  follow(tabv, straight_line({2, 0, 1.1}, 0.5), 8.0,
         [&](const Tabv& t) { fell = fell || t.phase() == Phase::kFalling; });
  EXPECT_TRUE(fell);
  EXPECT_EQ(tabv.meter().falls, 1);
  EXPECT_EQ(tabv.meter().mode_switches(), 0);
  EXPECT_GT(tabv.meter().air_time_s, 0.3);   // airborne while falling
  EXPECT_EQ(tabv.phase(), Phase::kRolling);  // back on its wheels below
  EXPECT_NEAR(tabv.state().body.position.z(), 0.1, 0.01);
  EXPECT_GT(tabv.state().body.position.x(), 4.0);
  EXPECT_TRUE(tabv.meter().ok());
  test::expect_energy_invariant(tabv.meter(), tabv.params(), tabv.time_s());
}

TEST(LedgeTest, AFallFromASecondStoreyLandsOnTheFloorBelowWithoutTunnelling) {
  scenarios::TriangleMesh mesh = test::box_room({-2, -3, 0}, {18, 3, 7});
  test::add_solid_box(mesh, {-2, -3, 4.0}, {4, 3, 4.2});  // a slab 4.2 m up, ending at x = 4
  scenarios::World world(mesh);
  Tabv tabv(world, Tabv::on_ground({2, 0, 4.2}, 0.0));
  double min_z = 1e9;
  follow(tabv, straight_line({2, 0, 4.3}, 0.5), 8.0,
         [&](const Tabv& t) { min_z = std::min(min_z, t.state().body.position.z()); });
  EXPECT_EQ(tabv.meter().falls, 1);
  EXPECT_GT(min_z, 0.1 - 0.03);  // 9 m/s at impact: CCD keeps it above the floor
  EXPECT_NEAR(tabv.state().body.position.z(), 0.1, 0.01);
  EXPECT_EQ(tabv.phase(), Phase::kRolling);
  EXPECT_TRUE(tabv.meter().ok()) << tabv.meter().status_message;
}

TEST(TransitionTest, TakeOffThenLandCountsTwoSwitchesAndMetersTheTransitionsAsAir) {
  scenarios::World world(test::long_room());
  Tabv tabv(world, Tabv::on_ground({2, 0, 0}, 0.0));
  tabv.run_for(Command::hold(Modality::kTerrestrial, {2, 0, 0.1}, 0.0), 1.0);
  ASSERT_EQ(tabv.meter().air_time_s, 0.0);

  const double t_request = tabv.time_s();
  double climbed_at = -1.0;
  follow(
      tabv,
      [](double) {
        return Command::hold(Modality::kAerial, {2, 0, 1.2}, 0.0);
      },
      6.0,
      [&](const Tabv& t) {
        if (climbed_at < 0 && t.state().body.position.z() > 0.15) climbed_at = t.time_s();
      });
  EXPECT_GT(climbed_at - t_request, 0.3);  // rotors spin up first: take-off takes time
  EXPECT_NEAR(tabv.state().body.position.z(), 1.2, 0.1);
  EXPECT_EQ(tabv.phase(), Phase::kFlying);

  const double t_land = tabv.time_s();
  double rolling_at = -1.0;
  follow(
      tabv,
      [](double) {
        return Command::hold(Modality::kTerrestrial, {2, 0, 0.1}, 0.0);
      },
      8.0,
      [&](const Tabv& t) {
        if (rolling_at < 0 && t.phase() == Phase::kRolling) rolling_at = t.time_s();
      });
  ASSERT_GT(rolling_at, 0.0) << "never landed";
  EXPECT_GT(rolling_at - t_land, 1.0);  // landing takes time too
  const MeterReading& m = tabv.meter();
  EXPECT_EQ(m.take_offs, 1);
  EXPECT_EQ(m.landings, 1);
  EXPECT_EQ(m.mode_switches(), 2);
  // Airborne from the take-off request until the wheels had settled: all of it is air time.
  EXPECT_NEAR(m.air_time_s, rolling_at - t_request, 1.5 * tabv.step_s());
  EXPECT_NEAR(tabv.state().body.position.z(), 0.1, 0.01);
  EXPECT_LT((tabv.state().body.position.head<2>() - Eigen::Vector2d(2, 0)).norm(), 0.1);
  test::expect_energy_invariant(m, tabv.params(), tabv.time_s());
}

}  // namespace
}  // namespace tabv::vehicle
