#pragma once
// What the body touched during the last physics step, as plain data (vehicle/body fills it
// from Bullet's contact manifolds), and how a contact is classified: a wheel on the ground,
// a wheel on an edge it may climb, or a collision with a wall or ceiling.

#include <Eigen/Core>
#include <vector>

#include "vehicle/model.hpp"

namespace tabv::vehicle {

/// One touching contact point between the body and the building.
struct ContactPoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< on the building surface, world, m
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   ///< unit, from the building into the body
  double depth_m = 0.0;         ///< penetration depth, >= 0 (0 when just touching)
  double normal_force_n = 0.0;  ///< the solver's normal impulse / step, N (>= 0)
  double height_m = 0.0;        ///< along body z from the body centre (negative: below it)
};

/// Contacts of one physics step.
struct ContactReport {
  std::vector<ContactPoint> points;

  [[nodiscard]] bool empty() const { return points.empty(); }
  /// Deepest penetration over all points, m (0 without contacts).
  [[nodiscard]] double max_depth_m() const {
    double d = 0.0;
    for (const auto& p : points) d = d > p.depth_m ? d : p.depth_m;
    return d;
  }
};

/// A contact's normal may carry the vehicle's weight (floor-like, up to 45 deg of slope).
inline constexpr double kGroundNormalMinZ = 0.7;
/// Below this normal z a contact is a collision (walls, ceilings, and edges higher than half
/// the wheel radius: the edge normal's z is (r - h) / r for an edge at height h < r).
inline constexpr double kCollisionNormalMaxZ = 0.5;

/// A contact on the wheels: below the body centre by more than a fifth of the wheel radius,
/// with an upward normal (a floor, or the edge of a low step the wheel rests against).
[[nodiscard]] inline bool is_wheel_contact(const ContactPoint& c, const VehicleParams& p) {
  return c.height_m < -0.2 * p.wheel_radius_m && c.normal.z() > 0.0;
}

/// A wheel contact that supports the vehicle: the vehicle rests on its wheels.
[[nodiscard]] inline bool is_ground_contact(const ContactPoint& c, const VehicleParams& p) {
  return is_wheel_contact(c, p) && c.normal.z() >= kGroundNormalMinZ;
}

/// A contact the meter counts as a collision (a wall, a ceiling, an edge too high to climb).
/// Not one at the very bottom of the wheels whose normal points down: nothing can press down
/// on the wheels' underside, and Bullet reports the floor under a wheel pressed into it (hard
/// braking into a reversal) with the normal of the floor slab's far face (measured on a flat
/// floor: n_z = -0.98 at height -wheel_radius).
[[nodiscard]] inline bool is_collision_contact(const ContactPoint& c, const VehicleParams& p) {
  const bool floor_seen_from_below =
      c.height_m < -0.8 * p.wheel_radius_m && c.normal.z() < -kGroundNormalMinZ;
  return c.normal.z() < kCollisionNormalMaxZ && !floor_seen_from_below;
}

/// Whether any contact of `report` is a ground contact.
[[nodiscard]] inline bool has_ground_contact(const ContactReport& report, const VehicleParams& p) {
  for (const auto& c : report.points)
    if (is_ground_contact(c, p)) return true;
  return false;
}

}  // namespace tabv::vehicle
