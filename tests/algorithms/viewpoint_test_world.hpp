#pragma once
// Hand-built maps and a fake ViewpointWorld for the viewpoint tests (tests/algorithms/
// viewpoint_*_test.cpp): every cell's state from a function of its centre, so that the
// expected visibility can be worked out by hand.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <vector>

#include "algorithms/frontier/cluster_geometry.hpp"
#include "algorithms/frontier/frontier_cluster.hpp"
#include "algorithms/map/occupancy_grid.hpp"
#include "algorithms/viewpoint/viewpoint_world.hpp"

namespace tabv::test {

enum class Fill { kUnknown, kFree, kOccupied };

/// A grid over `box` whose cells are set (one update each) to classify(cell centre).
inline algorithms::OccupancyGrid make_grid(
    const Eigen::AlignedBox3d& box, double resolution_m,
    const std::function<Fill(const Eigen::Vector3d&)>& classify) {
  algorithms::OccupancyGridOptions options;
  options.resolution_m = resolution_m;
  algorithms::OccupancyGrid grid(box, options);
  std::vector<std::int32_t> free_cells, occupied_cells;
  for (std::int32_t i = 0; i < grid.cell_count(); ++i) {
    const Fill f = classify(grid.index_to_coord(i));
    if (f == Fill::kFree) free_cells.push_back(i);
    if (f == Fill::kOccupied) occupied_cells.push_back(i);
  }
  grid.update_cells(free_cells, occupied_cells);
  return grid;
}

/// Whether `p` lies in [lo, hi) per axis.
inline bool in_box(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return (p.array() >= lo.array()).all() && (p.array() < hi.array()).all();
}

/// A cluster of the given cells (sorted), with mean, box, downsampled cells and normal.
inline algorithms::FrontierCluster make_cluster(const algorithms::OccupancyGrid& grid,
                                                std::vector<std::int32_t> cells, int id,
                                                int down_sample = 3) {
  // The frontier finder's own geometry: one piece (no split) of the given cells.
  algorithms::FrontierOptions options;
  options.down_sample = down_sample;
  options.max_cluster_radius_xy_m = 1e6;
  std::vector<algorithms::FrontierCluster> pieces =
      algorithms::split_cluster_xy(grid, std::move(cells), options);
  algorithms::FrontierCluster c = std::move(pieces.at(0));
  c.id = id;
  return c;
}

/// Ground cells listed by hand (cell -> surface height); a position is blocked in either view
/// when an occupied cell centre lies within clearance_m of it (brute force).
class FakeWorld final : public algorithms::ViewpointWorld {
 public:
  explicit FakeWorld(const algorithms::OccupancyGrid& grid, double clearance_m = 0.0)
      : grid_(grid), clearance_m_(clearance_m) {}

  std::map<std::int32_t, double> ground;  ///< ground cell -> surface z, m

  void ground_cells_in(const Eigen::AlignedBox3d& box,
                       std::vector<std::int32_t>& out) const override {
    for (const auto& [cell, z] : ground)
      if (box.contains(grid_.index_to_coord(cell))) out.push_back(cell);
  }
  [[nodiscard]] double ground_surface_z(std::int32_t index) const override {
    return ground.at(index);
  }
  [[nodiscard]] bool aerial_blocked(const Eigen::Vector3d& p) const override {
    return near_occupied(p);
  }
  [[nodiscard]] bool terrestrial_blocked(const Eigen::Vector3d& p) const override {
    return near_occupied(p);
  }

 private:
  [[nodiscard]] bool near_occupied(const Eigen::Vector3d& p) const {
    if (clearance_m_ <= 0.0) return false;
    const double r = grid_.resolution();
    const int n = static_cast<int>(std::ceil(clearance_m_ / r)) + 1;
    for (int dx = -n; dx <= n; ++dx)
      for (int dy = -n; dy <= n; ++dy)
        for (int dz = -n; dz <= n; ++dz) {
          const Eigen::Vector3d q = p + r * Eigen::Vector3d(dx, dy, dz);
          const auto i = grid_.coord_to_index(q);
          if (!i || grid_.state(*i) != algorithms::CellState::kOccupied) continue;
          if ((grid_.index_to_coord(*i) - p).norm() <= clearance_m_) return true;
        }
    return false;
  }

  const algorithms::OccupancyGrid& grid_;
  double clearance_m_;
};

}  // namespace tabv::test
