#include "algorithms/map/map_export.hpp"

#include <stdexcept>
#include <string>
#include <system_error>

namespace tabv::algorithms {

std::unique_ptr<octomap::OcTree> to_octree(const OccupancyGrid& grid) {
  auto tree = std::make_unique<octomap::OcTree>(grid.resolution());
  const OccupancyGridOptions& o = grid.options();
  tree->setProbHit(o.prob_hit);
  tree->setProbMiss(o.prob_miss);
  tree->setClampingThresMin(o.clamping_thres_min);
  tree->setClampingThresMax(o.clamping_thres_max);
  tree->setOccupancyThres(o.occupancy_thres);
  for (std::int32_t i = 0; i < grid.cell_count(); ++i) {
    if (!grid.is_known(i)) continue;
    tree->setNodeValue(grid.index_to_key(i), grid.log_odds(i), /*lazy_eval=*/true);
  }
  tree->updateInnerOccupancy();
  tree->prune();
  return tree;
}

void write_octomap_bt(const OccupancyGrid& grid, const std::filesystem::path& path) {
  const std::unique_ptr<octomap::OcTree> tree = to_octree(grid);
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  if (!tree->writeBinary(tmp.string())) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw std::runtime_error("cannot write OctoMap file '" + tmp.string() + "'");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw std::runtime_error("cannot rename '" + tmp.string() + "' to '" + path.string() +
                             "': " + ec.message());
  }
}

}  // namespace tabv::algorithms
