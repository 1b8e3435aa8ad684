// map.bt export: an OctoMap file that reads back to the grid's states.

#include "algorithms/map/map_export.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include <filesystem>

#include "algorithms/synthetic_scans.hpp"
#include "support/temp_dir.hpp"

namespace tabv::algorithms {
namespace {

using Eigen::Vector3d;

OccupancyGrid explored_office() {
  const test::BoxWorld world = test::small_office();
  OccupancyGrid grid(Eigen::AlignedBox3d(Vector3d(-0.2, -0.2, -0.2), Vector3d(6.2, 5.2, 2.7)));
  const vehicle::SensorModel depth = vehicle::sensor_by_name("depth");
  for (int k = 0; k < 10; ++k)
    grid.update(
        world.scan(test::sensor_pose(Vector3d(1.0 + 0.4 * k, 1.5, 1.2), 0.7 * k, 0.1), depth));
  return grid;
}

TEST(MapExportTest, WrittenFileReadsBackToTheGridStates) {
  const OccupancyGrid grid = explored_office();
  const test::TempDir dir;
  const std::filesystem::path path = dir.path() / "map.bt";
  {
    std::ofstream out(path, std::ios::binary);
    write_octomap_bt(grid, out);
  }
  ASSERT_TRUE(std::filesystem::exists(path));

  octomap::OcTree tree(0.05);
  ASSERT_TRUE(tree.readBinary(path.string()));
  EXPECT_DOUBLE_EQ(tree.getResolution(), 0.1);
  std::int64_t occupied = 0, free = 0;
  for (std::int32_t i = 0; i < grid.cell_count(); ++i) {
    const octomap::OcTreeNode* node = tree.search(grid.index_to_key(i));
    const CellState s = grid.state(i);
    if (s == CellState::kUnknown) {
      ASSERT_EQ(node, nullptr) << "cell " << i << " unknown in the grid but in the file";
      continue;
    }
    ASSERT_NE(node, nullptr) << "known cell " << i << " missing from the file";
    ASSERT_EQ(tree.isNodeOccupied(node), s == CellState::kOccupied) << "cell " << i;
    (s == CellState::kOccupied ? occupied : free) += 1;
  }
  EXPECT_GT(occupied, 1000);
  EXPECT_GT(free, 10000);
  // Nothing outside the grid either (a pruned leaf only ever merges 8 known grid cells).
  std::size_t leaves_in_grid = 0;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const octomap::point3d c = it.getCoordinate();
    EXPECT_TRUE(grid.contains(Vector3d(c.x(), c.y(), c.z()))) << c;
    ++leaves_in_grid;
  }
  EXPECT_GT(leaves_in_grid, 0u);
}

TEST(MapExportTest, OcTreeKeepsTheLogOdds) {
  const OccupancyGrid grid = explored_office();
  const auto tree = to_octree(grid);
  for (std::int32_t i = 0; i < grid.cell_count(); i += 7) {
    if (!grid.is_known(i)) continue;
    const octomap::OcTreeNode* node = tree->search(grid.index_to_key(i));
    ASSERT_NE(node, nullptr);
    ASSERT_FLOAT_EQ(node->getLogOdds(), grid.log_odds(i));
  }
}

TEST(MapExportTest, AFailingStreamThrows) {
  const OccupancyGrid grid(Eigen::AlignedBox3d(Vector3d(0, 0, 0), Vector3d(1, 1, 1)));
  std::ofstream out;  // not open: every write fails
  EXPECT_THROW(write_octomap_bt(grid, out), std::runtime_error);
}

}  // namespace
}  // namespace tabv::algorithms
