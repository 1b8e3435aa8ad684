#include "algorithms/ground/ground_segments.hpp"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

#include "algorithms/voxel_world.hpp"

namespace tabv::algorithms {
namespace {

using test::CellBox;
using test::VoxelPainter;

// A two-level room of 40 x 30 x 20 cells (4 x 3 x 2 m): a floor slab (z = 0), a platform slab
// at z = 10 over x >= 24 (free underneath, so the floor continues below it), and a staircase
// of four treads, two cells deep and ten wide (y 0..9), from the floor up to the platform:
// tread k covers x = 16 + 2k .. 17 + 2k, solid from z = 1 up to z = rise * (k + 1).
// With rise = 2 the platform (top z = 10) is one tread above the last (top z = 8).
struct TwoLevel {
  static constexpr int kRise = 2;
  OccupancyGrid grid = test::make_grid(40, 30, 20);

  void paint_free(VoxelPainter& p) const { p.free({{0, 0, 1}, {39, 29, 19}}); }
  void paint_floor(VoxelPainter& p) const { p.occupied({{0, 0, 0}, {39, 29, 0}}); }
  void paint_platform(VoxelPainter& p) const { p.occupied({{24, 0, 10}, {39, 29, 10}}); }
  void paint_stairs(VoxelPainter& p) const {
    for (int k = 0; k < 4; ++k) p.occupied({{16 + 2 * k, 0, 1}, {17 + 2 * k, 9, kRise * (k + 1)}});
  }
  MapUpdate build() {
    VoxelPainter p(grid);
    paint_free(p);
    paint_floor(p);
    paint_platform(p);
    paint_stairs(p);
    return p.apply(grid);
  }
  [[nodiscard]] std::int32_t index(int x, int y, int z) const {
    return grid.cell_to_index({x, y, z});
  }
};

TEST(GroundSegmentsTest, TwoLevelMapHasFloorAndPlatformSegmentsWithTreadsRejected) {
  TwoLevel w;
  w.build();
  const GroundSegments ground(w.grid);  // max_step 0.1 m = 1 cell < the 0.2 m rise
  const std::vector<int> ids = ground.valid_segment_ids();
  ASSERT_EQ(ids.size(), 2u);
  const int floor = ground.segment_id(w.index(5, 15, 1));
  const int platform = ground.segment_id(w.index(30, 15, 11));
  EXPECT_GE(floor, 0);
  EXPECT_GE(platform, 0);
  EXPECT_NE(floor, platform);
  // The floor continues under the platform (free headroom there).
  EXPECT_EQ(ground.segment_id(w.index(30, 15, 1)), floor);
  // Treads: surface cells, but their segments are too small to be ground.
  for (int k = 0; k < 4; ++k) {
    const std::int32_t tread = w.index(16 + 2 * k, 5, TwoLevel::kRise * (k + 1) + 1);
    EXPECT_TRUE(ground.is_surface(tread)) << "tread " << k;
    EXPECT_FALSE(ground.is_ground(tread)) << "tread " << k;
    EXPECT_GE(ground.raw_segment_id(tread), 0) << "tread " << k;
  }
  // Cells in the air or inside solids are not ground.
  EXPECT_FALSE(ground.is_ground(w.index(5, 15, 2)));
  EXPECT_FALSE(ground.is_ground(w.index(5, 15, 0)));
  // Heights: the floor surface is the top of the z = 0 slab.
  EXPECT_NEAR(ground.surface_height(w.index(5, 15, 1)), 0.1, 1e-9);
  EXPECT_NEAR(ground.sensor_position(w.index(5, 15, 1)).z(), 0.35, 1e-9);
}

TEST(GroundSegmentsTest, StairsJoinFloorAndPlatformWhenStepHeightAllowsTheRise) {
  TwoLevel w;
  w.build();
  const GroundSegments ground(w.grid, {.max_step_m = 0.2});
  ASSERT_EQ(ground.valid_segment_ids().size(), 1u);
  const int id = ground.segment_id(w.index(5, 15, 1));
  EXPECT_EQ(ground.segment_id(w.index(30, 15, 11)), id);
  EXPECT_EQ(ground.segment_id(w.index(18, 5, 5)), id);  // tread 1
}

TEST(GroundSegmentsTest, HeadroomExcludesCellsUnderALowSlab) {
  OccupancyGrid grid = test::make_grid(20, 20, 10);
  VoxelPainter p(grid);
  p.free({{0, 0, 1}, {19, 19, 9}}).occupied({{0, 0, 0}, {19, 19, 0}});
  p.occupied({{10, 0, 3}, {19, 19, 3}});  // a shelf 0.2 m above the floor surface (z 1..2 free)
  p.apply(grid);
  const GroundSegments ground(grid);  // headroom 0.3 m = 3 cells
  EXPECT_TRUE(ground.is_ground(grid.cell_to_index({5, 10, 1})));
  EXPECT_FALSE(ground.is_surface(grid.cell_to_index({15, 10, 1})));
  EXPECT_TRUE(ground.is_ground(grid.cell_to_index({15, 10, 4})));  // on top of the shelf
}

/// Same partition of the ground cells and same validity (ids may differ).
void expect_same_partition(const GroundSegments& a, const GroundSegments& b, int cells) {
  std::map<int, int> a_to_b;
  for (std::int32_t i = 0; i < cells; ++i) {
    ASSERT_EQ(a.is_ground(i), b.is_ground(i)) << "cell " << i;
    ASSERT_EQ(a.raw_segment_id(i) >= 0, b.raw_segment_id(i) >= 0) << "cell " << i;
    if (a.raw_segment_id(i) < 0) continue;
    const auto [it, inserted] = a_to_b.emplace(a.raw_segment_id(i), b.raw_segment_id(i));
    ASSERT_EQ(it->second, b.raw_segment_id(i)) << "cell " << i;
  }
  std::set<int> images;
  for (const auto& [from, to] : a_to_b) images.insert(to);
  EXPECT_EQ(images.size(), a_to_b.size());  // one-to-one
}

TEST(GroundSegmentsTest, IncrementalUpdatesMatchAFreshSegmentationAndKeepIds) {
  TwoLevel w;
  GroundSegments ground(w.grid);
  EXPECT_TRUE(ground.valid_segment_ids().empty());

  // 1) The left part of the room: free space and floor for x < 10.
  VoxelPainter p(w.grid);
  p.free({{0, 0, 1}, {9, 29, 19}}).occupied({{0, 0, 0}, {9, 29, 0}});
  GroundUpdate u = ground.update(p.apply(w.grid));
  const int floor = ground.segment_id(w.index(5, 15, 1));
  ASSERT_GE(floor, 0);
  EXPECT_FALSE(u.changed.empty());

  // 2) A separate floor patch at x 14..19, not yet connected: a second segment.
  p.free({{14, 10, 1}, {19, 29, 19}}).occupied({{14, 10, 0}, {19, 29, 0}});
  ground.update(p.apply(w.grid));
  const int patch = ground.segment_id(w.index(17, 20, 1));
  ASSERT_GE(patch, 0);
  EXPECT_NE(patch, floor);

  // 3) The gap x 10..13 appears: the patch merges into the older floor id.
  p.free({{10, 0, 1}, {13, 29, 19}}).occupied({{10, 0, 0}, {13, 29, 0}});
  u = ground.update(p.apply(w.grid));
  EXPECT_EQ(ground.segment_id(w.index(17, 20, 1)), floor);
  EXPECT_EQ(ground.segment_id(w.index(11, 5, 1)), floor);  // new cells inherit the id
  EXPECT_TRUE(std::count(u.removed_segments.begin(), u.removed_segments.end(), patch) == 1);

  // 4) The rest of the map.
  VoxelPainter rest(w.grid);
  w.paint_free(rest);
  w.paint_floor(rest);
  w.paint_platform(rest);
  w.paint_stairs(rest);
  ground.update(rest.apply(w.grid));
  EXPECT_EQ(ground.segment_id(w.index(5, 15, 1)), floor);
  EXPECT_EQ(ground.valid_segment_ids().size(), 2u);

  const GroundSegments fresh(w.grid);
  expect_same_partition(ground, fresh, w.grid.cell_count());
}

TEST(GroundSegmentsTest, UpdateReportsExactlyTheCellsWhoseGroundStatusChanged) {
  TwoLevel w;
  GroundSegments ground(w.grid);
  std::vector<char> before(static_cast<std::size_t>(w.grid.cell_count()), 0);
  auto step = [&](VoxelPainter& p) {
    for (std::int32_t i = 0; i < w.grid.cell_count(); ++i) before[i] = ground.is_ground(i);
    const GroundUpdate u = ground.update(p.apply(w.grid));
    std::set<std::int32_t> reported(u.changed.begin(), u.changed.end());
    EXPECT_EQ(reported.size(), u.changed.size());  // each once
    for (std::int32_t i = 0; i < w.grid.cell_count(); ++i)
      EXPECT_EQ(reported.count(i) == 1, before[i] != ground.is_ground(i)) << "cell " << i;
  };
  VoxelPainter p(w.grid);
  // A patch too small to be ground (5 x 5 = 25 cells < 50), then grown past the minimum.
  p.free({{0, 0, 1}, {4, 4, 19}}).occupied({{0, 0, 0}, {4, 4, 0}});
  step(p);
  EXPECT_FALSE(ground.is_ground(w.index(2, 2, 1)));
  p.free({{0, 5, 1}, {4, 14, 19}}).occupied({{0, 5, 0}, {4, 14, 0}});
  step(p);
  EXPECT_TRUE(ground.is_ground(w.index(2, 2, 1)));
  // An obstacle on the floor: the cells under it stop being surface, the segment may split.
  p.occupied({{0, 7, 1}, {4, 8, 3}});
  step(p);
  EXPECT_FALSE(ground.is_ground(w.index(2, 7, 1)));
}

TEST(GroundSegmentsTest, ObstacleCuttingASegmentSplitsItLargestKeepsTheId) {
  OccupancyGrid grid = test::make_grid(30, 20, 8);
  VoxelPainter p(grid);
  p.free({{0, 0, 1}, {29, 19, 7}}).occupied({{0, 0, 0}, {29, 19, 0}});
  p.apply(grid);
  GroundSegments ground(grid);
  const int id = ground.segment_id(grid.cell_to_index({5, 5, 1}));
  ASSERT_GE(id, 0);
  // A wall across the room at x = 20: left part 20 columns, right part 9 columns.
  p.occupied({{20, 0, 1}, {20, 19, 7}});
  ground.update(p.apply(grid));
  const int left = ground.segment_id(grid.cell_to_index({5, 5, 1}));
  const int right = ground.segment_id(grid.cell_to_index({25, 5, 1}));
  EXPECT_EQ(left, id);
  EXPECT_GE(right, 0);
  EXPECT_NE(right, id);
}

TEST(GroundSegmentsTest, RandomObstaclesAddedAndClearedMatchAFreshSegmentation) {
  OccupancyGrid grid = test::make_grid(36, 28, 8);
  VoxelPainter p(grid);
  p.free({{0, 0, 1}, {35, 27, 7}}).occupied({{0, 0, 0}, {35, 27, 0}});
  GroundSegments ground(grid, {.min_segment_cells = 30});
  ground.update(p.apply(grid));
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> coin(0, 3), x(0, 35), y(0, 27), len(3, 30), h(1, 4);
  std::vector<CellBox> placed;
  std::vector<char> before(static_cast<std::size_t>(grid.cell_count()));
  for (int step = 0; step < 40; ++step) {
    for (std::int32_t i = 0; i < grid.cell_count(); ++i) before[i] = ground.is_ground(i);
    std::set<std::int32_t> reported;
    auto apply = [&] {
      const GroundUpdate u = ground.update(p.apply(grid));
      reported.insert(u.changed.begin(), u.changed.end());
    };
    if (coin(rng) == 0 && !placed.empty()) {
      // Clear a placed block: three misses turn a once-hit cell free again.
      const CellBox b = placed.back();
      placed.pop_back();
      for (int k = 0; k < 3; ++k) {
        p.free(b);
        apply();
      }
    } else {
      // A thin wall (splits segments) or a block (a small raised segment on top).
      const bool wall = coin(rng) < 2;
      const Eigen::Vector3i lo(x(rng), y(rng), 1);
      const Eigen::Vector3i size =
          wall ? (coin(rng) < 2 ? Eigen::Vector3i(0, len(rng), 6) : Eigen::Vector3i(len(rng), 0, 6))
               : Eigen::Vector3i(3 + coin(rng), 3 + coin(rng), h(rng) - 1);
      const CellBox b{lo, (lo + size).cwiseMin(Eigen::Vector3i(35, 27, 7))};
      placed.push_back(b);
      p.occupied(b);
      apply();
    }
    const GroundSegments fresh(grid, {.min_segment_cells = 30});
    expect_same_partition(ground, fresh, grid.cell_count());
    // Reported changes over the step's updates: a superset of the net changes, never a cell
    // whose status did not change in one of them (net-unchanged cells may flip and flip back).
    for (std::int32_t i = 0; i < grid.cell_count(); ++i)
      if (before[i] != ground.is_ground(i))
        ASSERT_TRUE(reported.count(i)) << "step " << step << " cell " << i;
    if (HasFatalFailure()) return;
  }
}

TEST(GroundSegmentsTest, GroundCellBelowFindsTheCellUnderASensorPosition) {
  TwoLevel w;
  w.build();
  const GroundSegments ground(w.grid);
  const std::int32_t cell = w.index(5, 15, 1);
  const auto found = ground.ground_cell_below(ground.sensor_position(cell));
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(*found, cell);
  EXPECT_FALSE(ground.ground_cell_below(test::centre({5, 15, 15})).has_value());
  EXPECT_EQ(ground.ground_cell_below(test::centre({5, 15, 15}), 2.0), cell);
  // Over the platform the first ground going down is the platform, not the floor below.
  EXPECT_EQ(ground.ground_cell_below(test::centre({30, 15, 15}), 2.0), w.index(30, 15, 11));
}

TEST(GroundSegmentsTest, RejectsBadOptionsNamingTheField) {
  const OccupancyGrid grid = test::make_grid(4, 4, 4);
  try {
    GroundSegments g(grid, {.min_similar_neighbours = 9});
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("min_similar_neighbours"), std::string::npos);
  }
  EXPECT_THROW(GroundSegments(grid, {.max_step_m = -0.1}), std::invalid_argument);
}

}  // namespace
}  // namespace tabv::algorithms

