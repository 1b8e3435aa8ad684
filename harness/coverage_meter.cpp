#include "harness/coverage_meter.hpp"

#include <algorithm>
#include <cmath>

namespace tabv::harness {

CoverageMeter::CoverageMeter(const scenarios::GroundTruth& truth,
                             const algorithms::OccupancyGrid& map)
    : weight_(static_cast<std::size_t>(map.cell_count()), 0),
      counted_(static_cast<std::size_t>(map.cell_count()), 0),
      total_(static_cast<std::int64_t>(truth.explorable_count)) {
  const double r = truth.resolution_m;
  for (int z = 0; z < truth.dims.z(); ++z)
    for (int y = 0; y < truth.dims.y(); ++y)
      for (int x = 0; x < truth.dims.x(); ++x) {
        const std::size_t i = x + static_cast<std::size_t>(truth.dims.x()) *
                                      (y + static_cast<std::size_t>(truth.dims.y()) * z);
        if (!truth.explorable[i]) continue;
        const Eigen::Vector3d centre =
            truth.origin + r * Eigen::Vector3d(x + 0.5, y + 0.5, z + 0.5);
        // A voxel outside the map's box can never be observed: it stays in the denominator.
        if (const auto cell = map.coord_to_index(centre))
          ++weight_[static_cast<std::size_t>(*cell)];
      }
}

void CoverageMeter::add(const algorithms::MapUpdate& update, const algorithms::OccupancyGrid& map) {
  for (const std::int32_t cell : update.changed) {
    const auto c = static_cast<std::size_t>(cell);
    if (counted_[c] || !map.is_known(cell)) continue;
    counted_[c] = 1;
    observed_ += weight_[c];
  }
}

RegionCount region_count(const scenarios::GroundTruth& truth,
                         const algorithms::OccupancyGrid& map, const Eigen::AlignedBox3d& box) {
  const double r = truth.resolution_m;
  // The voxel range whose centres can lie in the box (clamped to the grid).
  auto first = [&](double lo, double origin) { return std::max(0, static_cast<int>(std::floor((lo - origin) / r - 0.5))); };
  auto last = [&](double hi, double origin, int dim) {
    return std::min(dim - 1, static_cast<int>(std::ceil((hi - origin) / r - 0.5)));
  };
  std::int64_t all = 0, seen = 0;
  for (int z = first(box.min().z(), truth.origin.z()); z <= last(box.max().z(), truth.origin.z(), truth.dims.z()); ++z)
    for (int y = first(box.min().y(), truth.origin.y()); y <= last(box.max().y(), truth.origin.y(), truth.dims.y()); ++y)
      for (int x = first(box.min().x(), truth.origin.x()); x <= last(box.max().x(), truth.origin.x(), truth.dims.x()); ++x) {
        const std::size_t i = x + static_cast<std::size_t>(truth.dims.x()) *
                                      (y + static_cast<std::size_t>(truth.dims.y()) * z);
        if (!truth.explorable[i]) continue;
        const Eigen::Vector3d centre = truth.origin + r * Eigen::Vector3d(x + 0.5, y + 0.5, z + 0.5);
        if (!box.contains(centre)) continue;
        ++all;
        if (const auto cell = map.coord_to_index(centre); cell && map.is_known(*cell)) ++seen;
      }
  return {all, seen};
}

std::optional<double> region_coverage(const scenarios::GroundTruth& truth,
                                      const algorithms::OccupancyGrid& map,
                                      const std::vector<Eigen::AlignedBox3d>& boxes) {
  RegionCount sum;
  for (const auto& box : boxes) {
    const RegionCount c = region_count(truth, map, box);
    sum.explorable += c.explorable;
    sum.observed += c.observed;
  }
  if (sum.explorable == 0) return std::nullopt;
  return static_cast<double>(sum.observed) / static_cast<double>(sum.explorable);
}

double CoverageMeter::coverage() const {
  return total_ > 0 ? static_cast<double>(observed_) / static_cast<double>(total_) : 0.0;
}

}  // namespace tabv::harness
