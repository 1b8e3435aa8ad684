#include "vehicle/ground_control.hpp"

#include <algorithm>
#include <cmath>

namespace tabv::vehicle {
namespace {

/// Below this reference speed (m/s) the reference is at rest: turn to its yaw.
constexpr double kMovingSpeedMps = 0.02;

/// Moves `current` toward `target` by at most `max_step`.
double slew(double current, double target, double max_step) {
  return current + std::clamp(target - current, -max_step, max_step);
}

}  // namespace

GroundController::GroundController(const VehicleParams& params, GroundTrackingGains gains)
    : params_(params), gains_(gains) {
  params_.validate();
}

void GroundController::reset(const RigidState& state) {
  const double yaw = state.yaw();
  speed_sp_ = state.linear_velocity.x() * std::cos(yaw) + state.linear_velocity.y() * std::sin(yaw);
  yaw_rate_sp_ = state.angular_velocity.z();
}

DriveSetpoint GroundController::update(const Command& command, const RigidState& state,
                                       double dt_s) {
  const double yaw = state.yaw();
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);

  double speed = 0.0;
  double yaw_rate = 0.0;
  if (command.track_position) {
    // The reference unicycle: moving, it heads along its velocity and turns at the path's
    // curvature x speed, (v x a)_z / |v|^2, whatever yaw the command carries (a wheeled body
    // cannot look sideways while driving); at rest it turns to the commanded yaw.
    // Backward: the reference body faces opposite to its motion and its speed is negative.
    const Eigen::Vector2d v = command.velocity.head<2>();
    double ref_speed = v.norm();
    double ref_yaw = command.yaw;
    double ref_yaw_rate = command.yaw_rate;
    if (ref_speed > kMovingSpeedMps) {
      const double motion = std::atan2(v.y(), v.x());
      ref_yaw = command.backward ? wrap_angle(motion + 3.14159265358979323846) : motion;
      if (command.backward) ref_speed = -ref_speed;
      ref_yaw_rate =
          (v.x() * command.acceleration.y() - v.y() * command.acceleration.x()) / v.squaredNorm();
    }
    // Errors in the body frame (Kanayama): along-track e_x, cross-track e_y, heading e_psi.
    const Eigen::Vector2d d = (command.position - state.position).head<2>();
    const double e_x = c * d.x() + s * d.y();
    const double e_y = -s * d.x() + c * d.y();
    const double e_psi = wrap_angle(ref_yaw - yaw);
    speed = ref_speed * std::cos(e_psi) + gains_.along_track_per_s * e_x;
    // The heading term takes |v_r|: Kanayama's Lyapunov argument needs its gain positive, so the
    // law stays stable backward too (the cross-track term keeps the sign of v_r).
    yaw_rate = ref_yaw_rate + ref_speed * gains_.cross_track_per_m2 * e_y +
               std::abs(ref_speed) * gains_.heading_per_m * std::sin(e_psi) +
               gains_.heading_at_rest_per_s * std::sin(e_psi);
  } else {
    speed = command.velocity.x() * c + command.velocity.y() * s;
    yaw_rate = command.yaw_rate;
  }
  const double v_max = params_.max_speed_terrestrial_mps;
  const double w_max = params_.max_yaw_rate_terrestrial_radps;
  speed = std::clamp(speed, -v_max, v_max);
  yaw_rate = std::clamp(yaw_rate, -w_max, w_max);

  DriveSetpoint sp;
  const double previous_speed = speed_sp_;
  const double previous_rate = yaw_rate_sp_;
  speed_sp_ = slew(speed_sp_, speed, params_.max_accel_terrestrial_mps2 * dt_s);
  yaw_rate_sp_ = slew(yaw_rate_sp_, yaw_rate, params_.max_yaw_accel_radps2 * dt_s);
  sp.speed_mps = speed_sp_;
  sp.yaw_rate_radps = yaw_rate_sp_;
  sp.accel_mps2 = (speed_sp_ - previous_speed) / dt_s;
  sp.yaw_accel_radps2 = (yaw_rate_sp_ - previous_rate) / dt_s;
  return sp;
}

}  // namespace tabv::vehicle
