#pragma once
// A triangle soup in world coordinates (metres, z up): the one mesh type every
// module exchanges. CGAL stays inside building.cpp; Bullet and OSMesa read this.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace tabv::scenarios {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  /// Counter-clockwise seen from the free side (outward normals point into free space).
  std::vector<Eigen::Vector3i> triangles;

  [[nodiscard]] Eigen::AlignedBox3d bounds() const {
    Eigen::AlignedBox3d box;
    for (const auto& v : vertices) box.extend(v);
    return box;
  }
};

}  // namespace tabv::scenarios
