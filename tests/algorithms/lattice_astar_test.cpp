// FUEL's pairwise search (lattice_astar.hpp) on hand-built maps: a free straight segment is
// its own length; around a wall the lattice path is no shorter than the true shortest way
// (the hand-computed detour round the wall's end) and reaches the goal within one step; a
// sealed wall, or a budget too small, gives FUEL's fixed failure length; the fine step finds a
// gap the coarse lattice misses. One searcher, which keeps what it read of the map for the next
// search from the same start, answers as a fresh searcher would, also after the map changes.

#include "algorithms/paths/lattice_astar.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "algorithms/voxel_world.hpp"

namespace tabv::algorithms {
namespace {

using test::centre;
using test::VoxelPainter;

struct World {
  OccupancyGrid grid;
  std::unique_ptr<GroundSegments> ground;
  std::unique_ptr<InflatedViews> views;
  explicit World(OccupancyGrid g) : grid(std::move(g)) {}
  const InflatedViews& finish() {
    ground = std::make_unique<GroundSegments>(grid);
    views = std::make_unique<InflatedViews>(grid, *ground, InflationOptions{0.0, 0.0});
    return *views;
  }
};

/// 4 x 4 x 1 m free, a wall at x = 2 (cells 20) over y = 0 .. `wall_to` cells, one cell thick
/// and the full height.
World walled(int wall_to) {
  World w(test::make_grid(40, 40, 10));
  VoxelPainter p(w.grid);
  p.free({{0, 0, 0}, {39, 39, 9}});
  if (wall_to >= 0) p.occupied({{20, 0, 0}, {20, wall_to, 9}});
  p.apply(w.grid);
  return w;
}

TEST(LatticeAstarTest, AFreeStraightSegmentIsItsOwnLength) {
  World w = walled(-1);
  LatticeAstar search(w.finish());
  const Eigen::Vector3d a = centre({5, 5, 5}), b = centre({30, 20, 5});
  const LatticePath p = search.search(a, b);
  EXPECT_TRUE(p.found);
  EXPECT_TRUE(p.straight);
  EXPECT_NEAR(p.length_m, (a - b).norm(), 1e-12);
  EXPECT_EQ(p.expansions, 0);
}

TEST(LatticeAstarTest, AroundAWallTheLengthIsNoShorterThanTheTrueDetourAndIsRepeatable) {
  World w = walled(29);  // the wall leaves y >= 3.0 m open
  LatticeAstar search(w.finish());
  const Eigen::Vector3d a = centre({10, 10, 5}), b = centre({30, 10, 5});
  const LatticePath p = search.search(a, b);
  ASSERT_TRUE(p.found);
  EXPECT_FALSE(p.straight);
  EXPECT_GT(p.expansions, 0);
  EXPECT_LE(p.expansions, search.options().max_expansions);
  // The shortest way passes the wall's free end at (2.0, 3.0): two straight pieces.
  const Eigen::Vector3d corner(2.0, 3.0, a.z());
  const double shortest = (corner - a).norm() + (b - corner).norm();
  EXPECT_GE(p.length_m, shortest - 1e-9);
  EXPECT_LT(p.length_m, 2.0 * shortest);  // a best-first lattice path, not a wild one
  const LatticePath again = search.search(a, b);
  EXPECT_EQ(again.length_m, p.length_m);
  EXPECT_EQ(again.expansions, p.expansions);
}

TEST(LatticeAstarTest, ASealedWallOrASmallBudgetGivesFuelsFailureLength) {
  World sealed = walled(39);
  LatticeAstar search(sealed.finish());
  const LatticePath p = search.search(centre({10, 10, 5}), centre({30, 10, 5}));
  EXPECT_FALSE(p.found);
  EXPECT_EQ(p.length_m, 1000.0);
  World open = walled(29);
  LatticeAstar tight(open.finish(), {.fine_resolution_m = 0.0, .max_expansions = 3});
  const LatticePath q = tight.search(centre({10, 10, 5}), centre({30, 10, 5}));
  EXPECT_FALSE(q.found);
  EXPECT_EQ(q.length_m, 1000.0);
  EXPECT_EQ(q.expansions, 3);
}

TEST(LatticeAstarTest, TheFineStepFindsAGapTheCoarseLatticeMisses) {
  // A wall 0.3 m thick (x 1.9 .. 2.2) with a 0.1 m gap at y = 2.0 .. 2.1 (cell 20), the full
  // height. From y = 1.05 the 0.4 m lattice's rows are y = 1.85 and 2.25, never in the gap,
  // and its diagonal steps cross the gap's 0.1 m of y in 0.1 m of x, under the wall's 0.3.
  World w(test::make_grid(40, 40, 10));
  VoxelPainter(w.grid)
      .free({{0, 0, 0}, {39, 39, 9}})
      .occupied({{19, 0, 0}, {21, 19, 9}})
      .occupied({{19, 21, 0}, {21, 39, 9}})
      .apply(w.grid);
  const InflatedViews& views = w.finish();
  const Eigen::Vector3d a = centre({10, 10, 5}), b = centre({30, 10, 5});
  LatticeAstar coarse(views, {.fine_resolution_m = 0.0});
  EXPECT_FALSE(coarse.search(a, b).found);
  LatticeAstar fine(views, {.fine_resolution_m = 0.1});
  const LatticePath p = fine.search(a, b);
  ASSERT_TRUE(p.found);
  const Eigen::Vector3d gap(1.9, 2.05, a.z());
  EXPECT_GE(p.length_m, (gap - a).norm() + (b - gap).norm() - 0.15);
}

TEST(LatticeAstarTest, ManySearchesFromOneStartGiveWhatAFreshSearcherGivesEach) {
  World w = walled(29);
  const InflatedViews& views = w.finish();
  LatticeAstar kept(views);
  const Eigen::Vector3d a = centre({10, 10, 5});
  int searched = 0;
  for (int x = 22; x < 40; x += 3)
    for (int y = 0; y < 40; y += 4) {
      const Eigen::Vector3d b = centre({x, y, 5});
      const LatticePath p = kept.search(a, b);
      LatticeAstar fresh(views);
      const LatticePath q = fresh.search(a, b);
      EXPECT_EQ(p.found, q.found);
      EXPECT_EQ(p.length_m, q.length_m);
      EXPECT_EQ(p.expansions, q.expansions);
      searched += p.straight ? 0 : 1;
    }
  EXPECT_GT(searched, 20);  // most goals are behind the wall: lattice searches, not lines
}

TEST(LatticeAstarTest, AfterTheMapChangesASearcherAnswersForTheNewMap) {
  // The wall x = 2 m over y < 3 m; its continuation (x = 2 m, y >= 3 m) starts unknown, so
  // the two halves are sealed apart until it is seen free.
  World w(test::make_grid(40, 40, 10));
  VoxelPainter(w.grid)
      .free({{0, 0, 0}, {19, 39, 9}})
      .free({{21, 0, 0}, {39, 39, 9}})
      .occupied({{20, 0, 0}, {20, 29, 9}})
      .apply(w.grid);
  const InflatedViews& views = w.finish();
  LatticeAstar kept(views);
  const Eigen::Vector3d a = centre({10, 10, 5}), b = centre({30, 10, 5});
  EXPECT_FALSE(kept.search(a, b).found);
  const MapUpdate seen = VoxelPainter(w.grid).free({{20, 30, 0}, {20, 39, 9}}).apply(w.grid);
  w.views->update(seen, w.ground->update(seen));
  const LatticePath p = kept.search(a, b);
  ASSERT_TRUE(p.found);
  LatticeAstar fresh(views);
  const LatticePath q = fresh.search(a, b);
  EXPECT_EQ(p.length_m, q.length_m);
  EXPECT_EQ(p.expansions, q.expansions);
}

}  // namespace
}  // namespace tabv::algorithms
