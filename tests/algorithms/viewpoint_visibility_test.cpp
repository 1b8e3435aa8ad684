// IG of a viewpoint against hand-counted visibility, FoV edges, and the yaw optimiser
// (algorithms/viewpoint/visibility.hpp, yaw_optimizer.hpp).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "algorithms/viewpoint/visibility.hpp"
#include "algorithms/viewpoint/yaw_optimizer.hpp"
#include "algorithms/viewpoint_test_world.hpp"

namespace tabv::algorithms {
namespace {

using Eigen::Vector3d;
using test::Fill;
using test::in_box;
using vehicle::Modality;

constexpr double kDeg = std::numbers::pi / 180.0;

/// A level offset at azimuth `az_deg`, horizontal distance `d_xy` and height dz.
Vector3d offset_at(double az_deg, double d_xy, double dz) {
  return {d_xy * std::cos(az_deg * kDeg), d_xy * std::sin(az_deg * kDeg), dz};
}

TEST(FovTest, DepthCameraHorizontalEdgeIsHalfTheHorizontalFov) {
  const vehicle::SensorModel depth = vehicle::sensor_by_name("depth");
  EXPECT_TRUE(in_field_of_view(depth, offset_at(44.9, 2.0, 0.0), 0.0));
  EXPECT_FALSE(in_field_of_view(depth, offset_at(45.1, 2.0, 0.0), 0.0));
  EXPECT_TRUE(in_field_of_view(depth, offset_at(-44.9, 2.0, 0.0), 0.0));
  EXPECT_FALSE(in_field_of_view(depth, offset_at(-45.1, 2.0, 0.0), 0.0));
  // The same edges relative to a yaw of 100 deg.
  EXPECT_TRUE(in_field_of_view(depth, offset_at(144.9, 2.0, 0.0), 100.0 * kDeg));
  EXPECT_FALSE(in_field_of_view(depth, offset_at(145.1, 2.0, 0.0), 100.0 * kDeg));
  EXPECT_FALSE(in_field_of_view(depth, offset_at(180.0, 2.0, 0.0), 0.0));  // behind
}

TEST(FovTest, DepthCameraVerticalEdgeFollowsTheImagePlane) {
  const vehicle::SensorModel depth = vehicle::sensor_by_name("depth");
  // Straight ahead: |dz| / forward = tan(30 deg).
  EXPECT_TRUE(in_field_of_view(depth, offset_at(0, 2.0, 2.0 * std::tan(29.9 * kDeg)), 0.0));
  EXPECT_FALSE(in_field_of_view(depth, offset_at(0, 2.0, 2.0 * std::tan(30.1 * kDeg)), 0.0));
  EXPECT_TRUE(in_field_of_view(depth, offset_at(0, 2.0, -2.0 * std::tan(29.9 * kDeg)), 0.0));
  EXPECT_FALSE(in_field_of_view(depth, offset_at(0, 2.0, -2.0 * std::tan(30.1 * kDeg)), 0.0));
  // Off-axis by 40 deg the forward distance is d cos 40: the vertical edge is lower.
  const double forward = 2.0 * std::cos(40.0 * kDeg);
  EXPECT_TRUE(in_field_of_view(depth, offset_at(40, 2.0, forward * std::tan(29.9 * kDeg)), 0.0));
  EXPECT_FALSE(in_field_of_view(depth, offset_at(40, 2.0, forward * std::tan(30.1 * kDeg)), 0.0));
  // Directly above: never.
  EXPECT_FALSE(fov_yaw_half_width(depth, Vector3d(0, 0, 1)).has_value());
}

// Supp. 10 as paper-gaps reads it: rolling, the planner counts the upper half of the FoV only
// (the lower half sees the nearby floor).
TEST(FovTest, TerrestrialPlanningFovIsTheUpperHalf) {
  const vehicle::SensorModel aerial = vehicle::sensor_by_name("depth");
  const vehicle::SensorModel rolling = vehicle::planning_fov(aerial, Modality::kTerrestrial);
  const Vector3d at_20_deg = offset_at(0, 2.0, 2.0 * std::tan(20.0 * kDeg));
  EXPECT_TRUE(in_field_of_view(aerial, at_20_deg, 0.0));
  EXPECT_TRUE(in_field_of_view(rolling, at_20_deg, 0.0));
  EXPECT_TRUE(in_field_of_view(rolling, offset_at(0, 2.0, 2.0 * std::tan(29.9 * kDeg)), 0.0));
  EXPECT_FALSE(in_field_of_view(rolling, offset_at(0, 2.0, 2.0 * std::tan(30.1 * kDeg)), 0.0));
  const Vector3d below = offset_at(0, 2.0, -2.0 * std::tan(5.0 * kDeg));
  EXPECT_TRUE(in_field_of_view(aerial, below, 0.0));
  EXPECT_FALSE(in_field_of_view(rolling, below, 0.0));
  EXPECT_TRUE(in_field_of_view(rolling, offset_at(0, 2.0, 0.0), 0.0));  // the horizon itself
  // Horizontal FoV kept.
  EXPECT_TRUE(in_field_of_view(rolling, offset_at(44.9, 2.0, 0.0), 0.0));
  EXPECT_FALSE(in_field_of_view(rolling, offset_at(45.1, 2.0, 0.0), 0.0));
}

TEST(FovTest, LidarSeesEveryAzimuthWithinItsElevationBand) {
  const vehicle::SensorModel lidar = vehicle::sensor_by_name("lidar");
  for (double az = -180.0; az < 180.0; az += 10.0) {
    EXPECT_TRUE(in_field_of_view(lidar, offset_at(az, 2.0, 2.0 * std::tan(29.9 * kDeg)), 0.3));
    EXPECT_FALSE(in_field_of_view(lidar, offset_at(az, 2.0, 2.0 * std::tan(30.1 * kDeg)), 0.3));
  }
  EXPECT_DOUBLE_EQ(*fov_yaw_half_width(lidar, offset_at(10, 1, 0)), std::numbers::pi);
  const vehicle::SensorModel livox = vehicle::sensor_by_name("livox");
  EXPECT_TRUE(in_field_of_view(livox, offset_at(89.9, 2.0, 0.0), 0.0));
  EXPECT_FALSE(in_field_of_view(livox, offset_at(90.1, 2.0, 0.0), 0.0));
  // Spherical: the elevation edge does not depend on the azimuth.
  EXPECT_TRUE(in_field_of_view(livox, offset_at(80, 2.0, 2.0 * std::tan(29.9 * kDeg)), 0.0));
}

TEST(FovTest, YawWindowAgreesWithTheCameraFrameTestOnRandomOffsets) {
  // Independent answer: rotate into the camera frame and test the image-plane bounds.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0), yaw_u(-std::numbers::pi, std::numbers::pi);
  for (const char* name : {"depth", "livox"}) {
    for (Modality m : {Modality::kAerial, Modality::kTerrestrial}) {
      const vehicle::SensorModel s = vehicle::planning_fov(vehicle::sensor_by_name(name), m);
      const double lo = (s.v_center_deg - 0.5 * s.v_fov_deg) * kDeg, hi = (s.v_center_deg + 0.5 * s.v_fov_deg) * kDeg;
      const double th = std::tan(0.5 * s.h_fov_deg * kDeg), t_lo = std::tan(lo), t_hi = std::tan(hi);
      int checked = 0;
      for (int i = 0; i < 20000; ++i) {
        const Vector3d o(u(rng), u(rng), u(rng));
        const double yaw = yaw_u(rng);
        const double fwd = o.x() * std::cos(yaw) + o.y() * std::sin(yaw);
        const double lat = -o.x() * std::sin(yaw) + o.y() * std::cos(yaw);
        bool expected;
        double margin;
        if (s.projection == vehicle::Projection::kPinhole) {
          expected = fwd > 0 && std::abs(lat) <= fwd * th && o.z() >= fwd * t_lo && o.z() <= fwd * t_hi;
          margin = std::min({std::abs(std::abs(lat) - fwd * th), std::abs(o.z() - fwd * t_lo),
                             std::abs(o.z() - fwd * t_hi)});
        } else {
          const double az = std::atan2(lat, fwd), el = std::atan2(o.z(), std::hypot(fwd, lat));
          expected = std::abs(az) <= 0.5 * s.h_fov_deg * kDeg && el >= lo && el <= hi;
          margin = std::min({std::abs(std::abs(az) - 0.5 * s.h_fov_deg * kDeg), std::abs(el - lo), std::abs(el - hi)});
        }
        if (margin < 1e-6) continue;  // on an edge: either answer is right
        ++checked;
        ASSERT_EQ(in_field_of_view(s, o, yaw), expected)
            << name << " offset " << o.transpose() << " yaw " << yaw;
      }
      EXPECT_GT(checked, 19000);
    }
  }
}

/// The hand-counted scene: a 5 x 4 x 2.2 m free room; the sensor at V looks toward +x.
/// Targets (cell centres) in six groups, each visible or not for one clear reason.
struct HandScene {
  static constexpr double kRes = 0.1;
  Vector3d v{1.05, 2.05, 1.05};
  OccupancyGrid grid;
  std::vector<std::int32_t> visible, blocked_by_wall, blocked_by_unknown, out_of_range, behind,
      above, steep;  // steep: in the aerial vertical FoV only

