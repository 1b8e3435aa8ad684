#pragma once
// A closed axis-aligned box room as a TriangleMesh, without CGAL: the analytic
// reference for ray, FoV and ground-truth tests. Triangles face inward (into the room).

#include "scenarios/mesh.hpp"

namespace tabv::test {

inline scenarios::TriangleMesh box_room(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  scenarios::TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                            (i & 4) ? hi.z() : lo.z());
  // Each face as two triangles, wound counter-clockwise seen from inside.
  const int faces[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1},
                           {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  for (const auto& f : faces) {
    m.triangles.emplace_back(f[0], f[1], f[2]);
    m.triangles.emplace_back(f[0], f[2], f[3]);
  }
  return m;
}

}  // namespace tabv::test
