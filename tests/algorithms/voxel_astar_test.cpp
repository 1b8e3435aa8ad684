#include "algorithms/paths/voxel_astar.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <random>
#include <vector>

#include "algorithms/voxel_world.hpp"

namespace tabv::algorithms {
namespace {

using test::centre;
using test::VoxelPainter;

/// Shortest 26-connected grid path between cell centres: with |d| sorted a >= b >= c,
/// c sqrt(3) + (b - c) sqrt(2) + (a - b), in cells.
double octile3(Eigen::Vector3i d) {
  int v[3] = {std::abs(d.x()), std::abs(d.y()), std::abs(d.z())};
  std::sort(v, v + 3, std::greater<>());
  return v[2] * std::sqrt(3.0) + (v[1] - v[2]) * std::sqrt(2.0) + (v[0] - v[1]);
}

/// A map, its ground and views (no inflation unless asked), and a searcher.
struct World {
  OccupancyGrid grid;
  std::unique_ptr<GroundSegments> ground;
  std::unique_ptr<InflatedViews> views;
  explicit World(OccupancyGrid g) : grid(std::move(g)) {}
  VoxelAstar finish(const InflationOptions& inflation = {0.0, 0.0}, VoxelSearchOptions o = {}) {
    ground = std::make_unique<GroundSegments>(grid);
    views = std::make_unique<InflatedViews>(grid, *ground, inflation);
    return VoxelAstar(*views, o);
  }
};

TEST(VoxelAstarTest, AerialLengthsInFreeSpaceAreThe26ConnectedOptimum) {
  World w(test::make_grid(20, 20, 20));
  VoxelPainter(w.grid).free({{0, 0, 0}, {19, 19, 19}}).apply(w.grid);
  VoxelAstar astar = w.finish();
  const Eigen::Vector3i from(2, 3, 4);
  for (const Eigen::Vector3i to : {Eigen::Vector3i(17, 3, 4), Eigen::Vector3i(12, 8, 4),
                                   Eigen::Vector3i(15, 9, 18), Eigen::Vector3i(2, 19, 0)}) {
    const VoxelPath p = astar.aerial(centre(from), centre(to));
    ASSERT_EQ(p.status, SearchStatus::kFound);
    EXPECT_NEAR(p.length_m, 0.1 * octile3(to - from), 1e-5);
    EXPECT_EQ(p.cells.front(), w.grid.cell_to_index(from));
    EXPECT_EQ(p.cells.back(), w.grid.cell_to_index(to));
  }
  // Off-centre ends add their straight offsets to the cell centres.
  const VoxelPath p = astar.aerial(centre(from) + Eigen::Vector3d(0.03, 0, 0), centre({12, 3, 4}));
  EXPECT_NEAR(p.length_m, 1.0 + 0.03, 1e-5);
}

TEST(VoxelAstarTest, AerialPathAroundAWallHasTheHandComputedLength) {
  // One layer (2-D): a wall at x = 10 for y = 0..14; from (5, 5) to (15, 5) around its end.
  World w(test::make_grid(20, 20, 1));
  VoxelPainter(w.grid)
      .free({{0, 0, 0}, {19, 19, 0}})
      .occupied({{10, 0, 0}, {10, 14, 0}})
      .apply(w.grid);
  VoxelAstar astar = w.finish({0.0, 0.0}, {.box_margin_m = 2.0});
  const VoxelPath p = astar.aerial(centre({5, 5, 0}), centre({15, 5, 0}));
  ASSERT_EQ(p.status, SearchStatus::kFound);
  // 20 moves in y are unavoidable (up to y = 15 and back); 10 of them also cover the x span.
  EXPECT_NEAR(p.length_m, 0.1 * (10.0 + 10.0 * std::sqrt(2.0)), 1e-5);
  // With inflation 0.1 m the path must pass y >= 16 around the wall's inflated end.
  World wi(test::make_grid(20, 20, 1));
  VoxelPainter(wi.grid)
      .free({{0, 0, 0}, {19, 19, 0}})
      .occupied({{10, 0, 0}, {10, 14, 0}})
      .apply(wi.grid);
  VoxelAstar inflated = wi.finish({0.1, 0.0}, {.box_margin_m = 2.0});
  const VoxelPath q = inflated.aerial(centre({5, 5, 0}), centre({15, 5, 0}));
  ASSERT_EQ(q.status, SearchStatus::kFound);
  // Up 11 and down 11; x 10: 10 diagonals + 12 straight moves.
  EXPECT_NEAR(q.length_m, 0.1 * (12.0 + 10.0 * std::sqrt(2.0)), 1e-5);
}

TEST(VoxelAstarTest, ReportsBudgetNoPathAndBadEndpoints) {
  World w(test::make_grid(20, 20, 1));
  VoxelPainter(w.grid)
      .free({{0, 0, 0}, {14, 19, 0}})
      .occupied({{10, 0, 0}, {10, 19, 0}})
      .apply(w.grid);
  VoxelAstar astar = w.finish({0.0, 0.0}, {.max_expansions = 5});
  // Budget: 5 expansions cannot cross 8 cells.
  VoxelPath p = astar.aerial(centre({1, 5, 0}), centre({9, 5, 0}));
  EXPECT_EQ(p.status, SearchStatus::kBudgetExhausted);
  EXPECT_EQ(p.expansions, 5);
  astar.set_max_expansions(100000);
  p = astar.aerial(centre({1, 5, 0}), centre({9, 5, 0}));
  EXPECT_EQ(p.status, SearchStatus::kFound);
  // A full wall: no path.
  p = astar.aerial(centre({5, 5, 0}), centre({12, 5, 0}));
  EXPECT_EQ(p.status, SearchStatus::kNoPath);
  // Goal unknown (x >= 15 never observed) or occupied: bad endpoint.
  EXPECT_EQ(astar.aerial(centre({5, 5, 0}), centre({17, 5, 0})).status, SearchStatus::kBadEndpoint);
  EXPECT_EQ(astar.aerial(centre({5, 5, 0}), centre({10, 5, 0})).status, SearchStatus::kBadEndpoint);
}

TEST(VoxelAstarTest, TerrestrialPathFollowsTheFloorAroundAWall) {
  // Floor z = 0; a wall at x = 10, y = 0..14, z = 1..5; sensor positions as the ends.
  World w(test::make_grid(24, 24, 6));
  VoxelPainter(w.grid)
      .free({{0, 0, 1}, {23, 23, 5}})
      .occupied({{0, 0, 0}, {23, 23, 0}})
      .occupied({{10, 0, 1}, {10, 14, 5}})
      .apply(w.grid);
  VoxelAstar astar = w.finish({0.0, 0.0}, {.box_margin_m = 2.0});
  const GroundSegments& ground = *w.ground;
  const std::int32_t s = w.grid.cell_to_index({5, 5, 1}), g = w.grid.cell_to_index({15, 5, 1});
  ASSERT_TRUE(ground.is_ground(s) && ground.is_ground(g));
  const VoxelPath p = astar.terrestrial(ground.sensor_position(s), ground.sensor_position(g));
  ASSERT_EQ(p.status, SearchStatus::kFound);
  EXPECT_NEAR(p.length_m, 0.1 * (10.0 + 10.0 * std::sqrt(2.0)), 1e-5);
  for (const std::int32_t c : p.cells) EXPECT_TRUE(ground.is_ground(c));
  // A point hovering 1 m above the floor descends to it: the descent is part of the length.
  const Eigen::Vector3d above = ground.sensor_position(s) + Eigen::Vector3d(0, 0, 0.2);
  EXPECT_NEAR(astar.terrestrial(above, ground.sensor_position(g)).length_m, p.length_m + 0.2, 1e-5);
}

TEST(VoxelAstarTest, TerrestrialEndsOnDifferentSegmentsHaveNoPath) {
  // Floor and a platform at z = 3 over x >= 12 (a 0.3 m step, above the 0.1 m step height).
  World w(test::make_grid(24, 12, 8));
  VoxelPainter(w.grid)
      .free({{0, 0, 1}, {23, 11, 7}})
      .occupied({{0, 0, 0}, {23, 11, 0}})
      .occupied({{12, 0, 1}, {23, 11, 3}})
      .apply(w.grid);
  VoxelAstar astar = w.finish();
  const GroundSegments& ground = *w.ground;
  const std::int32_t s = w.grid.cell_to_index({5, 5, 1}), g = w.grid.cell_to_index({18, 5, 4});
  ASSERT_TRUE(ground.is_ground(s));
  ASSERT_TRUE(ground.is_ground(g));
  EXPECT_EQ(astar.terrestrial(ground.sensor_position(s), ground.sensor_position(g)).status,
            SearchStatus::kDifferentSegments);
  EXPECT_EQ(astar.aerial(ground.sensor_position(s), ground.sensor_position(g)).status,
            SearchStatus::kFound);
  // No ground below a point in mid-air within the drop limit: bad endpoint.
  VoxelAstar short_drop(*w.views, {.terrestrial_max_drop_m = 0.1});
  EXPECT_EQ(short_drop.terrestrial(centre({5, 5, 7}), ground.sensor_position(s)).status,
            SearchStatus::kBadEndpoint);
}

/// Dijkstra over every cell of the box [lo, hi] that is free (the goal always enterable), 26
/// neighbours at their Euclidean lengths: the search's optimum, by brute force. -1: no path.
double box_dijkstra(const OccupancyGrid& grid, const Eigen::Vector3i& from, const Eigen::Vector3i& to,
                    const Eigen::Vector3i& lo, const Eigen::Vector3i& hi) {
  std::vector<double> dist(static_cast<std::size_t>(grid.cell_count()),
                           std::numeric_limits<double>::infinity());
  using Item = std::pair<double, std::int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const std::int32_t goal = grid.cell_to_index(to);
  dist[grid.cell_to_index(from)] = 0.0;
  open.push({0.0, grid.cell_to_index(from)});
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (d > dist[u]) continue;
    if (u == goal) return d;
    const Eigen::Vector3i c = grid.index_to_cell(u);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const Eigen::Vector3i n = c + Eigen::Vector3i(dx, dy, dz);
          if (n == c || (n.array() < lo.array()).any() || (n.array() > hi.array()).any()) continue;
          const std::int32_t v = grid.cell_to_index(n);
          if (v != goal && grid.state(v) != CellState::kFree) continue;
          const double nd = d + 0.1 * std::sqrt(double(dx * dx + dy * dy + dz * dz));
          if (nd < dist[v]) {
            dist[v] = nd;
            open.push({nd, v});
          }
        }
  }
  return -1.0;
}

