#pragma once
// The TABV as a Bullet rigid body in the scene's dynamics world (issue 5, "The vehicle").
//
// Shape: a capsule whose axis is the wheel axle (body y): its rounded ends are the two wheels
// (radius VehicleParams::wheel_radius_m), its length the cage width (2 x body_half_width_m).
// Bullet's own friction is zero: every tangential force the ground exerts comes from the
// wheel model (vehicle/wheel_drive), so the body rolls freely forward and grips sideways only
// as much as the wheel model says. Gravity comes from the world; continuous collision
// detection (CCD) is on, so the body cannot tunnel through a wall at any speed it can reach.
//
// Bullet headers stay in body.cpp: users see Eigen only.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>

#include "scenarios/world.hpp"
#include "vehicle/contact_report.hpp"
#include "vehicle/model.hpp"
#include "vehicle/rigid_state.hpp"

class btCapsuleShape;
class btRigidBody;

namespace tabv::vehicle {

/// Options of the simulated body (not the robot's knowledge, hence not in VehicleParams).
struct BodyOptions {
  /// Fixed physics step, s (../shared/notes/dependencies.md: 1/240 s, ~17 us per step).
  double physics_step_s = 1.0 / 240.0;
  /// CCD engages when the body moves more than this in one step, m (0.02 m/step = 4.8 m/s,
  /// faster than any commanded speed: only falls reach it).
  double ccd_motion_threshold_m = 0.02;
  /// Radius of the sphere CCD sweeps, m; must not exceed the wheel radius (or the body would
  /// stop short of the floor): 0.8 x wheel radius when <= 0.
  double ccd_swept_sphere_radius_m = 0.0;
  /// Manifold points closer than this count as touching, m (Bullet keeps points up to its
  /// contact breaking threshold, 0.02 m, in the manifold).
  double contact_distance_m = 0.005;

  /// Throws std::invalid_argument naming a non-positive step or threshold.
  void validate() const;
};

/// Owns the rigid body and its shape; adds itself to `world.dynamics()` and removes itself
/// on destruction (`world` must outlive the Body). Not copyable or movable (Bullet keeps a
/// raw pointer to the body).
class Body {
 public:
  /// Places the body centre at `pose` (body -> world, metres). Throws std::invalid_argument
  /// on bad params/options (VehicleParams::validate, BodyOptions::validate).
  Body(scenarios::World& world, const VehicleParams& params, const Eigen::Isometry3d& pose,
       BodyOptions options = {});
  ~Body();
  Body(const Body&) = delete;
  Body& operator=(const Body&) = delete;
  Body(Body&&) = delete;
  Body& operator=(Body&&) = delete;

  /// Adds a force at the centre of mass (N, world frame) for the next step only.
  void apply_force(const Eigen::Vector3d& force_n);
  /// Adds a torque (N m, world frame) for the next step only (masked by the upright lock).
  void apply_torque(const Eigen::Vector3d& torque_nm);

  /// Upright lock: while on (rolling and unpowered falls) the body turns only about world z,
  /// as a two-wheeled cage does whose chassis keeps level; turning it on levels the body
  /// (keeps the yaw) and drops the roll/pitch rates. Off in powered flight (full 6 DoF).
  void set_upright_lock(bool on);
  [[nodiscard]] bool upright_lock() const { return upright_lock_; }

  /// One physics step of physics_step_s (btDiscreteDynamicsWorld::stepSimulation with
  /// one fixed substep); then gathers the contacts of that step (contacts()).
  void step();

  /// Contacts touching after the last step (empty before the first).
  [[nodiscard]] const ContactReport& contacts() const { return contacts_; }
  [[nodiscard]] RigidState state() const;
  /// Sets the velocities (m/s, rad/s, world); for resets and tests.
  void set_velocity(const Eigen::Vector3d& linear_mps, const Eigen::Vector3d& angular_radps);

  /// Distance from the body centre straight down (world -z) to the building, m, if within
  /// `max_m`.
  [[nodiscard]] std::optional<double> ground_distance(double max_m) const;
  /// Whether the body centre is inside solid geometry: at least 5 of 6 axis rays from it
  /// first hit a triangle's back face (vehicle/inside_check.hpp).
  [[nodiscard]] bool centre_inside_geometry() const;

  [[nodiscard]] double step_s() const { return options_.physics_step_s; }
  [[nodiscard]] const VehicleParams& params() const { return params_; }
  /// World gravity, m/s^2.
  [[nodiscard]] Eigen::Vector3d gravity() const;
  [[nodiscard]] const Eigen::AlignedBox3d& world_bounds() const { return world_.bounds(); }

 private:
  void collect_contacts();

  scenarios::World& world_;
  VehicleParams params_;
  BodyOptions options_;
  bool upright_lock_ = false;
  std::unique_ptr<btCapsuleShape> shape_;
  std::unique_ptr<btRigidBody> body_;
  ContactReport contacts_;
};

}  // namespace tabv::vehicle
