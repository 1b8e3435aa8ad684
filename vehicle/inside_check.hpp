#pragma once
// Is a point inside solid building geometry? Triangles face free space (scenarios/mesh.hpp:
// counter-clockwise seen from the free side), so a ray from a free point first meets a front
// face, and a ray from inside a solid first meets a back face.

#include <Eigen/Core>

class btBvhTriangleMeshShape;

namespace tabv::vehicle {

/// Casts the six axis-aligned rays of length `max_distance_m` from `point` (world frame) and
/// returns how many first hit a triangle from its back side (0..6). Rays that hit nothing
/// count as front. Thread-safe: btBvhTriangleMeshShape::performRaycast only reads (it is
/// merely not declared const).
[[nodiscard]] int back_facing_axis_hits(btBvhTriangleMeshShape& mesh, const Eigen::Vector3d& point,
                                        double max_distance_m);

}  // namespace tabv::vehicle