TEST(VoxelAstarTest, AWallAcrossTheBoxIsNoPathAndEverythingElseMatchesBruteForce) {
  // Random worlds: a full wall across one axis between the ends, its door (2 x 2 cells) inside
  // or outside the search box, and 8% of the other cells occupied. Where the door lies outside
  // the box the search proves there is no path without expanding a cell; every outcome (found
  // or not, and the length) is the box-restricted optimum of a plain Dijkstra.
  std::mt19937 rng(7);
  const int n[3] = {16, 14, 10};
  int walled = 0, found = 0;
  for (int trial = 0; trial < 60; ++trial) {
    World w(test::make_grid(n[0], n[1], n[2]));
    const int axis = trial % 3, plane = n[axis] / 2;
    Eigen::Vector3i door, a, b;
    for (int k = 0; k < 3; ++k) {
      door[k] = std::uniform_int_distribution<int>(0, n[k] - 2)(rng);
      a[k] = std::uniform_int_distribution<int>(0, n[k] - 1)(rng);
      b[k] = std::uniform_int_distribution<int>(0, n[k] - 1)(rng);
    }
    a[axis] = std::uniform_int_distribution<int>(0, plane - 1)(rng);
    b[axis] = std::uniform_int_distribution<int>(plane + 1, n[axis] - 1)(rng);
    const auto in_door = [&](const Eigen::Vector3i& c) {
      for (int k = 0; k < 3; ++k)
        if (k != axis && (c[k] < door[k] || c[k] > door[k] + 1)) return false;
      return true;
    };
    VoxelPainter paint(w.grid);
    paint.free({{0, 0, 0}, {n[0] - 1, n[1] - 1, n[2] - 1}});
    for (int z = 0; z < n[2]; ++z)
      for (int y = 0; y < n[1]; ++y)
        for (int x = 0; x < n[0]; ++x) {
          const Eigen::Vector3i c(x, y, z);
          const bool wall = c[axis] == plane && !in_door(c);
          const bool clutter = c[axis] != plane && c != a && c != b &&
                               std::uniform_int_distribution<int>(0, 99)(rng) < 8;
          if (wall || clutter) paint.occupied_cell(c);
        }
    paint.apply(w.grid);
    VoxelAstar astar = w.finish({0.0, 0.0}, {.max_expansions = 1000000, .box_margin_m = 0.2});
    const VoxelPath p = astar.aerial(centre(a), centre(b));
    // The box: the ends' cells grown by 2 cells, inside the grid.
    const Eigen::Vector3i lo = (a.cwiseMin(b).array() - 2).max(0).matrix();
    const Eigen::Vector3i hi =
        (a.cwiseMax(b).array() + 2).min(Eigen::Array3i(n[0] - 1, n[1] - 1, n[2] - 1)).matrix();
    const double reference = box_dijkstra(w.grid, a, b, lo, hi);
    SCOPED_TRACE("trial " + std::to_string(trial));
    if (reference < 0.0) {
      ASSERT_EQ(p.status, SearchStatus::kNoPath);
      if (p.expansions == 0) ++walled;
    } else {
      ASSERT_EQ(p.status, SearchStatus::kFound);
      EXPECT_NEAR(p.length_m, reference, 1e-4);
      ++found;
    }
  }
  // Both kinds of outcome occur, and the walls whose door is outside the box are the proofs.
  EXPECT_GE(walled, 10);
  EXPECT_GE(found, 10);
}

