// Tests of vehicle/meter: energy = sum of P_M x dt in the real modality, counters, collision
// debouncing, sticky failures; and the meter inside the simulated vehicle: a 20 s ground
// drive meters 20, a 10 s hover 70, energy == P_T x ground + P_A x air always, and a body
// inside geometry or below the floor fails loudly.

#include "vehicle/meter.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "scenarios/world.hpp"
#include "vehicle/tabv.hpp"
#include "vehicle/vehicle_rooms.hpp"

namespace tabv::vehicle {
namespace {

ContactReport wall_contact() {
  ContactReport r;
  ContactPoint c;
  c.normal = Eigen::Vector3d(-1, 0, 0);  // a wall at +x, pushing back toward -x
  r.points.push_back(c);
  return r;
}

TEST(MeterTest, IntegratesPowerOfTheRealModality) {
  const VehicleParams p;
  Meter m(p);
  for (int i = 0; i < 240; ++i) m.record_step(Modality::kTerrestrial, 1.0 / 240);
  for (int i = 0; i < 480; ++i) m.record_step(Modality::kAerial, 1.0 / 240);
  EXPECT_NEAR(m.reading().ground_time_s, 1.0, 1e-12);
  EXPECT_NEAR(m.reading().air_time_s, 2.0, 1e-12);
  EXPECT_NEAR(m.reading().energy_used, 1.0 * 1 + 7.0 * 2, 1e-10);
  EXPECT_NEAR(m.reading().time_used_s(), 3.0, 1e-12);
  test::expect_energy_invariant(m.reading(), p, 3.0);
}

TEST(MeterTest, WattsGiveJoules) {
  VehicleParams p;
  p.power_terrestrial = 90.0;  // Sec. VII-B
  p.power_aerial = 648.0;
  Meter m(p);
  m.record_step(Modality::kTerrestrial, 10.0);
  m.record_step(Modality::kAerial, 10.0);
  EXPECT_DOUBLE_EQ(m.reading().energy_used, 900.0 + 6480.0);
}

TEST(MeterTest, ModeSwitchesAreTakeOffsPlusLandings) {
  Meter m({});
  m.record_take_off();
  m.record_landing();
  m.record_take_off();
  m.record_fall();
  EXPECT_EQ(m.reading().mode_switches(), 3);
  EXPECT_EQ(m.reading().falls, 1);
}

TEST(MeterTest, CountsOneCollisionPerImpactAndNoneForSlowContact) {
  Meter m({});
  const Eigen::Vector3d fast(0.4, 0, 0), slow(0.01, 0, 0);
  m.observe_contacts(wall_contact(), fast, 1.0);
  m.observe_contacts(wall_contact(), fast, 1.1);  // the same impact, still touching
  m.observe_contacts(wall_contact(), Eigen::Vector3d::Zero(), 1.5);  // pressing on
  EXPECT_EQ(m.reading().collisions, 1);
  m.observe_contacts(wall_contact(), fast, 3.0);  // after 1.5 s without contact: a new impact
  EXPECT_EQ(m.reading().collisions, 2);
  m.observe_contacts(wall_contact(), slow, 5.0);  // brushing the wall
  EXPECT_EQ(m.reading().collisions, 2);
  ContactReport floor;
  floor.points.emplace_back();  // normal +z: the ground, never a collision
  m.observe_contacts(floor, Eigen::Vector3d(0, 0, -3), 9.0);
  EXPECT_EQ(m.reading().collisions, 2);
}

TEST(MeterTest, AFloorContactUnderTheWheelsWithADownwardNormalIsNoCollision) {
  // Bullet's floor under a wheel pressed into it while braking hard (measured n_z = -0.98 at
  // the wheels' bottom) is not a wall; a ceiling (downward normal at the top) is.
  const VehicleParams p;
  Meter m(p);
  ContactReport floor;
  ContactPoint c;
  c.normal = Eigen::Vector3d(0.12, -0.16, -0.98).normalized();
  c.height_m = -p.wheel_radius_m;
  floor.points.push_back(c);
  m.observe_contacts(floor, Eigen::Vector3d(-0.5, 0, -0.1), 1.0);
  EXPECT_EQ(m.reading().collisions, 0);
  ContactReport ceiling = floor;
  ceiling.points[0].height_m = p.wheel_radius_m;
  m.observe_contacts(ceiling, Eigen::Vector3d(0, 0, 0.5), 3.0);
  EXPECT_EQ(m.reading().collisions, 1);
}

TEST(MeterTest, TheFirstFailureSticks) {
  Meter m({});
  EXPECT_TRUE(m.reading().ok());
  m.fail(VehicleStatus::kInsideGeometry, "first");
  m.fail(VehicleStatus::kFellThroughFloor, "second");
  EXPECT_EQ(m.reading().status, VehicleStatus::kInsideGeometry);
  EXPECT_EQ(m.reading().status_message, "first");
  EXPECT_STREQ(to_string(m.reading().status), "inside_geometry");
}

TEST(MeterTest, RejectsBadInput) {
  VehicleParams p;
  p.power_aerial = 0.0;
  EXPECT_THROW(Meter{p}, std::invalid_argument);
  MeterOptions o;
  o.collision_debounce_s = -1.0;
  EXPECT_THROW(Meter({}, o), std::invalid_argument);
  Meter m({});
  EXPECT_THROW(m.record_step(Modality::kAerial, -0.1), std::invalid_argument);
}

TEST(VehicleMeterTest, AStraightGroundDriveOfTwentySecondsMetersTwenty) {
  scenarios::World world(test::long_room());
  Tabv tabv(world, Tabv::on_ground({0, 0, 0}, 0.0));
  while (tabv.time_s() < 20.0 - 1e-9) {
    Command c;
    c.position = {0.5 * tabv.time_s(), 0, 0.1};
    c.velocity = {0.5, 0, 0};
    tabv.step(c);
  }
  const MeterReading& m = tabv.meter();
  EXPECT_NEAR(m.energy_used, 20.0, 0.2);
  EXPECT_NEAR(m.ground_time_s, 20.0, 1e-9);
  EXPECT_EQ(m.air_time_s, 0.0);
  EXPECT_GT(tabv.state().body.position.x(), 9.5);  // it really drove
  test::expect_energy_invariant(m, tabv.params(), tabv.time_s());
}

TEST(VehicleMeterTest, AHoverOfTenSecondsMetersSeventy) {
  scenarios::World world(test::long_room());
  Tabv tabv(world, Tabv::in_air({2, 0, 1.5}, 0.0));
  tabv.run_for(Command::hold(Modality::kAerial, {2, 0, 1.5}, 0.0), 10.0);
  const MeterReading& m = tabv.meter();
  EXPECT_NEAR(m.energy_used, 70.0, 0.7);
  EXPECT_NEAR(m.air_time_s, 10.0, 1e-9);
  EXPECT_EQ(m.ground_time_s, 0.0);
  EXPECT_LT((tabv.state().body.position - Eigen::Vector3d(2, 0, 1.5)).norm(), 0.02);
  test::expect_energy_invariant(m, tabv.params(), tabv.time_s());
}

TEST(VehicleMeterTest, EnergyMatchesGroundAndAirTimeThroughAMixedMission) {
  scenarios::TriangleMesh mesh = test::long_room();
  test::add_solid_box(mesh, {-2, -3, 0}, {4, 3, 1.0});  // a platform to fall from
  scenarios::World world(mesh);
  Tabv tabv(world, Tabv::on_ground({1, 0, 1.0}, 0.0));
  const auto drive = [](double x0, double z, double t) {
    Command c;
    c.position = {x0 + 0.5 * t, 0, z};
    c.velocity = {0.5, 0, 0};
    return c;
  };
  double t0 = tabv.time_s();
  while (tabv.time_s() - t0 < 8.0) tabv.step(drive(1, 1.1, tabv.time_s() - t0));  // off the edge
  tabv.run_for(Command::hold(Modality::kAerial, {6, 0, 1.5}, 0.0), 6.0);          // take off, fly
  tabv.run_for(Command::hold(Modality::kTerrestrial, {6, 0, 0.1}, 0.0), 6.0);     // land
  t0 = tabv.time_s();
  while (tabv.time_s() - t0 < 4.0) tabv.step(drive(6, 0.1, tabv.time_s() - t0));
  const MeterReading& m = tabv.meter();
  EXPECT_EQ(m.falls, 1);
  EXPECT_EQ(m.mode_switches(), 2);
  EXPECT_GT(m.ground_time_s, 5.0);
  EXPECT_GT(m.air_time_s, 6.0);
  test::expect_energy_invariant(m, tabv.params(), tabv.time_s());
  EXPECT_TRUE(m.ok()) << m.status_message;
}

TEST(VehicleMeterTest, ABodyInsideGeometryFailsLoudly) {
  scenarios::TriangleMesh mesh = test::long_room();
  test::add_solid_box(mesh, {4, -1, 0}, {6, 1, 1.5});
  scenarios::World world(mesh);
  Tabv tabv(world, Tabv::in_air({5, 0, 0.8}, 0.0));
  const VehicleStatus s = tabv.run_for(Command::hold(Modality::kAerial, {5, 0, 0.8}, 0.0), 0.5);
  EXPECT_EQ(s, VehicleStatus::kInsideGeometry);
  EXPECT_NE(tabv.meter().status_message.find("inside"), std::string::npos);
}

TEST(VehicleMeterTest, FallingThroughTheFloorFailsLoudly) {
  scenarios::World world(test::long_room());
  Tabv tabv(world, Tabv::on_ground({2, 0, -0.5}, 0.0));  // under the room: nothing below
  const VehicleStatus s =
      tabv.run_for(Command::hold(Modality::kTerrestrial, {2, 0, -0.4}, 0.0), 2.0);
  EXPECT_EQ(s, VehicleStatus::kFellThroughFloor);
  EXPECT_EQ(tabv.meter().falls, 1);
  EXPECT_NE(tabv.meter().status_message.find("fell through the floor"), std::string::npos);
}

TEST(VehicleMeterTest, AFreeVehicleStaysOk) {
  scenarios::World world(test::long_room());
  Tabv tabv(world, Tabv::on_ground({0, 0, 0}, 0.0));
  EXPECT_EQ(tabv.run_for(Command::hold(Modality::kTerrestrial, {0, 0, 0.1}, 0.0), 1.0),
            VehicleStatus::kOk);
  EXPECT_TRUE(tabv.meter().ok());
}

}  // namespace
}  // namespace tabv::vehicle
