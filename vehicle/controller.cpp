#include "vehicle/controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "vehicle/wheel_drive.hpp"

namespace tabv::vehicle {

const char* to_string(Phase p) {
  switch (p) {
    case Phase::kRolling:
      return "rolling";
    case Phase::kTakingOff:
      return "taking_off";
    case Phase::kFlying:
      return "flying";
    case Phase::kLanding:
      return "landing";
    case Phase::kFalling:
      return "falling";
  }
  return "unknown";
}

void TransitionOptions::validate() const {
  const auto check = [](const char* name, double v) {
    if (!std::isfinite(v) || v <= 0.0)
      throw std::invalid_argument(std::string("TransitionOptions.") + name + " = " +
                                  std::to_string(v) + " must be finite and > 0");
  };
  check("spin_up_s", spin_up_s);
  check("spin_down_s", spin_down_s);
  check("takeoff_climb_m", takeoff_climb_m);
  check("takeoff_timeout_s", takeoff_timeout_s);
  check("land_speed_mps", land_speed_mps);
  check("land_slow_height_m", land_slow_height_m);
  check("land_slow_speed_mps", land_slow_speed_mps);
  check("settle_s", settle_s);
  check("settle_speed_mps", settle_speed_mps);
  check("fall_detect_s", fall_detect_s);
  check("fall_drop_m", fall_drop_m);
}

Controller::Controller(const VehicleParams& params, const ControllerOptions& options, Phase initial,
                       const RigidState& state)
    : params_(params),
      options_(options),
      ground_(params, options.ground),
      aerial_(params, options.aerial),
      phase_(initial) {
  options_.transitions.validate();
  if (initial != Phase::kRolling && initial != Phase::kFlying)
    throw std::invalid_argument(std::string("Controller: initial phase '") + to_string(initial) +
                                "' (expected rolling or flying)");
  enter(initial, state);
  if (initial == Phase::kFlying) rotor_level_ = 1.0;
}

PhaseEvents Controller::take_events() {
  const PhaseEvents e = events_;
  events_ = {};
  return e;
}

void Controller::enter(Phase p, const RigidState& state) {
  phase_ = p;
  phase_time_s_ = 0.0;
  switch (p) {
    case Phase::kRolling:
      ground_.reset(state);
      rotor_level_ = 0.0;
      no_contact_s_ = 0.0;
      break;
    case Phase::kFalling:
      rotor_level_ = 0.0;
      ground_contact_s_ = 0.0;
      break;
    case Phase::kTakingOff:
      anchor_ = state.position;
      anchor_yaw_ = state.yaw();
      aerial_.reset(state);
      touched_down_ = false;
      break;
    case Phase::kFlying:
      if (rotor_level_ <= 0.0) aerial_.reset(state);
      touched_down_ = false;
      break;
    case Phase::kLanding:
      anchor_ = state.position;
      anchor_yaw_ = aerial_.yaw_setpoint();
      descent_z_ = state.position.z();
      touched_down_ = false;
      ground_contact_s_ = 0.0;
      break;
  }
}

void Controller::ramp_rotors(bool on, double dt_s) {
  const TransitionOptions& t = options_.transitions;
  rotor_level_ = on ? std::min(1.0, rotor_level_ + dt_s / t.spin_up_s)
                    : std::max(0.0, rotor_level_ - dt_s / t.spin_down_s);
}

Command Controller::aerial_reference(const Command& command, const RigidState& state, double dt_s) {
  const TransitionOptions& t = options_.transitions;
  Command ref;
  ref.mode = Modality::kAerial;
  ref.track_position = true;
  switch (phase_) {
    case Phase::kTakingOff: {
      // Hold x, y and yaw; climb straight up once the rotors are at speed.
      const double climbing_s = std::max(0.0, phase_time_s_ - t.spin_up_s);
      const double climb = std::min(t.takeoff_climb_m, params_.climb_speed_mps * climbing_s);
      ref.position = anchor_ + Eigen::Vector3d(0, 0, climb);
      ref.velocity.z() = climb < t.takeoff_climb_m && climbing_s > 0.0 ? params_.climb_speed_mps : 0.0;
      ref.yaw = anchor_yaw_;
      return ref;
    }
    case Phase::kLanding: {
      if (touched_down_) {  // spinning down: keep level, press gently onto the wheels
        ref.position = state.position - Eigen::Vector3d(0, 0, 0.1);
        ref.yaw = anchor_yaw_;
        return ref;
      }
      const bool low =
          ground_distance_m_ && *ground_distance_m_ - params_.wheel_radius_m < t.land_slow_height_m;
      const double speed = low ? t.land_slow_speed_mps : t.land_speed_mps;
      descent_z_ = std::max(descent_z_ - speed * dt_s, state.position.z() - 0.3);
      if (command.track_position) {
        ref.position = command.position;
        ref.velocity.head<2>() = command.velocity.head<2>();
        ref.yaw = command.yaw;
        ref.yaw_rate = command.yaw_rate;
      } else {
        ref.position = anchor_;
        ref.yaw = anchor_yaw_;
      }
      ref.position.z() = descent_z_;
      ref.velocity.z() = -speed;
      return ref;
    }
    default:
      return command;
  }
}

Actuation Controller::actuate(const Command& command, const RigidState& state,
                              const ContactReport& contacts, const Eigen::Vector3d& gravity,
                              double dt_s) {
  // Command-driven transitions.
  const bool wants_air = command.mode == Modality::kAerial;
  switch (phase_) {
    case Phase::kRolling:
    case Phase::kFalling:
      if (wants_air) {
        ++events_.take_offs;
        enter(Phase::kTakingOff, state);
      }
      break;
    case Phase::kTakingOff:
    case Phase::kFlying:
      if (!wants_air) enter(Phase::kLanding, state);
      break;
    case Phase::kLanding:
      if (wants_air) enter(Phase::kFlying, state);
      break;
  }

  Actuation a;
  if (phase_ == Phase::kRolling) {
    const DriveSetpoint sp = ground_.update(command, state, dt_s);
    const WheelForces w = wheel_forces(contacts, state, sp, params_, options_.ground.wheels, dt_s);
    a.force = w.force;
    a.torque = Eigen::Vector3d(0, 0, w.yaw_torque_nm);
    a.upright_lock = true;
    return a;
  }
  if (phase_ == Phase::kFalling) return a;  // unpowered, wheels in the air

  a.upright_lock = false;
  ramp_rotors(!(phase_ == Phase::kLanding && touched_down_), dt_s);
  const double cap =
      rotor_level_ * options_.aerial.max_thrust_to_weight * params_.mass_kg * gravity.norm();
  const Command ref = aerial_reference(command, state, dt_s);
  const AerialWrench w = aerial_.update(ref, state, gravity, cap, dt_s);
  a.force = w.force;
  a.thrust_n = w.thrust_n;
  if (rotor_level_ > 0.0) a.torque = w.torque;
  return a;
}

bool Controller::wants_ground_probe(const ContactReport& contacts) const {
  return phase_ == Phase::kLanding ||
         (phase_ == Phase::kRolling && !has_ground_contact(contacts, params_));
}

void Controller::observe(const RigidState& state, const ContactReport& contacts,
                         std::optional<double> ground_distance_m, double dt_s) {
  const TransitionOptions& t = options_.transitions;
  phase_time_s_ += dt_s;
  ground_distance_m_ = ground_distance_m;
  if (has_ground_contact(contacts, params_)) {
    ground_contact_s_ += dt_s;
    no_contact_s_ = 0.0;
  } else {
    ground_contact_s_ = 0.0;
    no_contact_s_ += dt_s;
  }
  // Settled on the wheels: in ground contact for a while, no longer bouncing (the wheels
  // may still roll: after a fall the body keeps its forward speed).
  const bool settled =
      ground_contact_s_ >= t.settle_s && std::abs(state.linear_velocity.z()) < t.settle_speed_mps;
  const bool ground_below =
      ground_distance_m && *ground_distance_m <= params_.wheel_radius_m + t.fall_drop_m;
  const bool lost_ground = no_contact_s_ >= t.fall_detect_s && !ground_below;

  switch (phase_) {
    case Phase::kRolling:
      if (lost_ground) {
        ++events_.falls;
        enter(Phase::kFalling, state);
      }
      break;
    case Phase::kTakingOff:
      if (state.position.z() >= anchor_.z() + t.takeoff_climb_m - 0.05 ||
          phase_time_s_ >= t.takeoff_timeout_s)
        enter(Phase::kFlying, state);
      break;
    case Phase::kFlying:
      break;
    case Phase::kLanding:
      if (ground_contact_s_ > 0.0) touched_down_ = true;
      if (touched_down_ && rotor_level_ <= 0.0) {
        if (settled) {
          ++events_.landings;
          enter(Phase::kRolling, state);
        } else if (lost_ground) {  // touched an edge, spun down, slid off
          ++events_.falls;
          enter(Phase::kFalling, state);
        }
      }
      break;
    case Phase::kFalling:
      if (settled) enter(Phase::kRolling, state);
      break;
  }
}

}  // namespace tabv::vehicle
