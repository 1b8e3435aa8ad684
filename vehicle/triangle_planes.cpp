#include "vehicle/triangle_planes.hpp"

#include <map>

namespace tabv::vehicle {
namespace {

/// Corner positions rounded to 1 um: corners repeated per part of a mesh meet again.
using CornerKey = std::array<std::int64_t, 3>;
CornerKey corner_key(const Eigen::Vector3d& v) {
  return {std::llround(v.x() * 1e6), std::llround(v.y() * 1e6), std::llround(v.z() * 1e6)};
}

}  // namespace

TrianglePlanes::TrianglePlanes(const scenarios::TriangleMesh& mesh) {
  planes_.resize(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Eigen::Vector3d v[3] = {mesh.vertices[tri[0]], mesh.vertices[tri[1]],
                                  mesh.vertices[tri[2]]};
    const Eigen::Vector3d n = (v[1] - v[0]).cross(v[2] - v[0]);
    const double area2 = n.norm();
    // Below ~1e-12 m^2 the edge normals are noise; such slivers are invisible anyway.
    if (!(area2 > 1e-12)) continue;
    Plane& p = planes_[t];
    p.normal = n / area2;
    p.offset = p.normal.dot(v[0]);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& a = v[k];
      const Eigen::Vector3d& b = v[(k + 1) % 3];
      // normal x edge points into the triangle for its counter-clockwise winding about normal.
      const Eigen::Vector3d inward = p.normal.cross(b - a).normalized();
      p.edges[k] << inward, inward.dot(a);
    }
  }
  index_neighbours(mesh);
}

void TrianglePlanes::index_neighbours(const scenarios::TriangleMesh& mesh) {
  std::map<CornerKey, std::vector<std::uint32_t>> at_corner;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      at_corner[corner_key(mesh.vertices[mesh.triangles[t][k]])].push_back(
          static_cast<std::uint32_t>(t));
  neighbour_begin_.assign(1, 0);
  std::vector<std::uint32_t> mine;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    mine.clear();
    for (int k = 0; k < 3; ++k)
      for (const std::uint32_t other : at_corner[corner_key(mesh.vertices[mesh.triangles[t][k]])])
        if (other != t) mine.push_back(other);
    std::sort(mine.begin(), mine.end());
    mine.erase(std::unique(mine.begin(), mine.end()), mine.end());
    neighbours_.insert(neighbours_.end(), mine.begin(), mine.end());
    neighbour_begin_.push_back(static_cast<std::uint32_t>(neighbours_.size()));
  }
}

}  // namespace tabv::vehicle
