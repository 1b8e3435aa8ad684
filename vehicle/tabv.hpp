#pragma once
// The terrestrial-aerial bimodal vehicle (TABV) as the episode drives it (issue 5): the
// Bullet body in the scene's world, its controller and its meter, advanced one fixed physics
// step at a time. This is the one vehicle object harness/episode needs:
//
//   scenarios::World world(scene.mesh);
//   vehicle::Tabv tabv(world, vehicle::Tabv::on_ground(scene.home, yaw));
//   while (...) { tabv.step(command); ... tabv.sensor_pose() ... }  // command: the explorer's setpoint
//   tabv.meter()  // energy_used, ground/air time, mode switches, collisions, falls, status
//
// Commands: vehicle/command.hpp (the contract). The real modality is the controller's phase
// (vehicle/controller.hpp), metered at every step. Failures (inside geometry, fell through the
// floor) are a status in meter().status the episode must read; they are also logged once.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "scenarios/world.hpp"
#include "vehicle/body.hpp"
#include "vehicle/command.hpp"
#include "vehicle/controller.hpp"
#include "vehicle/meter.hpp"
#include "vehicle/model.hpp"
#include "vehicle/rigid_state.hpp"

namespace tabv::vehicle {

/// Everything configurable about the simulated vehicle; defaults per VehicleParams and each
/// component's options.
struct TabvOptions {
  VehicleParams params;
  BodyOptions body;
  ControllerOptions controller;
  MeterOptions meter;
  /// How often the inside-geometry check runs (s of sim time); it casts 6 rays.
  double inside_check_interval_s = 0.1;
  /// The body is lost when its centre is this far below the scene's bounding box (m).
  double fell_through_margin_m = 1.0;
};

/// Where and how the vehicle starts.
struct TabvStart {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< body centre, body -> world
  Modality modality = Modality::kTerrestrial;  ///< kAerial: hovering with the rotors at speed
};

/// The vehicle's state as the episode and trajectory.csv see it.
struct VehicleState {
  double time_s = 0.0;  ///< sim time since construction
  RigidState body;
  Phase phase = Phase::kRolling;
  Modality modality = Modality::kTerrestrial;  ///< the real modality (modality_of(phase))
};

class Tabv {
 public:
  /// Adds the body to `world` (which must outlive this). Throws std::invalid_argument on bad
  /// options (the bad value named) or a non-finite start pose.
  Tabv(scenarios::World& world, const TabvStart& start, const TabvOptions& options = {});

  /// A start resting on the wheels at `ground_point` (a point on the floor surface, e.g.
  /// Scene::home), heading `yaw` rad; the body centre goes wheel radius above it.
  [[nodiscard]] static TabvStart on_ground(const Eigen::Vector3d& ground_point, double yaw,
                                           const VehicleParams& params = {});
  /// A start hovering with the body centre at `position`, heading `yaw` rad.
  [[nodiscard]] static TabvStart in_air(const Eigen::Vector3d& position, double yaw);

  /// Advances one physics step (BodyOptions::physics_step_s) toward `command`.
  /// Returns the status after the step (sticky once failed; stepping still works).
  VehicleStatus step(const Command& command);
  /// Steps for `duration_s` (rounded to whole steps) with one command; returns the status.
  VehicleStatus run_for(const Command& command, double duration_s);

  [[nodiscard]] VehicleState state() const;
  /// Sensor frame -> world: the body pose with the sensor VehicleParams::sensor_mount_z_m()
  /// above the centre along body z (0.25 m above the ground while rolling, paper-gaps).
  [[nodiscard]] Eigen::Isometry3d sensor_pose() const;
  [[nodiscard]] const MeterReading& meter() const { return meter_.reading(); }
  [[nodiscard]] Phase phase() const { return controller_.phase(); }
  [[nodiscard]] Modality modality() const { return controller_.modality(); }
  [[nodiscard]] double time_s() const { return time_s_; }
  [[nodiscard]] double step_s() const { return body_.step_s(); }
  [[nodiscard]] const VehicleParams& params() const { return options_.params; }
  /// The last step's contacts (for diagnostics and tests).
  [[nodiscard]] const ContactReport& contacts() const { return body_.contacts(); }
  /// The rigid body, for tests and tools (e.g. setting a velocity).
  [[nodiscard]] Body& body() { return body_; }

 private:
  void check_failures();

  TabvOptions options_;
  Body body_;
  Controller controller_;
  Meter meter_;
  Eigen::Vector3d gravity_;
  double time_s_ = 0.0;
  long steps_ = 0;
  long inside_check_every_ = 1;
  int inside_strikes_ = 0;
};

}  // namespace tabv::vehicle
