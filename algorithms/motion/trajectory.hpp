#pragma once
// A time-parameterised bimodal trajectory (Sec. VI back end): what the vehicle's controller
// tracks. Positions are the BODY CENTRE (vehicle::Command::position), not the sensor.

#include <Eigen/Core>
#include <vector>

#include "vehicle/model.hpp"

namespace tabv::algorithms {

/// One sample of a trajectory: the setpoint the controller tracks at a time.
struct TrajectorySample {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      ///< body centre, m
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      ///< m/s
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  ///< m/s^2
  double yaw = 0.0;                                        ///< rad
  double yaw_rate = 0.0;                                   ///< rad/s
  vehicle::Modality modality = vehicle::Modality::kTerrestrial;
  bool backward = false;  ///< rolling backward: the yaw faces away from the velocity
};

/// Pieces of one modality each; sample(t) is continuous in position across pieces.
class BimodalTrajectory {
 public:
  /// Total duration, s (0 for an empty trajectory).
  [[nodiscard]] virtual double duration() const = 0;
  /// The setpoint at time t in [0, duration()]; t is clamped; at and after the end the
  /// velocity is zero and the position the end point.
  [[nodiscard]] virtual TrajectorySample sample(double t) const = 0;
  virtual ~BimodalTrajectory() = default;
};

}  // namespace tabv::algorithms
