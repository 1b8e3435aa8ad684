// Incremental frontiers and clusters against brute force after every update.

#include "algorithms/frontier/frontier_finder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "algorithms/synthetic_scans.hpp"

namespace tabv::algorithms {
namespace {

using Eigen::Vector3d;
using Eigen::Vector3i;

std::vector<std::uint8_t> brute_force_frontier(const OccupancyGrid& grid) {
  std::vector<std::uint8_t> f(grid.cell_count(), 0);
  for (int z = 0; z < grid.dims().z(); ++z)
    for (int y = 0; y < grid.dims().y(); ++y)
      for (int x = 0; x < grid.dims().x(); ++x) {
        const Vector3i c(x, y, z);
        if (grid.state(grid.cell_to_index(c)) != CellState::kFree) continue;
        bool unknown_next = false;
        for (int axis = 0; axis < 3; ++axis)
          for (int d : {-1, 1}) {
            Vector3i n = c;
            n[axis] += d;
            if (grid.contains_cell(n) && grid.state(grid.cell_to_index(n)) == CellState::kUnknown)
              unknown_next = true;
          }
        f[grid.cell_to_index(c)] = unknown_next ? 1 : 0;
      }
  return f;
}

/// 26-connected components of the cells with mask == 1, each sorted, sorted by first cell.
std::vector<std::vector<std::int32_t>> components(const OccupancyGrid& grid,
                                                  std::vector<std::uint8_t> mask) {
  std::vector<std::vector<std::int32_t>> result;
  for (std::int32_t s = 0; s < grid.cell_count(); ++s) {
    if (!mask[s]) continue;
    std::vector<std::int32_t> comp{s};
    mask[s] = 0;
    for (std::size_t h = 0; h < comp.size(); ++h) {
      const Vector3i c = grid.index_to_cell(comp[h]);
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const Vector3i n = c + Vector3i(dx, dy, dz);
            if (!grid.contains_cell(n)) continue;
            const std::int32_t ni = grid.cell_to_index(n);
            if (mask[ni]) {
              mask[ni] = 0;
              comp.push_back(ni);
            }
          }
    }
    std::sort(comp.begin(), comp.end());
    result.push_back(std::move(comp));
  }
  std::sort(result.begin(), result.end());
  return result;
}

/// Every invariant the finder promises, checked against brute force.
void expect_consistent(const FrontierFinder& finder, const OccupancyGrid& grid,
                       const std::string& when) {
  SCOPED_TRACE(when);
  const std::vector<std::uint8_t> truth = brute_force_frontier(grid);
  std::int32_t count = 0;
  for (std::int32_t i = 0; i < grid.cell_count(); ++i) {
    ASSERT_EQ(finder.is_frontier(i), truth[i] != 0) << "frontier flag of cell " << i;
    ASSERT_EQ(finder.is_grouped(i), truth[i] != 0) << "grouping of cell " << i;
    count += truth[i];
  }
  ASSERT_EQ(finder.frontier_count(), count);

  // Clusters: disjoint, frontier, ascending ids, geometry from their cells.
  std::vector<std::uint8_t> rest = truth;  // frontier cells not in a cluster
  int last_id = -1;
  for (const FrontierCluster& c : finder.clusters()) {
    ASSERT_GT(c.id, last_id);
    last_id = c.id;
    ASSERT_FALSE(c.cells.empty());
    ASSERT_TRUE(std::is_sorted(c.cells.begin(), c.cells.end()));
    Vector3d sum = Vector3d::Zero();
    for (const std::int32_t cell : c.cells) {
      ASSERT_TRUE(rest[cell]) << "cell " << cell << " in cluster " << c.id
                              << " not frontier or shared";
      ASSERT_EQ(finder.cluster_id_of(cell), c.id);
      rest[cell] = 0;
      sum += grid.index_to_coord(cell);
    }
    ASSERT_TRUE(c.mean.isApprox(sum / c.cells.size(), 1e-9));
    ASSERT_NEAR(c.normal.norm(), 1.0, 1e-9);
    ASSERT_FALSE(c.downsampled.empty());
    ASSERT_EQ(finder.covered_count(c), 0);
  }
  // What is left are exactly the small regions: the maximal 26-connected groups of frontier
  // cells outside clusters, each below the minimum size.
  const auto expected_small = components(grid, rest);
  const auto small = finder.small_regions();
  ASSERT_EQ(small, expected_small);
  for (const auto& r : small) {
    ASSERT_LT(static_cast<int>(r.size()), finder.options().min_cluster_cells);
    for (const std::int32_t cell : r) ASSERT_EQ(finder.cluster_id_of(cell), -1);
  }
}

/// A scripted exploration of the small office: the robot walks and turns, pitching a little.
std::vector<Eigen::Isometry3d> scripted_poses() {
  std::vector<Eigen::Isometry3d> poses;
  for (int k = 0; k < 22; ++k) {
    const double t = k / 21.0;
    const Vector3d p = k < 11 ? Vector3d(0.6 + 2.0 * t, 0.8 + 3.0 * t, 0.9 + 0.4 * std::sin(3 * t))
                              : Vector3d(3.6 + 4.0 * (t - 0.5), 4.2 - 5.0 * (t - 0.5), 1.1);
    poses.push_back(test::sensor_pose(p, 1.3 * k, 0.25 * std::sin(2.0 * k)));
  }
  return poses;
}

class FrontierFinderTest : public ::testing::TestWithParam<int> {};

TEST_P(FrontierFinderTest, IncrementalEqualsBruteForceAfterEveryScan) {
  const test::BoxWorld world = test::small_office();
  OccupancyGrid grid(Eigen::AlignedBox3d(Vector3d(-0.2, -0.2, -0.2), Vector3d(6.2, 5.2, 2.7)));
  FrontierOptions options;
  options.min_cluster_cells = GetParam();
  FrontierFinder finder(grid, options);
  const vehicle::SensorModel depth = vehicle::sensor_by_name("depth");
  std::set<int> live;
  std::size_t max_removed = 0, removed_total = 0;
  int k = 0;
  for (const Eigen::Isometry3d& pose : scripted_poses()) {
    const FrontierUpdate fu = finder.update(grid.update(world.scan(pose, depth)));
    expect_consistent(finder, grid, "after scan " + std::to_string(k++));
    if (HasFatalFailure()) return;
    max_removed = std::max(max_removed, fu.removed.size());
    removed_total += fu.removed.size();
    for (const FrontierCluster& r : fu.removed) {
      EXPECT_EQ(live.erase(r.id), 1u) << "removed a cluster that was not live";
    }
    for (const int id : fu.added_ids) EXPECT_TRUE(live.insert(id).second);
    std::set<int> now;
    for (const auto& c : finder.clusters()) now.insert(c.id);
    EXPECT_EQ(now, live);
  }
  std::printf("[ figure   ] %zu clusters live, %zu removed (at most %zu in one update)\n",
              finder.clusters().size(), removed_total, max_removed);
  EXPECT_GE(max_removed, 2u);  // the sequence exercises several removals per update
  EXPECT_GT(finder.clusters().size(), 2u);
  EXPECT_GT(finder.frontier_count(), 1000);
  // A finder built from scratch on the final map sees the same frontier.
  const FrontierFinder fresh(grid, options);
  for (std::int32_t i = 0; i < grid.cell_count(); ++i)
    ASSERT_EQ(fresh.is_frontier(i), finder.is_frontier(i));
}

INSTANTIATE_TEST_SUITE_P(MinClusterCells, FrontierFinderTest, ::testing::Values(100, 15));

TEST(FrontierFinderDeterminismTest, SameScansGiveSameClustersAndIds) {
  auto run = [] {
    const test::BoxWorld world = test::small_office();
    OccupancyGrid grid(Eigen::AlignedBox3d(Vector3d(-0.2, -0.2, -0.2), Vector3d(6.2, 5.2, 2.7)));
    FrontierFinder finder(grid);
    for (const auto& pose : scripted_poses())
      finder.update(grid.update(world.scan(pose, vehicle::sensor_by_name("depth"))));
    return finder.clusters();
  };
  const auto a = run();
  const auto b = run();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, b[i].id);
    EXPECT_EQ(a[i].cells, b[i].cells);
    EXPECT_EQ(a[i].downsampled, b[i].downsampled);
    EXPECT_EQ(a[i].normal, b[i].normal);
  }
}

