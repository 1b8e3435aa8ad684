#include "algorithms/motion/path_shortcut.hpp"

#include <cmath>
#include <cstdlib>
#include <utility>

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

int PathShortcut::height_near(int x, int y, int z, std::int32_t from) const {
  const int max_step = ground_.max_step_cells();
  for (int dz = 0; dz <= max_step; ++dz)
    for (const int sign : {-1, 1}) {
      const Eigen::Vector3i c(x, y, z + sign * dz);
      if (!map_.contains_cell(c)) continue;
      const std::int32_t i = map_.cell_to_index(c);
      if (search_.drivable(i) && (from < 0 || ground_.step_ok(from, i))) return c.z();
    }
  return -1;
}

int PathShortcut::walk_ground(const Eigen::Vector3i& ca, int bx, int by) const {
  // Every column the xy segment between the two cell centres passes through, in order (an
  // exact supercover walk in integers: the segment crosses the next x boundary first when
  // (2 ix + 1) ny < (2 iy + 1) nx). Where it passes exactly through a cell corner both cells
  // beside the corner are checked as well (the body is never exactly on the line).
  const int sx = bx > ca.x() ? 1 : -1, sy = by > ca.y() ? 1 : -1;
  const long nx = std::abs(bx - ca.x()), ny = std::abs(by - ca.y());
  int x = ca.x(), y = ca.y(), z = ca.z();
  for (long ix = 0, iy = 0; ix < nx || iy < ny;) {
    const long decision = (2 * ix + 1) * ny - (2 * iy + 1) * nx;
    const std::int32_t from = map_.cell_to_index({x, y, z});
    if (decision == 0) {
      if (height_near(x + sx, y, z, from) < 0 || height_near(x, y + sy, z, from) < 0) return -1;
      x += sx, y += sy, ++ix, ++iy;
    } else if (decision < 0) {
      x += sx, ++ix;
    } else {
      y += sy, ++iy;
    }
    z = height_near(x, y, z, from);
    if (z < 0) return -1;
  }
  return z;
}

bool PathShortcut::ground_line_ok(std::int32_t a, std::int32_t b) const {
  const Eigen::Vector3i cb = map_.index_to_cell(b);
  return walk_ground(map_.index_to_cell(a), cb.x(), cb.y()) == cb.z();
}

bool PathShortcut::ground_curve_ok(const std::vector<Eigen::Vector3d>& body_points,
                                   bool margin) const {
  if (body_points.empty()) return true;
  // The cell whose bottom face is the surface under the body (position()'s inverse).
  const double below = params_.rest_height_m() - 0.5 * map_.resolution();
  const auto first = map_.coord_to_index(body_points.front() - Eigen::Vector3d(0, 0, below));
  if (!first) return false;
  Eigen::Vector3i c = map_.index_to_cell(*first);
  c.z() = height_near(c.x(), c.y(), c.z(), -1);
  if (c.z() < 0) return false;
  for (const Eigen::Vector3d& p : body_points) {
    const auto i = map_.coord_to_index(p - Eigen::Vector3d(0, 0, below));
    if (!i) return false;
    const Eigen::Vector3i n = map_.index_to_cell(*i);
    if (n.x() == c.x() && n.y() == c.y()) continue;
    const int z = walk_ground(c, n.x(), n.y());
    if (z < 0) return false;
    c = Eigen::Vector3i(n.x(), n.y(), z);
    if (!margin) continue;
    // A cell of margin on each side: the tracker lags a little where the curvature starts
    // (no clothoid), and the inflation leaves no margin of its own (a door's 2 drivable cells).
    for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
      if (height_near(c.x() + dx, c.y() + dy, z, map_.cell_to_index(c)) < 0) return false;
  }
  return true;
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
