#include "vehicle/inside_check.hpp"

#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>
#include <btBulletDynamicsCommon.h>

namespace tabv::vehicle {
namespace {

/// Closest hit along one ray, remembering whether it met the triangle's back face.
/// kF_KeepUnflippedNormal makes Bullet report the triangle's own normal
/// ((v1 - v0) x (v2 - v0), pointing to its free side) instead of one facing the ray.
class FacingCallback final : public btTriangleRaycastCallback {
 public:
  FacingCallback(const btVector3& from, const btVector3& to)
      : btTriangleRaycastCallback(from, to, kF_KeepUnflippedNormal), direction_(to - from) {}

  btScalar reportHit(const btVector3& normal, btScalar fraction, int, int) override {
    hit_ = true;
    back_ = normal.dot(direction_) > 0;
    return fraction;  // shrink the ray: later reports are closer
  }

  [[nodiscard]] bool back() const { return hit_ && back_; }

 private:
  btVector3 direction_;
  bool hit_ = false;
  bool back_ = false;
};

}  // namespace

int back_facing_axis_hits(btBvhTriangleMeshShape& mesh, const Eigen::Vector3d& point,
                          double max_distance_m) {
  const btVector3 from(static_cast<btScalar>(point.x()), static_cast<btScalar>(point.y()),
                       static_cast<btScalar>(point.z()));
  int back = 0;
  for (int axis = 0; axis < 3; ++axis) {
    for (const double sign : {-1.0, 1.0}) {
      btVector3 to = from;
      to[axis] += static_cast<btScalar>(sign * max_distance_m);
      FacingCallback callback(from, to);
      mesh.performRaycast(&callback, from, to);
      if (callback.back()) ++back;
    }
  }
  return back;
}

}  // namespace tabv::vehicle
