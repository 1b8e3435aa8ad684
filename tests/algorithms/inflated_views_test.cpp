#include "algorithms/inflation/inflated_views.hpp"

#include <gtest/gtest.h>

#include <random>

#include "algorithms/voxel_world.hpp"

namespace tabv::algorithms {
namespace {

using test::VoxelPainter;

/// Brute force of the aerial view: known free and every occupied cell centre farther than r.
bool brute_aerial_free(const OccupancyGrid& grid, std::int32_t i, double r) {
  if (grid.state(i) != CellState::kFree) return false;
  const Eigen::Vector3i c = grid.index_to_cell(i);
  for (std::int32_t j = 0; j < grid.cell_count(); ++j)
    if (grid.state(j) == CellState::kOccupied &&
        (grid.index_to_cell(j) - c).cast<double>().norm() * grid.resolution() <= r + 1e-9)
      return false;
  return true;
}

/// Brute force of the terrestrial view: known free and no occupied cell that does not support
/// ground within r in xy over the body's heights (this cell .. headroom - 1 above).
bool brute_terrestrial_free(const GroundSegments& ground, std::int32_t i, double r) {
  const OccupancyGrid& grid = ground.grid();
  if (grid.state(i) != CellState::kFree) return false;
  const Eigen::Vector3i c = grid.index_to_cell(i);
  for (std::int32_t j = 0; j < grid.cell_count(); ++j) {
    if (grid.state(j) != CellState::kOccupied) continue;
    const Eigen::Vector3i o = grid.index_to_cell(j);
    const bool support = o.z() + 1 < grid.dims().z() && ground.is_ground(j + grid.stride(2));
    if (support) continue;
    const int dz = o.z() - c.z();
    if (dz < 0 || dz > ground.headroom_cells() - 1) continue;
    if (std::hypot(o.x() - c.x(), o.y() - c.y()) * grid.resolution() <= r + 1e-9) return false;
  }
  return true;
}

TEST(InflatedViewsTest, FloorDoesNotBlockTheGroundInTheTerrestrialViewButDoesInTheAerial) {
  OccupancyGrid grid = test::make_grid(30, 30, 10);
  VoxelPainter p(grid);
  p.free({{0, 0, 1}, {29, 29, 9}}).occupied({{0, 0, 0}, {29, 29, 0}});
  p.occupied({{15, 0, 1}, {15, 29, 9}});  // a wall across x = 15
  p.apply(grid);
  const GroundSegments ground(grid);
  const InflatedViews views(grid, ground);  // radii 0.3 m = 3 cells
  const std::int32_t open_floor = grid.cell_to_index({5, 15, 1});
  EXPECT_TRUE(views.traversable(open_floor));
  EXPECT_FALSE(views.aerial_free(open_floor));                     // 0.1 m above the floor
  EXPECT_TRUE(views.aerial_free(grid.cell_to_index({5, 15, 4})));  // 0.3 m above the floor
  EXPECT_FALSE(views.aerial_free(grid.cell_to_index({5, 15, 3})));
  // Near the wall: blocked within 3 cells in both views.
  EXPECT_FALSE(views.traversable(grid.cell_to_index({12, 15, 1})));
  EXPECT_TRUE(views.traversable(grid.cell_to_index({11, 15, 1})));
  EXPECT_FALSE(views.aerial_free(grid.cell_to_index({12, 15, 5})));
  EXPECT_TRUE(views.aerial_free(grid.cell_to_index({11, 15, 5})));
  // Unknown is not free.
  const OccupancyGrid empty = test::make_grid(5, 5, 5);
  const GroundSegments g2(empty);
  const InflatedViews v2(empty, g2);
  EXPECT_FALSE(v2.aerial_free(0));
  EXPECT_FALSE(v2.terrestrial_free(0));
  EXPECT_FALSE(views.aerial_free(Eigen::Vector3d(-1.0, 0.0, 0.0)));  // outside the grid
}

TEST(InflatedViewsTest, StepWithinTheStepHeightStaysOpenHigherStepBlocks) {
  OccupancyGrid grid = test::make_grid(40, 20, 10);
  VoxelPainter p(grid);
  p.free({{0, 0, 1}, {39, 19, 9}}).occupied({{0, 0, 0}, {39, 19, 0}});
  p.occupied({{20, 0, 1}, {39, 9, 1}});    // y < 10: a 1-cell step up at x = 20
  p.occupied({{20, 10, 1}, {39, 19, 2}});  // y >= 10: a 2-cell step up at x = 20
  p.apply(grid);
  const GroundSegments ground(grid);
  const InflatedViews views(grid, ground);
  EXPECT_TRUE(views.traversable(grid.cell_to_index({19, 5, 1})));    // at the foot of the low step
  EXPECT_TRUE(views.traversable(grid.cell_to_index({20, 5, 2})));    // on it
  EXPECT_FALSE(views.traversable(grid.cell_to_index({19, 15, 1})));  // at the foot of the high one
  EXPECT_TRUE(views.traversable(grid.cell_to_index({16, 15, 1})));
}

TEST(InflatedViewsTest, IncrementalViewsEqualBruteForceAfterEveryUpdate) {
  OccupancyGrid grid = test::make_grid(16, 14, 10);
  GroundSegments ground(grid, {.min_segment_cells = 10});
  const InflationOptions options{.aerial_radius_m = 0.2, .terrestrial_radius_m = 0.25};
  InflatedViews views(grid, ground, options);
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> x(0, 15), y(0, 13), z(1, 9);
  VoxelPainter p(grid);
  for (int step = 0; step < 6; ++step) {
    if (step == 0) p.free({{0, 0, 1}, {15, 13, 9}}).occupied({{0, 0, 0}, {15, 13, 0}});
    // Random boxes and blocks: tables (ground on top), posts, and some unknown left alone.
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3i lo(x(rng), y(rng), z(rng));
      const Eigen::Vector3i hi =
          (lo + Eigen::Vector3i(3, 3, 1)).cwiseMin(Eigen::Vector3i(15, 13, 9));
      p.occupied({lo, hi});
    }
    const MapUpdate mu = p.apply(grid);
    const GroundUpdate gu = ground.update(mu);
    views.update(mu, gu);
    for (std::int32_t i = 0; i < grid.cell_count(); ++i) {
      ASSERT_EQ(views.aerial_free(i), brute_aerial_free(grid, i, options.aerial_radius_m))
          << "step " << step << " cell " << i;
      ASSERT_EQ(views.terrestrial_free(i),
                brute_terrestrial_free(ground, i, options.terrestrial_radius_m))
          << "step " << step << " cell " << i;
    }
  }
}

TEST(InflatedViewsTest, AerialLineFreeFollowsTheRayCells) {
  OccupancyGrid grid = test::make_grid(40, 10, 10);
  VoxelPainter p(grid);
  p.free({{0, 0, 0}, {39, 9, 9}}).occupied({{20, 0, 0}, {20, 4, 9}});
  p.apply(grid);
  const GroundSegments ground(grid);
  const InflatedViews views(grid, ground, {.aerial_radius_m = 0.1});
  EXPECT_TRUE(views.aerial_line_free(test::centre({5, 8, 5}), test::centre({35, 8, 5})));
  EXPECT_FALSE(views.aerial_line_free(test::centre({5, 2, 5}), test::centre({35, 2, 5})));
  EXPECT_FALSE(
      views.aerial_line_free(test::centre({5, 5, 5}), test::centre({35, 5, 5})));  // inflated
  EXPECT_TRUE(views.aerial_line_free(test::centre({5, 6, 5}), test::centre({35, 6, 5})));
}

}  // namespace
}  // namespace tabv::algorithms
