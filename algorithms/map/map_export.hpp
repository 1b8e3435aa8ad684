#pragma once
// The robot's map as an OctoMap file (`map.bt` in the run folder, CONTRACTS.md) that octovis
// and the other OctoMap tools open.

#include <octomap/OcTree.h>

#include <filesystem>
#include <memory>

#include "algorithms/map/occupancy_grid.hpp"

namespace tabv::algorithms {

/// An OcTree of the grid's resolution holding every known cell with its log-odds
/// (setNodeValue, then updateInnerOccupancy and prune); unknown cells have no node. The
/// tree's sensor model is the grid's (prob_hit, prob_miss, clamping, occupancy threshold).
[[nodiscard]] std::unique_ptr<octomap::OcTree> to_octree(const OccupancyGrid& grid);

/// Writes to_octree(grid) with OcTree::writeBinary (the maximum-likelihood .bt format: each
/// known cell free or occupied) to `path`, atomically: to `path` + ".tmp", then renamed.
/// Throws std::runtime_error naming the path when the file cannot be written.
void write_octomap_bt(const OccupancyGrid& grid, const std::filesystem::path& path);

}  // namespace tabv::algorithms
