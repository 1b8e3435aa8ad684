// Step heights from the measured hit points (OccupancyGrid::hit_top,
// GroundOptions::measured_step_heights): a 0.1 m map puts a slab whose top is at 0.08 m and
// a floor 0.15 m lower (top -0.07 m) in neighbouring cell layers, one cell's step; the hit
// points say 0.15 m. The scans are cast analytically (synthetic_scans.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

#include "algorithms/ground/ground_segments.hpp"
#include "algorithms/map/occupancy_grid.hpp"
#include "algorithms/paths/voxel_astar.hpp"
#include "algorithms/synthetic_scans.hpp"

namespace tabv::algorithms {
namespace {

using Eigen::Vector3d;
using Eigen::Vector3f;

vehicle::Scan one_hit(const Vector3d& origin, const Vector3f& end) {
  vehicle::Scan s;
  s.sensor_pose.translation() = origin;
  s.max_range_m = 3.5f;
  s.endpoints.push_back(end);
  s.hit.push_back(1);
  return s;
}

TEST(OccupancyGridHitTopTest, RecordsTheHighestHitOfEachCellAndReportsEachRise) {
  OccupancyGrid grid(Eigen::AlignedBox3d(Vector3d(0, 0, 0), Vector3d(1, 1, 1)));
  const Vector3d origin(0.55, 0.55, 0.85);
  const std::int32_t cell = *grid.coord_to_index(Vector3d(0.55, 0.55, 0.05));
  EXPECT_TRUE(std::isnan(grid.hit_top(cell)));

  MapUpdate u = grid.update(one_hit(origin, Vector3f(0.55f, 0.55f, 0.032f)));
  EXPECT_EQ(u.raised_tops, std::vector<std::int32_t>{cell});
  EXPECT_NEAR(grid.hit_top(cell), 0.030, 1e-9);  // 0.32 of the cell, down to 1/20

  u = grid.update(one_hit(origin, Vector3f(0.56f, 0.54f, 0.012f)));  // lower: no rise
  EXPECT_TRUE(u.raised_tops.empty());
  EXPECT_NEAR(grid.hit_top(cell), 0.030, 1e-9);

  u = grid.update(one_hit(origin, Vector3f(0.54f, 0.56f, 0.071f)));
  EXPECT_EQ(u.raised_tops, std::vector<std::int32_t>{cell});
  EXPECT_NEAR(grid.hit_top(cell), 0.070, 1e-9);
  EXPECT_TRUE(u.changed.empty());  // occupied throughout: only its top rose

  // Cells set by hand have no measured top.
  const std::int32_t other = *grid.coord_to_index(Vector3d(0.25, 0.25, 0.05));
  const std::int32_t occupied[] = {other};
  grid.update_cells({}, occupied);
  EXPECT_TRUE(std::isnan(grid.hit_top(other)));
}

// A room 4 x 3 m: a slab over x < 2 with its top at `slab_top`, a floor over x >= 2 at
// `floor_top`; both 0.5 m thick. Scanned by a downward-pitched depth camera at 0.8 m above
// each part, turning through eight yaws at nine places.
struct SteppedFloor {
  double slab_top;
  double floor_top;
  OccupancyGrid grid{Eigen::AlignedBox3d(Vector3d(1e-6, 1e-6, -0.6 + 1e-6),
                                         Vector3d(4 - 1e-6, 3 - 1e-6, 1.5 - 1e-6))};
  test::BoxWorld world;

