#include "harness/coverage_meter.hpp"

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

double CoverageMeter::coverage() const {
  return total_ > 0 ? static_cast<double>(observed_) / static_cast<double>(total_) : 0.0;
}

}  // namespace tabv::harness
