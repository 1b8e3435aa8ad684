#include "algorithms/viewpoint/visibility.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "algorithms/viewpoint/yaw_optimizer.hpp"

namespace tabv::algorithms {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDegToRad = kPi / 180.0;

int floor_div(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

/// The downsampling block of a key: the blocks of FrontierCluster::downsampled (aligned to the
/// world origin in key space, cluster_geometry.cpp), packed into one integer.
std::uint64_t block_of(const octomap::OcTreeKey& key, int factor) {
  constexpr int kOffset = 1 << 20;
  auto axis = [&](int i) {
    return static_cast<std::uint64_t>(floor_div(key[i] - RayKeyTracer::kTreeMaxVal, factor) +
                                      kOffset);
  };
  return (axis(0) << 42) | (axis(1) << 21) | axis(2);
}

// The planner's model of a terrestrial viewpoint (ViewpointOptions::terrestrial_fov_upper_half).
vehicle::SensorModel terrestrial_view(const vehicle::SensorModel& aerial, bool upper_half) {
  vehicle::SensorModel m = vehicle::planning_fov(aerial, vehicle::Modality::kTerrestrial);
  if (!upper_half) m.v_center_deg = aerial.v_center_deg;  // the half about the horizon
  return m;
}

}  // namespace

FovGeometry::FovGeometry(const vehicle::SensorModel& sensor)
    : pinhole(sensor.projection == vehicle::Projection::kPinhole),
      all_yaws(vehicle::sees_every_yaw(sensor)),
      half_h_rad(std::min(kPi, 0.5 * sensor.h_fov_deg * kDegToRad)),
      cos_half_h(std::cos(half_h_rad)),
      tan_up(std::tan((sensor.v_center_deg + 0.5 * sensor.v_fov_deg) * kDegToRad)),
      tan_down(std::tan((0.5 * sensor.v_fov_deg - sensor.v_center_deg) * kDegToRad)) {}

std::optional<double> FovGeometry::yaw_half_width(const Eigen::Vector3d& offset) const {
  const double d_xy = std::sqrt(offset.x() * offset.x() + offset.y() * offset.y());
  // Above the sensor the upper bound holds, below it the lower one; a target level with the
  // sensor (to 10 um: cell centres are floats) is on the horizon, inside both.
  const double dz = std::abs(offset.z()) < 1e-5 ? 0.0 : std::abs(offset.z());
  const double tan_v = offset.z() >= 0.0 ? tan_up : tan_down;
  if (!pinhole) {
    // Azimuth x elevation grid: the elevation bound does not depend on yaw.
    if (dz > d_xy * tan_v) return std::nullopt;
    return all_yaws ? kPi : half_h_rad;
  }
  // Pinhole, level: forward = d_xy cos(delta); dz <= forward tan_v bounds |delta|.
  if (d_xy <= 0.0) return std::nullopt;
  if (dz > 0.0 && !(tan_v > 0.0)) return std::nullopt;
  const double ratio = dz > 0.0 ? dz / (d_xy * tan_v) : 0.0;
  if (ratio > 1.0) return std::nullopt;
  return ratio <= cos_half_h ? half_h_rad
                             : std::acos(ratio);  // acos(ratio) >= h/2 iff ratio <= cos
}

CoverageTargets make_targets(const OccupancyGrid& grid, const FrontierCluster& cluster,
                             const ViewpointOptions& options) {
  CoverageTargets t;
  const bool downsampled = options.use_downsampled && options.down_sample > 1;
  if (!downsampled) {
    t.cells = cluster.cells;
    t.weights.assign(t.cells.size(), 1);
  } else {
    // Weight of a representative = the cluster's cells in its block.
    std::vector<std::uint64_t> blocks;
    blocks.reserve(cluster.cells.size());
    for (const std::int32_t c : cluster.cells)
      blocks.push_back(block_of(grid.index_to_key(c), options.down_sample));
    std::sort(blocks.begin(), blocks.end());
    t.cells = cluster.downsampled;
    std::int64_t sum = 0;
    for (const std::int32_t c : t.cells) {
      const std::uint64_t b = block_of(grid.index_to_key(c), options.down_sample);
      const auto range = std::equal_range(blocks.begin(), blocks.end(), b);
      const auto n = static_cast<std::int32_t>(range.second - range.first);
      t.weights.push_back(n);
      sum += n;
    }
    if (sum != cluster.size() ||
        std::find(t.weights.begin(), t.weights.end(), 0) != t.weights.end()) {
      throw std::invalid_argument(
          "cluster " + std::to_string(cluster.id) + ": its " +
          std::to_string(cluster.downsampled.size()) +
          " downsampled cells do not match viewpoint option down_sample = " +
          std::to_string(options.down_sample) + " (block weights sum to " + std::to_string(sum) +
          ", cluster has " + std::to_string(cluster.size()) + " cells)");
    }
  }
  t.centres.reserve(t.cells.size());
  for (const std::int32_t c : t.cells) t.centres.push_back(grid.index_to_coord(c).cast<float>());
  t.total_weight = 0;
  for (const std::int32_t w : t.weights) t.total_weight += w;
  return t;
}

std::optional<double> fov_yaw_half_width(const vehicle::SensorModel& sensor,
                                         const Eigen::Vector3d& offset) {
  return FovGeometry(sensor).yaw_half_width(offset);
}

bool in_field_of_view(const vehicle::SensorModel& sensor, const Eigen::Vector3d& offset,
                      double yaw_rad) {
  const auto half_width = fov_yaw_half_width(sensor, offset);
  if (!half_width) return false;
  const YawWindow w{0, std::atan2(offset.y(), offset.x()), *half_width};
  return window_contains(w, yaw_rad);
}

VisibilityEvaluator::VisibilityEvaluator(const OccupancyGrid& grid,
                                         const vehicle::SensorModel& aerial_sensor,
                                         const ViewpointOptions& options)
    : grid_(grid),
      aerial_sensor_(aerial_sensor),
      terrestrial_sensor_(terrestrial_view(aerial_sensor, options.terrestrial_fov_upper_half)),
      aerial_fov_(aerial_sensor_),
      terrestrial_fov_(terrestrial_sensor_),
      options_(options) {
  options_.validate();
  if (!(aerial_sensor.max_range_m > 0.0))
    throw std::invalid_argument("sensor '" + aerial_sensor.name +
                                "' max_range_m must be > 0, got " +
                                std::to_string(aerial_sensor.max_range_m));
  if (!(aerial_sensor.h_fov_deg > 0.0) || !(aerial_sensor.v_fov_deg > 0.0) ||
      aerial_sensor.v_fov_deg >= 180.0 ||
      (aerial_sensor.projection == vehicle::Projection::kPinhole &&
       aerial_sensor.h_fov_deg >= 180.0))
    throw std::invalid_argument("sensor '" + aerial_sensor.name + "' has an impossible FoV " +
                                std::to_string(aerial_sensor.h_fov_deg) + " x " +
                                std::to_string(aerial_sensor.v_fov_deg) + " deg");
}

std::optional<CellState> VisibilityEvaluator::first_not_free(const Eigen::Vector3f& from,
                                                             const Eigen::Vector3f& to,
                                                             std::int32_t skip) const {
  // The map's index walk (RayKeyTracer::trace_indices, computeRayKeys' cells as grid indices,
  // clipped to the grid). It has no early exit; after the first cell found the visits only
  // count steps, which is still cheaper than the key walk with its per-step key checks.
  std::optional<CellState> found;
  const std::int32_t strides[3] = {grid_.stride(0), grid_.stride(1), grid_.stride(2)};
  grid_.tracer().trace_indices(from, to, grid_.key_box(), strides, [&](std::int32_t index) {
    if (found || index == skip) return;
    const CellState st = grid_.state(index);
    if (st != CellState::kFree) found = st;
  });
  return found;
}

bool VisibilityEvaluator::line_of_sight(const Eigen::Vector3f& from,
                                        const Eigen::Vector3f& to) const {
  // Both ends inside the grid: the segment stays inside (the box is convex), so the walk
  // visits every cell.
  const KeyBox& box = grid_.key_box();
  const auto k_from = grid_.coord_to_key(from.cast<double>());
  const auto k_to = grid_.coord_to_key(to.cast<double>());
  if (!k_from || !k_to || !box.contains(*k_from) || !box.contains(*k_to)) return false;
  return !first_not_free(from, to);
}

bool VisibilityEvaluator::reveals(const Eigen::Vector3f& from, std::int32_t frontier_cell) const {
  const Eigen::Vector3f at = grid_.index_to_coord(frontier_cell).cast<float>();
  if (!line_of_sight(from, at)) return false;
  // The beam through the cell, continued three cells: entering unknown space right behind it
  // (a view along the frontier's normal, or oblique to a sheet of frontier cells) reveals it.
  const Eigen::Vector3f d = at - from;
  const float len = d.norm();
  if (len > 0.0f) {
    const float extend = 3.0f * static_cast<float>(grid_.resolution()) / len;
    if (first_not_free(at, at + d * extend, frontier_cell) == CellState::kUnknown) return true;
  }
  // Else a ray to one of its unknown 6-neighbours that meets unknown space before anything
  // occupied (the walk ends before the neighbour: all free reaches it): it makes the cell's
  // unknown side, or the unknown next to it, known.
  const Eigen::Vector3i cell = grid_.index_to_cell(frontier_cell);
  const Eigen::Vector3i& dims = grid_.dims();
  for (int axis = 0; axis < 3; ++axis) {
    for (const int step : {-1, 1}) {
      const int c = cell[axis] + step;
      if (c < 0 || c >= dims[axis]) continue;
      const std::int32_t n = frontier_cell + step * grid_.stride(axis);
      if (grid_.state(n) != CellState::kUnknown) continue;
      if (first_not_free(from, grid_.index_to_coord(n).cast<float>()) != CellState::kOccupied)
        return true;
    }
  }
  return false;
}

void VisibilityEvaluator::fov_windows(const Eigen::Vector3d& position, vehicle::Modality modality,
                                      const CoverageTargets& targets,
                                      std::vector<YawWindow>& out) const {
  out.clear();
  const FovGeometry& fov = modality == vehicle::Modality::kAerial ? aerial_fov_ : terrestrial_fov_;
  const double range = sensor(modality).max_range_m;
  const double range_sq = range * range;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const Eigen::Vector3d offset = targets.centres[i].cast<double>() - position;
    if (offset.squaredNorm() > range_sq) continue;
    const auto half_width = fov.yaw_half_width(offset);
    if (!half_width) continue;
    // A 360 deg sensor's window holds every yaw: its azimuth is never read.
    const double azimuth = fov.all_yaws ? 0.0 : std::atan2(offset.y(), offset.x());
    out.push_back({static_cast<std::int32_t>(i), azimuth, *half_width});
  }
}

