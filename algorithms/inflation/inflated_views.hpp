#pragma once
// The two inflated occupancy views of Supp. 2, Fig. 3, kept incrementally:
// - aerial (Fig. 3(c)): every occupied cell inflated isotropically by aerial_radius_m (a ball);
// - terrestrial (Fig. 3(b)): "the z axis of ground segments will not be inflated". An occupied
//   cell that supports ground (the cell directly below a ground cell, ground_segments.hpp) is
//   not inflated at all; every other occupied cell (walls, obstacles, the tops of too-small
//   segments, the inside of slabs) is inflated in xy by terrestrial_radius_m over the heights
//   of a vehicle body that it would hit: the cells at and up to headroom - 1 below it (a body
//   standing on a cell z occupies z .. z + headroom - 1). So a floor never blocks the ground
//   cells on it, a step within the allowed step height stays open, and a wall blocks the
//   ground within the radius of it.
// Queries treat unknown as not free ("unknown is not free", for planners): a cell is free in a
// view when it is known free and no inflated obstacle covers it. Cells outside the grid are
// unknown.
//
// Each view holds a per-cell count of the obstacles whose kernel covers the cell, so an update
// only adds or removes the kernels of cells whose occupancy (or support status) changed.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "algorithms/ground/ground_segments.hpp"
#include "algorithms/map/occupancy_grid.hpp"

namespace tabv::algorithms {

/// Inflation radii: the vehicle's radius (~0.25-0.3 m; not given by the paper) plus margin.
struct InflationOptions {
  double aerial_radius_m = 0.3;       ///< ball radius around occupied cells, m
  double terrestrial_radius_m = 0.3;  ///< xy radius around non-support occupied cells, m

  /// Throws std::invalid_argument naming a negative radius.
  void validate() const;

  template <class Visitor>
  void visit(Visitor&& v) {
    v("aerial_radius_m", aerial_radius_m, "ball radius around occupied cells, m");
    v("terrestrial_radius_m", terrestrial_radius_m, "xy radius around non-support occupied cells, m");
  }
};

class InflatedViews {
 public:
  /// Builds both views from the current `grid` and `ground`; both must outlive this object.
  /// Throws std::invalid_argument on bad options.
  InflatedViews(const OccupancyGrid& grid, const GroundSegments& ground,
                const InflationOptions& options = {});

  /// Brings both views up to date after `grid` returned `map_update` and
  /// `ground.update(map_update)` returned `ground_update` (call in that order, every update).
  void update(const MapUpdate& map_update, const GroundUpdate& ground_update);

  // ---- Aerial view -----------------------------------------------------------------------
  /// Known free and at least aerial_radius_m (ball) from every occupied cell.
  [[nodiscard]] bool aerial_free(std::int32_t index) const {
    return grid_.state(index) == CellState::kFree && aerial_count_[index] == 0;
  }
  [[nodiscard]] bool aerial_free(const Eigen::Vector3d& p) const {
    const auto i = grid_.coord_to_index(p);
    return i && aerial_free(*i);
  }
  /// Whether an inflated obstacle covers the cell in the aerial view (known or not).
  [[nodiscard]] bool aerial_inflated(std::int32_t index) const { return aerial_count_[index] != 0; }

  // ---- Terrestrial view ------------------------------------------------------------------
  /// Known free and not covered by an inflated obstacle of the terrestrial view: a vehicle
  /// body standing on this cell is terrestrial_radius_m clear of every non-support obstacle.
  [[nodiscard]] bool terrestrial_free(std::int32_t index) const {
    return grid_.state(index) == CellState::kFree && body_count_[index] == 0;
  }
  [[nodiscard]] bool terrestrial_free(const Eigen::Vector3d& p) const {
    const auto i = grid_.coord_to_index(p);
    return i && terrestrial_free(*i);
  }
  /// A ground cell free in the terrestrial view: where the rolling vehicle may stand.
  [[nodiscard]] bool traversable(std::int32_t index) const {
    return ground_.is_ground(index) && terrestrial_free(index);
  }

  /// Whether the segment a-b (m) passes only cells free in the aerial view (every cell the
  /// ray keys visit, plus b's cell). False if either end is outside the grid.
  [[nodiscard]] bool aerial_line_free(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;

  [[nodiscard]] const InflationOptions& options() const { return options_; }
  [[nodiscard]] const OccupancyGrid& grid() const { return grid_; }
  [[nodiscard]] const GroundSegments& ground() const { return ground_; }

 private:
  /// What an occupied cell contributes: bit 0 the aerial ball, bit 1 the terrestrial kernel.
  enum Applied : std::uint8_t { kAerial = 1, kBody = 2 };

  void apply(std::int32_t index, std::uint8_t what, int sign);
  void refresh(std::int32_t index);
  [[nodiscard]] std::uint8_t wanted(std::int32_t index) const;

  const OccupancyGrid& grid_;
  const GroundSegments& ground_;
  InflationOptions options_;
  std::vector<Eigen::Vector3i> aerial_ball_;  ///< cell offsets of the aerial kernel
  std::vector<Eigen::Vector3i> body_kernel_;  ///< xy disc x dz in [-(headroom - 1), 0]
  std::vector<std::uint16_t> aerial_count_;   ///< aerial view: balls covering the cell
  std::vector<std::uint16_t> body_count_;     ///< terrestrial view: kernels covering the cell
  std::vector<std::uint8_t> applied_;         ///< per cell: Applied bits in effect
};

}  // namespace tabv::algorithms
