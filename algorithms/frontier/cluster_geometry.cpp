#include "algorithms/frontier/cluster_geometry.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <limits>
#include <utility>

namespace tabv::algorithms {
namespace {

int floor_div(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

/// A cell with its centre, computed once per region (index_to_coord divides).
struct CellPoint {
  std::int32_t index;
  Eigen::Vector3d p;
};

std::vector<CellPoint> to_points(const OccupancyGrid& grid, std::span<const std::int32_t> cells) {
  std::vector<CellPoint> points;
  points.reserve(cells.size());
  for (const std::int32_t c : cells) points.push_back({c, grid.index_to_coord(c)});
  return points;
}

Eigen::Vector3d mean_of(const std::vector<CellPoint>& points) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const CellPoint& c : points) sum += c.p;
  return sum / static_cast<double>(points.size());
}

/// downsample_cells on points (ascending by index in, ascending out).
std::vector<std::int32_t> downsample(const OccupancyGrid& grid, const std::vector<CellPoint>& points,
                                     int factor) {
  std::vector<std::int32_t> result;
  if (factor <= 1) {
    for (const CellPoint& c : points) result.push_back(c.index);
    return result;
  }
  // Block of a cell: floor((key - 32768) / factor) per axis, i.e. world-aligned blocks,
  // numbered over the points' block box.
  std::vector<Eigen::Vector3i> block(points.size());
  Eigen::Vector3i lo = Eigen::Vector3i::Constant(std::numeric_limits<int>::max());
  Eigen::Vector3i hi = Eigen::Vector3i::Constant(std::numeric_limits<int>::min());
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (int a = 0; a < 3; ++a) {
      const int key = grid.tracer().coord_to_key_unchecked(points[i].p[a]) - RayKeyTracer::kTreeMaxVal;
      block[i][a] = floor_div(key, factor);
    }
    lo = lo.cwiseMin(block[i]);
    hi = hi.cwiseMax(block[i]);
  }
  const Eigen::Vector3i span = hi - lo + Eigen::Vector3i::Ones();
  std::vector<std::int64_t> number(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3i b = block[i] - lo;
    number[i] = b.x() + std::int64_t{span.x()} * (b.y() + std::int64_t{span.y()} * b.z());
  }
  // Group the points by block: a dense table when the block box is small (the usual case
  // for a cluster), else a sort. `slot[i]` = the group of point i, groups numbered densely.
  std::vector<std::int32_t> slot(points.size());
  std::int32_t groups = 0;
  const std::int64_t volume = std::int64_t{span.x()} * span.y() * span.z();
  if (volume <= 4 * static_cast<std::int64_t>(points.size()) + 1024) {
    std::vector<std::int32_t> table(static_cast<std::size_t>(volume), -1);
    for (std::size_t i = 0; i < points.size(); ++i) {
      std::int32_t& g = table[static_cast<std::size_t>(number[i])];
      if (g < 0) g = groups++;
      slot[i] = g;
    }
  } else {
    std::vector<std::int64_t> sorted = number;
    std::sort(sorted.begin(), sorted.end());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    for (std::size_t i = 0; i < points.size(); ++i)
      slot[i] = static_cast<std::int32_t>(std::lower_bound(sorted.begin(), sorted.end(), number[i]) -
                                          sorted.begin());
    groups = static_cast<std::int32_t>(sorted.size());
  }
  std::vector<Eigen::Vector3d> centroid(static_cast<std::size_t>(groups), Eigen::Vector3d::Zero());
  std::vector<std::int32_t> count(static_cast<std::size_t>(groups), 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    centroid[slot[i]] += points[i].p;
    ++count[slot[i]];
  }
  for (std::int32_t g = 0; g < groups; ++g) centroid[g] /= static_cast<double>(count[g]);
  // Nearest cell to its block's centroid; points ascend by index, so a strict < keeps the
  // lower index on ties.
  std::vector<std::int32_t> best(static_cast<std::size_t>(groups), -1);
  std::vector<double> best_d(static_cast<std::size_t>(groups), 0.0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::int32_t g = slot[i];
    const double d = (points[i].p - centroid[g]).squaredNorm();
    if (best[g] < 0 || d < best_d[g]) {
      best[g] = static_cast<std::int32_t>(i);
      best_d[g] = d;
    }
  }
  result.reserve(best.size());
  for (const std::int32_t i : best) result.push_back(points[i].index);
  std::sort(result.begin(), result.end());
  return result;
}