  HandScene()
      : grid(test::make_grid(Eigen::AlignedBox3d(Vector3d(0, 0, 0), Vector3d(5, 4, 2.2)), kRes,
                             [](const Vector3d& c) {
                               // An occupied wall and an unknown block, both 0.1 m thick at x
                               // = 2.5.
                               if (in_box(c, {2.5, 2.5, 0.5}, {2.6, 3.5, 1.6}))
                                 return Fill::kOccupied;
                               if (in_box(c, {2.5, 0.9, 0.5}, {2.6, 1.6, 1.6}))
                                 return Fill::kUnknown;
                               return Fill::kFree;
                             })) {
    auto add = [&](std::vector<std::int32_t>& group, double x, double y, double z) {
      group.push_back(*grid.coord_to_index({x, y, z}));
    };
    for (double y : {1.85, 1.95, 2.05, 2.15}) add(visible, 3.05, y, 1.05);
    for (double y : {2.85, 2.95, 3.05}) add(blocked_by_wall, 3.05, y, 1.05);
    for (double y : {1.15, 1.25}) add(blocked_by_unknown, 3.05, y, 1.05);
    for (double y : {2.05, 2.25}) add(out_of_range, 4.85, y, 1.05);  // 3.8 m > 3.5 m
    for (double y : {2.05, 2.25}) add(behind, 0.25, y, 1.05);
    for (double x : {1.85, 1.95}) add(above, x, 2.05, 2.05);  // 51 deg up
    for (double y : {2.05, 2.15}) add(steep, 2.05, y, 1.45);  // ~22 deg up: aerial only
  }

