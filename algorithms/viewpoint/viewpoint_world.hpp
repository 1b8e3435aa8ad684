#pragma once
// What viewpoint sampling asks of the world model beyond the occupancy grid (Supp. 1-2):
// where the traversable ground is, and whether a sensor position lies in an inflated
// obstacle of the aerial or the terrestrial view. Implemented over the ground segments and
// inflation views of algorithms/ground/ and algorithms/inflation/
// (ground_viewpoint_world.hpp) and by test fakes.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

namespace tabv::algorithms {

class ViewpointWorld {
 public:
  virtual ~ViewpointWorld() = default;

  /// Appends to `out` the traversable ground cells (grid indices) whose centre lies in `box`
  /// (m), in ascending index order. A ground cell is a cell of a valid ground segment
  /// (Supp. 2) where a rolling vehicle may stand (free in the terrestrial view).
  virtual void ground_cells_in(const Eigen::AlignedBox3d& box,
                               std::vector<std::int32_t>& out) const = 0;

  /// Height (world z, m) of the traversable surface of ground cell `index` (one returned by
  /// ground_cells_in): a rolling vehicle's sensor sits a fixed offset above it.
  [[nodiscard]] virtual double ground_surface_z(std::int32_t index) const = 0;

  /// Whether a flying vehicle's sensor at `p` (m) lies in an inflated obstacle of the aerial
  /// (isotropically inflated) view. Unknown space is checked separately by the generator.
  [[nodiscard]] virtual bool aerial_blocked(const Eigen::Vector3d& p) const = 0;

  /// Whether a rolling vehicle's sensor at `p` (m) lies in an inflated obstacle of the
  /// terrestrial view (ground not inflated along z).
  [[nodiscard]] virtual bool terrestrial_blocked(const Eigen::Vector3d& p) const = 0;
};

}  // namespace tabv::algorithms
