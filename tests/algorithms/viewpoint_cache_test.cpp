// Viewpoint groups are regenerated only for clusters that changed (viewpoint_cache.hpp), and
// the whole pipeline on a scanned office map keeps its invariants.

#include "algorithms/viewpoint/viewpoint_cache.hpp"

#include <gtest/gtest.h>

#include <set>

#include "algorithms/frontier/frontier_finder.hpp"
#include "algorithms/ground/ground_segments.hpp"
#include "algorithms/inflation/inflated_views.hpp"
#include "algorithms/synthetic_scans.hpp"
#include "algorithms/viewpoint/ground_viewpoint_world.hpp"
#include "algorithms/viewpoint_test_world.hpp"

namespace tabv::algorithms {
namespace {

using Eigen::Vector3d;
using vehicle::Modality;

TEST(ViewpointCacheTest, GeneratesNewIdsOnlyAndDropsVanishedOnes) {
  const OccupancyGrid grid =
      test::make_grid(Eigen::AlignedBox3d(Vector3d(0, 0, 0), Vector3d(8, 8, 3)), 0.1,
                      [](const Vector3d&) { return test::Fill::kFree; });
  const test::FakeWorld world(grid);
  const ViewpointGenerator gen(grid, world, vehicle::sensor_by_name("depth"));
  auto plane = [&](double x, int id) {
    std::vector<std::int32_t> cells;
    for (int y = 0; y < 10; ++y)
      for (int z = 0; z < 10; ++z)
        cells.push_back(*grid.coord_to_index({x, 3.55 + 0.1 * y, 1.05 + 0.1 * z}));
    FrontierCluster c = test::make_cluster(grid, cells, id);
    c.normal = Vector3d::UnitX();
    return c;
  };
  const FrontierCluster c1 = plane(2.05, 1), c2 = plane(4.05, 2), c3 = plane(6.05, 5);

  ViewpointCache cache;
  EXPECT_EQ(cache.update(std::vector<FrontierCluster>{c2, c1}, gen), (std::vector<int>{1, 2}));
  ASSERT_NE(cache.find(2), nullptr);
  EXPECT_FALSE(cache.find(2)->as.empty());
  const std::vector<Viewpoint> as2 = cache.find(2)->as;

  // c1 gone, c2 unchanged, c3 new: only c3 is generated.
  EXPECT_EQ(cache.update(std::vector<FrontierCluster>{c3, c2}, gen), (std::vector<int>{5}));
  EXPECT_EQ(cache.generated_count(), 3);
  EXPECT_EQ(cache.find(1), nullptr);
  ASSERT_EQ(cache.groups().size(), 2u);
  EXPECT_EQ(cache.groups()[0].cluster_id, 2);
  EXPECT_EQ(cache.groups()[1].cluster_id, 5);
  ASSERT_EQ(cache.find(2)->as.size(), as2.size());
  for (std::size_t i = 0; i < as2.size(); ++i)
    EXPECT_EQ(cache.find(2)->as[i].position, as2[i].position);

  // Nothing changed: nothing generated.
  EXPECT_TRUE(cache.update(std::vector<FrontierCluster>{c2, c3}, gen).empty());
  EXPECT_EQ(cache.generated_count(), 3);
  EXPECT_THROW(cache.update(std::vector<FrontierCluster>{c2, c2}, gen), std::invalid_argument);
}

TEST(ViewpointCacheTest, FollowsTheFrontierFinderThroughAScanSequence) {
  // The office room scanned from a few poses; after each update the cache generates exactly
  // the clusters formed since the last one, and every viewpoint it holds is valid.
  const test::BoxWorld office = test::small_office();
  OccupancyGrid grid(Eigen::AlignedBox3d(Vector3d(-0.2, -0.2, -0.2), Vector3d(6.2, 5.2, 2.6)));
  FrontierFinder finder(grid);
  GroundSegments ground(grid);
  InflatedViews views(grid, ground);
  const GroundViewpointWorld world(ground, views);
  const vehicle::SensorModel depth = vehicle::sensor_by_name("depth");
  const ViewpointGenerator gen(grid, world, depth);
  ViewpointCache cache;

  const std::vector<std::pair<Vector3d, double>> poses = {{{1.0, 1.0, 1.0}, 0.4},
                                                          {{1.5, 2.5, 0.35}, 1.2},
                                                          {{2.0, 4.0, 1.2}, -0.5},
                                                          {{4.5, 1.0, 1.0}, 2.0}};
  std::set<int> seen_ids;
  std::size_t checked = 0;
  for (const auto& [position, yaw] : poses) {
    const MapUpdate update = grid.update(office.scan(test::sensor_pose(position, yaw), depth));
    const FrontierUpdate fu = finder.update(update);
    const GroundUpdate gu = ground.update(update);
    views.update(update, gu);

    std::set<int> fresh;
    for (const FrontierCluster& c : finder.clusters())
      if (!seen_ids.count(c.id)) fresh.insert(c.id);
    const std::vector<int> generated = cache.update(finder.clusters(), gen);
    EXPECT_EQ(std::set<int>(generated.begin(), generated.end()), fresh);
    for (const FrontierCluster& c : finder.clusters()) seen_ids.insert(c.id);
    ASSERT_EQ(cache.groups().size(), finder.clusters().size());

    for (const int id : generated) {
      const ViewpointGroup& g = *cache.find(id);
      // The lazy greedy's group equals scoring every candidate first.
      const ViewpointGroup eager = gen.select(id, gen.raw_viewpoints(*finder.find(id)));
      ASSERT_EQ(g.as.size(), eager.as.size());
      ASSERT_EQ(g.hs.size(), eager.hs.size());
      for (std::size_t i = 0; i < g.hs.size(); ++i) {
        EXPECT_EQ(g.hs[i].position, eager.hs[i].position);
        EXPECT_EQ(g.hs[i].gain, eager.hs[i].gain);
      }
      for (const Viewpoint& v : g.as) {
        EXPECT_EQ(v.modality, Modality::kAerial);
        EXPECT_TRUE(views.aerial_free(v.position)) << v.position.transpose();
        ++checked;
      }
      for (const Viewpoint& v : g.hs) {
        if (v.modality == Modality::kAerial) {
          EXPECT_TRUE(views.aerial_free(v.position));
        } else {
          const auto cell = ground.ground_cell_below(v.position);
          ASSERT_TRUE(cell.has_value()) << v.position.transpose();
          EXPECT_TRUE(views.traversable(*cell));
          EXPECT_NEAR(v.position.z() - ground.surface_height(*cell), 0.25, 1e-9);
        }
        EXPECT_GE(v.ig, gen.options().min_visible_cells);
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 5u);
}

// Rolling viewpoints stand where the motion planner may drive: with an edge margin the world
// offers exactly the traversable ground cells at least that far inside their segment (the
// motion planner's drivable cells), and the margin does drop cells of a scanned room.
TEST(GroundViewpointWorldTest, AnEdgeMarginOffersOnlyCellsThatFarInsideTheirSegment) {
  const test::BoxWorld office = test::small_office();
  OccupancyGrid grid(Eigen::AlignedBox3d(Vector3d(-0.2, -0.2, -0.2), Vector3d(6.2, 5.2, 2.6)));
  GroundSegments ground(grid);
  InflatedViews views(grid, ground);
  const vehicle::SensorModel depth = vehicle::sensor_by_name("depth");
  for (const auto& [position, yaw] : std::vector<std::pair<Vector3d, double>>{
           {{1.0, 1.0, 1.0}, 0.4}, {{1.5, 2.5, 0.35}, 1.2}, {{4.5, 1.0, 1.0}, 2.0}}) {
    const MapUpdate update = grid.update(office.scan(test::sensor_pose(position, yaw), depth));
    views.update(update, ground.update(update));
  }
  const Eigen::AlignedBox3d all(Vector3d(-0.2, -0.2, -0.2), Vector3d(6.2, 5.2, 2.6));
  std::vector<std::int32_t> loose, strict;
  GroundViewpointWorld(ground, views).ground_cells_in(all, loose);
  GroundViewpointWorld(ground, views, 0.15).ground_cells_in(all, strict);
  ASSERT_FALSE(strict.empty());
  EXPECT_LT(strict.size(), loose.size());
  const std::set<std::int32_t> strict_set(strict.begin(), strict.end());
  for (std::int32_t c : loose) {
    EXPECT_TRUE(views.traversable(c));
    EXPECT_EQ(strict_set.count(c) == 1, ground.edge_distance(c) >= 0.15) << "cell " << c;
  }
  // A rolling sensor over a dropped cell is blocked; over a kept one it is not.
  const GroundViewpointWorld world(ground, views, 0.15);
  for (std::int32_t c : loose)
    EXPECT_EQ(world.terrestrial_blocked(ground.sensor_position(c)), strict_set.count(c) == 0);
}

}  // namespace
}  // namespace tabv::algorithms