  [[nodiscard]] std::vector<std::int32_t> all() const {
    std::vector<std::int32_t> cells;
    for (const auto* g :
         {&visible, &blocked_by_wall, &blocked_by_unknown, &out_of_range, &behind, &above, &steep})
      cells.insert(cells.end(), g->begin(), g->end());
    return cells;
  }
};

std::vector<std::int32_t> seen_cells(const ViewpointCoverage& c, const CoverageTargets& t) {
  std::vector<std::int32_t> cells;
  for (const std::int32_t i : c.visible) cells.push_back(t.cells[static_cast<std::size_t>(i)]);
  std::sort(cells.begin(), cells.end());
  return cells;
}

TEST(VisibilityTest, IgEqualsTheHandCountedVisibleCells) {
  const HandScene s;
  const FrontierCluster cluster = test::make_cluster(s.grid, s.all(), 1);
  ViewpointOptions options;
  options.use_downsampled = false;
  const CoverageTargets targets = make_targets(s.grid, cluster, options);
  ASSERT_EQ(targets.total_weight, 17);
  const VisibilityEvaluator eval(s.grid, vehicle::sensor_by_name("depth"), options);

  // Aerial: the clear row and the two steep cells (the yaw toward +x sees both groups).
  const ViewpointCoverage aerial = eval.evaluate(s.v, Modality::kAerial, targets, 0.0);
  std::vector<std::int32_t> expected = s.visible;
  expected.insert(expected.end(), s.steep.begin(), s.steep.end());
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(aerial.viewpoint.ig, 6);
  EXPECT_EQ(seen_cells(aerial, targets), expected);
  EXPECT_NEAR(aerial.viewpoint.yaw_rad, 0.0, 1e-12);  // ties go to the reference yaw
  EXPECT_EQ(aerial.viewpoint.modality, Modality::kAerial);

  // Terrestrial at the same position: the upper half of the FoV (paper-gaps) still holds the
  // level row and the steep cells (22 deg up), the half about the horizon (+-15 deg) loses them.
  const ViewpointCoverage rolling = eval.evaluate(s.v, Modality::kTerrestrial, targets, 0.0);
  EXPECT_EQ(rolling.viewpoint.ig, 6);
  EXPECT_EQ(seen_cells(rolling, targets), expected);
  ViewpointOptions centred = options;
  centred.terrestrial_fov_upper_half = false;
  const VisibilityEvaluator eval_centred(s.grid, vehicle::sensor_by_name("depth"), centred);
  const ViewpointCoverage level = eval_centred.evaluate(s.v, Modality::kTerrestrial, targets, 0.0);
  std::vector<std::int32_t> row = s.visible;
  std::sort(row.begin(), row.end());
  EXPECT_EQ(level.viewpoint.ig, 4);
  EXPECT_EQ(seen_cells(level, targets), row);
}

TEST(VisibilityTest, YawIsOptimisedAwayFromABadReference) {
  const HandScene s;
  const FrontierCluster cluster = test::make_cluster(s.grid, s.all(), 1);
  ViewpointOptions options;
  options.use_downsampled = false;
  const CoverageTargets targets = make_targets(s.grid, cluster, options);
  const VisibilityEvaluator eval(s.grid, vehicle::sensor_by_name("depth"), options);
  // Reference pointing backwards: the optimiser turns to the clear row (6 cells), not the
  // two cells behind.
  const ViewpointCoverage c = eval.evaluate(s.v, Modality::kAerial, targets, std::numbers::pi);
  EXPECT_EQ(c.viewpoint.ig, 6);
  EXPECT_LT(std::abs(wrap_angle(c.viewpoint.yaw_rad)), 45.0 * kDeg);
  // Only the two cells behind are in the FoV looking backwards.
  std::vector<YawWindow> windows;
  eval.yaw_windows(s.v, Modality::kAerial, targets, windows);
  int behind = 0;
  for (const YawWindow& w : windows) behind += window_contains(w, std::numbers::pi) ? 1 : 0;
  EXPECT_EQ(behind, 2);
}

TEST(VisibilityTest, LidarCountsEveryUnblockedCellInRangeAndBand) {
  const HandScene s;
  const FrontierCluster cluster = test::make_cluster(s.grid, s.all(), 1);
  ViewpointOptions options;
  options.use_downsampled = false;
  const CoverageTargets targets = make_targets(s.grid, cluster, options);
  // 360 x [-30, 30] deg, 4.5 m: the row, the cells behind, the steep ones and the far ones.
  const VisibilityEvaluator eval(s.grid, vehicle::sensor_by_name("lidar"), options);
  const ViewpointCoverage c = eval.evaluate(s.v, Modality::kAerial, targets, 0.3);
  EXPECT_EQ(c.viewpoint.ig, 4 + 2 + 2 + 2);
  EXPECT_DOUBLE_EQ(c.viewpoint.yaw_rad, 0.3);  // any yaw: faces the reference
}

TEST(VisibilityTest, LineOfSightStopsAtOccupiedAndUnknownCells) {
  const HandScene s;
  const VisibilityEvaluator eval(s.grid, vehicle::sensor_by_name("depth"), {});
  const Eigen::Vector3f v = s.v.cast<float>();
  EXPECT_TRUE(eval.line_of_sight(v, Eigen::Vector3f(3.05f, 2.05f, 1.05f)));
  EXPECT_FALSE(eval.line_of_sight(v, Eigen::Vector3f(3.05f, 3.05f, 1.05f)));  // wall
  EXPECT_FALSE(eval.line_of_sight(v, Eigen::Vector3f(3.05f, 1.25f, 1.05f)));  // unknown
  // The target cell itself may be anything: the ray ends before it.
  EXPECT_TRUE(eval.line_of_sight(v, Eigen::Vector3f(2.55f, 3.05f, 1.05f)));
  // Leaving the grid counts as unknown.
  EXPECT_FALSE(eval.line_of_sight(v, Eigen::Vector3f(6.0f, 2.05f, 1.05f)));
}

TEST(VisibilityTest, LineOfSightAgreesWithAFineRayMarch) {
  // A 3 x 3 x 2 m map with random occupied (4 %) and unknown (4 %) cells. Independent answer:
  // march each segment in 1 mm steps and look up the cell of every point before the end's
  // cell. The two may differ only on rays grazing a cell edge within the step.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const OccupancyGrid grid = test::make_grid(
      Eigen::AlignedBox3d(Vector3d(0, 0, 0), Vector3d(3, 3, 2)), 0.1, [&](const Vector3d&) {
        const double r = u01(rng);
        return r < 0.04 ? Fill::kOccupied : (r < 0.08 ? Fill::kUnknown : Fill::kFree);
      });
  const VisibilityEvaluator eval(grid, vehicle::sensor_by_name("depth"), {});
  int agree = 0, rays = 0, blocked = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vector3d a(0.05 + 2.9 * u01(rng), 0.05 + 2.9 * u01(rng), 0.05 + 1.9 * u01(rng));
    const Vector3d b = grid.index_to_coord(*grid.coord_to_index(
        {0.05 + 2.9 * u01(rng), 0.05 + 2.9 * u01(rng), 0.05 + 1.9 * u01(rng)}));
    const std::int32_t end_cell = *grid.coord_to_index(b);
    bool clear = true;
    const int steps = static_cast<int>((b - a).norm() / 0.001) + 1;
    for (int k = 0; k <= steps && clear; ++k) {
      const auto c = grid.coord_to_index(a + (b - a) * (static_cast<double>(k) / steps));
      if (*c == end_cell) break;
      clear = grid.state(*c) == CellState::kFree;
    }
    ++rays;
    blocked += clear ? 0 : 1;
    agree += eval.line_of_sight(a.cast<float>(), b.cast<float>()) == clear ? 1 : 0;
  }
  EXPECT_GT(blocked, rays / 10);      // the scene does block rays
  EXPECT_LT(blocked, rays * 9 / 10);  // and leaves many clear
  EXPECT_GE(agree, rays * 99 / 100);
}

