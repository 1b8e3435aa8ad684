#include "scenarios/world.hpp"

#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>
#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace tabv::scenarios {
namespace {

/// Keeps the smallest hit fraction along one ray. Bullet's processTriangle only reports a
/// triangle whose crossing lies below m_hitFraction and then stores what reportHit returns,
/// so returning the fraction makes the ray shrink to the closest hit so far. Backfaces are
/// kept (flags = kF_None): a sensor must hit a wall from either side.
class ClosestHitCallback final : public btTriangleRaycastCallback {
 public:
  ClosestHitCallback(const btVector3& from, const btVector3& to)
      : btTriangleRaycastCallback(from, to, kF_None) {}

  btScalar reportHit(const btVector3& /*hitNormalLocal*/, btScalar hit_fraction, int /*partId*/,
                     int /*triangleIndex*/) override {
    hit_ = true;
    return hit_fraction;
  }

  [[nodiscard]] bool hit() const { return hit_; }

 private:
  bool hit_ = false;
};

std::string vertex_text(const Eigen::Vector3d& v) {
  return "(" + std::to_string(v.x()) + ", " + std::to_string(v.y()) + ", " + std::to_string(v.z()) +
         ")";
}

}  // namespace

World::World(const TriangleMesh& mesh, WorldOptions options) {
  if (mesh.triangles.empty()) throw std::invalid_argument("World: the mesh has no triangles");
  if (mesh.vertices.size() > static_cast<std::size_t>(std::numeric_limits<int>::max() / 3))
    throw std::invalid_argument("World: too many vertices (" +
                                std::to_string(mesh.vertices.size()) + ")");
  if (!std::isfinite(options.gravity_z_mps2))
    throw std::invalid_argument(
        "World: gravity_z_mps2 = " + std::to_string(options.gravity_z_mps2) + " is not finite");

  vertices_.reserve(mesh.vertices.size() * 3);
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d& v = mesh.vertices[i];
    if (!v.allFinite())
      throw std::invalid_argument("World: vertex " + std::to_string(i) + " " + vertex_text(v) +
                                  " is not finite");
    bounds_.extend(v);
    for (int k = 0; k < 3; ++k) vertices_.push_back(static_cast<float>(v[k]));
  }
  const int vertex_count = static_cast<int>(mesh.vertices.size());
  indices_.reserve(mesh.triangles.size() * 3);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int index = mesh.triangles[t][k];
      if (index < 0 || index >= vertex_count)
        throw std::invalid_argument("World: triangle " + std::to_string(t) + " has vertex index " +
                                    std::to_string(index) + " outside [0, " +
                                    std::to_string(vertex_count) + ")");
      indices_.push_back(index);
    }
  }

  // Tightly packed arrays: 3 ints per triangle, 3 floats per vertex (Bullet is single
  // precision here: btScalar == float).
  static_assert(sizeof(btScalar) == sizeof(float), "Debian's Bullet uses float btScalar");
  mesh_interface_ = std::make_unique<btTriangleIndexVertexArray>(
      static_cast<int>(triangle_count()), indices_.data(), static_cast<int>(3 * sizeof(int)),
      vertex_count, vertices_.data(), static_cast<int>(3 * sizeof(float)));
  shape_ = std::make_unique<btBvhTriangleMeshShape>(mesh_interface_.get(),
                                                    /*useQuantizedAabbCompression=*/true);

  btRigidBody::btRigidBodyConstructionInfo info(/*mass=*/0.0f, /*motionState=*/nullptr,
                                                shape_.get());
  static_body_ = std::make_unique<btRigidBody>(info);

  collision_config_ = std::make_unique<btDefaultCollisionConfiguration>();
  dispatcher_ = std::make_unique<btCollisionDispatcher>(collision_config_.get());
  broadphase_ = std::make_unique<btDbvtBroadphase>();
  solver_ = std::make_unique<btSequentialImpulseConstraintSolver>();
  dynamics_ = std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), broadphase_.get(),
                                                        solver_.get(), collision_config_.get());
  dynamics_->setGravity(btVector3(0, 0, static_cast<btScalar>(options.gravity_z_mps2)));
  dynamics_->addRigidBody(static_body_.get());
}

World::~World() {
  // The world must let go of the body before either is destroyed.
  dynamics_->removeRigidBody(static_body_.get());
}

std::optional<float> World::closest_hit_fraction(const Eigen::Vector3f& from,
                                                 const Eigen::Vector3f& to) const {
  if (from == to) return std::nullopt;  // Bullet would normalise a zero direction
  const btVector3 bt_from(from.x(), from.y(), from.z());
  const btVector3 bt_to(to.x(), to.y(), to.z());
  ClosestHitCallback callback(bt_from, bt_to);
  // performRaycast only reads the BVH and the vertex arrays (safe from several threads).
  shape_->performRaycast(&callback, bt_from, bt_to);
  if (!callback.hit()) return std::nullopt;
  return callback.m_hitFraction;
}

std::optional<double> World::cast(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const {
  const Eigen::Vector3f from_f = from.cast<float>();
  const Eigen::Vector3f to_f = to.cast<float>();
  const std::optional<float> fraction = closest_hit_fraction(from_f, to_f);
  if (!fraction) return std::nullopt;
  // Measure along the float segment Bullet actually cast.
  return (static_cast<double>(*fraction) * (to_f - from_f).cast<double>()).norm();
}

}  // namespace tabv::scenarios