void VisibilityEvaluator::keep_in_sight(const Eigen::Vector3d& position,
                                        const CoverageTargets& targets,
                                        std::vector<YawWindow>& windows) const {
  const Eigen::Vector3f from = position.cast<float>();
  const bool reveal = options_.reveal_unknown_side;
  const auto end = std::remove_if(windows.begin(), windows.end(), [&](const YawWindow& w) {
    const auto i = static_cast<std::size_t>(w.target);
    return reveal ? !reveals(from, targets.cells[i]) : !line_of_sight(from, targets.centres[i]);
  });
  windows.erase(end, windows.end());
}

void VisibilityEvaluator::yaw_windows(const Eigen::Vector3d& position, vehicle::Modality modality,
                                      const CoverageTargets& targets,
                                      std::vector<YawWindow>& out) const {
  fov_windows(position, modality, targets, out);  // the cheap tests before the rays
  keep_in_sight(position, targets, out);
}

YawChoice VisibilityEvaluator::choose_yaw(std::span<const YawWindow> windows,
                                          vehicle::Modality modality,
                                          std::span<const std::int32_t> weights,
                                          double reference_yaw_rad) const {
  if (vehicle::sees_every_yaw(sensor(modality))) {
    YawChoice choice{wrap_angle(reference_yaw_rad), 0};  // any yaw sees the same: face the cluster
    for (const YawWindow& w : windows) choice.ig += weights[static_cast<std::size_t>(w.target)];
    return choice;
  }
  YawChoice choice =
      best_yaw(windows, weights, reference_yaw_rad, options_.yaw_step_deg * kDegToRad);
  choice.ig = std::max(0, choice.ig);
  return choice;
}

ViewpointCoverage VisibilityEvaluator::coverage_from(const Eigen::Vector3d& position,
                                                     vehicle::Modality modality,
                                                     std::span<const YawWindow> visible_windows,
                                                     const CoverageTargets& targets,
                                                     double reference_yaw_rad) const {
  const YawChoice choice =
      choose_yaw(visible_windows, modality, targets.weights, reference_yaw_rad);
  ViewpointCoverage result;
  result.viewpoint.position = position;
  result.viewpoint.yaw_rad = choice.yaw_rad;
  result.viewpoint.modality = modality;
  result.viewpoint.ig = choice.ig;
  for (const YawWindow& w : visible_windows)
    if (window_contains(w, choice.yaw_rad)) result.visible.push_back(w.target);
  return result;
}

ViewpointCoverage VisibilityEvaluator::evaluate(const Eigen::Vector3d& position,
                                                vehicle::Modality modality,
                                                const CoverageTargets& targets,
                                                double reference_yaw_rad) const {
  std::vector<YawWindow> windows;
  yaw_windows(position, modality, targets, windows);
  return coverage_from(position, modality, windows, targets, reference_yaw_rad);
}

}  // namespace tabv::algorithms
