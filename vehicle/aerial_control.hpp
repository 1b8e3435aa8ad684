#pragma once
// The aerial controller (issue 5, "Aerial modality"): a cascade of
//   position -> velocity (P, clipped to v_A,max) -> acceleration (P + feedforward, clipped to
//   the aerial acceleration limit) -> thrust vector -> attitude (geometric SO(3) PD, Lee et al.
//   2010) -> body torques,
// producing rotor thrust along body z and body torques. Yaw follows a setpoint slewed at
// omega_A,max (paper-gaps) so the body never turns faster than the yaw-rate limit.
// Plain Eigen: no Bullet.

#include <Eigen/Core>

#include "vehicle/command.hpp"
#include "vehicle/model.hpp"
#include "vehicle/rigid_state.hpp"

namespace tabv::vehicle {

/// Gains (chosen: each loop about 3-4x faster than the one around it).
struct AerialGains {
  double position_per_s = 1.5;  ///< velocity demand per metre of position error
  double velocity_per_s = 4.0;  ///< acceleration demand per m/s of velocity error
  /// The velocity loop compares v_des with the velocity predicted this far ahead from the
  /// thrust already applied (lead for the attitude loop's lag): keeps the speed within ~1%
  /// of v_A,max instead of overshooting it while accelerating.
  double velocity_lead_s = 0.1;
  double attitude_natural_freq_radps = 15.0;  ///< attitude loop, per axis
  double attitude_damping = 0.9;
  double yaw_per_s = 2.0;      ///< yaw-rate demand per rad of yaw error
  double max_tilt_deg = 35.0;  ///< cap on the thrust vector's tilt from vertical
  double max_thrust_to_weight = 2.0;

  /// Throws std::invalid_argument naming the first field that is not finite and positive.
  void validate() const;
};

/// Rotor output for one step: total thrust along body z and the torque, both also as world
/// vectors ready to apply at the centre of mass.
struct AerialWrench {
  double thrust_n = 0.0;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< thrust x body z, world, N
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  ///< world, N m
};

class AerialController {
 public:
  explicit AerialController(const VehicleParams& params, AerialGains gains = {});

  /// Restarts the yaw setpoint at the body's yaw and zero yaw rate (at take-off).
  void reset(const RigidState& state);

  /// The wrench for the next step of `dt_s`. `gravity` is the world's (m/s^2); the thrust is
  /// capped at `thrust_cap_n` (rotor spin-up and spin-down ramps) and at
  /// max_thrust_to_weight x m g.
  [[nodiscard]] AerialWrench update(const Command& command, const RigidState& state,
                                    const Eigen::Vector3d& gravity, double thrust_cap_n,
                                    double dt_s);

  [[nodiscard]] double yaw_setpoint() const { return yaw_sp_; }
  [[nodiscard]] double hover_thrust_n(const Eigen::Vector3d& gravity) const {
    return params_.mass_kg * gravity.norm();
  }

 private:
  /// Advances the yaw setpoint toward the command; returns its rate (rad/s).
  double advance_yaw(const Command& command, double dt_s);

  VehicleParams params_;
  AerialGains gains_;
  Eigen::Vector3d inertia_;
  double yaw_sp_ = 0.0;
  double yaw_rate_sp_ = 0.0;
  Eigen::Vector3d last_accel_ = Eigen::Vector3d::Zero();  // thrust / m + g of the last update
};

}  // namespace tabv::vehicle
