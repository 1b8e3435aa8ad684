#include "algorithms/viewpoint/raw_viewpoints.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>
#include <unordered_map>

namespace tabv::algorithms {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

/// Minimum-spacing filter over a hash of spacing-sized buckets.
class SpacingFilter {
 public:
  explicit SpacingFilter(double spacing_m) : spacing_(spacing_m) {}

  /// Accepts `p` (and remembers it) unless an accepted point lies closer than the spacing.
  bool accept(const Eigen::Vector3d& p) {
    if (spacing_ <= 0.0) return true;
    const Eigen::Vector3i b = bucket(p);
    const double limit_sq = spacing_ * spacing_;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = buckets_.find(pack(b + Eigen::Vector3i(dx, dy, dz)));
          if (it == buckets_.end()) continue;
          for (const Eigen::Vector3d& q : it->second)
            if ((q - p).squaredNorm() < limit_sq) return false;
        }
    buckets_[pack(b)].push_back(p);
    return true;
  }

 private:
  [[nodiscard]] Eigen::Vector3i bucket(const Eigen::Vector3d& p) const {
    return (p / spacing_).array().floor().cast<int>();
  }
  static std::int64_t pack(const Eigen::Vector3i& b) {
    constexpr std::int64_t kOffset = 1 << 20;
    return ((b.x() + kOffset) << 42) | ((b.y() + kOffset) << 21) | (b.z() + kOffset);
  }

  double spacing_;
  std::unordered_map<std::int64_t, std::vector<Eigen::Vector3d>> buckets_;
};

}  // namespace

bool aerial_position_valid(const OccupancyGrid& grid, const ViewpointWorld& world,
                           const Eigen::Vector3d& p) {
  return grid.state(p) == CellState::kFree && !world.aerial_blocked(p);
}

bool terrestrial_position_valid(const OccupancyGrid& grid, const ViewpointWorld& world,
                                const Eigen::Vector3d& p) {
  return grid.state(p) == CellState::kFree && !world.terrestrial_blocked(p);
}

std::vector<double> aerial_azimuths(const Eigen::Vector3d& normal,
                                    const ViewpointOptions& options) {
  std::vector<double> azimuths;
  const double step = options.aerial_azimuth_step_deg * kDegToRad;
  const Eigen::Vector2d n_xy = normal.head<2>();
  if (n_xy.norm() < options.min_normal_xy) {
    const int count =
        std::max(1, static_cast<int>(std::ceil(2.0 * std::numbers::pi / step - 1e-9)));
    for (int k = 0; k < count; ++k) azimuths.push_back(k * step);
    return azimuths;
  }
  const double centre = std::atan2(n_xy.y(), n_xy.x());
  const int half = static_cast<int>(
      std::floor(options.aerial_azimuth_half_range_deg / options.aerial_azimuth_step_deg + 1e-9));
  for (int k = -half; k <= half; ++k) {
    // phi = 180 deg: -180 and +180 are the same azimuth; keep one.
    if (k == half && k > 0 && 2.0 * half * step >= 2.0 * std::numbers::pi - 1e-9) break;
    azimuths.push_back(centre + k * step);
  }
  return azimuths;
}