/// Marks every cell whose centre satisfies `pred` free (one update).
template <class Pred>
MapUpdate set_free(OccupancyGrid& grid, Pred pred) {
  std::vector<std::int32_t> cells;
  for (std::int32_t i = 0; i < grid.cell_count(); ++i)
    if (pred(grid.index_to_coord(i))) cells.push_back(i);
  return grid.update_cells(cells, {});
}

TEST(FrontierClusterTest, LongThinFrontierSplitsIntoPiecesWithinTheSizeLimit) {
  // A free bar 9 m x 0.3 m x 0.3 m in unknown space: its surface is one frontier region.
  OccupancyGrid grid2(Eigen::AlignedBox3d(Vector3d(0, 0, 0), Vector3d(10, 1.5, 1.5)));
  FrontierFinder incremental(grid2);
  incremental.update(set_free(grid2, [](const Vector3d& p) {
    return p.x() > 0.5 && p.x() < 9.5 && p.y() > 0.5 && p.y() < 0.8 && p.z() > 0.5 && p.z() < 0.8;
  }));
  expect_consistent(incremental, grid2, "bar");
  const auto& clusters = incremental.clusters();
  ASSERT_GE(clusters.size(), 4u);  // 9 m long, pieces at most ~4 m across
  std::int32_t total = 0;
  for (const FrontierCluster& c : clusters) {
    total += c.size();
    for (const std::int32_t d : c.downsampled)
      EXPECT_LE((grid2.index_to_coord(d).head<2>() - c.mean.head<2>()).norm(), 2.0 + 1e-9);
    EXPECT_LT(c.bbox.sizes().x(), 4.6);
  }
  EXPECT_EQ(total, incremental.frontier_count());
  EXPECT_EQ(total, 90 * 8 + 2);  // 90 cells long, 8 of the 9 cells of a 3 x 3 section + 2 ends
  // Built from scratch on the same map: the same pieces.
  const FrontierFinder fresh(grid2);
  ASSERT_EQ(fresh.clusters().size(), clusters.size());
  for (std::size_t i = 0; i < clusters.size(); ++i)
    EXPECT_EQ(fresh.clusters()[i].cells, clusters[i].cells);
}

