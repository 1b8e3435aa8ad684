#pragma once
// The building as a static Bullet collision object: a triangle-mesh BVH inside a dynamics
// world (issue 2, "World and sensors"). The ray-cast sensors (vehicle/bullet_ray_engine)
// query the BVH shape directly; a later issue adds the vehicle's rigid body to dynamics().
//
// Bullet headers are not included here: users of dynamics() or mesh_shape() include
// <btBulletDynamicsCommon.h> themselves, everyone else only sees Eigen.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "scenarios/mesh.hpp"

class btBroadphaseInterface;
class btBvhTriangleMeshShape;
class btCollisionDispatcher;
class btDefaultCollisionConfiguration;
class btDiscreteDynamicsWorld;
class btRigidBody;
class btSequentialImpulseConstraintSolver;
class btTriangleIndexVertexArray;

namespace tabv::scenarios {

/// Options of the Bullet world.
struct WorldOptions {
  /// Gravity along world z in m/s^2 (z up; the vehicle's rigid body of a later issue falls
  /// under it while rolling).
  double gravity_z_mps2 = -9.81;
};

/// Owns the Bullet objects that make a scene mesh collidable and ray-castable.
///
/// The mesh is copied (vertices as float, indices as int) into arrays this object owns, so
/// the TriangleMesh may go away after construction. The static body sits at the identity
/// transform: shape coordinates are world coordinates (metres, z up).
///
/// Thread safety: closest_hit_fraction() and cast() go through
/// btBvhTriangleMeshShape::performRaycast, which only reads the BVH and may be called from
/// several threads at once. btCollisionWorld::rayTest must not be: Debian's Bullet is built
/// without BT_THREADSAFE (../shared/notes/dependencies.md, "Bullet ray casts").
/// Not copyable or movable: Bullet keeps raw pointers between these objects.
class World {
 public:
  /// Builds the BVH (quantized AABB compression) and adds the mesh as a static body.
  /// Throws std::invalid_argument for a mesh without triangles, a triangle index outside
  /// the vertex list, or a non-finite vertex (the bad value is named).
  explicit World(const TriangleMesh& mesh, WorldOptions options = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  World(World&&) = delete;
  World& operator=(World&&) = delete;

  /// The dynamics world holding the static building body (gravity from WorldOptions).
  [[nodiscard]] btDiscreteDynamicsWorld& dynamics() { return *dynamics_; }
  /// The building's triangle-mesh BVH shape.
  [[nodiscard]] btBvhTriangleMeshShape& mesh_shape() { return *shape_; }
  [[nodiscard]] const btBvhTriangleMeshShape& mesh_shape() const { return *shape_; }
  /// The static (mass 0) rigid body carrying mesh_shape().
  [[nodiscard]] btRigidBody& static_body() { return *static_body_; }

  /// Closest hit of the segment from -> to (world frame, metres) against the building mesh,
  /// as the fraction in [0, 1) of the segment where it first crosses a triangle, from either
  /// side (a sensor sees a wall's back face too). std::nullopt if it crosses nothing, or if
  /// from == to. A segment that starts exactly on a triangle's plane does not hit that
  /// triangle; one lying inside a triangle's plane does not hit it either. Thread-safe.
  [[nodiscard]] std::optional<float> closest_hit_fraction(const Eigen::Vector3f& from,
                                                          const Eigen::Vector3f& to) const;

  /// Single-ray convenience for tests and tools: the distance in metres from `from` to the
  /// closest hit on the segment from -> to, or std::nullopt. Thread-safe.
  [[nodiscard]] std::optional<double> cast(const Eigen::Vector3d& from,
                                           const Eigen::Vector3d& to) const;

  [[nodiscard]] std::size_t triangle_count() const { return indices_.size() / 3; }
  /// Axis-aligned bounds of the mesh vertices, metres.
  [[nodiscard]] const Eigen::AlignedBox3d& bounds() const { return bounds_; }

 private:
  // Declaration order is construction order; destruction runs in reverse, so the Bullet
  // world goes before the body, the body before the shape, the shape before the arrays.
  std::vector<float> vertices_;  // x, y, z per vertex
  std::vector<int> indices_;     // three per triangle
  Eigen::AlignedBox3d bounds_;
  std::unique_ptr<btTriangleIndexVertexArray> mesh_interface_;
  std::unique_ptr<btBvhTriangleMeshShape> shape_;
  std::unique_ptr<btRigidBody> static_body_;
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> dynamics_;
};

}  // namespace tabv::scenarios