std::vector<Eigen::Vector3d> sample_aerial_positions(const OccupancyGrid& grid,
                                                     const ViewpointWorld& world,
                                                     const FrontierCluster& cluster,
                                                     const ViewpointOptions& options) {
  // Heights: mean z + (j - (L-1)/2) * step, clamped into the grid's box (half a voxel in).
  const double res = grid.resolution();
  const double z_lo = grid.box().min().z() + 0.5 * res;
  const double z_hi = grid.box().max().z() - 0.5 * res;
  std::vector<double> heights;
  for (int j = 0; j < options.aerial_height_layers; ++j) {
    const double offset =
        (j - 0.5 * (options.aerial_height_layers - 1)) * options.aerial_height_step_m;
    const double z = std::clamp(cluster.mean.z() + offset, z_lo, std::max(z_lo, z_hi));
    if (std::none_of(heights.begin(), heights.end(),
                     [&](double h) { return std::abs(h - z) < 1e-9; }))
      heights.push_back(z);
  }
  const std::vector<double> azimuths = aerial_azimuths(cluster.normal, options);

  std::vector<Eigen::Vector3d> positions;
  const int rings = options.aerial_rings;
  for (int i = 0; i < rings; ++i) {
    const double r =
        rings == 1
            ? 0.5 * (options.aerial_radius_min_m + options.aerial_radius_max_m)
            : options.aerial_radius_min_m +
                  i * (options.aerial_radius_max_m - options.aerial_radius_min_m) / (rings - 1);
    for (const double az : azimuths) {
      for (const double z : heights) {
        const Eigen::Vector3d p(cluster.mean.x() + r * std::cos(az),
                                cluster.mean.y() + r * std::sin(az), z);
        if (aerial_position_valid(grid, world, p)) positions.push_back(p);
      }
    }
  }
  return positions;
}

std::vector<Eigen::Vector3d> sample_terrestrial_positions(const OccupancyGrid& grid,
                                                          const ViewpointWorld& world,
                                                          const FrontierCluster& cluster,
                                                          const ViewpointOptions& options,
                                                          double max_view_dz_m) {
  const double radius = options.terrestrial_radius_m;
  const double height = options.terrestrial_sensor_height_m;
  // Sensor heights that can see the cluster: its box widened by the view band, within the
  // sphere around the mean.
  const double z_lo = std::max(cluster.mean.z() - radius, cluster.bbox.min().z() - max_view_dz_m);
  const double z_hi = std::min(cluster.mean.z() + radius, cluster.bbox.max().z() + max_view_dz_m);
  if (z_lo > z_hi) return {};
  // Ground cells whose viewpoint can lie in that band (lowered by the sensor height, padded
  // by a voxel), asked row by row over the disc of the radius rather than its square box.
  const double res = grid.resolution();
  std::vector<std::int32_t> ground;
  const double row0 = grid.index_to_coord(0).y();  // centre of the grid's first row
  const int first = static_cast<int>(std::floor((cluster.mean.y() - radius - res - row0) / res));
  const int last = static_cast<int>(std::ceil((cluster.mean.y() + radius + res - row0) / res));
  for (int row = first; row <= last; ++row) {
    const double y = row0 + row * res;
    const double dy = std::max(0.0, std::abs(y - cluster.mean.y()) - 0.5 * res);
    if (dy > radius) continue;
    const double half = std::sqrt(radius * radius - dy * dy) + res;
    world.ground_cells_in(
        Eigen::AlignedBox3d(
            Eigen::Vector3d(cluster.mean.x() - half, y - 0.25 * res, z_lo - height - res),
            Eigen::Vector3d(cluster.mean.x() + half, y + 0.25 * res, z_hi - height + res)),
        ground);
  }

  std::vector<std::tuple<double, std::int32_t, Eigen::Vector3d>> near;  // (dist^2, cell, p)
  const double radius_sq = radius * radius;
  for (const std::int32_t cell : ground) {
    const Eigen::Vector3d c = grid.index_to_coord(cell);
    const Eigen::Vector3d p(c.x(), c.y(), world.ground_surface_z(cell) + height);
    const double d_sq = (p - cluster.mean).squaredNorm();
    if (d_sq > radius_sq || p.z() < z_lo || p.z() > z_hi) continue;
    if (!terrestrial_position_valid(grid, world, p)) continue;
    near.emplace_back(d_sq, cell, p);
  }
  std::sort(near.begin(), near.end(), [](const auto& a, const auto& b) {
    return std::tie(std::get<0>(a), std::get<1>(a)) < std::tie(std::get<0>(b), std::get<1>(b));
  });

  std::vector<Eigen::Vector3d> positions;
  SpacingFilter spacing(options.terrestrial_min_spacing_m);
  for (const auto& [d_sq, cell, p] : near)
    if (spacing.accept(p)) positions.push_back(p);
  return positions;
}

}  // namespace tabv::algorithms