TEST(FrontierClusterTest, NormalPointsTowardKnownSpace) {
  struct Case {
    int axis;
    bool free_below;  // free where coordinate < 1.5 (else where > 1.5)
  };
  for (const Case c : {Case{0, true}, Case{0, false}, Case{1, true}, Case{2, false}}) {
    OccupancyGrid grid(Eigen::AlignedBox3d(Vector3d(0, 0, 0), Vector3d(3, 3, 3)));
    FrontierFinder finder(grid);
    finder.update(set_free(
        grid, [&](const Vector3d& p) { return c.free_below ? p[c.axis] < 1.5 : p[c.axis] > 1.5; }));
    ASSERT_FALSE(finder.clusters().empty());
    const Vector3d expected = Vector3d::Unit(c.axis) * (c.free_below ? -1.0 : 1.0);
    std::int32_t cells = 0;
    for (const FrontierCluster& cl : finder.clusters()) {
      EXPECT_GT(cl.normal.dot(expected), 0.999)
          << "axis " << c.axis << " normal " << cl.normal.transpose();
      cells += cl.size();
    }
    EXPECT_EQ(cells, 900);  // one 30 x 30 sheet
  }
}

TEST(FrontierClusterTest, CoveredFractionRisesAsCellsAreObserved) {
  OccupancyGrid grid(Eigen::AlignedBox3d(Vector3d(0, 0, 0), Vector3d(3, 3, 3)));
  FrontierFinder finder(grid);
  finder.update(set_free(grid, [](const Vector3d& p) { return p.x() < 1.5; }));
  ASSERT_EQ(finder.clusters().size(), 1u);
  FrontierCluster goal = finder.clusters().front();  // the planner's copy
  EXPECT_EQ(goal.size(), 900);
  auto covered_fraction = [&] { return static_cast<double>(finder.covered_count(goal)) / goal.size(); };
  EXPECT_DOUBLE_EQ(covered_fraction(), 0.0);

  // Observe the unknown layer behind a third of the sheet (y < 1.0).
  FrontierUpdate fu = finder.update(
      set_free(grid, [](const Vector3d& p) { return p.x() > 1.5 && p.x() < 1.6 && p.y() < 1.0; }));
  ASSERT_EQ(fu.removed.size(), 1u);
  EXPECT_EQ(fu.removed[0].id, goal.id);
  EXPECT_NEAR(covered_fraction(), 1.0 / 3.0, 1e-12);
  EXPECT_EQ(finder.find(goal.id), nullptr);
  expect_consistent(finder, grid, "after a third");

  // Then two thirds: past Supp. 4's 50 % trigger.
  finder.update(
      set_free(grid, [](const Vector3d& p) { return p.x() > 1.5 && p.x() < 1.6 && p.y() < 2.0; }));
  EXPECT_NEAR(covered_fraction(), 2.0 / 3.0, 1e-12);
  EXPECT_GT(covered_fraction(), 0.5);
}

