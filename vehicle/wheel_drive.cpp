#include "vehicle/wheel_drive.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tabv::vehicle {
namespace {

/// `axis` projected onto the plane of `normal`, normalised; zero when nearly parallel.
Eigen::Vector3d tangent(const Eigen::Vector3d& axis, const Eigen::Vector3d& normal) {
  const Eigen::Vector3d t = axis - axis.dot(normal) * normal;
  const double n = t.norm();
  return n < 1e-3 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(t / n);
}

/// Distributes a force demand `demand` (N, along `axis`) over the wheel contacts in
/// proportion to their grip mu x N_i, each pushing along its own tangent of `axis`.
/// Returns the summed force and whether the demand was cut to the grip available.
Eigen::Vector3d distribute(const ContactReport& contacts, const std::vector<int>& wheels,
                           const Eigen::Vector3d& axis, double demand, double mu, bool* limited) {
  double capacity = 0.0;  // largest force along `axis` the contacts can give
  for (const int i : wheels) {
    const ContactPoint& c = contacts.points[static_cast<std::size_t>(i)];
    capacity += mu * c.normal_force_n * tangent(axis, c.normal).dot(axis);
  }
  if (capacity <= 1e-9) {
    if (limited != nullptr) *limited = std::abs(demand) > 0.0;
    return Eigen::Vector3d::Zero();
  }
  const double scale = std::clamp(demand / capacity, -1.0, 1.0);
  if (limited != nullptr) *limited = std::abs(demand) > capacity;
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (const int i : wheels) {
    const ContactPoint& c = contacts.points[static_cast<std::size_t>(i)];
    f += scale * mu * c.normal_force_n * tangent(axis, c.normal);
  }
  return f;
}

}  // namespace

WheelForces wheel_forces(const ContactReport& contacts, const RigidState& state,
                         const DriveSetpoint& setpoint, const VehicleParams& params,
                         const WheelDriveGains& gains, double dt_s) {
  WheelForces out;
  std::vector<int> wheels;
  double load_n = 0.0;
  for (std::size_t i = 0; i < contacts.points.size(); ++i) {
    if (!is_wheel_contact(contacts.points[i], params)) continue;
    wheels.push_back(static_cast<int>(i));
    load_n += contacts.points[i].normal_force_n;
  }
  if (wheels.empty()) return out;

  const double yaw = state.yaw();
  const Eigen::Vector3d forward(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Vector3d left(-std::sin(yaw), std::cos(yaw), 0.0);
  const double mu = params.wheel_friction;
  const double m = params.mass_kg;

  // Traction: a speed servo on the forward speed, limited by the grip.
  const double forward_speed = state.linear_velocity.dot(forward);
  const double drive_n =
      m * (setpoint.accel_mps2 + gains.speed_gain_per_s * (setpoint.speed_mps - forward_speed));
  out.force += distribute(contacts, wheels, forward, drive_n, mu, &out.traction_limited);

  // Side grip: cancel the lateral velocity within one step if the grip allows.
  const double lateral_speed = state.linear_velocity.dot(left);
  out.force += distribute(contacts, wheels, left, -m * lateral_speed / dt_s, mu, nullptr);

  // Yaw: differential wheel speeds; each wheel's push is at most half the grip, at
  // body_half_width_m from the centre, so the torque is at most mu x N x half width.
  const double izz = principal_inertia(params).z();
  const double torque =
      izz * (setpoint.yaw_accel_radps2 +
             gains.yaw_rate_gain_per_s * (setpoint.yaw_rate_radps - state.angular_velocity.z()));
  const double torque_limit = mu * load_n * params.body_half_width_m;
  out.yaw_torque_nm = std::clamp(torque, -torque_limit, torque_limit);
  return out;
}

}  // namespace tabv::vehicle
