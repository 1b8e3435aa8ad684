// The observed share of a region (s8.3-decision's elevated_coverage) against a hand count: a
// truth grid whose every voxel is explorable, a map known over its lower-x half, and boxes
// whose voxel centres are counted by hand.

#include "harness/coverage_meter.hpp"

#include <gtest/gtest.h>

#include "algorithms/voxel_world.hpp"
#include "scenarios/scene_loader.hpp"

namespace tabv::harness {
namespace {

scenarios::GroundTruth all_explorable(int nx, int ny, int nz) {
  scenarios::GroundTruth t;
  t.resolution_m = 0.1;
  t.dims = {nx, ny, nz};
  t.explorable.assign(static_cast<std::size_t>(nx) * ny * nz, 1);
  t.explorable_count = t.explorable.size();
  return t;
}

TEST(RegionCoverageTest, CountsTheExplorableVoxelsWhoseCentresLieInTheBoxesAndTheKnownOnes) {
  const scenarios::GroundTruth truth = all_explorable(20, 10, 10);  // 2 x 1 x 1 m
  algorithms::OccupancyGrid map = test::make_grid(20, 10, 10);
  test::VoxelPainter(map).free({{0, 0, 0}, {9, 9, 9}}).apply(map);  // x < 1 m known
  // x in [0.5, 1.5]: centres 0.55 .. 1.45, ten columns of 10 x 10 voxels, five of them known.
  const Eigen::AlignedBox3d middle(Eigen::Vector3d(0.5, 0, 0), Eigen::Vector3d(1.5, 1, 1));
  const RegionCount c = region_count(truth, map, middle);
  EXPECT_EQ(c.explorable, 1000);
  EXPECT_EQ(c.observed, 500);
  // Two boxes together: the known quarter [0, 0.5] adds 500 observed of 500.
  const Eigen::AlignedBox3d left(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.5, 1, 1));
  EXPECT_DOUBLE_EQ(*region_coverage(truth, map, {middle, left}), 1000.0 / 1500.0);
  // A box outside the grid holds nothing: no share at all, not 0.
  const Eigen::AlignedBox3d outside(Eigen::Vector3d(5, 5, 5), Eigen::Vector3d(6, 6, 6));
  EXPECT_FALSE(region_coverage(truth, map, {outside}).has_value());
  EXPECT_FALSE(region_coverage(truth, map, {}).has_value());
}

TEST(RegionCoverageTest, TheElevatedSceneHasItsRaisedRoomAsTheRegion) {
  // single_path_elevated: room 4 (x 18.05 .. 23.95) raised 1 m in a 3 m storey.
  const scenarios::Scene s = scenarios::load_scene("single_path_elevated", 1);
  ASSERT_EQ(s.elevated_regions.size(), 1u);
  const Eigen::AlignedBox3d& box = s.elevated_regions.front();
  EXPECT_NEAR(box.min().x(), 18.05, 1e-9);
  EXPECT_NEAR(box.max().x(), 23.95, 1e-9);
  EXPECT_NEAR(box.min().z(), 1.0, 1e-9);
  EXPECT_NEAR(box.max().z(), 3.0, 1e-9);
  EXPECT_TRUE(scenarios::load_scene("two_story_house", 1).elevated_regions.empty());
}

}  // namespace
}  // namespace tabv::harness
