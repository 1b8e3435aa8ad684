#pragma once
// Exact ray-triangle crossings for the triangles a GL render says a ray may see
// (vehicle/gl_depth_engine): the render names candidate triangles, this finds where the ray
// meets their planes in double, so a spherical sensor's range is not interpolated from depth
// samples at all (no depth quantisation, exact on grazing floors).

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "scenarios/mesh.hpp"

namespace tabv::vehicle {

/// Where a ray meets a triangle's plane.
struct PlaneCrossing {
  double distance = std::numeric_limits<double>::infinity();  ///< along the unit ray; inf: parallel
  /// How far the crossing lies outside the triangle (metres, the largest distance beyond an
  /// edge, measured in the plane); <= 0 inside. +inf for a parallel ray or degenerate triangle.
  double outside_m = std::numeric_limits<double>::infinity();
};

/// Every triangle's plane and its three inward edge planes, world frame, in double, and its
/// neighbours: the triangles sharing a corner with it (by position, so meshes that repeat
/// vertices per part still connect).
class TrianglePlanes {
 public:
  /// Accepts any mesh; zero-area triangles are kept (their index stays valid) but never crossed.
  explicit TrianglePlanes(const scenarios::TriangleMesh& mesh);

  [[nodiscard]] std::size_t size() const { return planes_.size(); }

  /// The other triangles with a corner at one of `index`'s corners, ascending: on a mesh
  /// without cracks, what a ray passing just beyond one of its edges meets if it meets the
  /// same surface at all.
  [[nodiscard]] std::span<const std::uint32_t> neighbours(std::size_t index) const {
    return {neighbours_.data() + neighbour_begin_[index],
            neighbours_.data() + neighbour_begin_[index + 1]};
  }

  /// The crossing of the ray origin + t * unit_dir with triangle `index`'s plane.
  [[nodiscard]] PlaneCrossing crossing(std::size_t index, const Eigen::Vector3d& origin,
                                       const Eigen::Vector3d& unit_dir) const {
    const Plane& p = planes_[index];
    const double along = p.normal.dot(unit_dir);
    if (!(std::abs(along) > kParallel)) return {};
    PlaneCrossing c;
    c.distance = (p.offset - p.normal.dot(origin)) / along;
    const Eigen::Vector3d at = origin + c.distance * unit_dir;
    c.outside_m = -std::numeric_limits<double>::infinity();
    for (const auto& e : p.edges) c.outside_m = std::max(c.outside_m, e.w() - e.head<3>().dot(at));
    return c;
  }

 private:
  /// |cos| between ray and plane normal below this: the ray runs along the plane.
  static constexpr double kParallel = 1e-12;

  struct Plane {
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< unit; zero for a degenerate triangle
    double offset = 0.0;                               ///< normal . x on the plane
    /// Unit inward edge normals (xyz) and their offsets (w): inside when xyz . x >= w.
    /// (A degenerate triangle's zero normal makes every ray parallel: never crossed.)
    std::array<Eigen::Vector4d, 3> edges{};
  };
  void index_neighbours(const scenarios::TriangleMesh& mesh);

  std::vector<Plane> planes_;
  std::vector<std::uint32_t> neighbour_begin_;  // CSR: neighbours of t at [begin[t], begin[t + 1])
  std::vector<std::uint32_t> neighbours_;
};

}  // namespace tabv::vehicle
