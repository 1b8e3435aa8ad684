#include "algorithms/motion/path_shortcut.hpp"

#include <cmath>
#include <cstdlib>

#include "algorithms/ground/ground_segments.hpp"
#include "algorithms/inflation/inflated_views.hpp"
#include "algorithms/map/occupancy_grid.hpp"

namespace tabv::algorithms {

PathShortcut::PathShortcut(const OccupancyGrid& map, const GroundSegments& ground,
                           const InflatedViews& views, const BimodalSearch& search,
                           const vehicle::VehicleParams& params)
    : map_(map), ground_(ground), views_(views), search_(search), params_(params) {}

Eigen::Vector3d PathShortcut::position(const PathPoint& p) const {
  const Eigen::Vector3d c = map_.index_to_coord(p.cell);
  if (p.modality == vehicle::Modality::kAerial) return c;
  return {c.x(), c.y(), ground_.surface_height(p.cell) + params_.rest_height_m()};
}

bool PathShortcut::ground_line_ok(std::int32_t a, std::int32_t b) const {
  const Eigen::Vector3i ca = map_.index_to_cell(a), cb = map_.index_to_cell(b);
  const int max_step = ground_.max_step_cells();
  // The height of the drivable cell of column (x, y) nearest height z within a step; -1 if none.
  const auto height_near = [&](int x, int y, int z) {
    for (int dz = 0; dz <= max_step; ++dz)
      for (const int sign : {-1, 1}) {
        const Eigen::Vector3i c(x, y, z + sign * dz);
        if (map_.contains_cell(c) && search_.drivable(map_.cell_to_index(c))) return c.z();
      }
    return -1;
  };
  // Every column the xy segment between the two cell centres passes through, in order (an
  // exact supercover walk in integers: the segment crosses the next x boundary first when
  // (2 ix + 1) ny < (2 iy + 1) nx). Where it passes exactly through a cell corner both cells
  // beside the corner are checked as well (the body is never exactly on the line).
  const int sx = cb.x() > ca.x() ? 1 : -1, sy = cb.y() > ca.y() ? 1 : -1;
  const long nx = std::abs(cb.x() - ca.x()), ny = std::abs(cb.y() - ca.y());
  int x = ca.x(), y = ca.y(), z = ca.z();
  for (long ix = 0, iy = 0; ix < nx || iy < ny;) {
    const long decision = (2 * ix + 1) * ny - (2 * iy + 1) * nx;
    if (decision == 0) {
      if (height_near(x + sx, y, z) < 0 || height_near(x, y + sy, z) < 0) return false;
      x += sx, y += sy, ++ix, ++iy;
    } else if (decision < 0) {
      x += sx, ++ix;
    } else {
      y += sy, ++iy;
    }
    z = height_near(x, y, z);
    if (z < 0) return false;
  }
  return z == cb.z();
}

bool PathShortcut::air_line_ok(std::int32_t a, std::int32_t b) const {
  return views_.aerial_line_free(map_.index_to_coord(a), map_.index_to_coord(b));
}

std::vector<std::int32_t> PathShortcut::simplify(const std::vector<PathPoint>& path,
                                                 std::size_t first, std::size_t last) const {
  std::vector<std::int32_t> out{path[first].cell};
  const bool air = path[first].modality == vehicle::Modality::kAerial;
  std::size_t i = first;
  while (i < last) {
    std::size_t j = i + 1;
    // Extend the straight piece as far as it stays safe (the next cell always is: neighbours).
    while (j < last && (air ? air_line_ok(path[i].cell, path[j + 1].cell)
                            : ground_line_ok(path[i].cell, path[j + 1].cell)))
      ++j;
    out.push_back(path[j].cell);
    i = j;
  }
  return out;
}

}  // namespace tabv::algorithms
