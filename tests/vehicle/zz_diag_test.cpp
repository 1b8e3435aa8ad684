// TEMPORARY diagnostics (to be deleted)
#include <gtest/gtest.h>
#include <cstdio>
#include "scenarios/world.hpp"
#include "vehicle/tabv.hpp"
#include "vehicle/vehicle_rooms.hpp"
namespace tabv::vehicle {
TEST(ZzDiag, TakeOffLand) {
  scenarios::World world(test::long_room());
  Tabv tabv(world, Tabv::on_ground({2, 0, 0}, 0.0));
  Phase last = tabv.phase();
  for (int i = 0; i < 240 * 14; ++i) {
    const Command c = i < 240 * 6 ? Command::hold(Modality::kAerial, {2, 0, 1.2}, 0.0) : Command::hold(Modality::kTerrestrial, {2, 0, 0.1}, 0.0);
    tabv.step(c);
    const auto s = tabv.state();
    if (i % 48 == 0 || tabv.phase() != last) {
      const Eigen::Vector3d z = s.body.orientation * Eigen::Vector3d::UnitZ();
      std::printf("t %.3f p %.3f %.3f %.4f v %.3f %.3f %.3f tilt %.4f phase %s coll %d\n", s.time_s, s.body.position.x(), s.body.position.y(), s.body.position.z(), s.body.linear_velocity.x(), s.body.linear_velocity.y(), s.body.linear_velocity.z(), std::acos(std::min(1.0, z.z())), to_string(s.phase), tabv.meter().collisions);
    }
    last = tabv.phase();
  }
}
TEST(ZzDiag, Ledge) {
  scenarios::TriangleMesh mesh = test::long_room();
  test::add_solid_box(mesh, {-2, -3, 0}, {4, 3, 1.0});
  scenarios::World world(mesh);
  Tabv tabv(world, Tabv::on_ground({2, 0, 1.0}, 0.0));
  Phase last = tabv.phase();
  for (int i = 0; i < 240 * 8; ++i) {
    Command c; c.position = {2 + 0.5 * tabv.time_s(), 0, 1.1}; c.velocity = {0.5, 0, 0};
    tabv.step(c);
    const auto s = tabv.state();
    if ((s.body.position.x() > 3.8 && s.body.position.x() < 5.0 && i % 6 == 0) || tabv.phase() != last)
      std::printf("t %.3f p %.3f %.3f %.4f v %.3f %.3f %.3f phase %s coll %d contacts %zu\n", s.time_s, s.body.position.x(), s.body.position.y(), s.body.position.z(), s.body.linear_velocity.x(), s.body.linear_velocity.y(), s.body.linear_velocity.z(), to_string(s.phase), tabv.meter().collisions, tabv.contacts().points.size());
    last = tabv.phase();
  }
}
}
