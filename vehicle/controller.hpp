#pragma once
// The TABV's controller (issue 5): the phase machine of the two modalities and their
// transitions, dispatching to the terrestrial tracker + wheel model (vehicle/ground_control,
// vehicle/wheel_drive) or the aerial cascade (vehicle/aerial_control).
//
// Phases and the real modality (what the meter integrates; paper-gaps: take-off and landing
// are metered as aerial):
//   kRolling    rotors off, resting on the wheels            terrestrial
//   kTakingOff  rotors spinning up, then a vertical climb     aerial
//   kFlying     tracking the command in the air               aerial
//   kLanding    descending until the wheels have settled      aerial
//   kFalling    unpowered: lost the ground while rolling      aerial (airborne, not on wheels)
// Transitions: kRolling -> kTakingOff when the command's mode is kAerial (a take-off);
// kTakingOff -> kFlying after the climb; kFlying/kTakingOff -> kLanding when the mode is
// kTerrestrial; kLanding -> kRolling once the rotors have spun down and the wheels kept ground
// contact for settle_s (a landing); kLanding -> kFlying when kAerial is asked again;
// kRolling -> kFalling when ground contact is lost with no ground just below (a fall: rolling
// off an edge); kFalling -> kRolling once the wheels settle again; kFalling -> kTakingOff when
// kAerial is asked (a take-off).

#include <Eigen/Core>
#include <cstdint>
#include <optional>

#include "vehicle/aerial_control.hpp"
#include "vehicle/command.hpp"
#include "vehicle/contact_report.hpp"
#include "vehicle/ground_control.hpp"
#include "vehicle/model.hpp"
#include "vehicle/rigid_state.hpp"

namespace tabv::vehicle {

enum class Phase : std::uint8_t { kRolling, kTakingOff, kFlying, kLanding, kFalling };

[[nodiscard]] const char* to_string(Phase p);  // "rolling", "taking_off", ...

/// The real modality of a phase: terrestrial only while rolling on the wheels.
[[nodiscard]] constexpr Modality modality_of(Phase p) {
  return p == Phase::kRolling ? Modality::kTerrestrial : Modality::kAerial;
}

/// Timings and speeds of the mode transitions (all chosen; the paper gives none).
struct TransitionOptions {
  double spin_up_s = 0.3;             ///< rotors from rest to full thrust available
  double spin_down_s = 0.3;           ///< full thrust to rest, after touchdown
  double takeoff_climb_m = 0.4;       ///< straight climb from the take-off point before tracking
  // The climb's speed is VehicleParams::climb_speed_mps (one source with the motion planner).
  double takeoff_timeout_s = 4.0;     ///< start tracking anyway if the climb is blocked
  double land_speed_mps = 0.4;        ///< descent speed
  double land_slow_height_m = 0.25;   ///< wheels this close to the ground: descend slower
  double land_slow_speed_mps = 0.15;  ///< the slower descent speed
  double settle_s = 0.2;              ///< ground contact held this long = resting on the wheels
  double settle_speed_mps = 0.1;      ///< and moving up or down slower than this
  double fall_detect_s = 0.05;        ///< ground contact lost this long while rolling ...
  double fall_drop_m = 0.05;          ///< ... with no ground within wheel radius + this below

  /// Throws std::invalid_argument naming the first field that is not finite and positive.
  void validate() const;
};

struct ControllerOptions {
  GroundTrackingGains ground;
  AerialGains aerial;
  TransitionOptions transitions;
};

/// What to apply to the body for the next step.
struct Actuation {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< world, N, at the centre of mass
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  ///< world, N m
  bool upright_lock = true;                          ///< Body::set_upright_lock
  double thrust_n = 0.0;                             ///< rotor thrust (0 with the rotors off)
};

/// Transition events since the last take_events().
struct PhaseEvents {
  int take_offs = 0;
  int landings = 0;
  int falls = 0;
};

class Controller {
 public:
  /// Starts in `initial` (kRolling, or kFlying with the rotors already at speed).
  /// Throws std::invalid_argument on bad params/options or another initial phase.
  Controller(const VehicleParams& params, const ControllerOptions& options, Phase initial,
             const RigidState& state);

  /// Before a physics step of `dt_s`: applies the command-driven transitions, then returns
  /// the actuation. `contacts` are the last step's; `gravity` the world's (m/s^2).
  [[nodiscard]] Actuation actuate(const Command& command, const RigidState& state,
                                  const ContactReport& contacts, const Eigen::Vector3d& gravity,
                                  double dt_s);

  /// After the step: the state-driven transitions (climb done, touchdown, settle, fall).
  /// `ground_distance_m`: body centre to the building straight below, when wants_ground_probe().
  void observe(const RigidState& state, const ContactReport& contacts,
               std::optional<double> ground_distance_m, double dt_s);

  /// Whether observe() needs the ground distance this step (the probe costs one ray).
  [[nodiscard]] bool wants_ground_probe(const ContactReport& contacts) const;

  [[nodiscard]] Phase phase() const { return phase_; }
  [[nodiscard]] Modality modality() const { return modality_of(phase_); }
  /// Fraction of full rotor speed, 0..1 (spin-up and spin-down ramps).
  [[nodiscard]] double rotor_level() const { return rotor_level_; }
  /// Returns and clears the events since the last call.
  [[nodiscard]] PhaseEvents take_events();

 private:
  void enter(Phase p, const RigidState& state);
  [[nodiscard]] Command aerial_reference(const Command& command, const RigidState& state,
                                         double dt_s);
  void ramp_rotors(bool on, double dt_s);

  VehicleParams params_;
  ControllerOptions options_;
  GroundController ground_;
  AerialController aerial_;
  Phase phase_;
  double phase_time_s_ = 0.0;
  double rotor_level_ = 0.0;
  double ground_contact_s_ = 0.0;                     // continuous ground contact
  double no_contact_s_ = 0.0;                         // continuous lack of ground contact
  bool touched_down_ = false;                         // landing: wheels have touched
  Eigen::Vector3d anchor_ = Eigen::Vector3d::Zero();  // take-off point / landing hold point
  double anchor_yaw_ = 0.0;
  double descent_z_ = 0.0;                   // landing: the descending height setpoint
  std::optional<double> ground_distance_m_;  // last probe
  PhaseEvents events_;
};

}  // namespace tabv::vehicle
