#pragma once
// The 3-D octile distance: the shortest 26-connected path between two grid points in free
// space, the A* heuristics of the voxel and lattice searches (FUEL's getDiagHeu).

#include <Eigen/Core>
#include <cmath>
#include <utility>

namespace tabv::algorithms {

/// With |d| sorted a >= b >= c: c sqrt(3) + (b - c) sqrt(2) + (a - b), in d's units.
[[nodiscard]] inline double octile_distance(const Eigen::Vector3d& d) {
  double a = std::abs(d.x()), b = std::abs(d.y()), c = std::abs(d.z());
  if (a < b) std::swap(a, b);
  if (b < c) std::swap(b, c);
  if (a < b) std::swap(a, b);
  return c * std::sqrt(3.0) + (b - c) * std::sqrt(2.0) + (a - b);
}

}  // namespace tabv::algorithms