namespace tabv::algorithms {
namespace {

// A disk of floor made known in one update (as the episode's home pad), on a grid whose box
// starts below the floor: the incremental labelling gives what a fresh segmentation gives, one
// valid segment. (Cells are addressed by integer offsets: home lies on a cell boundary.)
TEST(GroundSegmentsTest, DiskPadInOneUpdateIsOneValidSegmentLikeAFreshSegmentation) {
  OccupancyGrid grid(Eigen::AlignedBox3d(Eigen::Vector3d(-0.2, -0.2, -0.2), Eigen::Vector3d(4.2, 4.2, 2.2)),
                     {.resolution_m = 0.1});
  GroundSegments ground(grid);
  std::vector<std::int32_t> free, occupied;
  const Eigen::Vector3d home(2.0, 2.0, 0.0);
  for (int dx = -10; dx <= 10; ++dx)
    for (int dy = -10; dy <= 10; ++dy) {
      if (dx * dx + dy * dy > 100) continue;
      const Eigen::Vector3i c = grid.index_to_cell(*grid.coord_to_index(home + Eigen::Vector3d(0.05, 0.05, 0.05))) +
                                Eigen::Vector3i(dx, dy, 0);
      occupied.push_back(grid.cell_to_index(c - Eigen::Vector3i(0, 0, 1)));
      for (int k = 0; k < 10; ++k) free.push_back(grid.cell_to_index(c + Eigen::Vector3i(0, 0, k)));
    }
  ground.update(grid.update_cells(free, occupied));
  const GroundSegments fresh(grid);
  EXPECT_EQ(fresh.valid_segment_ids().size(), 1u);
  EXPECT_EQ(ground.valid_segment_ids().size(), 1u);
  EXPECT_EQ(ground.ground_cell_count(), fresh.ground_cell_count());
  EXPECT_TRUE(ground.ground_cell_below(home + Eigen::Vector3d(0, 0, 0.25)).has_value());
}

}  // namespace
}  // namespace tabv::algorithms
