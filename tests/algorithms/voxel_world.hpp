#pragma once
// Hand-built voxel maps for the ground, inflation and path tests: cells are set free or
// occupied directly through OccupancyGrid::update_cells (one update each, which makes an
// unknown cell free or occupied), by boxes of cell coordinates.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "algorithms/map/occupancy_grid.hpp"

namespace tabv::test {

/// Inclusive box of cell coordinates.
struct CellBox {
  Eigen::Vector3i lo;
  Eigen::Vector3i hi;
};

/// Collects cells to mark, then applies them as one grid update.
class VoxelPainter {
 public:
  explicit VoxelPainter(const algorithms::OccupancyGrid& grid) : grid_(grid) {}

  VoxelPainter& free(const CellBox& b) { return add(b, free_); }
  VoxelPainter& occupied(const CellBox& b) { return add(b, occupied_); }
  VoxelPainter& free_cell(const Eigen::Vector3i& c) { return free({c, c}); }
  VoxelPainter& occupied_cell(const Eigen::Vector3i& c) { return occupied({c, c}); }

  /// Applies the marks (occupied wins) and forgets them.
  algorithms::MapUpdate apply(algorithms::OccupancyGrid& grid) {
    auto update = grid.update_cells(free_, occupied_);
    free_.clear();
    occupied_.clear();
    return update;
  }

 private:
  VoxelPainter& add(const CellBox& b, std::vector<std::int32_t>& out) {
    for (int z = b.lo.z(); z <= b.hi.z(); ++z)
      for (int y = b.lo.y(); y <= b.hi.y(); ++y)
        for (int x = b.lo.x(); x <= b.hi.x(); ++x)
          if (grid_.contains_cell({x, y, z})) out.push_back(grid_.cell_to_index({x, y, z}));
    return *this;
  }

  const algorithms::OccupancyGrid& grid_;
  std::vector<std::int32_t> free_;
  std::vector<std::int32_t> occupied_;
};

/// A grid of nx x ny x nz cells of 0.1 m whose cell (0, 0, 0) has its corner at the origin
/// (cell centres at (i + 0.5) * 0.1).
inline algorithms::OccupancyGrid make_grid(int nx, int ny, int nz, double res = 0.1) {
  const Eigen::Vector3d hi(nx * res - 1e-6, ny * res - 1e-6, nz * res - 1e-6);
  return algorithms::OccupancyGrid(Eigen::AlignedBox3d(Eigen::Vector3d::Constant(1e-6), hi),
                                   {.resolution_m = res});
}

/// Centre of cell c of a make_grid grid, metres.
inline Eigen::Vector3d centre(const Eigen::Vector3i& c, double res = 0.1) {
  return (c.cast<double>() + Eigen::Vector3d::Constant(0.5)) * res;
}

}  // namespace tabv::test
