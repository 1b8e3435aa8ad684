#pragma once
// Information gain of a viewpoint (Sec. IV-A, Supp. 1): the number of its cluster's frontier
// voxels inside the modality's FoV, within range, and seen along a ray through the map that
// crosses only known-free cells (an occupied or unknown cell blocks it, as in FUEL).
//
// Visibility is split in two so that the yaw can be optimised without re-casting rays: from a
// position, each target cell that is in range, in line of sight and inside the vertical FoV
// gets the window of yaws that put it inside the horizontal FoV (YawWindow); the yaw
// optimiser (yaw_optimizer.hpp) then picks the yaw inside the most windows.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "algorithms/frontier/frontier_cluster.hpp"
#include "algorithms/map/occupancy_grid.hpp"
#include "algorithms/viewpoint/viewpoint.hpp"
#include "algorithms/viewpoint/viewpoint_options.hpp"
#include "vehicle/model.hpp"

namespace tabv::algorithms {

/// The cells of one cluster that IG counts. With ViewpointOptions::use_downsampled these are
/// the cluster's downsampled cells, each weighted by the number of the cluster's cells in its
/// block; otherwise every cell with weight 1. Either way the weights sum to the cluster's size,
/// so IG, gains and coverage are counts of frontier voxels (C.size of Alg. 1).
struct CoverageTargets {
  std::vector<std::int32_t> cells;       ///< grid indices
  std::vector<Eigen::Vector3f> centres;  ///< cell centres, m (float, as the ray tracer takes)
  std::vector<std::int32_t> weights;     ///< cluster cells each target stands for (>= 1)
  std::int32_t total_weight = 0;         ///< sum of weights = cluster size

  [[nodiscard]] std::size_t size() const { return cells.size(); }
};

/// Builds the targets of `cluster`. Throws std::invalid_argument when the downsampled cells do
/// not match options.down_sample (weights not summing to the cluster's size), naming both.
[[nodiscard]] CoverageTargets make_targets(const OccupancyGrid& grid,
                                           const FrontierCluster& cluster,
                                           const ViewpointOptions& options);

/// Yaws (about +z) from which a target lies inside the horizontal FoV:
/// |wrap(yaw - azimuth_rad)| <= half_width_rad; half_width_rad = pi: every yaw.
struct YawWindow {
  std::int32_t target = 0;    ///< index into CoverageTargets
  double azimuth_rad = 0.0;   ///< direction from the sensor to the target, in (-pi, pi]
                              ///< (0 for a full-circle window, which holds every yaw)
  double half_width_rad = 0;  ///< in [0, pi]
};

/// A sensor's FoV shape, precomputed for the per-target test of fov_yaw_half_width().
struct FovGeometry {
  explicit FovGeometry(const vehicle::SensorModel& sensor);
  /// See fov_yaw_half_width().
  [[nodiscard]] std::optional<double> yaw_half_width(const Eigen::Vector3d& offset) const;

  bool pinhole;
  bool all_yaws;      ///< spherical with h >= 360 deg: every yaw
  double half_h_rad;  ///< h/2, at most pi
  double cos_half_h;
  double tan_up;      ///< tan of the FoV's upper elevation, centre + v/2
  double tan_down;    ///< tan of minus its lower elevation, v/2 - centre (0: nothing below level)
};

/// The FoV test for one offset (target - sensor, world frame, m) of a level sensor (no roll,
/// no pitch; sensor frame x forward, z up), range not included: the half width of the yaw
/// window, or nullopt if no yaw puts the offset inside the FoV. The vertical FoV spans
/// elevations [c - v/2, c + v/2] (c = v_center_deg; tan_down, tan_up below).
/// Pinhole (depth camera): inside iff |lateral| <= forward tan(h/2) and -forward tan_down <= dz
/// <= forward tan_up, i.e. |yaw - az| <= min(h/2, acos(dz / (d_xy tan_up))) above the sensor
/// (acos(-dz / (d_xy tan_down)) below). Spherical (LiDAR, Livox): elevation within the span and
/// |yaw - az| <= h/2 (any yaw for h >= 360 deg).
[[nodiscard]] std::optional<double> fov_yaw_half_width(const vehicle::SensorModel& sensor,
                                                       const Eigen::Vector3d& offset);

/// Whether `offset` is inside the sensor's FoV at `yaw_rad` (range not included).
[[nodiscard]] bool in_field_of_view(const vehicle::SensorModel& sensor,
                                    const Eigen::Vector3d& offset, double yaw_rad);

/// A chosen yaw and the IG it gives (yaw_optimizer.hpp).
struct YawChoice {
  double yaw_rad = 0.0;  ///< in (-pi, pi]
  std::int32_t ig = 0;   ///< summed weight of the windows holding yaw_rad
};

/// A raw viewpoint with its IG-maximising yaw and the targets seen at that yaw.
struct ViewpointCoverage {
  Viewpoint viewpoint;                ///< position, yaw, modality, ig (gain stays 0)
  std::vector<std::int32_t> visible;  ///< target indices seen at viewpoint.yaw_rad, ascending
};

class VisibilityEvaluator {
 public:
  /// `aerial_sensor` is the full sensor model; the terrestrial one is
  /// vehicle::planning_fov(aerial_sensor, kTerrestrial) (Supp. 10: the upper half).
  /// `grid` must outlive the evaluator. Throws std::invalid_argument for options that fail
  /// ViewpointOptions::validate or a sensor without a positive range.
  VisibilityEvaluator(const OccupancyGrid& grid, const vehicle::SensorModel& aerial_sensor,
                      const ViewpointOptions& options);

