#include "algorithms/frontier/cluster_geometry.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <limits>
#include <utility>

#include "algorithms/frontier/sort_indices.hpp"

namespace tabv::algorithms {
namespace {

/// A cell of a region with what the geometry needs, computed once per region: index_to_cell
/// and the block division are the costly parts of a cluster's geometry.
struct CellPoint {
  std::int32_t index;
  Eigen::Vector3i cell;   ///< local grid coordinates
  Eigen::Vector3i block;  ///< downsampling block, world-aligned
  Eigen::Vector3d p;      ///< centre, metres
};

/// floor(a / b) for b > 0.
int floor_div(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

/// Points of cells given ascending.
std::vector<CellPoint> to_points(const OccupancyGrid& grid, std::span<const std::int32_t> cells,
                                 int factor) {
  std::vector<CellPoint> points;
  points.reserve(cells.size());
  const int f = std::max(factor, 1);
  for (const std::int32_t c : cells) {
    CellPoint pt;
    pt.index = c;
    pt.cell = grid.index_to_cell(c);
    const octomap::OcTreeKey key = grid.cell_to_key(pt.cell);
    for (int a = 0; a < 3; ++a) pt.block[a] = floor_div(key[a] - RayKeyTracer::kTreeMaxVal, f);
    pt.p = grid.key_to_coord(key);
    points.push_back(pt);
  }
  return points;
}

Eigen::Vector3d mean_of(const std::vector<CellPoint>& points) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const CellPoint& c : points) sum += c.p;
  return sum / static_cast<double>(points.size());
}

/// downsample_cells on points (ascending by index in, ascending out).
std::vector<std::int32_t> downsample(const std::vector<CellPoint>& points, int factor) {
  std::vector<std::int32_t> result;
  if (factor <= 1) {
    for (const CellPoint& c : points) result.push_back(c.index);
    return result;
  }
  Eigen::Vector3i lo = Eigen::Vector3i::Constant(std::numeric_limits<int>::max());
  Eigen::Vector3i hi = Eigen::Vector3i::Constant(std::numeric_limits<int>::min());
  for (const CellPoint& c : points) {
    lo = lo.cwiseMin(c.block);
    hi = hi.cwiseMax(c.block);
  }
  const Eigen::Vector3i span = hi - lo + Eigen::Vector3i::Ones();
  const std::int64_t volume = std::int64_t{span.x()} * span.y() * span.z();
  auto number = [&](const CellPoint& c) {
    const Eigen::Vector3i b = c.block - lo;
    return b.x() + std::int64_t{span.x()} * (b.y() + std::int64_t{span.y()} * b.z());
  };
  // Group the points by block: through a dense table over the block box when it is small
  // (the usual case for a cluster), else through the sorted list of block numbers.
  std::vector<std::int32_t> group(points.size());
  std::int32_t groups = 0;
  if (volume <= 4 * static_cast<std::int64_t>(points.size()) + 1024) {
    std::vector<std::int32_t> table(static_cast<std::size_t>(volume), -1);
    for (std::size_t i = 0; i < points.size(); ++i) {
      std::int32_t& g = table[static_cast<std::size_t>(number(points[i]))];
      if (g < 0) g = groups++;
      group[i] = g;
    }
  } else {
    std::vector<std::int64_t> numbers;
    numbers.reserve(points.size());
    for (const CellPoint& c : points) numbers.push_back(number(c));
    std::vector<std::int64_t> sorted = numbers;
    std::sort(sorted.begin(), sorted.end());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    for (std::size_t i = 0; i < points.size(); ++i)
      group[i] = static_cast<std::int32_t>(
          std::lower_bound(sorted.begin(), sorted.end(), numbers[i]) - sorted.begin());
    groups = static_cast<std::int32_t>(sorted.size());
  }
  std::vector<Eigen::Vector3d> centroid(static_cast<std::size_t>(groups), Eigen::Vector3d::Zero());
  std::vector<std::int32_t> count(static_cast<std::size_t>(groups), 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    centroid[group[i]] += points[i].p;
    ++count[group[i]];
  }
  for (std::int32_t g = 0; g < groups; ++g) centroid[g] /= static_cast<double>(count[g]);
  // Nearest cell to its block's centroid; points ascend by index, so a strict < keeps the
  // lower index on ties.
  std::vector<std::int32_t> best(static_cast<std::size_t>(groups), -1);
  std::vector<double> best_d(static_cast<std::size_t>(groups), 0.0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::int32_t g = group[i];
    const double d = (points[i].p - centroid[g]).squaredNorm();
    if (best[g] < 0 || d < best_d[g]) {
      best[g] = static_cast<std::int32_t>(i);
      best_d[g] = d;
    }
  }
  result.reserve(best.size());
  for (const std::int32_t i : best) result.push_back(points[i].index);
  sort_indices(result);
  return result;
}

/// Covariance about `mean`, bbox of the centres, and orientation evidence per axis (sum over
/// 6-neighbours of direction x {+1 free, -1 unknown, 0 occupied}) -> bbox and oriented normal.
void finish_geometry(const OccupancyGrid& grid, const std::vector<CellPoint>& points,
                     FrontierCluster& cluster) {
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  Eigen::Vector3d side = Eigen::Vector3d::Zero();
  cluster.bbox.setEmpty();
  const Eigen::Vector3i& dims = grid.dims();
  for (const CellPoint& c : points) {
    cluster.bbox.extend(c.p);
    const Eigen::Vector3d d = c.p - cluster.mean;
    cov += d * d.transpose();
    for (int axis = 0; axis < 3; ++axis) {
      for (const int dir : {-1, 1}) {
        const int n = c.cell[axis] + dir;
        if (n < 0 || n >= dims[axis]) continue;
        const CellState s = grid.state(c.index + dir * grid.stride(axis));
        side[axis] += dir * (s == CellState::kFree ? 1.0 : (s == CellState::kUnknown ? -1.0 : 0.0));
      }
    }
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
  const Eigen::Vector3d normal = solver.eigenvectors().col(0).normalized();  // smallest eigenvalue
  cluster.normal = normal.dot(side) < 0.0 ? Eigen::Vector3d(-normal) : normal;
}

void split_recursive(const OccupancyGrid& grid, std::vector<CellPoint> points,
                     const FrontierOptions& options, std::vector<FrontierCluster>& out) {
  FrontierCluster piece;
  piece.mean = mean_of(points);
  piece.downsampled = downsample(points, options.down_sample);
  const Eigen::Vector2d mean_xy = piece.mean.head<2>();
  const double limit_sq = options.max_cluster_radius_xy_m * options.max_cluster_radius_xy_m;
  std::vector<Eigen::Vector2d> sampled;
  sampled.reserve(piece.downsampled.size());
  bool too_large = false;
  for (const std::int32_t c : piece.downsampled) {
    sampled.push_back(grid.index_to_coord(c).head<2>() - mean_xy);
    too_large |= sampled.back().squaredNorm() > limit_sq;
  }
  auto keep = [&] {
    piece.cells.reserve(points.size());
    for (const CellPoint& c : points) piece.cells.push_back(c.index);
    finish_geometry(grid, points, piece);
    out.push_back(std::move(piece));
  };
  if (!too_large) return keep();

  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2d& d : sampled) cov += d * d.transpose();
  cov /= static_cast<double>(sampled.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(cov);
  const Eigen::Vector2d first_pc = solver.eigenvectors().col(1);  // eigenvalues ascending

  std::vector<CellPoint> positive, negative;
  for (const CellPoint& c : points)
    ((c.p.head<2>() - mean_xy).dot(first_pc) >= 0.0 ? positive : negative).push_back(c);
  if (positive.empty() || negative.empty()) return keep();  // degenerate: cannot cut further
  split_recursive(grid, std::move(positive), options, out);
  split_recursive(grid, std::move(negative), options, out);
}

std::vector<std::int32_t> sorted_copy(std::span<const std::int32_t> cells) {
  std::vector<std::int32_t> sorted(cells.begin(), cells.end());
  std::sort(sorted.begin(), sorted.end());
  return sorted;
}

}  // namespace

Eigen::Vector3d cells_mean(const OccupancyGrid& grid, std::span<const std::int32_t> cells) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const std::int32_t c : cells) sum += grid.index_to_coord(c);
  return sum / static_cast<double>(cells.size());
}

std::vector<std::int32_t> downsample_cells(const OccupancyGrid& grid,
                                           std::span<const std::int32_t> cells, int factor) {
  return downsample(to_points(grid, sorted_copy(cells), factor), factor);
}

Eigen::Vector3d oriented_normal(const OccupancyGrid& grid, std::span<const std::int32_t> cells) {
  FrontierCluster c;
  const std::vector<CellPoint> points = to_points(grid, sorted_copy(cells), 1);
  c.mean = mean_of(points);
  finish_geometry(grid, points, c);
  return c.normal;
}

std::vector<FrontierCluster> split_cluster_xy(const OccupancyGrid& grid,
                                              std::vector<std::int32_t> cells,
                                              const FrontierOptions& options) {
  std::vector<FrontierCluster> pieces;
  if (cells.empty()) return pieces;
  sort_indices(cells);
  split_recursive(grid, to_points(grid, cells, options.down_sample), options, pieces);
  return pieces;
}

}  // namespace tabv::algorithms
