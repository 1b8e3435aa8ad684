// Tests of vehicle/body (the Bullet rigid body), vehicle/inside_check and VehicleParams,
// against analytic answers: free fall, resting height = wheel radius, the weight on the
// wheels, a thin wall that only CCD stops.

#include "vehicle/body.hpp"

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "scenarios/world.hpp"
#include "vehicle/inside_check.hpp"
#include "vehicle/vehicle_rooms.hpp"

namespace tabv::vehicle {
namespace {

Eigen::Isometry3d at(const Eigen::Vector3d& p) {
  return Eigen::Isometry3d(Eigen::Translation3d(p));
}

void run(Body& body, double seconds) {
  const long n = std::lround(seconds / body.step_s());
  for (long i = 0; i < n; ++i) body.step();
}

TEST(VehicleParamsTest, DefaultsAreThePapers) {
  const VehicleParams p;
  EXPECT_DOUBLE_EQ(p.mass_kg, 1.85);
  EXPECT_DOUBLE_EQ(p.max_speed_terrestrial_mps, 0.5);
  EXPECT_DOUBLE_EQ(p.max_speed_aerial_mps, 1.0);
  EXPECT_DOUBLE_EQ(p.power_terrestrial, 1.0);
  EXPECT_DOUBLE_EQ(p.power_aerial, 7.0);
  EXPECT_DOUBLE_EQ(p.sensor_height_ground_m, 0.25);
  EXPECT_DOUBLE_EQ(p.rest_height_m() + p.sensor_mount_z_m(), 0.25);
  EXPECT_NO_THROW(p.validate());
}

TEST(VehicleParamsTest, ValidateNamesTheBadField) {
  VehicleParams p;
  p.mass_kg = -1.0;
  try {
    p.validate();
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mass_kg"), std::string::npos) << e.what();
  }
  p = {};
  p.sensor_height_ground_m = 0.05;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

TEST(BodyTest, RejectsBadOptionsNamingTheField) {
  scenarios::World world(test::long_room());
  BodyOptions o;
  o.physics_step_s = 0.0;
  try {
    Body body(world, {}, at({0, 0, 1}), o);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("physics_step_s"), std::string::npos) << e.what();
  }
  o = {};
  o.ccd_swept_sphere_radius_m = 0.5;  // larger than the wheel
  EXPECT_THROW(Body(world, {}, at({0, 0, 1}), o), std::invalid_argument);
}

TEST(BodyTest, FallsFreelyUnderGravity) {
  scenarios::World world(test::long_room());
  Body body(world, {}, at({0, 0, 2.5}));
  run(body, 0.5);
  // Bullet integrates semi-implicitly: v_k = -g k dt, z_n = z_0 - g dt^2 n (n + 1) / 2.
  const double dt = body.step_s();
  const double n = std::round(0.5 / dt);
  EXPECT_NEAR(body.state().position.z(), 2.5 - 9.81 * dt * dt * n * (n + 1) / 2, 1e-3);
  EXPECT_NEAR(body.state().linear_velocity.z(), -9.81 * 0.5, 1e-3);
  EXPECT_TRUE(body.contacts().empty());
}

TEST(BodyTest, RestsOnItsWheelsAtWheelRadiusCarryingItsWeight) {
  scenarios::World world(test::long_room());
  const VehicleParams p;
  Body body(world, p, at({1, 0, p.wheel_radius_m + 0.02}));
  body.set_upright_lock(true);
  run(body, 1.0);
  EXPECT_NEAR(body.state().position.z(), p.wheel_radius_m, 0.005);
  EXPECT_LT(body.state().linear_velocity.norm(), 1e-3);
  ASSERT_FALSE(body.contacts().empty());
  double load = 0.0;
  for (const ContactPoint& c : body.contacts().points) {
    EXPECT_TRUE(is_ground_contact(c, p));
    EXPECT_NEAR(c.normal.z(), 1.0, 1e-3);
    EXPECT_NEAR(c.height_m, -p.wheel_radius_m, 0.005);
    load += c.normal_force_n;
  }
  EXPECT_NEAR(load, p.mass_kg * 9.81, 0.05 * p.mass_kg * 9.81);
  EXPECT_TRUE(has_ground_contact(body.contacts(), p));
}

TEST(BodyTest, UprightLockLevelsTheBodyAndKeepsOnlyTheYawRate) {
  scenarios::World world(test::long_room());
  const Eigen::Isometry3d tilted = Eigen::Translation3d(0, 0, 1) *
                                   Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX());
  Body body(world, {}, tilted);
  body.set_upright_lock(true);
  EXPECT_NEAR(body.state().yaw(), 0.7, 1e-6);
  EXPECT_NEAR((body.state().orientation * Eigen::Vector3d::UnitZ()).z(), 1.0, 1e-6);
  body.set_velocity(Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 1, 0.5));
  body.apply_torque(Eigen::Vector3d(5, 5, 0));
  body.step();
  const RigidState s = body.state();
  EXPECT_NEAR(s.angular_velocity.x(), 0.0, 1e-9);
  EXPECT_NEAR(s.angular_velocity.y(), 0.0, 1e-9);
  EXPECT_NEAR(s.angular_velocity.z(), 0.5, 1e-6);
  EXPECT_NEAR((s.orientation * Eigen::Vector3d::UnitZ()).z(), 1.0, 1e-6);
}