  SteppedFloor(double slab, double floor) : slab_top(slab), floor_top(floor) {
    world.room = Eigen::AlignedBox3d(Vector3d(0, 0, -0.6), Vector3d(4, 3, 1.5));
    world.solids.emplace_back(Vector3d(0, 0, slab - 0.5), Vector3d(2, 3, slab));
    world.solids.emplace_back(Vector3d(2, 0, floor - 0.5), Vector3d(4, 3, floor));
  }
  std::vector<vehicle::Scan> scans() const {
    vehicle::SensorModel camera = vehicle::sensor_by_name("depth");
    std::vector<vehicle::Scan> out;
    for (const double x : {0.7, 1.4, 1.9, 2.1, 2.6, 3.3})
      for (const double y : {0.8, 1.5, 2.2})
        for (int k = 0; k < 8; ++k) {
          const double top = x < 2 ? slab_top : floor_top;
          out.push_back(world.scan(test::sensor_pose({x, y, top + 0.8}, k * M_PI / 4, 0.9), camera));
        }
    return out;
  }
  /// Integrates every scan; with `ground`, updates it after each.
  void map(GroundSegments* ground = nullptr) {
    for (const vehicle::Scan& s : scans()) {
      const MapUpdate u = grid.update(s);
      if (ground != nullptr) ground->update(u);
    }
  }
  /// The ground cell under (x, y), from 0.3 m above the higher part.
  [[nodiscard]] std::optional<std::int32_t> ground_at(const GroundSegments& g, double x,
                                                      double y) const {
    return g.ground_cell_below(Vector3d(x, y, std::max(slab_top, floor_top) + 0.3), 1.0);
  }
};

GroundOptions measured() {
  GroundOptions o;
  o.measured_step_heights = true;
  return o;
}

TEST(MeasuredStepHeightsTest, ASlabEdgeOneCellAboveALowerFloorIsAStepOnlyWhenMeasured) {
  SteppedFloor w(0.08, -0.07);  // 0.15 m: layers 0 and -1, one cell apart
  w.map();
  const GroundSegments cells(w.grid);
  const GroundSegments hits(w.grid, measured());
  for (const GroundSegments* g : {&cells, &hits}) {
    ASSERT_TRUE(w.ground_at(*g, 1.0, 1.5).has_value());
    ASSERT_TRUE(w.ground_at(*g, 3.0, 1.5).has_value());
  }
  EXPECT_EQ(cells.segment_id(*w.ground_at(cells, 1.0, 1.5)),
            cells.segment_id(*w.ground_at(cells, 3.0, 1.5)));
  EXPECT_NE(hits.segment_id(*w.ground_at(hits, 1.0, 1.5)),
            hits.segment_id(*w.ground_at(hits, 3.0, 1.5)));
  // The step heights are the measured tops, within the 5 mm quantization.
  EXPECT_NEAR(hits.step_height(*w.ground_at(hits, 1.0, 1.5)), 0.08, 0.0051);
  EXPECT_NEAR(hits.step_height(*w.ground_at(hits, 3.0, 1.5)), -0.07, 0.0051);
  // Whole-cell heights are the surface cells' bottoms.
  EXPECT_NEAR(cells.step_height(*w.ground_at(cells, 1.0, 1.5)), 0.1, 1e-9);
  // Neighbouring ground cells of different segments are no step apart (the labelling's
  // invariant), and with whole cells there are none.
  int across = 0;
  for (const GroundSegments* g : {&cells, &hits})
    for (std::int32_t i = 0; i < w.grid.cell_count(); ++i) {
      if (!g->is_ground(i)) continue;
      const Eigen::Vector3i c = w.grid.index_to_cell(i);
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const Eigen::Vector3i n = c + Eigen::Vector3i(dx, dy, dz);
            if ((dx == 0 && dy == 0) || !w.grid.contains_cell(n)) continue;
            const std::int32_t j = w.grid.cell_to_index(n);
            if (!g->is_ground(j) || g->segment_id(j) == g->segment_id(i)) continue;
            EXPECT_EQ(g, &hits) << "whole cells: cells " << i << ", " << j;
            EXPECT_FALSE(g->step_ok(i, j)) << "cells " << i << ", " << j;
            ++across;
          }
    }
  EXPECT_GT(across, 0);  // the two floors meet at the edge
}

TEST(MeasuredStepHeightsTest, AStepWithinTheLimitAcrossACellBoundaryStaysOneFloor) {
  SteppedFloor w(0.08, 0.12);  // 0.04 m up, across the 0.1 m boundary
  w.map();
  const GroundSegments hits(w.grid, measured());
  ASSERT_TRUE(w.ground_at(hits, 1.0, 1.5).has_value());
  ASSERT_TRUE(w.ground_at(hits, 3.0, 1.5).has_value());
  EXPECT_EQ(hits.segment_id(*w.ground_at(hits, 1.0, 1.5)),
            hits.segment_id(*w.ground_at(hits, 3.0, 1.5)));
  EXPECT_GE(hits.segment_id(*w.ground_at(hits, 1.0, 1.5)), 0);
}

// Incremental updates (tops that rise after their cells were occupied included) give the
// partition a fresh segmentation of the final map gives.
TEST(MeasuredStepHeightsTest, IncrementalUpdatesMatchAFreshSegmentation) {
  for (const double floor : {-0.07, 0.03, 0.12}) {
    SteppedFloor w(0.08, floor);
    GroundSegments incremental(w.grid, measured());
    w.map(&incremental);
    const GroundSegments fresh(w.grid, measured());
    std::map<int, int> to_fresh;  // incremental id -> fresh id
    std::map<int, int> to_incremental;
    int ground_cells = 0;
    for (std::int32_t i = 0; i < w.grid.cell_count(); ++i) {
      ASSERT_EQ(incremental.is_ground(i), fresh.is_ground(i)) << "floor " << floor << " cell " << i;
      if (!fresh.is_ground(i)) continue;
      ++ground_cells;
      const int a = incremental.segment_id(i), b = fresh.segment_id(i);
      ASSERT_EQ(to_fresh.emplace(a, b).first->second, b) << "floor " << floor << " cell " << i;
      ASSERT_EQ(to_incremental.emplace(b, a).first->second, a) << "floor " << floor << " cell " << i;
    }
    EXPECT_GT(ground_cells, 300) << "floor " << floor;
  }
}

// Straight-down rays onto every column of x in [x0, x1) at height z (one scan).
vehicle::Scan floor_hits(double x0, double x1, double z) {
  vehicle::Scan s;
  s.sensor_pose.translation() = Vector3d(2.0, 1.5, 1.2);
  s.max_range_m = 10.0f;
  for (double x = x0 + 0.05; x < x1; x += 0.1)
    for (double y = 0.05; y < 3.0; y += 0.1) {
      s.endpoints.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
      s.hit.push_back(1);
    }
  return s;
}

// The same partition into ground segments (ids may differ).
void expect_same_partition(const GroundSegments& a, const GroundSegments& b, int cells) {
  std::map<int, int> ab, ba;
  for (std::int32_t i = 0; i < cells; ++i) {
    ASSERT_EQ(a.is_ground(i), b.is_ground(i)) << "cell " << i;
    if (!a.is_ground(i)) continue;
    ASSERT_EQ(ab.emplace(a.segment_id(i), b.segment_id(i)).first->second, b.segment_id(i)) << i;
    ASSERT_EQ(ba.emplace(b.segment_id(i), a.segment_id(i)).first->second, a.segment_id(i)) << i;
  }
}

// Tops that rise after their floor was labelled: a slab first seen at 0.00 m beside a floor at
// -0.085 m (one floor), then measured at 0.08 m (a 0.165 m step: two); and a floor first at
// -0.085 m below a slab at 0.08 m (two), then measured at -0.015 m (0.095 m: one).
TEST(MeasuredStepHeightsTest, TopsThatRiseAfterLabellingSplitOrJoinFloorsAsAFreshSegmentation) {
  struct Case {
    double slab_first, floor_first, slab_then, floor_then;
    std::size_t segments_first, segments_then;
  };
  for (const Case& k : {Case{0.003, -0.085, 0.08, -0.085, 1, 2}, Case{0.08, -0.085, 0.08, -0.015, 2, 1}}) {
    OccupancyGrid grid(Eigen::AlignedBox3d(Vector3d(1e-6, 1e-6, -0.6 + 1e-6),
                                           Vector3d(4 - 1e-6, 3 - 1e-6, 1.5 - 1e-6)));
    GroundSegments ground(grid, measured());
    ground.update(grid.update(floor_hits(0.0, 2.0, k.slab_first)));
    ground.update(grid.update(floor_hits(2.0, 4.0, k.floor_first)));
    EXPECT_EQ(ground.valid_segment_ids().size(), k.segments_first) << k.slab_first;
    const MapUpdate slab = grid.update(floor_hits(0.0, 2.0, k.slab_then));
    ground.update(slab);
    const MapUpdate floor = grid.update(floor_hits(2.0, 4.0, k.floor_then));
    ground.update(floor);
    EXPECT_TRUE(slab.changed.empty() && floor.changed.empty());  // only tops rose
    EXPECT_EQ(ground.valid_segment_ids().size(), k.segments_then) << k.slab_first;
    expect_same_partition(ground, GroundSegments(grid, measured()), grid.cell_count());
  }
}

// The terrestrial voxel search stays on its ends' segment: no path across the measured step.
TEST(MeasuredStepHeightsTest, TheTerrestrialSearchDoesNotRollDownTheStep) {
  SteppedFloor w(0.08, -0.07);
  w.map();
  for (const bool measure : {false, true}) {
    GroundOptions o;
    o.measured_step_heights = measure;
    const GroundSegments ground(w.grid, o);
    const InflatedViews views(w.grid, ground);
    VoxelAstar search(views);
    const VoxelPath path = search.terrestrial(Vector3d(1.0, 1.5, 0.33), Vector3d(3.0, 1.5, 0.18));
    EXPECT_EQ(path.status == SearchStatus::kFound, !measure) << "measured " << measure;
  }
}

}  // namespace
}  // namespace tabv::algorithms
