#include "harness/coverage_meter.hpp"

namespace tabv::harness {
namespace {

/// Calls f(centre) for the centre of every explorable truth voxel.
template <class F>
void for_each_explorable_centre(const scenarios::GroundTruth& truth, F&& f) {
  const double r = truth.resolution_m;
  for (int z = 0; z < truth.dims.z(); ++z)
    for (int y = 0; y < truth.dims.y(); ++y)
      for (int x = 0; x < truth.dims.x(); ++x) {
        const std::size_t i = x + static_cast<std::size_t>(truth.dims.x()) *
                                      (y + static_cast<std::size_t>(truth.dims.y()) * z);
        if (truth.explorable[i])
          f(Eigen::Vector3d(truth.origin + r * Eigen::Vector3d(x + 0.5, y + 0.5, z + 0.5)));
      }
}

}  // namespace

CoverageMeter::CoverageMeter(const scenarios::GroundTruth& truth,
                             const algorithms::OccupancyGrid& map)
    : weight_(static_cast<std::size_t>(map.cell_count()), 0),
      counted_(static_cast<std::size_t>(map.cell_count()), 0),
      total_(static_cast<std::int64_t>(truth.explorable_count)) {
  for_each_explorable_centre(truth, [&](const Eigen::Vector3d& centre) {
    // A voxel outside the map's box can never be observed: it stays in the denominator.
    if (const auto cell = map.coord_to_index(centre)) ++weight_[static_cast<std::size_t>(*cell)];
  });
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
  RegionCount c;
  for_each_explorable_centre(truth, [&](const Eigen::Vector3d& centre) {
    if (!box.contains(centre)) return;
    ++c.explorable;
    if (const auto cell = map.coord_to_index(centre); cell && map.is_known(*cell)) ++c.observed;
  });
  return c;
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