TEST(BodyTest, ReportsAWallContactWithAHorizontalNormal) {
  scenarios::World world(test::long_room());
  const VehicleParams p;
  Body body(world, p, at({17.0, 0, 1.5}));
  body.set_velocity(Eigen::Vector3d(1.0, 0, 0), Eigen::Vector3d::Zero());
  bool seen = false;
  for (int i = 0; i < 480 && !seen; ++i) {
    body.apply_force(Eigen::Vector3d(0, 0, p.mass_kg * 9.81));  // hover: cancel gravity
    body.step();
    for (const ContactPoint& c : body.contacts().points) {
      if (!is_collision_contact(c, p)) continue;
      seen = true;
      EXPECT_NEAR(c.normal.x(), -1.0, 1e-3);  // from the wall at x = 18 into the body
      EXPECT_NEAR(c.position.x(), 18.0, 0.01);
    }
  }
  EXPECT_TRUE(seen);
  // The capsule's axis is the axle (body y): its front is one wheel radius ahead.
  EXPECT_LE(body.state().position.x(), 18.0 - p.wheel_radius_m + 0.01);
}

TEST(BodyTest, CcdStopsABodyFasterThanItsSizePerStepAtAThinWall) {
  for (const bool ccd : {true, false}) {
    scenarios::TriangleMesh mesh = test::long_room();
    test::add_solid_box(mesh, {8.0, -3, 0}, {8.02, 3, 3});  // a 2 cm wall
    scenarios::World world(mesh);
    BodyOptions o;
    if (!ccd) o.ccd_motion_threshold_m = 1e3;  // never engages
    // 120 m/s = 0.5 m per step: from x = 7.7 (front at 7.8) the next step would put the
    // whole body (x - 0.1 = 8.1) beyond the wall.
    Body body(world, {}, at({5.2, 0, 1.5}), o);
    body.set_velocity(Eigen::Vector3d(120.0, 0, 0), Eigen::Vector3d::Zero());
    double max_x = -1e9;
    for (int i = 0; i < 30; ++i) {
      body.step();
      max_x = std::max(max_x, body.state().position.x());
    }
    if (ccd)
      EXPECT_LT(max_x, 8.0) << "tunnelled through the wall with CCD on";
    else
      EXPECT_GT(max_x, 8.02) << "the test is void: even without CCD it did not tunnel";
  }
}

TEST(BodyTest, MeasuresTheGroundDistanceStraightDown) {
  scenarios::World world(test::long_room());
  Body body(world, {}, at({2, 1, 1.25}));
  ASSERT_TRUE(body.ground_distance(2.0).has_value());
  EXPECT_NEAR(*body.ground_distance(2.0), 1.25, 1e-4);
  EXPECT_FALSE(body.ground_distance(1.0).has_value());
}

TEST(InsideCheckTest, CountsBackFacesFromInsideASolidAndNoneFromFreeSpace) {
  scenarios::TriangleMesh mesh = test::long_room();
  test::add_solid_box(mesh, {4, -1, 0.2}, {6, 1, 1});
  // Standing on the floor: its bottom face coincides with the floor's, and the ray down may
  // report either of the two (hence "5 or more of 6" in Body::centre_inside_geometry).
  test::add_solid_box(mesh, {8, -1, 0}, {9, 1, 1});
  scenarios::World world(mesh);
  EXPECT_EQ(back_facing_axis_hits(world.mesh_shape(), {5, 0, 0.5}, 50.0), 6);
  EXPECT_GE(back_facing_axis_hits(world.mesh_shape(), {8.5, 0, 0.5}, 50.0), 5);
  EXPECT_EQ(back_facing_axis_hits(world.mesh_shape(), {2, 0, 0.5}, 50.0), 0);
  EXPECT_EQ(back_facing_axis_hits(world.mesh_shape(), {5, 0, 2.0}, 50.0), 0);
  // Below the room: only the ray up meets the floor, from behind.
  EXPECT_EQ(back_facing_axis_hits(world.mesh_shape(), {2, 0, -1.0}, 50.0), 1);

  Body inside(world, {}, at({5, 0, 0.5}));
  EXPECT_TRUE(inside.centre_inside_geometry());
  Body outside(world, {}, at({2, 0, 0.5}));
  EXPECT_FALSE(outside.centre_inside_geometry());
}

}  // namespace
}  // namespace tabv::vehicle
