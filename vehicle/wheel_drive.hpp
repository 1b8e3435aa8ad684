#pragma once
// The wheel model of the terrestrial modality (issue 5: "nonholonomic motion, no sideways slip
// beyond what friction allows"). Each wheel contact pushes only tangentially to its own
// contact surface, at most wheel_friction x its normal force:
//   - traction along the heading, from a speed servo on the forward speed;
//   - side grip that cancels the lateral velocity (the nonholonomic constraint);
//   - a yaw torque from differential wheel speeds.
// Traction and side grip are each limited to mu x N (no friction-circle coupling between
// them: a simplification; the demands of tracking at 0.5 m/s stay far below the grip).
// Tangential to a floor means horizontal; tangential to the edge of a low step means tilted
// upward, so the wheels climb an edge whose normal is steep enough (tan(tilt) <= mu: about
// 0.3 x wheel radius for mu = 1) and are stopped by anything higher (stairs, walls: their
// normals are horizontal and give no tangential push forward).
// Plain Eigen: no Bullet.

#include <Eigen/Core>

#include "vehicle/contact_report.hpp"
#include "vehicle/model.hpp"
#include "vehicle/rigid_state.hpp"

namespace tabv::vehicle {

/// What the ground controller asks of the wheels for one step.
struct DriveSetpoint {
  double speed_mps = 0.0;         ///< forward speed along the heading (signed)
  double accel_mps2 = 0.0;        ///< its rate of change (feedforward)
  double yaw_rate_radps = 0.0;    ///< about world z
  double yaw_accel_radps2 = 0.0;  ///< its rate of change (feedforward)
};

/// Servo gains of the wheel motors (chosen: stiff against a ramped setpoint, well inside the
/// stability limit of the 240 Hz step).
struct WheelDriveGains {
  double speed_gain_per_s = 10.0;     ///< forward force = m (accel + gain x speed error)
  double yaw_rate_gain_per_s = 20.0;  ///< yaw torque = I_zz (yaw accel + gain x rate error)
};

/// Force (world, N, at the centre of mass) and yaw torque (N m about world z) of the wheels.
struct WheelForces {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  double yaw_torque_nm = 0.0;
  bool traction_limited = false;  ///< the forward demand exceeded mu x N
};

/// The wheel forces for the step of `dt_s` seconds, given the last step's contacts.
/// Only wheel contacts (is_wheel_contact) push; with none the wheels spin freely (zero).
[[nodiscard]] WheelForces wheel_forces(const ContactReport& contacts, const RigidState& state,
                                       const DriveSetpoint& setpoint, const VehicleParams& params,
                                       const WheelDriveGains& gains, double dt_s);

}  // namespace tabv::vehicle
