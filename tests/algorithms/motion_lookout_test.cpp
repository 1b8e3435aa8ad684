// What a rolling robot that knows no way home relies on (Explorer::seek_way_home): a start on
// ground within the edge margin still rolls, and BimodalMotionPlanner::floor_lookout finds
// where it can look at floor it has not seen: by a door, not beside a wall with unknown floor
// behind it. Hand-built maps (motion_worlds.hpp), 0.1 m cells; the floor is cells z = 0 and the
// vehicle's level z = 1.

#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/motion/motion_planner.hpp"
#include "algorithms/motion_checks.hpp"

namespace tabv::test {
namespace {

using algorithms::ModalitySet;
using algorithms::to_string;

// 3 x 2 m: a known floor with one floor cell never seen (a hole of a speckled floor) at
// (10, 10). The cell beside it is the ground segment's edge; its neighbours lie within the
// 0.15 m edge margin, the next ring beyond it.
std::unique_ptr<MotionWorld> floor_with_a_hole() {
  auto w = std::make_unique<MotionWorld>(30, 20, 12);
  w->paint()
      .occupied({{0, 0, 0}, {29, 9, 0}})
      .occupied({{0, 11, 0}, {29, 19, 0}})
      .occupied({{0, 10, 0}, {9, 10, 0}})
      .occupied({{11, 10, 0}, {29, 10, 0}})
      .free({{0, 0, 1}, {29, 19, 11}});
  w->finish();
  return w;
}

TEST(MotionStartTest, ARollingStartWithinTheEdgeMarginRollsOnFromTheNearestDrivableCell) {
  const auto w = floor_with_a_hole();
  const Eigen::Vector3i start(11, 10, 1), goal(25, 10, 1);
  ASSERT_TRUE(w->ground().is_ground(w->index(start)));
  ASSERT_LT(w->ground().edge_distance(w->index(start)), MotionPlannerOptions{}.edge_margin_m);
  // Every cell the start could roll to first is within the margin too (no move out of it).
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      EXPECT_LT(w->ground().edge_distance(w->index(start + Eigen::Vector3i(dx, dy, 0))),
                MotionPlannerOptions{}.edge_margin_m);
  for (const ModalitySet m : {ModalitySet::kTerrestrialOnly, ModalitySet::kBimodal}) {
    MotionPlannerOptions o;
    o.modalities = m;
    const auto plan = w->planner(o).plan(w->rolling(start), w->ground_goal(goal));
    ASSERT_TRUE(plan.ok()) << to_string(plan.status);
    const Sampled x = sample_all(*plan.trajectory, Modality::kTerrestrial);
    EXPECT_FALSE(x.any(Modality::kAerial)) << "rolled, not flown out";
    EXPECT_LE((x.s.back().position - w->rest_on(goal)).norm(), 1e-6);
  }
}

// 4 x 3 m: a known floor for x < 2.0 m (cells 0..19), unknown beyond (under the wall too); a
// wall at cells x = 20 (z 1..10) across the map, with a 1 m door at cells y = 10..19 when
// `door`. The nearest drivable cells (x = 16, the terrestrial inflation's 0.3 m from the wall)
// are 4 cells from the unknown floor, within floor_lookout's reach: only the wall hides it.
std::unique_ptr<MotionWorld> room_before_unknown_floor(bool door) {
  auto w = std::make_unique<MotionWorld>(40, 30, 12);
  w->paint().occupied({{0, 0, 0}, {19, 29, 0}}).free({{0, 0, 1}, {39, 29, 11}});
  if (door)
    w->paint().occupied({{20, 0, 1}, {20, 9, 10}}).occupied({{20, 20, 1}, {20, 29, 10}});
  else
    w->paint().occupied({{20, 0, 1}, {20, 29, 10}});
  w->finish();
  return w;
}

TEST(FloorLookoutTest, IsWhereTheKnownFloorEndsNearestTheTargetFacingTheUnknownFloor) {
  const auto w = room_before_unknown_floor(/*door=*/true);
  const Eigen::Vector3d target = w->rest_on({38, 2, 1});
  const auto look = w->planner().floor_lookout(w->rolling({5, 15, 1}), target);
  ASSERT_TRUE(look.has_value());
  // By the wall, turned so that it looks through the door (the only way to the unknown floor):
  // along its yaw, within 4 cells, the doorway.
  const auto cell = w->grid().coord_to_index(look->sensor_position -
                                              Eigen::Vector3d(0, 0, w->params().sensor_height_ground_m));
  ASSERT_TRUE(cell.has_value());
  const Eigen::Vector3i c = w->grid().index_to_cell(*cell);
  EXPECT_GE(c.x(), 15);
  const Eigen::Vector3i dir(static_cast<int>(std::lround(std::cos(look->yaw_rad))),
                            static_cast<int>(std::lround(std::sin(look->yaw_rad))), 0);
  EXPECT_EQ(dir.x(), 1) << look->yaw_rad;
  bool through_door = false;
  for (int k = 1; k <= 4; ++k) {
    const Eigen::Vector3i n = c + k * dir;
    through_door = through_door || (n.x() == 20 && n.y() >= 10 && n.y() <= 19);
  }
  EXPECT_TRUE(through_door) << c.transpose() << " yaw " << look->yaw_rad;
  // The robot can drive there.
  MotionPlannerOptions o;
  o.modalities = ModalitySet::kTerrestrialOnly;
  const auto plan = w->planner(o).plan(
      w->rolling({5, 15, 1}), {look->sensor_position, look->yaw_rad, Modality::kTerrestrial});
  EXPECT_TRUE(plan.ok()) << to_string(plan.status);
}

TEST(FloorLookoutTest, UnknownFloorBehindAWallIsNoLookoutNorIsTheAir) {
  const auto w = room_before_unknown_floor(/*door=*/false);
  const Eigen::Vector3d target = w->rest_on({38, 15, 1});
  EXPECT_FALSE(w->planner().floor_lookout(w->rolling({5, 15, 1}), target).has_value());
  const auto open = room_before_unknown_floor(/*door=*/true);
  EXPECT_FALSE(open->planner()
                   .floor_lookout(open->flying(open->rest_on({5, 15, 1}) + Eigen::Vector3d(0, 0, 1)),
                                  target)
                   .has_value())
      << "from the air there is no rolling reach";
}

}  // namespace
}  // namespace tabv::test
