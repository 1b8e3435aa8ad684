#include "algorithms/inflation/inflated_views.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tabv::algorithms {
namespace {

/// Cell offsets whose centres lie within `radius_m` of the centre cell's.
std::vector<Eigen::Vector3i> ball(double radius_m, double resolution_m) {
  const double r = radius_m / resolution_m + 1e-9;
  const int n = static_cast<int>(std::floor(r));
  std::vector<Eigen::Vector3i> offsets;
  for (int dz = -n; dz <= n; ++dz)
    for (int dy = -n; dy <= n; ++dy)
      for (int dx = -n; dx <= n; ++dx)
        if (dx * dx + dy * dy + dz * dz <= r * r) offsets.emplace_back(dx, dy, dz);
  return offsets;
}

/// An xy disc of `radius_m` repeated over dz in [-(height_cells - 1), 0]: the cells where a
/// body standing there (height_cells tall) would come within the radius of the centre cell.
std::vector<Eigen::Vector3i> body_kernel(double radius_m, double resolution_m, int height_cells) {
  const double r = radius_m / resolution_m + 1e-9;
  const int n = static_cast<int>(std::floor(r));
  std::vector<Eigen::Vector3i> offsets;
  for (int dz = -(height_cells - 1); dz <= 0; ++dz)
    for (int dy = -n; dy <= n; ++dy)
      for (int dx = -n; dx <= n; ++dx)
        if (dx * dx + dy * dy <= r * r) offsets.emplace_back(dx, dy, dz);
  return offsets;
}

}  // namespace

void InflationOptions::validate() const {
  if (!(aerial_radius_m >= 0.0))
    throw std::invalid_argument(
        "InflationOptions.aerial_radius_m = " + std::to_string(aerial_radius_m) + ": must be >= 0");
  if (!(terrestrial_radius_m >= 0.0))
    throw std::invalid_argument("InflationOptions.terrestrial_radius_m = " +
                                std::to_string(terrestrial_radius_m) + ": must be >= 0");
}

InflatedViews::InflatedViews(const OccupancyGrid& grid, const GroundSegments& ground,
                             const InflationOptions& options)
    : grid_(grid), ground_(ground), options_(options) {
  options_.validate();
  if (&ground.grid() != &grid)
    throw std::invalid_argument("InflatedViews: the ground segments belong to another grid");
  const double res = grid_.resolution();
  aerial_ball_ = ball(options_.aerial_radius_m, res);
  body_kernel_ = body_kernel(options_.terrestrial_radius_m, res, ground_.headroom_cells());
  const auto n = static_cast<std::size_t>(grid_.cell_count());
  aerial_count_.assign(n, 0);
  body_count_.assign(n, 0);
  applied_.assign(n, 0);
  for (std::int32_t i = 0; i < grid_.cell_count(); ++i)
    if (grid_.state(i) == CellState::kOccupied) refresh(i);
}

std::uint8_t InflatedViews::wanted(std::int32_t index) const {
  if (grid_.state(index) != CellState::kOccupied) return 0;
  const Eigen::Vector3i c = grid_.index_to_cell(index);
  // Supports ground (the cell directly above is a ground cell): not inflated (Fig. 3(b)).
  const bool support = c.z() + 1 < grid_.dims().z() && ground_.is_ground(index + grid_.stride(2));
  return support ? kAerial : kAerial | kBody;
}

void InflatedViews::apply(std::int32_t index, std::uint8_t what, int sign) {
  const Eigen::Vector3i c = grid_.index_to_cell(index);
  auto add = [&](const std::vector<Eigen::Vector3i>& offsets, std::vector<std::uint16_t>& count) {
    for (const Eigen::Vector3i& o : offsets) {
      const Eigen::Vector3i n = c + o;
      if (!grid_.contains_cell(n)) continue;
      auto& v = count[static_cast<std::size_t>(grid_.cell_to_index(n))];
      v = static_cast<std::uint16_t>(v + sign);
    }
  };
  if (what & kAerial) add(aerial_ball_, aerial_count_);
  if (what & kBody) add(body_kernel_, body_count_);
}

void InflatedViews::refresh(std::int32_t index) {
  const std::uint8_t want = wanted(index);
  const std::uint8_t has = applied_[index];
  if (want == has) return;
  apply(index, has & static_cast<std::uint8_t>(~want), -1);
  apply(index, want & static_cast<std::uint8_t>(~has), +1);
  applied_[index] = want;
}

void InflatedViews::update(const MapUpdate& map_update, const GroundUpdate& ground_update) {
  for (const std::int32_t i : map_update.changed) refresh(i);
  // A ground cell appearing or vanishing changes the kernel of the cell below it.
  const std::int32_t sz = grid_.stride(2);
  for (const std::int32_t i : ground_update.changed)
    if (grid_.index_to_cell(i).z() > 0) refresh(i - sz);
}

bool InflatedViews::aerial_line_free(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  const auto end = grid_.coord_to_index(b);
  if (!end || !grid_.coord_to_index(a) || !aerial_free(*end)) return false;
  bool free = true;
  const bool ok =
      grid_.tracer().trace(a.cast<float>(), b.cast<float>(), [&](const octomap::OcTreeKey& k) {
        free = grid_.contains(k) && aerial_free(grid_.key_to_index(k));
        return free;
      });
  return ok && free;
}

}  // namespace tabv::algorithms