// FrontierCluster::track (issue 12 item 3): a cluster regrown after part of it stopped being
// frontier keeps the track of the one it continues, through several regrowings, while its id
// changes; a cluster split in two leaves the track to the piece sharing more cells (equal
// shares: the smaller id); a frontier that continues none starts its own track.
TEST(FrontierClusterTest, ARegrownClusterKeepsItsTrackAndASplitOneGivesItToOnePiece) {
  OccupancyGrid grid(Eigen::AlignedBox3d(Vector3d(0, 0, 0), Vector3d(4, 3, 3)));
  FrontierFinder finder(grid);
  // An occupied band in front of the sheet: its cells there have no unknown neighbour left.
  auto wall = [&grid](double y_lo, double y_hi) {
    std::vector<std::int32_t> cells;
    for (std::int32_t i = 0; i < grid.cell_count(); ++i) {
      const Vector3d p = grid.index_to_coord(i);
      if (p.x() > 1.5 && p.x() < 1.6 && p.y() > y_lo && p.y() < y_hi) cells.push_back(i);
    }
    return grid.update_cells({}, cells);
  };
  finder.update(set_free(grid, [](const Vector3d& p) { return p.x() < 1.5; }));
  ASSERT_EQ(finder.clusters().size(), 1u);  // the sheet x = 1.45: 30 x 30 cells
  const FrontierCluster sheet = finder.clusters().front();
  EXPECT_EQ(sheet.track, sheet.id);
  // Rows y < 1 walled off: the other 20 rows regrow under a new id, on the sheet's track.
  finder.update(wall(0.0, 1.0));
  ASSERT_EQ(finder.clusters().size(), 1u);
  EXPECT_EQ(finder.clusters().front().size(), 600);
  EXPECT_NE(finder.clusters().front().id, sheet.id);
  EXPECT_EQ(finder.clusters().front().track, sheet.id);
  // Rows y = 1.95 and 2.05 walled off: 9 rows on each side, 270 cells each, apart.
  finder.update(wall(1.9, 2.1));
  ASSERT_EQ(finder.clusters().size(), 2u);
  const FrontierCluster& a = finder.clusters()[0];
  const FrontierCluster& b = finder.clusters()[1];
  EXPECT_EQ(a.size(), 270);
  EXPECT_EQ(b.size(), 270);
  EXPECT_EQ(a.track, sheet.id);  // equal shares: the smaller id continues the sheet
  EXPECT_EQ(b.track, b.id);
  // Then the lower piece loses one more row (y = 1.05): 240 cells, still the sheet's track;
  // the upper one, untouched, keeps its id and track.
  const int upper_id = b.id;
  finder.update(wall(1.0, 1.1));
  ASSERT_EQ(finder.clusters().size(), 2u);
  EXPECT_EQ(finder.clusters()[0].id, upper_id);
  EXPECT_EQ(finder.clusters()[0].track, upper_id);
  EXPECT_EQ(finder.clusters()[1].size(), 240);
  EXPECT_EQ(finder.clusters()[1].track, sheet.id);
  // A frontier that continues none (the box's far side, freed from elsewhere): its own track.
  finder.update(set_free(grid, [](const Vector3d& p) { return p.x() > 3.5; }));
  const FrontierCluster* far = nullptr;
  for (const FrontierCluster& c : finder.clusters())
    if (c.mean.x() > 3.5) far = &c;
  ASSERT_NE(far, nullptr);
  EXPECT_EQ(far->track, far->id);
  expect_consistent(finder, grid, "tracks");
}

TEST(FrontierClusterTest, SmallGroupsAreDroppedUntilTheyGrow) {
  OccupancyGrid grid(Eigen::AlignedBox3d(Vector3d(0, 0, 0), Vector3d(4, 4, 2)));
  FrontierFinder finder(grid);  // default: clusters need 100 cells
  // A 4 x 4 x 1 free patch: 16 frontier cells, a small region, no cluster.
  finder.update(
      set_free(grid, [](const Vector3d& p) { return p.x() < 0.4 && p.y() < 0.4 && p.z() < 0.1; }));
  EXPECT_TRUE(finder.clusters().empty());
  EXPECT_EQ(finder.frontier_count(), 16);
  ASSERT_EQ(finder.small_regions().size(), 1u);
  // Extend it to 12 x 12 x 1 cells touching the patch: the patch joins one 144-cell cluster.
  const FrontierUpdate fu = finder.update(set_free(grid, [](const Vector3d& p) {
    return p.x() < 1.2 && p.y() < 1.2 && p.z() < 0.1 && (p.x() > 0.4 || p.y() > 0.4);
  }));
  ASSERT_EQ(finder.clusters().size(), 1u);
  EXPECT_EQ(finder.clusters()[0].size(), 144);
  EXPECT_EQ(fu.added_ids.size(), 1u);
  EXPECT_TRUE(finder.small_regions().empty());
  expect_consistent(finder, grid, "grown");
}

TEST(FrontierClusterTest, RejectsBadOptions) {
  const OccupancyGrid grid(Eigen::AlignedBox3d(Vector3d(0, 0, 0), Vector3d(1, 1, 1)));
  FrontierOptions o;
  o.down_sample = 0;
  EXPECT_THROW(FrontierFinder(grid, o), std::invalid_argument);
  o = {};
  o.max_cluster_radius_xy_m = 0.0;
  EXPECT_THROW(FrontierFinder(grid, o), std::invalid_argument);
}

}  // namespace
}  // namespace tabv::algorithms
