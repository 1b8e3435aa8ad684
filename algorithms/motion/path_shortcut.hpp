#pragma once
// Turns the search's cell path into few straight pieces (the back end's input): within a run
// of one modality, a vertex is dropped whenever the straight line that skips it is as safe as
// the cells it replaces. Terrestrial lines must stay on drivable ground cells (no height step
// beyond the wheel's limit between samples); aerial lines must stay in the aerial inflated view.

#include <cstdint>
#include <vector>

#include "algorithms/motion/bimodal_search.hpp"

namespace tabv::algorithms {

class PathShortcut {
 public:
  PathShortcut(const OccupancyGrid& map, const GroundSegments& ground, const InflatedViews& views,
               const BimodalSearch& search, const vehicle::VehicleParams& params);

  /// The body centre at a path point: on a ground cell, rest height above its surface; in the
  /// air, the cell centre.
  [[nodiscard]] Eigen::Vector3d position(const PathPoint& p) const;

  /// The vertices of path[first..last] (one modality) after shortcutting, first and last kept.
  [[nodiscard]] std::vector<std::int32_t> simplify(const std::vector<PathPoint>& path,
                                                   std::size_t first, std::size_t last) const;

  /// Whether a straight terrestrial drive between two ground cells stays drivable: every
  /// column the xy segment between their centres passes through holds a drivable cell within
  /// a wheel step of the previous one, ending at b.
  [[nodiscard]] bool ground_line_ok(std::int32_t a, std::int32_t b) const;
  /// Whether the body can roll through these body-centre points in order (densely sampled: a
  /// curve): every column between consecutive points holds a drivable cell within a wheel step
  /// of the previous one, starting at the drivable cell under the first point, and each of these
  /// cells has a drivable cell on all four sides (a cell of margin beyond the inflation).
  /// `margin` false: without that cell of margin (a straight line, which the tracker follows
  /// without lag, as the search's own lines).
  [[nodiscard]] bool ground_curve_ok(const std::vector<Eigen::Vector3d>& body_points,
                                     bool margin = true) const;
  /// Whether a straight flight between two cells stays in the aerial view.
  [[nodiscard]] bool air_line_ok(std::int32_t a, std::int32_t b) const;

 private:
  /// The height (cell z) of the drivable cell of column (x, y) nearest z within a wheel step
  /// of cell `from` (GroundSegments::step_ok; -1: no step test, the column's own cell); -1 if
  /// none.
  [[nodiscard]] int height_near(int x, int y, int z, std::int32_t from) const;
  /// Walks the columns from cell `a` to column (bx, by) on drivable cells within a wheel step of
  /// each other; the height reached there, or -1 where the walk is blocked.
  [[nodiscard]] int walk_ground(const Eigen::Vector3i& a, int bx, int by) const;

  const OccupancyGrid& map_;
  const GroundSegments& ground_;
  const InflatedViews& views_;
  const BimodalSearch& search_;
  vehicle::VehicleParams params_;
};

}  // namespace tabv::algorithms
