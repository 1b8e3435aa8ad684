#include "vehicle/body.hpp"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "vehicle/inside_check.hpp"

namespace tabv::vehicle {
namespace {

btVector3 to_bt(const Eigen::Vector3d& v) {
  return {static_cast<btScalar>(v.x()), static_cast<btScalar>(v.y()), static_cast<btScalar>(v.z())};
}
Eigen::Vector3d to_eigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

void require_positive(const char* name, double value) {
  if (!std::isfinite(value) || value <= 0.0)
    throw std::invalid_argument(std::string("BodyOptions.") + name + " = " + std::to_string(value) +
                                " must be finite and > 0");
}

btTransform to_bt(const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.linear());
  btTransform t;
  t.setOrigin(to_bt(Eigen::Vector3d(pose.translation())));
  t.setRotation(btQuaternion(static_cast<btScalar>(q.x()), static_cast<btScalar>(q.y()),
                             static_cast<btScalar>(q.z()), static_cast<btScalar>(q.w())));
  return t;
}

}  // namespace

void BodyOptions::validate() const {
  require_positive("physics_step_s", physics_step_s);
  require_positive("ccd_motion_threshold_m", ccd_motion_threshold_m);
  require_positive("contact_distance_m", contact_distance_m);
  if (!std::isfinite(ccd_swept_sphere_radius_m))
    throw std::invalid_argument("BodyOptions.ccd_swept_sphere_radius_m = " +
                                std::to_string(ccd_swept_sphere_radius_m) + " is not finite");
}

Body::Body(scenarios::World& world, const VehicleParams& params, const Eigen::Isometry3d& pose,
           BodyOptions options)
    : world_(world), params_(params), options_(options) {
  params_.validate();
  options_.validate();
  if (!pose.translation().allFinite())
    throw std::invalid_argument("Body: start position is not finite");
  const double ccd_radius = options_.ccd_swept_sphere_radius_m > 0.0
                                ? options_.ccd_swept_sphere_radius_m
                                : 0.8 * params_.wheel_radius_m;
  if (ccd_radius > params_.wheel_radius_m)
    throw std::invalid_argument(
        "BodyOptions.ccd_swept_sphere_radius_m = " + std::to_string(ccd_radius) +
        " exceeds the wheel radius " + std::to_string(params_.wheel_radius_m));

  // btCapsuleShape's axis is its local y: the axle. Its height is the distance between the
  // two hemisphere centres (the wheels).
  shape_ = std::make_unique<btCapsuleShape>(
      static_cast<btScalar>(params_.wheel_radius_m),
      static_cast<btScalar>(2.0 * (params_.body_half_width_m - params_.wheel_radius_m)));
  const Eigen::Vector3d inertia = principal_inertia(params_);
  btRigidBody::btRigidBodyConstructionInfo info(static_cast<btScalar>(params_.mass_kg), nullptr,
                                                shape_.get(), to_bt(inertia));
  info.m_startWorldTransform = to_bt(pose);
  // Zero Bullet friction and restitution: the wheel model supplies every tangential force.
  info.m_friction = 0;
  info.m_rollingFriction = 0;
  info.m_spinningFriction = 0;
  info.m_restitution = 0;
  info.m_linearDamping = 0;
  info.m_angularDamping = 0;
  body_ = std::make_unique<btRigidBody>(info);
  body_->setActivationState(DISABLE_DEACTIVATION);  // forces act at every step, never asleep
  body_->setCcdMotionThreshold(static_cast<btScalar>(options_.ccd_motion_threshold_m));
  body_->setCcdSweptSphereRadius(static_cast<btScalar>(ccd_radius));
  world_.dynamics().addRigidBody(body_.get());
}

Body::~Body() { world_.dynamics().removeRigidBody(body_.get()); }

void Body::apply_force(const Eigen::Vector3d& force_n) { body_->applyCentralForce(to_bt(force_n)); }

void Body::apply_torque(const Eigen::Vector3d& torque_nm) { body_->applyTorque(to_bt(torque_nm)); }

