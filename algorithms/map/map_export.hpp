#pragma once
// The robot's map as an OctoMap file (`map.bt` in the run folder, CONTRACTS.md) that octovis
// and the other OctoMap tools open.

#include <octomap/OcTree.h>

#include <filesystem>
#include <memory>
#include <ostream>

#include "algorithms/map/occupancy_grid.hpp"

namespace tabv::algorithms {

/// An OcTree of the grid's resolution holding every known cell with its log-odds
/// (setNodeValue, then updateInnerOccupancy and prune); unknown cells have no node. The
/// tree's sensor model is the grid's (prob_hit, prob_miss, clamping, occupancy threshold).
[[nodiscard]] std::unique_ptr<octomap::OcTree> to_octree(const OccupancyGrid& grid);

/// Writes to_octree(grid) with OcTree::writeBinary (the maximum-likelihood .bt format: each
/// known cell free or occupied) to `out` (the harness writes files atomically:
/// harness/atomic_file.hpp). Throws std::runtime_error when the stream fails.
void write_octomap_bt(const OccupancyGrid& grid, std::ostream& out);

}  // namespace tabv::algorithms
