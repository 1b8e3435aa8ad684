#pragma once
// Which range-sensor engine a run uses (CONTRACTS.md `--sensor`, `--sensor-engine`). Each
// sensor's default is the fastest engine that passes the cross-engine test
// (tests/vehicle/gl_depth_engine_test.cpp): the OSMesa engine for all of them (a depth render for
// the pinhole depth camera, cube faces of triangle ids and exact ray-triangle hits for the
// LiDARs); `--sensor-engine bullet` casts every ray in Bullet instead.

#include <memory>
#include <string>

#include "scenarios/mesh.hpp"
#include "scenarios/world.hpp"
#include "vehicle/model.hpp"
#include "vehicle/range_sensor.hpp"

namespace tabv::harness {

struct SensorChoice {
  vehicle::SensorModel model;
  std::string engine;  ///< "bullet" or "gl"
};

/// Throws scenarios::InputError("command line", "--sensor" / "--sensor-engine", ...) for an
/// unknown sensor or engine, or an engine that cannot draw the sensor's rays.
[[nodiscard]] SensorChoice choose_sensor(const std::string& sensor, const std::string& engine,
                                         double voxel_m);

[[nodiscard]] std::unique_ptr<vehicle::RangeSensorEngine> make_sensor_engine(
    const SensorChoice& choice, const scenarios::World& world, const scenarios::TriangleMesh& mesh);

}  // namespace tabv::harness
