// The home station is always a plannable terrestrial goal: after the known pad (episode start)
// and one scan from home, the motion planner plans from home to home in every built-in scene,
// and the ground under home is a ground segment. Without it a `budget_return` could never land.

#include <gtest/gtest.h>

#include "algorithms/exploration/exploration_stack.hpp"
#include "algorithms/motion/motion_planner.hpp"
#include "harness/sensor_engines.hpp"
#include "scenarios/scene_loader.hpp"
#include "scenarios/world.hpp"
#include "vehicle/tabv.hpp"

namespace tabv::harness {
namespace {

class HomePlan : public ::testing::TestWithParam<std::string> {};

TEST_P(HomePlan, HomeIsGroundAndPlannableAfterThePadAndOneScan) {
  const auto scene = scenarios::load_scene(GetParam(), 1);
  const vehicle::VehicleParams params;
  const SensorChoice sensor = choose_sensor(scene.default_sensor, "bullet", 0.1);
  scenarios::World world(scene.mesh);
  auto engine = make_sensor_engine(sensor, world, scene.mesh);
  vehicle::Tabv tabv(world, vehicle::Tabv::on_ground(scene.home, 0.0, params));
  const Eigen::Vector3d home_sensor = scene.home + Eigen::Vector3d(0, 0, params.sensor_height_ground_m);
  algorithms::ExplorationStack stack(scene.bounds(), sensor.model, home_sensor);
  (void)stack.assume_known_pad(scene.home, 1.0, 1.0);
  (void)stack.integrate(engine->scan(tabv.sensor_pose(), sensor.model));

  const auto under = stack.ground().ground_cell_below(home_sensor);
  ASSERT_TRUE(under.has_value()) << "no ground cell under home " << home_sensor.transpose();
  EXPECT_TRUE(stack.ground().is_ground(*under));

  algorithms::BimodalMotionPlanner motion(stack.map(), stack.ground(), stack.views(), params);
  const auto s = tabv.state();
  const algorithms::MotionStart start{s.body.position, s.body.linear_velocity, 0.0, s.modality};
  const auto plan = motion.plan(start, {home_sensor, 0.0, vehicle::Modality::kTerrestrial});
  EXPECT_EQ(algorithms::to_string(plan.status), std::string("ok"));
  EXPECT_LT(stack.ground().edge_distance(*under), 1e9);
  EXPECT_GE(stack.ground().edge_distance(*under), 0.15) << "home is within the edge margin";
}

INSTANTIATE_TEST_SUITE_P(BuiltinScenes, HomePlan, ::testing::ValuesIn(scenarios::builtin_scene_names()));

}  // namespace
}  // namespace tabv::harness