  [[nodiscard]] const vehicle::SensorModel& sensor(vehicle::Modality m) const {
    return m == vehicle::Modality::kAerial ? aerial_sensor_ : terrestrial_sensor_;
  }

  /// Whether the segment from `from` to the centre of `to`'s cell crosses only free cells
  /// (the cells OctoMap's computeRayKeys visits: from's cell up to, not including, to's cell;
  /// a cell outside the grid counts as unknown).
  [[nodiscard]] bool line_of_sight(const Eigen::Vector3f& from, const Eigen::Vector3f& to) const;

  /// Whether a scan from `from` can make a frontier cell's unknown side known
  /// (ViewpointOptions::reveal_unknown_side): a line of sight to the cell, and either the beam
  /// through it enters unknown space within three cells behind it, or the ray to one of its
  /// unknown 6-neighbours meets unknown space before anything occupied.
  [[nodiscard]] bool reveals(const Eigen::Vector3f& from, std::int32_t frontier_cell) const;

  /// The windows (`out`, cleared first) of the targets visible from `position` in `modality`
  /// for some yaw: within the sensor's range, inside its vertical FoV, and in line of sight.
  /// Ascending target index. = fov_windows, then keep_in_sight.
  void yaw_windows(const Eigen::Vector3d& position, vehicle::Modality modality,
                   const CoverageTargets& targets, std::vector<YawWindow>& out) const;

  /// The cheap part of yaw_windows (no rays): range and vertical FoV only. An upper bound on
  /// what yaw_windows returns, used by the lazy greedy (lazy_greedy.hpp).
  void fov_windows(const Eigen::Vector3d& position, vehicle::Modality modality,
                   const CoverageTargets& targets, std::vector<YawWindow>& out) const;

  /// The ray part of yaw_windows: drops the windows whose target is not in line of sight.
  void keep_in_sight(const Eigen::Vector3d& position, const CoverageTargets& targets,
                     std::vector<YawWindow>& windows) const;

  /// The yaw maximising the windows' weight (yaw_optimizer.hpp; candidates from
  /// `reference_yaw_rad`, the direction to the cluster mean); a 360 deg sensor faces the
  /// reference and counts every window.
  [[nodiscard]] YawChoice choose_yaw(std::span<const YawWindow> windows, vehicle::Modality modality,
                                     std::span<const std::int32_t> weights,
                                     double reference_yaw_rad) const;

  /// The viewpoint at `position` with the yaw chosen over its visible windows and the
  /// targets seen at that yaw.
  [[nodiscard]] ViewpointCoverage coverage_from(const Eigen::Vector3d& position,
                                                vehicle::Modality modality,
                                                std::span<const YawWindow> visible_windows,
                                                const CoverageTargets& targets,
                                                double reference_yaw_rad) const;

  /// The viewpoint at `position` in `modality` with the yaw maximising IG:
  /// coverage_from(yaw_windows(...)).
  [[nodiscard]] ViewpointCoverage evaluate(const Eigen::Vector3d& position,
                                           vehicle::Modality modality,
                                           const CoverageTargets& targets,
                                           double reference_yaw_rad) const;

 private:
  /// The state of the first cell that is not free on the walk from `from` toward the centre
  /// of `to`'s cell (the cells computeRayKeys visits, clipped to the grid: never to's own
  /// cell), `skip` left out; nullopt: every cell free.
  [[nodiscard]] std::optional<CellState> first_not_free(const Eigen::Vector3f& from,
                                                        const Eigen::Vector3f& to,
                                                        std::int32_t skip = -1) const;

  const OccupancyGrid& grid_;
  vehicle::SensorModel aerial_sensor_;
  vehicle::SensorModel terrestrial_sensor_;
  FovGeometry aerial_fov_;
  FovGeometry terrestrial_fov_;
  ViewpointOptions options_;
};

}  // namespace tabv::algorithms
