#include "algorithms/paths/map_path_estimator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/voxel_world.hpp"

namespace tabv::algorithms {
namespace {

using test::centre;
using test::VoxelPainter;
using vehicle::Modality;

// A room of 12 x 4 x 1.2 m (120 x 40 x 12 cells) with a floor (z = 0) and a wall along
// y = 2.0 m (cells y = 20) from x = 0 to 10 m (x = 0..99), splitting it into a lower and an
// upper corridor joined past x = 10 m. The robot rolled along the lower corridor to x = 11 m,
// flew across, and rolled back along the upper corridor: a topo-graph node every metre.
struct Scene {
  OccupancyGrid grid = test::make_grid(120, 40, 12);
  GroundSegments ground{grid};
  InflatedViews views{grid, ground, {.aerial_radius_m = 0.1, .terrestrial_radius_m = 0.1}};
  TopoGraph graph{grid};
  std::vector<int> lower, upper;
  int turn = -1;

  Scene() {
    VoxelPainter p(grid);
    p.free({{0, 0, 1}, {119, 39, 11}}).occupied({{0, 0, 0}, {119, 39, 0}});
    p.occupied({{0, 20, 1}, {99, 20, 11}});
    const MapUpdate mu = p.apply(grid);
    views.update(mu, ground.update(mu));
    for (int i = 0; i <= 10; ++i)
      lower.push_back(graph.add_node({0.55 + i, 1.05, 0.35}, Modality::kTerrestrial));
    turn = graph.add_node({10.55, 2.05, 0.85}, Modality::kAerial);
    for (int i = 10; i >= 0; --i)
      upper.push_back(graph.add_node({0.55 + i, 3.05, 0.35}, Modality::kTerrestrial));
  }
  /// Marks a box occupied and updates the ground and the inflated views with it (as the
  /// exploration stack does after a scan); returns the map update.
  MapUpdate occupy(const test::CellBox& box) {
    VoxelPainter p(grid);
    p.occupied(box);
    const MapUpdate mu = p.apply(grid);
    views.update(mu, ground.update(mu));
    return mu;
  }
  MapPathEstimator estimator(PathEstimateOptions o = {}) {
    o.home = graph.node(lower.front()).position;
    return MapPathEstimator(views, graph, o);
  }
};

TEST(MapPathEstimatorTest, StraightFreeSegmentIsItsOwnLength) {
  Scene s;
  const MapPathEstimator est = s.estimator();
  const Eigen::Vector3d a(1.05, 1.05, 0.65), b(4.05, 1.45, 0.75);
  const PathEstimate e = est.estimate(a, b, CostModality::kAerial);
  EXPECT_EQ(e.stage, EstimateStage::kStraightLine);
  EXPECT_NEAR(e.length_m, (a - b).norm(), 1e-12);
  // kAverage is the aerial estimate (our documented choice).
  EXPECT_DOUBLE_EQ(est.length(a, b, CostModality::kAverage), e.length_m);
}

TEST(MapPathEstimatorTest, NearbyPointsBehindTheWallUseTheVoxelMap) {
  Scene s;
  // Lower and upper corridor near the wall's end: 1.0 m apart in y, 2.0 m straight line.
  const Eigen::Vector3d a = centre({95, 15, 5}), b = centre({95, 25, 5});
  const MapPathEstimator est = s.estimator({.voxel = {.box_margin_m = 1.5}});
  const PathEstimate e = est.estimate(a, b, CostModality::kAerial);
  ASSERT_EQ(e.stage, EstimateStage::kVoxel);
  EXPECT_TRUE(e.voxel_tried);
  // Around the wall end (x = 99, inflated to x = 100): up to x = 101 and back, 6 cells in x
  // each way while crossing 10 cells in y: 12 diagonal moves would need 12 of the y moves;
  // octile: from (95,15) to (101,20) = 5 sqrt2 + 1, and back the same.
  EXPECT_NEAR(e.length_m, 0.1 * 2.0 * (5.0 * std::sqrt(2.0) + 1.0), 1e-5);
  EXPECT_GT(e.length_m, (a - b).norm());
}

TEST(MapPathEstimatorTest, FarPointsAndBudgetHitsFallBackToTheTopoGraph) {
  Scene s;
  const Eigen::Vector3d a = s.graph.node(s.lower[2]).position;  // (2.55, 1.05)
  const Eigen::Vector3d b = s.graph.node(s.upper[8]).position;  // (2.55, 3.05), behind the wall
  // Far: dis_thres 1 m < 2 m straight line: straight to the topo-graph, no voxel search.
  const MapPathEstimator far = s.estimator({.dis_thres_m = 1.0});
  PathEstimate e = far.estimate(a, b, CostModality::kAerial);
  EXPECT_EQ(e.stage, EstimateStage::kTopoGraph);
  EXPECT_FALSE(e.voxel_tried);
  // The graph route runs through the turn node: 8 m along the lower corridor, the two
  // edges to and from the turn, 8 m back (joins along a corridor are collinear with it).
  const TopoRoute r = topo_route(s.graph, a, b);
  ASSERT_TRUE(r.found);
  EXPECT_NEAR(e.length_m, r.length_m, 1e-12);
  const double lower_leg = 10.55 - 2.55, turn = 2.0 * std::hypot(1.0, 0.5);
  EXPECT_NEAR(e.length_m, 2.0 * lower_leg + turn, 1e-9);

  // Near, but the wall spans the whole search box between them (the box reaches x = 4.05 m,
  // the wall's end is at 10 m): no voxel path, proven without expanding a cell; the topo-graph
  // answers.
  const MapPathEstimator near = s.estimator();
  e = near.estimate(a, b, CostModality::kAerial);
  EXPECT_TRUE(e.voxel_tried);
  EXPECT_EQ(e.voxel_status, SearchStatus::kNoPath);
  EXPECT_EQ(e.stage, EstimateStage::kTopoGraph);
  EXPECT_NEAR(e.length_m, r.length_m, 1e-12);
  // Near, with the wall's end inside a wider box, but the voxel search runs out of its
  // expansion budget: the topo-graph answers.
  const MapPathEstimator tight = s.estimator({.voxel = {.max_expansions = 20, .box_margin_m = 9.0}});
  e = tight.estimate(a, b, CostModality::kAerial);
  EXPECT_TRUE(e.voxel_tried);
  EXPECT_EQ(e.voxel_status, SearchStatus::kBudgetExhausted);
  EXPECT_EQ(e.stage, EstimateStage::kTopoGraph);
  EXPECT_NEAR(e.length_m, r.length_m, 1e-12);
  // With enough budget the voxel map gives a shorter, more accurate path.
  const MapPathEstimator ample =
      s.estimator({.voxel = {.max_expansions = 200000, .box_margin_m = 9.0}});
  e = ample.estimate(a, b, CostModality::kAerial);
  EXPECT_EQ(e.stage, EstimateStage::kVoxel);
  EXPECT_LT(e.length_m, r.length_m);
}

TEST(MapPathEstimatorTest, BothStagesFailingIsInfeasible) {
  Scene s;
  const MapPathEstimator est = s.estimator();
  // Outside the map (unknown): no voxel path, no visible node.
  const PathEstimate e =
      est.estimate(centre({5, 5, 5}), Eigen::Vector3d(20.0, 1.0, 0.5), CostModality::kAerial);
  EXPECT_EQ(e.stage, EstimateStage::kInfeasible);
  EXPECT_EQ(e.length_m, kInfeasibleLength);
  EXPECT_FALSE(
      is_feasible_length(est.length(centre({5, 5, 5}), {20.0, 1.0, 0.5}, CostModality::kAerial)));
}

TEST(MapPathEstimatorTest, TerrestrialNeedsOneGroundSegment) {
  Scene s;
  const MapPathEstimator est = s.estimator();
  // Both corridors are one floor segment (joined past the wall): a rolled path exists.
  const std::int32_t lo = s.grid.cell_to_index({95, 15, 1}), hi = s.grid.cell_to_index({95, 25, 1});
  ASSERT_EQ(s.ground.segment_id(lo), s.ground.segment_id(hi));
  const PathEstimate e = est.estimate(s.ground.sensor_position(lo), s.ground.sensor_position(hi),
                                      CostModality::kTerrestrial);
  EXPECT_EQ(e.stage, EstimateStage::kVoxel);
  EXPECT_NEAR(e.length_m, 0.1 * 2.0 * (5.0 * std::sqrt(2.0) + 1.0), 1e-5);
  // A point over a table top (its own small segment): no terrestrial path; aerial is fine.
  s.occupy({{40, 5, 1}, {49, 14, 4}});  // a 1 x 1 m table block, top at z = 4
  const std::int32_t top = s.grid.cell_to_index({45, 10, 5});
  ASSERT_TRUE(s.ground.is_ground(top));
  ASSERT_NE(s.ground.segment_id(top), s.ground.segment_id(lo));
  const Eigen::Vector3d on_table = s.ground.sensor_position(top);
  const Eigen::Vector3d floor = s.ground.sensor_position(s.grid.cell_to_index({45, 17, 1}));
  EXPECT_EQ(est.length(floor, on_table, CostModality::kTerrestrial), kInfeasibleLength);
  EXPECT_TRUE(is_feasible_length(est.length(floor, on_table, CostModality::kAerial)));
}

TEST(MapPathEstimatorTest, GroupLengthsAreCachedUntilTheirClusterIsInvalidated) {
  Scene s;
  MapPathEstimator est = s.estimator();
  const Eigen::Vector3d a = centre({95, 15, 5}), b = centre({95, 25, 5});
  const double first = est.group_length(3, a, 7, b, CostModality::kAerial);
  EXPECT_EQ(est.cache_hits(), 0);
  EXPECT_DOUBLE_EQ(est.group_length(7, b, 3, a, CostModality::kAerial), first);  // either order
  EXPECT_EQ(est.cache_hits(), 1);
  EXPECT_EQ(est.cache_size(), 1u);
  // Another modality is another entry.
  (void)est.group_length(3, a, 7, b, CostModality::kTerrestrial);
  EXPECT_EQ(est.cache_size(), 2u);

  // The map changes (the gap past the wall closes): the cache still answers...
  const MapUpdate mu = s.occupy({{100, 20, 1}, {119, 20, 11}});
  est.note_changed_cells(mu.changed);  // as ExplorationStack does after every update
  EXPECT_DOUBLE_EQ(est.group_length(3, a, 7, b, CostModality::kAerial), first);
  // ...until cluster 7 changes: then the estimate is recomputed (now via the topo-graph, whose
  // straight turn edge no longer matters: the estimate follows the recorded route).
  est.invalidate_cluster(7);
  EXPECT_EQ(est.cache_size(), 0u);
  const double after = est.group_length(3, a, 7, b, CostModality::kAerial);
  EXPECT_NE(after, first);
  // Moved group points are recomputed even without invalidation.
  const double moved =
      est.group_length(3, a + Eigen::Vector3d(-0.5, 0, 0), 7, b, CostModality::kAerial);
  EXPECT_EQ(est.cache_hits(), 2);
  (void)moved;
}

TEST(MapPathEstimatorTest, ReturnHomeSplitsTheTopoRouteByRecordedModality) {
  Scene s;
  const MapPathEstimator est = s.estimator();
  const Eigen::Vector3d from = s.graph.node(s.upper.back()).position;  // (0.55, 3.05), upper end
  const ReturnLegs legs = est.return_home(from);
  ASSERT_TRUE(legs.feasible);
  // Rolled: both corridors (10 m each); flown: the two edges touching the aerial turn node.
  EXPECT_NEAR(legs.terrestrial_m, 20.0, 1e-9);
  EXPECT_NEAR(legs.aerial_m, 2.0 * std::hypot(1.0, 0.5), 1e-9);
  const TopoRoute r = est.route_home(from);
  EXPECT_NEAR(legs.terrestrial_m + legs.aerial_m, r.length_m, 1e-9);
  // A home station given on the floor surface (inside no free cell) joins at its nearest node.
  PathEstimateOptions on_floor;
  on_floor.home = Eigen::Vector3d(0.55, 1.05, 0.1);
  const MapPathEstimator floor_home(s.views, s.graph, on_floor);
  const ReturnLegs from_floor = floor_home.return_home(from);
  ASSERT_TRUE(from_floor.feasible);
  EXPECT_NEAR(from_floor.terrestrial_m, 20.0 + 0.25, 1e-9);  // + the node's 0.25 m to the pad
  // From beyond every node's reach: no way home is known.
  EXPECT_FALSE(est.return_home({30.0, 1.0, 0.5}).feasible);
}

// The remembered aerial stage i (note_changed_cells): a repeated query is answered from memory
// while nothing near it changed, and a change it could see (the gap past the wall closing) makes
// it search again: the answers equal a fresh estimator's every time.
TEST(MapPathEstimatorTest, RememberedAerialSearchesMatchAFreshEstimatorAcrossMapChanges) {
  Scene s;
  MapPathEstimator est = s.estimator();
  const Eigen::Vector3d a = centre({95, 15, 5}), b = centre({95, 25, 5});
  const double before = est.length(a, b, CostModality::kAerial);
  EXPECT_EQ(est.stage_i_hits(), 0);
  EXPECT_DOUBLE_EQ(est.length(a, b, CostModality::kAerial), before);
  EXPECT_EQ(est.stage_i_hits(), 1);
  // A change far away (more than the search box and the inflation radius): still remembered.
  const MapUpdate mf = s.occupy({{5, 5, 1}, {6, 6, 2}});
  est.note_changed_cells(mf.changed);
  EXPECT_DOUBLE_EQ(est.length(a, b, CostModality::kAerial), s.estimator().length(a, b, CostModality::kAerial));
  EXPECT_EQ(est.stage_i_hits(), 2);
  // The gap past the wall closes: searched again, as a fresh estimator would.
  const MapUpdate mu = s.occupy({{100, 20, 1}, {119, 20, 11}});
  est.note_changed_cells(mu.changed);
  const double after = est.length(a, b, CostModality::kAerial);
  EXPECT_EQ(est.stage_i_hits(), 2);
  EXPECT_DOUBLE_EQ(after, s.estimator().length(a, b, CostModality::kAerial));
  EXPECT_NE(after, before);
}

}  // namespace
}  // namespace tabv::algorithms
