#pragma once
// Geometry of a frontier cluster: mean, box, downsampled cells, PCA normal, and FUEL's split
// of large clusters along their first principal axis (Sec. IV-A; FUEL's splitHorizontally).

#include <cstdint>
#include <span>
#include <vector>

#include "algorithms/frontier/frontier_cluster.hpp"
#include "algorithms/map/occupancy_grid.hpp"

namespace tabv::algorithms {

/// Centroid of the cells' centres, metres. Precondition: cells not empty.
[[nodiscard]] Eigen::Vector3d cells_mean(const OccupancyGrid& grid,
                                         std::span<const std::int32_t> cells);

/// One representative per block of `factor`^3 cells (blocks aligned to the world origin in
/// key space: floor((key - 32768) / factor) per axis): the block's cell nearest the centroid
/// of its cells, ties to the lower index. Returned ascending; factor <= 1 returns the cells.
[[nodiscard]] std::vector<std::int32_t> downsample_cells(const OccupancyGrid& grid,
                                                         std::span<const std::int32_t> cells,
                                                         int factor);

/// The least-variance eigenvector of the cells' covariance (Eigen::SelfAdjointEigenSolver),
/// flipped so that the cells' free 6-neighbours lie on its positive side and their unknown
/// 6-neighbours on its negative side, in sum (i.e. it points toward known space).
[[nodiscard]] Eigen::Vector3d oriented_normal(const OccupancyGrid& grid,
                                              std::span<const std::int32_t> cells);

/// FUEL's horizontal split, recursively: while some downsampled cell of a piece lies more than
/// options.max_cluster_radius_xy_m from the piece's mean in xy, cut the piece in two by the
/// sign of (cell - mean) . first principal axis of the downsampled cells' xy covariance.
/// Returns one cluster per piece (id -1; cells ascending, mean, bbox,
/// downsampled with options.down_sample, oriented normal), in a deterministic order.
[[nodiscard]] std::vector<FrontierCluster> split_cluster_xy(const OccupancyGrid& grid,
                                                            std::vector<std::int32_t> cells,
                                                            const FrontierOptions& options);

}  // namespace tabv::algorithms
