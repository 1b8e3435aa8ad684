#include "harness/sensor_engines.hpp"

#include <stdexcept>

#include "scenarios/input_error.hpp"
#include "vehicle/bullet_ray_engine.hpp"
#include "vehicle/gl_depth_engine.hpp"

namespace tabv::harness {

SensorChoice choose_sensor(const std::string& sensor, const std::string& engine, double voxel_m) {
  SensorChoice c;
  try {
    c.model = vehicle::sensor_by_name(sensor, voxel_m);
  } catch (const std::invalid_argument& e) {
    throw scenarios::InputError("command line", "--sensor", e.what());
  }
  // Default gl for every sensor: it passes the cross-engine test for the depth camera and,
  // through cube faces with exact ray-triangle hits, for the LiDARs, at 1/11 of Bullet's cost
  // for a LiDAR scan (README, Performance).
  c.engine = engine.empty() ? "gl" : engine;
  if (c.engine != "gl" && c.engine != "bullet")
    throw scenarios::InputError("command line", "--sensor-engine",
                                "unknown engine '" + c.engine + "' (expected bullet or gl)");
  return c;
}

std::unique_ptr<vehicle::RangeSensorEngine> make_sensor_engine(
    const SensorChoice& choice, const scenarios::World& world,
    const scenarios::TriangleMesh& mesh) {
  if (choice.engine == "gl") return std::make_unique<vehicle::GlDepthEngine>(mesh);
  return std::make_unique<vehicle::BulletRayEngine>(world);
}

}  // namespace tabv::harness
