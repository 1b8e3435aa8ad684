#pragma once
// The terrestrial tracking controller: a unicycle trajectory tracker (Kanayama et al. 1990)
// turning the command into forward-speed and yaw-rate setpoints for the wheels, with the
// speed, yaw-rate and acceleration limits of VehicleParams (Sec. VII-A, paper-gaps).
// The reference unicycle heads along the command's velocity (against it when the command says
// backward; nonholonomic, Supp. 2); the command's yaw steers only a reference at rest
// (vehicle/command.hpp).

#include "vehicle/command.hpp"
#include "vehicle/model.hpp"
#include "vehicle/rigid_state.hpp"
#include "vehicle/wheel_drive.hpp"

namespace tabv::vehicle {

/// Gains of the tracker (chosen: at v_r = 0.5 m/s the cross-track error behaves as a
/// second-order system with about 1.2 rad/s natural frequency and 0.6 damping).
struct GroundTrackingGains {
  double along_track_per_s = 1.5;      ///< k_x: speed added per metre of along-track error
  double cross_track_per_m2 = 6.0;     ///< k_y: yaw rate per (m/s x m) of cross-track error
  double heading_per_m = 3.0;          ///< k_psi: yaw rate per (m/s x rad) of heading error
  double heading_at_rest_per_s = 2.0;  ///< yaw rate per rad of heading error at any speed
  WheelDriveGains wheels;
};

class GroundController {
 public:
  explicit GroundController(const VehicleParams& params, GroundTrackingGains gains = {});

  /// Setpoints for the next step of `dt_s`: the tracking law clipped to the speed and yaw-rate
  /// limits, then slewed at the acceleration limits from the previous setpoint.
  [[nodiscard]] DriveSetpoint update(const Command& command, const RigidState& state, double dt_s);

  /// Restarts the slew from the body's current motion (after landing or a fall).
  void reset(const RigidState& state);

  [[nodiscard]] const GroundTrackingGains& gains() const { return gains_; }

 private:
  VehicleParams params_;
  GroundTrackingGains gains_;
  double speed_sp_ = 0.0;
  double yaw_rate_sp_ = 0.0;
};

}  // namespace tabv::vehicle