// ViewpointOptions::reveal_unknown_side. A 0.6 m box whose faces were seen from the floor and
// whose top was not (its top layer and inside unknown), and a door in a wall at y = 3.5 to an
// unknown room. The free cells over the box top are frontier cells whose unknown side is
// below them: from a rolling sensor at 0.25 m the old test sees the front ones over the box's
// edge, but no ray to the unknown top gets past the box's front face; from the air both tests
// see them. Through the door every frontier cell in sight has its unknown side behind it.
TEST(VisibilityTest, RevealTestSeesAFrontierOnlyWhereARayReachesItsUnknownSide) {
  const Vector3d box_lo(3.0, 1.5, 0.0), box_hi(4.0, 2.5, 0.6);
  const Vector3d inner_lo(3.1, 1.6, 0.0), inner_hi(3.9, 2.4, 0.6);
  const OccupancyGrid grid = test::make_grid(
      Eigen::AlignedBox3d(Vector3d(0, 0, 0), Vector3d(6, 5, 2)), 0.1, [&](const Vector3d& p) {
        if (p.y() >= 3.6) return Fill::kUnknown;  // the room behind the wall
        if (p.y() >= 3.5) return p.x() >= 1.0 && p.x() < 2.0 ? Fill::kFree : Fill::kOccupied;
        if (in_box(p, inner_lo, inner_hi)) return Fill::kUnknown;  // the top layer and inside
        if (in_box(p, box_lo, box_hi)) return Fill::kOccupied;     // the faces seen
        return Fill::kFree;
      });
  std::vector<std::int32_t> top, door;
  for (std::int32_t i = 0; i < grid.cell_count(); ++i) {
    const Vector3d p = grid.index_to_coord(i);
    if (in_box(p, Vector3d(3.1, 1.6, 0.6), Vector3d(3.9, 2.4, 0.7))) top.push_back(i);
    if (in_box(p, Vector3d(1.0, 3.5, 0.0), Vector3d(2.0, 3.6, 2.0))) door.push_back(i);
  }
  ViewpointOptions plain;
  plain.use_downsampled = false;
  ViewpointOptions reveal = plain;
  reveal.reveal_unknown_side = true;
  const vehicle::SensorModel depth = vehicle::sensor_by_name("depth");
  const VisibilityEvaluator before(grid, depth, plain), after(grid, depth, reveal);
  const CoverageTargets top_targets = make_targets(grid, test::make_cluster(grid, top, 1), plain);
  const CoverageTargets door_targets =
      make_targets(grid, test::make_cluster(grid, door, 2), plain);
  const Vector3d rolling(1.05, 2.05, 0.25), above(2.25, 2.05, 1.45);
  // Rolling, facing the box (+x): the old test counts the sheet's front rows, the new none.
  EXPECT_GT(before.evaluate(rolling, Modality::kTerrestrial, top_targets, 0.0).viewpoint.ig, 0);
  EXPECT_EQ(after.evaluate(rolling, Modality::kTerrestrial, top_targets, 0.0).viewpoint.ig, 0);
  // From the air over its near edge, looking down at it, both see the top.
  const int air_before = before.evaluate(above, Modality::kAerial, top_targets, 0.0).viewpoint.ig;
  const int air_after = after.evaluate(above, Modality::kAerial, top_targets, 0.0).viewpoint.ig;
  EXPECT_GT(air_after, 0);
  EXPECT_EQ(air_after, air_before);
  // The door, rolling and facing it (+y): the same cells by either test.
  const double to_door = std::numbers::pi / 2;
  const int door_before =
      before.evaluate(rolling, Modality::kTerrestrial, door_targets, to_door).viewpoint.ig;
  EXPECT_GT(door_before, 10);
  EXPECT_EQ(after.evaluate(rolling, Modality::kTerrestrial, door_targets, to_door).viewpoint.ig,
            door_before);
  // reveals() by hand: a sheet cell whose unknown side is hidden, one over the box's far half
  // seen from above, and a cell that is no frontier (no unknown neighbour).
  const auto index = [&](double x, double y, double z) { return *grid.coord_to_index({x, y, z}); };
  EXPECT_FALSE(after.reveals(rolling.cast<float>(), index(3.15, 2.05, 0.65)));
  EXPECT_TRUE(after.reveals(above.cast<float>(), index(3.45, 2.05, 0.65)));
  EXPECT_FALSE(after.reveals(rolling.cast<float>(), index(2.05, 2.05, 0.65)));
}

