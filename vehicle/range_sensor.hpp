#pragma once
// One interface for every range-sensor engine: Bullet ray casts (the reference, and the
// LiDAR's engine) and the OSMesa depth render (camera-like sensors). Engines are chosen per
// sensor by `run --sensor-engine bullet|gl` (CONTRACTS.md).

#include <string_view>

#include "vehicle/model.hpp"

namespace tabv::vehicle {

class RangeSensorEngine {
 public:
  virtual ~RangeSensorEngine() = default;

  /// "bullet" or "gl".
  [[nodiscard]] virtual std::string_view name() const = 0;

  /// Whether this engine can produce `model`'s ray layout.
  [[nodiscard]] virtual bool supports(const SensorModel& model) const = 0;

  /// Casts `model`'s rays (vehicle::ray_directions, in that order) from `sensor_pose`
  /// (sensor frame -> world) and returns world-frame endpoints; a ray without a hit within
  /// max range ends at max range with hit = 0. Throws std::invalid_argument if unsupported.
  [[nodiscard]] virtual Scan scan(const Eigen::Isometry3d& sensor_pose, const SensorModel& model) = 0;
};

}  // namespace tabv::vehicle