void split_recursive(const OccupancyGrid& grid, std::vector<CellPoint> points,
                     const FrontierOptions& options, std::vector<FrontierPiece>& out) {
  FrontierPiece piece;
  piece.mean = mean_of(points);
  piece.downsampled = downsample(grid, points, options.down_sample);
  const Eigen::Vector2d mean_xy = piece.mean.head<2>();
  const double limit_sq = options.max_cluster_radius_xy_m * options.max_cluster_radius_xy_m;
  std::vector<Eigen::Vector2d> sampled;
  bool too_large = false;
  for (const std::int32_t c : piece.downsampled) {
    sampled.push_back(grid.index_to_coord(c).head<2>() - mean_xy);
    too_large |= sampled.back().squaredNorm() > limit_sq;
  }
  auto keep = [&] {
    for (const CellPoint& c : points) piece.cells.push_back(c.index);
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

}  // namespace

Eigen::Vector3d cells_mean(const OccupancyGrid& grid, std::span<const std::int32_t> cells) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const std::int32_t c : cells) sum += grid.index_to_coord(c);
  return sum / static_cast<double>(cells.size());
}

std::vector<std::int32_t> downsample_cells(const OccupancyGrid& grid,
                                           std::span<const std::int32_t> cells, int factor) {
  std::vector<std::int32_t> sorted(cells.begin(), cells.end());
  std::sort(sorted.begin(), sorted.end());
  return downsample(grid, to_points(grid, sorted), factor);
}

namespace {

/// One pass over a cluster's cells: covariance about `mean`, bbox of the centres, and the
/// orientation evidence per axis (sum over 6-neighbours of direction x {+1 free, -1 unknown}).
struct ClusterStats {
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  Eigen::AlignedBox3d bbox;
  Eigen::Vector3d side = Eigen::Vector3d::Zero();
};

ClusterStats cluster_stats(const OccupancyGrid& grid, std::span<const std::int32_t> cells,
                           const Eigen::Vector3d& mean) {
  ClusterStats st;
  const Eigen::Vector3i& dims = grid.dims();
  for (const std::int32_t c : cells) {
    const Eigen::Vector3i cell = grid.index_to_cell(c);
    const Eigen::Vector3d p = grid.key_to_coord(grid.cell_to_key(cell));
    st.bbox.extend(p);
    const Eigen::Vector3d d = p - mean;
    st.cov += d * d.transpose();
    for (int axis = 0; axis < 3; ++axis) {
      for (const int dir : {-1, 1}) {
        const int n = cell[axis] + dir;
        if (n < 0 || n >= dims[axis]) continue;
        const CellState s = grid.state(c + dir * grid.stride(axis));
        st.side[axis] += dir * (s == CellState::kFree ? 1.0 : (s == CellState::kUnknown ? -1.0 : 0.0));
      }
    }
  }
  return st;
}

Eigen::Vector3d normal_from(const ClusterStats& st) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(st.cov);
  const Eigen::Vector3d normal = solver.eigenvectors().col(0).normalized();  // smallest eigenvalue
  return normal.dot(st.side) < 0.0 ? Eigen::Vector3d(-normal) : normal;
}

}  // namespace

Eigen::Vector3d oriented_normal(const OccupancyGrid& grid, std::span<const std::int32_t> cells,
                                const Eigen::Vector3d& mean) {
  return normal_from(cluster_stats(grid, cells, mean));
}

std::vector<FrontierPiece> split_cluster_xy(const OccupancyGrid& grid, std::vector<std::int32_t> cells,
                                            const FrontierOptions& options) {
  std::vector<FrontierPiece> pieces;
  if (cells.empty()) return pieces;
  std::sort(cells.begin(), cells.end());
  split_recursive(grid, to_points(grid, cells), options, pieces);
  return pieces;
}

FrontierCluster make_cluster(const OccupancyGrid& grid, int id, FrontierPiece piece) {
  FrontierCluster cluster;
  cluster.id = id;
  cluster.cells = std::move(piece.cells);
  cluster.downsampled = std::move(piece.downsampled);
  cluster.mean = piece.mean;
  const ClusterStats st = cluster_stats(grid, cluster.cells, cluster.mean);
  cluster.bbox = st.bbox;
  cluster.normal = normal_from(st);
  return cluster;
}

}  // namespace tabv::algorithms
