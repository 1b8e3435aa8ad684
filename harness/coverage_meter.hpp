#pragma once
// Coverage as CONTRACTS.md defines it: the observed fraction of the scene's explorable volume,
// measured against the ground truth (never against the map's own idea of what exists). A truth
// voxel counts as observed once the map cell holding its centre is known (free or occupied).
// Incremental: each map update's changed cells add their weight once.

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <vector>

#include "algorithms/map/occupancy_grid.hpp"
#include "scenarios/truth.hpp"

namespace tabv::harness {

class CoverageMeter {
 public:
  /// Precomputes, per map cell, how many explorable truth voxels have their centre in it.
  CoverageMeter(const scenarios::GroundTruth& truth, const algorithms::OccupancyGrid& map);

  /// Counts the cells of `update` that became known. Call once per map update, in order.
  void add(const algorithms::MapUpdate& update, const algorithms::OccupancyGrid& map);

  /// Observed explorable voxels / all explorable voxels, in [0, 1].
  [[nodiscard]] double coverage() const;
  [[nodiscard]] std::int64_t observed_voxels() const { return observed_; }

 private:
  std::vector<std::uint16_t> weight_;  ///< per map cell: explorable truth voxels in it
  std::vector<std::uint8_t> counted_;  ///< per map cell: already counted
  std::int64_t observed_ = 0;
  std::int64_t total_ = 0;
};

/// The explorable truth voxels whose centres lie in a box, and how many of them are observed
/// (the same rule as CoverageMeter: the map cell holding the centre is known).
struct RegionCount {
  std::int64_t explorable = 0;
  std::int64_t observed = 0;
};
[[nodiscard]] RegionCount region_count(const scenarios::GroundTruth& truth,
                                       const algorithms::OccupancyGrid& map,
                                       const Eigen::AlignedBox3d& box);

/// The observed share over several boxes together; nullopt when they hold no explorable voxel.
[[nodiscard]] std::optional<double> region_coverage(const scenarios::GroundTruth& truth,
                                                    const algorithms::OccupancyGrid& map,
                                                    const std::vector<Eigen::AlignedBox3d>& boxes);

}  // namespace tabv::harness