TEST(VisibilityTest, DownsampledTargetsWeighTheirBlocks) {
  // A 9 x 9 frontier plane of cells: 3 x 3 blocks of 9 cells each at down_sample 3.
  const OccupancyGrid grid =
      test::make_grid(Eigen::AlignedBox3d(Vector3d(0, 0, 0), Vector3d(3, 3, 3)), 0.1,
                      [](const Vector3d&) { return Fill::kFree; });
  std::vector<std::int32_t> cells;
  for (int y = 0; y < 9; ++y)
    for (int z = 0; z < 9; ++z)
      cells.push_back(*grid.coord_to_index({2.05, 0.05 + 0.1 * (y + 6), 0.05 + 0.1 * (z + 6)}));
  const FrontierCluster cluster = test::make_cluster(grid, cells, 3);
  const CoverageTargets t = make_targets(grid, cluster, {});
  EXPECT_EQ(t.size(), 9u);
  EXPECT_EQ(t.total_weight, 81);
  for (const std::int32_t w : t.weights) EXPECT_EQ(w, 9);
  ViewpointOptions mismatched;
  mismatched.down_sample = 2;
  EXPECT_THROW((void)make_targets(grid, cluster, mismatched), std::invalid_argument);
}

TEST(YawOptimizerTest, PicksTheCandidateYawInsideTheMostWeight) {
  // Windows around 90 deg (weight 5) and around 0 deg (weight 3): the 15 deg grid from a
  // reference of 0 contains 90 deg exactly.
  const std::vector<YawWindow> windows = {{0, 90.0 * kDeg, 10.0 * kDeg}, {1, 0.0, 10.0 * kDeg}};
  const std::vector<std::int32_t> weights = {5, 3};
  const YawChoice c = best_yaw(windows, weights, 0.0, 15.0 * kDeg);
  EXPECT_NEAR(c.yaw_rad, 90.0 * kDeg, 1e-12);
  EXPECT_EQ(c.ig, 5);
  // A tie resolves to the smallest turn from the reference.
  const std::vector<std::int32_t> equal = {3, 3};
  EXPECT_NEAR(best_yaw(windows, equal, 0.0, 15.0 * kDeg).yaw_rad, 0.0, 1e-12);
  EXPECT_NEAR(wrap_angle(3.0 * std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrap_angle(-std::numbers::pi), std::numbers::pi, 1e-12);
}

TEST(YawOptimizerTest, EqualsTestingEveryCandidateYawAgainstEveryWindow) {
  // Independent answer: the pairwise test over the candidate yaws in the same order.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> az(-std::numbers::pi, std::numbers::pi), hw(0.0, 3.3);
  std::uniform_int_distribution<int> wt(1, 9), n(0, 40);
  for (const double step_deg : {15.0, 25.0, 7.0, 360.0}) {
    for (int trial = 0; trial < 300; ++trial) {
      std::vector<YawWindow> windows;
      std::vector<std::int32_t> weights;
      const int m = n(rng);
      for (int i = 0; i < m; ++i) {
        // Some windows put an edge exactly on a candidate yaw.
        const double centre =
            trial % 3 == 0 ? std::round(az(rng) / (15 * kDeg)) * 15 * kDeg : az(rng);
        const double half =
            trial % 3 == 0 ? 15 * kDeg * std::round(hw(rng) / (15 * kDeg)) : hw(rng);
        windows.push_back({i, centre, std::min(half, std::numbers::pi)});
        weights.push_back(wt(rng));
      }
      const double ref = az(rng), step = step_deg * kDeg;
      const int count =
          std::max(1, static_cast<int>(std::ceil(2.0 * std::numbers::pi / step - 1e-9)));
      YawChoice expected{wrap_angle(ref), -1};
      for (int i = 0; i < count; ++i) {
        const int k = (i % 2 == 1) ? (i + 1) / 2 : -(i / 2);
        const double yaw = wrap_angle(ref + k * step);
        std::int32_t ig = 0;
        for (const YawWindow& w : windows) ig += window_contains(w, yaw) ? weights[w.target] : 0;
        if (ig > expected.ig) expected = {yaw, ig};
      }
      const YawChoice got = best_yaw(windows, weights, ref, step);
      ASSERT_EQ(got.ig, expected.ig) << "step " << step_deg << " trial " << trial;
      ASSERT_EQ(got.yaw_rad, expected.yaw_rad);
    }
  }
}

}  // namespace
}  // namespace tabv::algorithms
