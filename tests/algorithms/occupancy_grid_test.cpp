// The dense grid against hand-computed log-odds, brute-force change lists, and an
// octomap::OcTree fed the same scans.

#include "algorithms/map/occupancy_grid.hpp"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <set>

#include "algorithms/synthetic_scans.hpp"

namespace tabv::algorithms {
namespace {

using Eigen::Vector3d;
using Eigen::Vector3f;

vehicle::Scan one_ray(const Vector3d& origin, const Vector3f& end, bool hit) {
  vehicle::Scan s;
  s.sensor_pose.translation() = origin;
  s.max_range_m = 3.5f;
  s.endpoints.push_back(end);
  s.hit.push_back(hit ? 1 : 0);
  return s;
}

float logodds(double p) { return static_cast<float>(std::log(p / (1.0 - p))); }

TEST(OccupancyGridTest, CoversTheBoxWithOcTreeKeys) {
  const OccupancyGrid grid(Eigen::AlignedBox3d(Vector3d(0, 0, 0), Vector3d(18, 24, 4)));
  EXPECT_EQ(grid.dims(), Eigen::Vector3i(180, 240, 40));
  EXPECT_EQ(grid.cell_count(), 180 * 240 * 40);
  const octomap::OcTree tree(0.1);
  EXPECT_EQ(grid.key_box().min, tree.coordToKey(0.05, 0.05, 0.05));
  EXPECT_EQ(grid.key_box().max, tree.coordToKey(17.95, 23.95, 3.95));

  const OccupancyGrid odd(
      Eigen::AlignedBox3d(Vector3d(-1.23, -0.5, 0.01), Vector3d(2.04, 0.5, 1.0)));
  EXPECT_EQ(odd.key_box().min, tree.coordToKey(-1.23, -0.5, 0.01));
  EXPECT_EQ(odd.key_box().max, tree.coordToKey(2.04, 0.49, 0.99));
  std::mt19937_64 rng(1);
  std::uniform_int_distribution<std::int32_t> pick(0, odd.cell_count() - 1);
  for (int i = 0; i < 1000; ++i) {
    const std::int32_t index = pick(rng);
    const octomap::OcTreeKey key = odd.index_to_key(index);
    EXPECT_EQ(odd.key_to_index(key), index);
    const octomap::point3d c = tree.keyToCoord(key);
    EXPECT_TRUE(odd.index_to_coord(index).isApprox(Vector3d(c.x(), c.y(), c.z()), 1e-6));
    EXPECT_EQ(odd.coord_to_index(odd.index_to_coord(index)), index);
    EXPECT_EQ(odd.state(index), CellState::kUnknown);
  }
  EXPECT_TRUE(odd.contains(Vector3d(2.05, 0, 0.5)));  // the cell holding x = 2.04
  EXPECT_FALSE(odd.contains(Vector3d(2.11, 0, 0.5)));
  EXPECT_FALSE(odd.coord_to_index(Vector3d(0, 0, 1.01)).has_value());
  EXPECT_EQ(odd.state(Vector3d(100, 0, 0)), CellState::kUnknown);
}

TEST(OccupancyGridTest, RejectsBadInputNamingTheValue) {
  const Eigen::AlignedBox3d box(Vector3d(0, 0, 0), Vector3d(1, 1, 1));
  OccupancyGridOptions bad;
  bad.resolution_m = -0.1;
  EXPECT_THROW({ OccupancyGrid g(box, bad); }, std::invalid_argument);
  bad = {};
  bad.prob_hit = 1.2;
  try {
    OccupancyGrid g(box, bad);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("prob_hit = 1.2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(OccupancyGrid(Eigen::AlignedBox3d(Vector3d(0, 0, 0), Vector3d(0, 1, 1))),
               std::invalid_argument);
  OccupancyGrid grid(box);
  vehicle::Scan s = one_ray(Vector3d(0.5, 0.5, 0.5), Vector3f(0.9f, 0.5f, 0.5f), true);
  s.hit.clear();
  EXPECT_THROW(grid.update(s), std::invalid_argument);
  const std::int32_t bad_index[] = {grid.cell_count()};
  EXPECT_THROW(grid.update_cells(bad_index, {}), std::out_of_range);
}

TEST(OccupancyGridTest, HitMarksFreeRayAndOccupiedEndpointWithOctoMapLogOdds) {
  OccupancyGrid grid(Eigen::AlignedBox3d(Vector3d(0, 0, 0), Vector3d(2, 1, 1)));
  const MapUpdate u =
      grid.update(one_ray(Vector3d(0.05, 0.55, 0.55), Vector3f(1.04f, 0.55f, 0.55f), true));
  // Cells x = 0.05 .. 0.95 free (10 cells), x = 1.05 occupied.
  for (int i = 0; i < 10; ++i) {
    const auto idx = *grid.coord_to_index(Vector3d(0.05 + 0.1 * i, 0.55, 0.55));
    EXPECT_EQ(grid.state(idx), CellState::kFree) << i;
    EXPECT_FLOAT_EQ(grid.log_odds(idx), logodds(0.4));
  }
  const auto end = *grid.coord_to_index(Vector3d(1.05, 0.55, 0.55));
  EXPECT_EQ(grid.state(end), CellState::kOccupied);
  EXPECT_FLOAT_EQ(grid.log_odds(end), logodds(0.7));
  EXPECT_EQ(grid.state(Vector3d(1.15, 0.55, 0.55)), CellState::kUnknown);
  EXPECT_EQ(u.changed.size(), 11u);
  EXPECT_EQ(grid.known_count(), 11);
  EXPECT_EQ(u.changed_box.min, grid.coord_to_key(Vector3d(0.05, 0.55, 0.55)).value());
  EXPECT_EQ(u.changed_box.max, grid.coord_to_key(Vector3d(1.05, 0.55, 0.55)).value());
}

TEST(OccupancyGridTest, MissClearsToMaxRangeWithoutOccupiedCell) {
  OccupancyGrid grid(Eigen::AlignedBox3d(Vector3d(0, 0, 0), Vector3d(5, 1, 1)));
  grid.update(one_ray(Vector3d(0.05, 0.55, 0.55), Vector3f(3.55f, 0.55f, 0.55f), false));
  for (int i = 0; i < 35; ++i)
    EXPECT_EQ(grid.state(Vector3d(0.05 + 0.1 * i, 0.55, 0.55)), CellState::kFree) << i;
  EXPECT_EQ(grid.state(Vector3d(3.55, 0.55, 0.55)), CellState::kUnknown);  // the endpoint's cell
  EXPECT_EQ(grid.known_count(), 35);
}

TEST(OccupancyGridTest, OneUpdatePerCellPerScanAndOccupiedWins) {
  OccupancyGrid grid(Eigen::AlignedBox3d(Vector3d(0, 0, 0), Vector3d(3, 1, 1)));
  vehicle::Scan s = one_ray(Vector3d(0.05, 0.55, 0.55), Vector3f(2.55f, 0.55f, 0.55f), false);
  s.endpoints.push_back(Vector3f(2.55f, 0.55f, 0.55f));  // the same miss again
  s.hit.push_back(0);
  s.endpoints.push_back(Vector3f(1.02f, 0.53f, 0.57f));  // a hit inside the miss's free cells
  s.hit.push_back(1);
  s.endpoints.push_back(Vector3f(1.08f, 0.58f, 0.51f));  // same endpoint cell: traced once
  s.hit.push_back(1);
  const MapUpdate u = grid.update(s);
  EXPECT_EQ(u.updated_cells, 25);
  EXPECT_FLOAT_EQ(grid.log_odds(*grid.coord_to_index(Vector3d(0.55, 0.55, 0.55))), logodds(0.4));
  EXPECT_FLOAT_EQ(grid.log_odds(*grid.coord_to_index(Vector3d(1.05, 0.55, 0.55))), logodds(0.7));
  EXPECT_FLOAT_EQ(grid.log_odds(*grid.coord_to_index(Vector3d(1.55, 0.55, 0.55))), logodds(0.4));
}

TEST(OccupancyGridTest, LogOddsClampAtOctoMapThresholds) {
  OccupancyGrid grid(Eigen::AlignedBox3d(Vector3d(0, 0, 0), Vector3d(1, 1, 1)));
  const std::int32_t a[] = {*grid.coord_to_index(Vector3d(0.15, 0.15, 0.15))};
  const std::int32_t b[] = {*grid.coord_to_index(Vector3d(0.85, 0.85, 0.85))};
  MapUpdate last;
  for (int i = 0; i < 20; ++i) last = grid.update_cells(a, b);
  EXPECT_FLOAT_EQ(grid.log_odds(a[0]), logodds(0.1192));
  EXPECT_FLOAT_EQ(grid.log_odds(b[0]), logodds(0.971));
  EXPECT_TRUE(last.empty());  // states stopped changing after the first update
  // Free -> occupied takes ceil(2.0 / 0.847) = 3 hits from the free clamp.
  int hits = 0;
  while (grid.state(a[0]) != CellState::kOccupied) {
    grid.update_cells({}, a);
    ++hits;
  }
  EXPECT_EQ(hits, 3);
}

// OcTree::updateNode's early abort: once a cell's misses have brought it to the lower clamp
// (5 misses of logodds(0.4) from 0 reach logodds(0.1192)), a further miss is no update: the
// scan updates only the cells it can still change, and a hit on a clamped cell in the same scan
// as misses through it still counts (occupied wins).
TEST(OccupancyGridTest, AMissOnACellAtTheLowerClampIsNoUpdate) {
  OccupancyGrid grid(Eigen::AlignedBox3d(Vector3d(0, 0, 0), Vector3d(3, 1, 1)));
  const vehicle::Scan miss = one_ray(Vector3d(0.05, 0.55, 0.55), Vector3f(2.55f, 0.55f, 0.55f), false);
  std::vector<std::int32_t> updated;
  for (int i = 0; i < 7; ++i) updated.push_back(grid.update(miss).updated_cells);
  // The ray's 25 cells (the origin's to the endpoint's, less the endpoint's) until they clamp.
  EXPECT_EQ(updated, (std::vector<std::int32_t>{25, 25, 25, 25, 25, 0, 0}));
  const std::int32_t at = *grid.coord_to_index(Vector3d(1.05, 0.55, 0.55));
  EXPECT_FLOAT_EQ(grid.log_odds(at), logodds(0.1192));
  vehicle::Scan both = miss;
  both.endpoints.push_back(Vector3f(1.02f, 0.53f, 0.57f));  // a hit on a clamped cell
  both.hit.push_back(1);
  EXPECT_EQ(grid.update(both).updated_cells, 1);
  EXPECT_FLOAT_EQ(grid.log_odds(at), logodds(0.1192) + logodds(0.7));
}

TEST(OccupancyGridTest, RaysAreClippedToTheBox) {
  OccupancyGrid grid(Eigen::AlignedBox3d(Vector3d(0, 0, 0), Vector3d(1, 1, 1)));
  grid.update(one_ray(Vector3d(0.55, 0.55, 0.55), Vector3f(3.0f, 0.55f, 0.55f), true));
  EXPECT_EQ(grid.known_count(), 5);  // x = 0.55 .. 0.95, no occupied endpoint (outside)
  // From outside the box, the cells inside are still cleared.
  grid.update(one_ray(Vector3d(-1.55, 0.25, 0.25), Vector3f(2.0f, 0.25f, 0.25f), false));
  EXPECT_EQ(grid.state(Vector3d(0.05, 0.25, 0.25)), CellState::kFree);
  EXPECT_EQ(grid.state(Vector3d(0.95, 0.25, 0.25)), CellState::kFree);
}

TEST(OccupancyGridTest, ChangedListEqualsBruteForceStateDiff) {
  const test::BoxWorld world = test::small_office();
  OccupancyGrid grid(Eigen::AlignedBox3d(Vector3d(-0.2, -0.2, -0.2), Vector3d(6.2, 5.2, 2.7)));
  const vehicle::SensorModel depth = vehicle::sensor_by_name("depth");
  std::vector<CellState> before(grid.cell_count(), CellState::kUnknown);
  for (int k = 0; k < 12; ++k) {
    const double yaw = 0.55 * k;
    const Vector3d p(1.0 + 0.35 * k, 1.2 + 0.2 * (k % 5), 1.0 + 0.1 * (k % 3));
    const MapUpdate u = grid.update(world.scan(test::sensor_pose(p, yaw, 0.2), depth));
    ASSERT_EQ(u.previous.size(), u.changed.size());
    for (std::size_t j = 0; j < u.changed.size(); ++j)
      ASSERT_EQ(u.previous[j], before[u.changed[j]]);
    std::set<std::int32_t> expected;
    KeyBox box;
    for (std::int32_t i = 0; i < grid.cell_count(); ++i) {
      if (grid.state(i) != before[i]) {
        expected.insert(i);
        box.extend(grid.index_to_key(i));
      }
      before[i] = grid.state(i);
    }
    const std::set<std::int32_t> reported(u.changed.begin(), u.changed.end());
    ASSERT_EQ(reported.size(), u.changed.size()) << "duplicates in the changed list";
    ASSERT_EQ(reported, expected) << "scan " << k;
    ASSERT_EQ(u.changed_box.min, box.min);
    ASSERT_EQ(u.changed_box.max, box.max);
  }
}

/// Fraction of the cells both maps know on which they agree (free vs occupied).
struct Agreement {
  std::int64_t both_known = 0;
  std::int64_t same = 0;
  [[nodiscard]] double fraction() const {
    return both_known ? double(same) / double(both_known) : 0.0;
  }
};

Agreement compare(const OccupancyGrid& grid, const octomap::OcTree& tree) {
  Agreement a;
  for (std::int32_t i = 0; i < grid.cell_count(); ++i) {
    if (!grid.is_known(i)) continue;
    const octomap::OcTreeNode* node = tree.search(grid.index_to_key(i));
    if (node == nullptr) continue;
    ++a.both_known;
    const bool occ = tree.isNodeOccupied(node);
    a.same += occ == (grid.state(i) == CellState::kOccupied) ? 1 : 0;
  }
  return a;
}

TEST(OccupancyGridTest, AgreesWithOcTreeInsertPointCloudOnTheCellsBothKnow) {
  const test::BoxWorld world = test::small_office();
  OccupancyGrid grid(Eigen::AlignedBox3d(Vector3d(-0.2, -0.2, -0.2), Vector3d(6.2, 5.2, 2.7)));
  octomap::OcTree tree(0.1);
  // OctoMap discretizes endpoints before its max-range test: a hit just inside max range may
  // have its cell centre up to half a cell diagonal beyond. Its max range is therefore padded
  // by that much, and each miss is placed far enough beyond for its centre to stay outside:
  // OctoMap then clears it to the padded range along the discretized direction
  // (../shared/notes/dependencies.md: "put the endpoint just past max range").
  const double max_range = 3.5;
  const double padded = max_range + 0.5 * std::sqrt(3.0) * 0.1 + 1e-3;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (const char* name : {"depth", "lidar"}) {
    vehicle::SensorModel model = vehicle::sensor_by_name(name);
    model.max_range_m = max_range;
    for (int k = 0; k < 15; ++k) {
      const Vector3d p(0.4 + 5.2 * u01(rng), 0.4 + 4.2 * u01(rng), 0.3 + 1.8 * u01(rng));
      if (world.cast(p, Vector3d::UnitZ()) < 0.2) continue;
      bool inside_solid = false;
      for (const auto& s : world.solids) inside_solid |= s.contains(p);
      if (inside_solid) continue;
      const vehicle::Scan scan = world.scan(
          test::sensor_pose(p, 2.0 * std::numbers::pi * u01(rng), 0.6 * u01(rng) - 0.3), model);
      grid.update(scan);
      octomap::Pointcloud cloud;
      const Eigen::Vector3f o = p.cast<float>();
      for (std::size_t i = 0; i < scan.size(); ++i) {
        Eigen::Vector3f e = scan.endpoints[i];
        if (!scan.hit[i]) e = o + (e - o).normalized() * static_cast<float>(max_range + 0.5);
        cloud.push_back(e.x(), e.y(), e.z());
      }
      tree.insertPointCloud(cloud, octomap::point3d(o.x(), o.y(), o.z()), padded, false, true);
    }
  }
  const Agreement a = compare(grid, tree);
  std::printf("[ figure   ] grid vs OcTree: %lld of %lld cells both know agree (%.3f%%)\n",
              static_cast<long long>(a.same), static_cast<long long>(a.both_known),
              100.0 * a.fraction());
  RecordProperty("agreement_percent", std::to_string(100.0 * a.fraction()));
  EXPECT_GT(a.both_known, 50000);
  EXPECT_GE(a.fraction(), 0.99);
}

}  // namespace
}  // namespace tabv::algorithms