TEST(VoxelAstarTest, TerrestrialWallAcrossTheBoxIsNoPathWithoutExpansions) {
  // Floor z = 0; a wall at x = 10 over y = 0..21 with a door at y = 22..23 (far outside a
  // 0.2 m box around the two ends at y = 5): the ground path exists, but not inside the box.
  World w(test::make_grid(24, 24, 6));
  VoxelPainter(w.grid)
      .free({{0, 0, 1}, {23, 23, 5}})
      .occupied({{0, 0, 0}, {23, 23, 0}})
      .occupied({{10, 0, 1}, {10, 21, 5}})
      .apply(w.grid);
  const std::int32_t s = w.grid.cell_to_index({5, 5, 1}), g = w.grid.cell_to_index({15, 5, 1});
  VoxelAstar narrow = w.finish({0.0, 0.0}, {.box_margin_m = 0.2});
  const GroundSegments& ground = *w.ground;
  VoxelPath p = narrow.terrestrial(ground.sensor_position(s), ground.sensor_position(g));
  EXPECT_EQ(p.status, SearchStatus::kNoPath);
  EXPECT_EQ(p.expansions, 0);
  VoxelAstar wide(*w.views, {.box_margin_m = 2.0});
  p = wide.terrestrial(ground.sensor_position(s), ground.sensor_position(g));
  ASSERT_EQ(p.status, SearchStatus::kFound);
  EXPECT_NEAR(p.length_m, 0.1 * (24.0 + 10.0 * std::sqrt(2.0)), 1e-5);  // via y = 22, back
}

}  // namespace
}  // namespace tabv::algorithms
