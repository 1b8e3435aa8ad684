#include "vehicle/gl_face_culling.hpp"

#include <algorithm>
#include <stdexcept>

namespace tabv::vehicle {

std::array<Eigen::Vector3d, 4> cube_face_side_planes(const CubeFaceView& face, double pitch) {
  // Face frame: a = -y / x (right) in [l, r], b = z / x (up) in [b, t]; each bound is a plane
  // through the origin, written as n . q <= 0 inside (the four together imply x >= 0).
  const double l = face.left;
  const double r = face.left + face.width * pitch;
  const double b = face.bottom;
  const double t = face.bottom + face.height * pitch;
  const std::array<Eigen::Vector3d, 4> in_face = {Eigen::Vector3d(-r, -1.0, 0.0),  // a <= r
                                                  Eigen::Vector3d(l, 1.0, 0.0),    // a >= l
                                                  Eigen::Vector3d(-t, 0.0, 1.0),   // b <= t
                                                  Eigen::Vector3d(b, 0.0, -1.0)};  // b >= b
  std::array<Eigen::Vector3d, 4> out;
  for (int k = 0; k < 4; ++k) out[k] = face.sensor_to_face.transpose() * in_face[k];
  return out;
}

FaceCuller::FaceCuller(const scenarios::TriangleMesh& mesh)
    : vertices_(mesh.vertices), codes_(mesh.vertices.size(), 0), stamp_(mesh.vertices.size(), 0) {
  triangles_.reserve(mesh.triangles.size());
  spheres_.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    triangles_.push_back({t[0], t[1], t[2]});
    const Eigen::Vector3d c =
        (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.0;
    double r = 0.0;
    for (int k = 0; k < 3; ++k) r = std::max(r, (mesh.vertices[t[k]] - c).norm());
    spheres_.emplace_back(c.x(), c.y(), c.z(), r);
  }
}

std::uint32_t FaceCuller::outcode(int vertex) {
  const auto v = static_cast<std::size_t>(vertex);
  if (stamp_[v] == scan_) return codes_[v];
  const Eigen::Vector3d p = vertices_[v] - origin_;
  std::uint32_t code = 0;
  for (std::size_t k = 0; k < world_planes_.size(); ++k)
    if (world_planes_[k].dot(p) > 0.0) code |= 1u << k;
  stamp_[v] = scan_;
  codes_[v] = code;
  return code;
}

void FaceCuller::cull(const Eigen::Isometry3d& sensor_pose, double range_m,
                      const std::vector<std::array<Eigen::Vector3d, 4>>& face_planes,
                      std::vector<std::vector<std::uint32_t>>& out) {
  if (face_planes.size() > 8) throw std::invalid_argument("FaceCuller: more than 8 faces");
  if (++scan_ == 0) {  // stamps wrapped around: forget them all
    std::fill(stamp_.begin(), stamp_.end(), 0);
    scan_ = 1;
  }
  origin_ = sensor_pose.translation();
  world_planes_.clear();
  for (const auto& planes : face_planes)
    for (const auto& n : planes) world_planes_.push_back(sensor_pose.linear() * n);
  out.resize(face_planes.size());
  for (auto& list : out) list.clear();
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    const Eigen::Vector4d& s = spheres_[t];
    if ((s.head<3>() - origin_).norm() - s.w() > range_m) continue;  // wholly beyond range
    const auto& tri = triangles_[t];
    const std::uint32_t outside = outcode(tri[0]) & outcode(tri[1]) & outcode(tri[2]);
    for (std::size_t f = 0; f < face_planes.size(); ++f) {
      if ((outside >> (4 * f)) & 0xFu) continue;  // all three corners beyond one side plane
      const auto first = static_cast<std::uint32_t>(3 * t);
      out[f].insert(out[f].end(), {first, first + 1, first + 2});
    }
  }
}

}  // namespace tabv::vehicle
