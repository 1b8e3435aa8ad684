#pragma once
// The body's kinematic state as plain Eigen data (no Bullet), shared by the controllers,
// the meter and the episode.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "vehicle/model.hpp"

namespace tabv::vehicle {

/// Pose and velocities of the body centre (= centre of mass), world frame, SI units.
struct RigidState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               ///< m
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< body -> world
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();        ///< m/s
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();       ///< rad/s, world frame

  /// Heading of the body x axis about world z, rad in (-pi, pi].
  [[nodiscard]] double yaw() const {
    const Eigen::Vector3d x = orientation * Eigen::Vector3d::UnitX();
    return std::atan2(x.y(), x.x());
  }
  [[nodiscard]] Eigen::Isometry3d pose() const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = orientation.toRotationMatrix();
    t.translation() = position;
    return t;
  }
};

/// Principal moments of inertia (kg m^2, body x, y, z) used by the simulated body and the
/// attitude controller alike. Not given by the paper: the quadrotor's mass is taken as a
/// solid disc of the cage's width (radius body_half_width) and height (2 x wheel radius),
/// about 0.017 / 0.017 / 0.021 kg m^2 for the defaults, typical of a 1.85 kg quadrotor.
[[nodiscard]] inline Eigen::Vector3d principal_inertia(const VehicleParams& p) {
  const double r = p.body_half_width_m;
  const double h = 2.0 * p.wheel_radius_m;
  const double lateral = p.mass_kg * (3.0 * r * r + h * h) / 12.0;
  return {lateral, lateral, 0.5 * p.mass_kg * r * r};
}

/// Wraps an angle to (-pi, pi].
[[nodiscard]] inline double wrap_angle(double a) {
  constexpr double kPi = std::numbers::pi;
  a = std::remainder(a, 2.0 * kPi);
  return a <= -kPi ? a + 2.0 * kPi : a;
}

}  // namespace tabv::vehicle
