#include "vehicle/aerial_control.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace tabv::vehicle {
namespace {

/// Scales `v` down to norm `max_norm` if longer.
Eigen::Vector3d clip_norm(const Eigen::Vector3d& v, double max_norm) {
  const double n = v.norm();
  return n > max_norm ? Eigen::Vector3d(v * (max_norm / n)) : v;
}

/// The vee map of a skew-symmetric matrix.
Eigen::Vector3d vee(const Eigen::Matrix3d& m) { return {m(2, 1), m(0, 2), m(1, 0)}; }

}  // namespace

void AerialGains::validate() const {
  const auto check = [](const char* name, double v) {
    if (!std::isfinite(v) || v <= 0.0)
      throw std::invalid_argument(std::string("AerialGains.") + name + " = " + std::to_string(v) +
                                  " must be finite and > 0");
  };
  check("position_per_s", position_per_s);
  check("velocity_per_s", velocity_per_s);
  if (!std::isfinite(velocity_lead_s) || velocity_lead_s < 0.0)
    throw std::invalid_argument("AerialGains.velocity_lead_s = " + std::to_string(velocity_lead_s) +
                                " must be finite and >= 0");
  check("attitude_natural_freq_radps", attitude_natural_freq_radps);
  check("attitude_damping", attitude_damping);
  check("yaw_per_s", yaw_per_s);
  check("max_tilt_deg", max_tilt_deg);
  check("max_thrust_to_weight", max_thrust_to_weight);
  if (max_tilt_deg >= 90.0)
    throw std::invalid_argument("AerialGains.max_tilt_deg = " + std::to_string(max_tilt_deg) +
                                " must be < 90");
}

AerialController::AerialController(const VehicleParams& params, AerialGains gains)
    : params_(params), gains_(gains), inertia_(principal_inertia(params)) {
  params_.validate();
  gains_.validate();
}

void AerialController::reset(const RigidState& state) {
  yaw_sp_ = state.yaw();
  yaw_rate_sp_ = 0.0;
  last_accel_.setZero();
}

double AerialController::advance_yaw(const Command& command, double dt_s) {
  const double w_max = params_.max_yaw_rate_aerial_radps;
  double rate = command.yaw_rate;
  if (command.track_position) rate += gains_.yaw_per_s * wrap_angle(command.yaw - yaw_sp_);
  rate = std::clamp(rate, -w_max, w_max);
  const double max_change = params_.max_yaw_accel_radps2 * dt_s;
  yaw_rate_sp_ += std::clamp(rate - yaw_rate_sp_, -max_change, max_change);
  yaw_sp_ = wrap_angle(yaw_sp_ + yaw_rate_sp_ * dt_s);
  return yaw_rate_sp_;
}

AerialWrench AerialController::update(const Command& command, const RigidState& state,
                                      const Eigen::Vector3d& gravity, double thrust_cap_n,
                                      double dt_s) {
  const double m = params_.mass_kg;

  // Position -> velocity -> acceleration, each clipped to the aerial limits (Sec. VII-A).
  Eigen::Vector3d v_des = command.velocity;
  if (command.track_position) v_des += gains_.position_per_s * (command.position - state.position);
  v_des = clip_norm(v_des, params_.max_speed_aerial_mps);
  const Eigen::Vector3d v_ahead = state.linear_velocity + gains_.velocity_lead_s * last_accel_;
  Eigen::Vector3d a_des = gains_.velocity_per_s * (v_des - v_ahead);
  if (command.track_position) a_des += command.acceleration;
  a_des = clip_norm(a_des, params_.max_accel_aerial_mps2);

  // Thrust vector, tilt-limited: keep its vertical part, shorten the horizontal one.
  Eigen::Vector3d f_des = m * (a_des - gravity);
  const double max_tilt = gains_.max_tilt_deg * std::numbers::pi / 180.0;
  const double vertical = std::max(f_des.z(), 0.1 * m * gravity.norm());
  f_des.z() = vertical;
  const double max_horizontal = vertical * std::tan(max_tilt);
  const double horizontal = f_des.head<2>().norm();
  if (horizontal > max_horizontal) f_des.head<2>() *= max_horizontal / horizontal;

  const Eigen::Matrix3d r = state.orientation.toRotationMatrix();
  const Eigen::Vector3d z_body = r.col(2);
  AerialWrench out;
  const double thrust_max =
      std::min(thrust_cap_n, gains_.max_thrust_to_weight * m * gravity.norm());
  out.thrust_n = std::clamp(f_des.dot(z_body), 0.0, std::max(0.0, thrust_max));
  out.force = out.thrust_n * z_body;
  // The acceleration this thrust gives in free flight; beyond the aerial limit the body must
  // be resting on something (spin-up on the ground), so clip the estimate there.
  last_accel_ = clip_norm(out.force / m + gravity, params_.max_accel_aerial_mps2);

  // Desired attitude from the thrust direction and the yaw setpoint.
  const double previous_yaw_rate = yaw_rate_sp_;
  const double yaw_rate = advance_yaw(command, dt_s);
  const double yaw_accel = (yaw_rate - previous_yaw_rate) / dt_s;
  const Eigen::Vector3d z_d = f_des.normalized();
  const Eigen::Vector3d x_c(std::cos(yaw_sp_), std::sin(yaw_sp_), 0.0);
  Eigen::Vector3d y_d = z_d.cross(x_c);
  y_d = y_d.norm() < 1e-6 ? Eigen::Vector3d(r.col(1)) : Eigen::Vector3d(y_d.normalized());
  Eigen::Matrix3d r_d;
  r_d.col(0) = y_d.cross(z_d);
  r_d.col(1) = y_d;
  r_d.col(2) = z_d;

  // Geometric attitude PD in the body frame, plus the gyroscopic term.
  const Eigen::Vector3d e_r = 0.5 * vee(r_d.transpose() * r - r.transpose() * r_d);
  const Eigen::Vector3d w_body = r.transpose() * state.angular_velocity;
  const Eigen::Vector3d w_des_body = r.transpose() * Eigen::Vector3d(0.0, 0.0, yaw_rate);
  const Eigen::Vector3d e_w = w_body - w_des_body;
  const double wn = gains_.attitude_natural_freq_radps;
  const Eigen::Vector3d alpha = -wn * wn * e_r - 2.0 * gains_.attitude_damping * wn * e_w +
                                r.transpose() * Eigen::Vector3d(0.0, 0.0, yaw_accel);
  const Eigen::Vector3d torque_body =
      inertia_.cwiseProduct(alpha) + w_body.cross(inertia_.cwiseProduct(w_body));
  out.torque = r * torque_body;
  return out;
}

}  // namespace tabv::vehicle