void Body::set_upright_lock(bool on) {
  if (on == upright_lock_) return;
  upright_lock_ = on;
  if (!on) {
    body_->setAngularFactor(btVector3(1, 1, 1));
    return;
  }
  // Level the body about its current yaw; keep only the yaw rate.
  const RigidState s = state();
  const double yaw = s.yaw();
  btTransform t = body_->getWorldTransform();
  t.setRotation(btQuaternion(btVector3(0, 0, 1), static_cast<btScalar>(yaw)));
  body_->setWorldTransform(t);
  body_->setInterpolationWorldTransform(t);
  body_->setAngularFactor(btVector3(0, 0, 1));
  body_->setAngularVelocity(btVector3(0, 0, body_->getAngularVelocity().z()));
  body_->updateInertiaTensor();
}

void Body::step() {
  const auto dt = static_cast<btScalar>(options_.physics_step_s);
  // maxSubSteps = 0: exactly one internal step of dt (no interpolation, no accumulator).
  world_.dynamics().stepSimulation(dt, 0, dt);
  collect_contacts();
}

void Body::collect_contacts() {
  contacts_.points.clear();
  btDispatcher* dispatcher = world_.dynamics().getDispatcher();
  const btTransform& t = body_->getWorldTransform();
  const btVector3 centre = t.getOrigin();
  const btVector3 up = t.getBasis().getColumn(2);
  const double dt = options_.physics_step_s;
  for (int i = 0; i < dispatcher->getNumManifolds(); ++i) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(i);
    const bool ours_is_a = manifold->getBody0() == body_.get();
    if (!ours_is_a && manifold->getBody1() != body_.get()) continue;
    for (int k = 0; k < manifold->getNumContacts(); ++k) {
      const btManifoldPoint& pt = manifold->getContactPoint(k);
      if (pt.getDistance() > options_.contact_distance_m) continue;
      // m_normalWorldOnB points from B towards A; we want it from the building into us.
      const btVector3 normal = ours_is_a ? pt.m_normalWorldOnB : -pt.m_normalWorldOnB;
      const btVector3& on_us = ours_is_a ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB();
      const btVector3& on_building =
          ours_is_a ? pt.getPositionWorldOnB() : pt.getPositionWorldOnA();
      ContactPoint c;
      c.position = to_eigen(on_building);
      c.normal = to_eigen(normal).normalized();
      c.depth_m = std::max(0.0, -static_cast<double>(pt.getDistance()));
      c.normal_force_n = std::max(0.0, static_cast<double>(pt.getAppliedImpulse()) / dt);
      c.height_m = static_cast<double>((on_us - centre).dot(up));
      contacts_.points.push_back(c);
    }
  }
}

RigidState Body::state() const {
  const btTransform& t = body_->getWorldTransform();
  const btQuaternion q = t.getRotation();
  RigidState s;
  s.position = to_eigen(t.getOrigin());
  s.orientation = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized();
  s.linear_velocity = to_eigen(body_->getLinearVelocity());
  s.angular_velocity = to_eigen(body_->getAngularVelocity());
  return s;
}

void Body::set_velocity(const Eigen::Vector3d& linear_mps, const Eigen::Vector3d& angular_radps) {
  body_->setLinearVelocity(to_bt(linear_mps));
  Eigen::Vector3d w = angular_radps;
  if (upright_lock_) w.head<2>().setZero();
  body_->setAngularVelocity(to_bt(w));
}

std::optional<double> Body::ground_distance(double max_m) const {
  const Eigen::Vector3d from = to_eigen(body_->getWorldTransform().getOrigin());
  return world_.cast(from, from - Eigen::Vector3d(0, 0, max_m));
}

bool Body::centre_inside_geometry() const {
  const Eigen::Vector3d centre = to_eigen(body_->getWorldTransform().getOrigin());
  const double reach = world_.bounds().diagonal().norm() + 1.0;
  return back_facing_axis_hits(world_.mesh_shape(), centre, reach) >= 5;
}

Eigen::Vector3d Body::gravity() const { return to_eigen(world_.dynamics().getGravity()); }

}  // namespace tabv::vehicle
