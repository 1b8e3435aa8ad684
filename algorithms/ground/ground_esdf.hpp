#pragma once
// The ground ESDF of one ground segment (Supp. 2, Fig. 2(c); Sec. VI): a 2-D field over the
// segment's xy footprint holding, per cell, the Euclidean distance (m) to the nearest edge cell
// of the segment. Edge cells (segment cells with an xy 8-neighbour outside the segment's
// footprint) hold 0; the value grows inward. The back end uses it to keep a rolling vehicle
// away from edges (it takes off before an edge instead of rolling off).
//
// The footprint is the xy projection of the segment's cells (a column holding a segment cell
// at any height is inside). Holes narrower than the wheels can span (the floor a sensor saw
// from afar is speckled with cells it missed) may be bridged: they are then no edge. Computed
// with the exact separable Euclidean distance transform of Felzenszwalb & Huttenlocher (2012)
// over the footprint's bounding rectangle.

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

namespace tabv::algorithms {

class GroundEsdf {
 public:
  GroundEsdf() = default;

  /// Builds the field of a footprint given as grid cell xy coordinates (duplicates allowed),
  /// with `resolution_m` per cell. An empty footprint gives an empty field.
  /// `bridged_hole_cells` > 0: a hole in the footprint (an 8-connected group of cells outside
  /// it that the footprint encloses: it does not reach the footprint's bounding rectangle's
  /// border) spanning at most that many cells in x and in y is no edge: its rim is not a
  /// source and the distance runs across it (the hole's own cells stay outside, -1).
  /// Throws std::invalid_argument for a non-positive resolution or negative bridged_hole_cells.
  GroundEsdf(std::span<const Eigen::Vector2i> footprint, double resolution_m,
             int bridged_hole_cells = 0);

  /// Distance to the nearest edge cell, m; -1 for a cell outside the footprint.
  [[nodiscard]] double distance(const Eigen::Vector2i& cell) const {
    if (!inside_rect(cell)) return -1.0;
    return distance_[local(cell)];
  }
  [[nodiscard]] bool contains(const Eigen::Vector2i& cell) const {
    return inside_rect(cell) && distance_[local(cell)] >= 0.0f;
  }
  [[nodiscard]] bool empty() const { return distance_.empty(); }
  /// Largest distance over the footprint, m (0 for an empty field).
  [[nodiscard]] double max_distance() const { return max_distance_; }
  [[nodiscard]] const Eigen::Vector2i& min_cell() const { return min_; }  ///< rectangle corner
  [[nodiscard]] const Eigen::Vector2i& size() const { return size_; }     ///< rectangle size

 private:
  [[nodiscard]] bool inside_rect(const Eigen::Vector2i& c) const {
    return c.x() >= min_.x() && c.y() >= min_.y() && c.x() < min_.x() + size_.x() &&
           c.y() < min_.y() + size_.y();
  }
  [[nodiscard]] std::size_t local(const Eigen::Vector2i& c) const {
    return static_cast<std::size_t>(c.x() - min_.x()) +
           static_cast<std::size_t>(size_.x()) * static_cast<std::size_t>(c.y() - min_.y());
  }

  Eigen::Vector2i min_ = Eigen::Vector2i::Zero();
  Eigen::Vector2i size_ = Eigen::Vector2i::Zero();
  std::vector<float> distance_;  ///< row-major over the rectangle; -1 outside the footprint
  double max_distance_ = 0.0;
};

}  // namespace tabv::algorithms
