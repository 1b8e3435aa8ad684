#pragma once
// Hand-built maps for the bimodal motion planner tests (algorithms/motion/): 0.1 m grids
// painted cell by cell (voxel_world.hpp) with their ground segments and inflated views: a
// floor with a 1 m partition wall (optionally with a door, reaching the top of the map, or
// with the space above it unobserved), and a two-level map whose stair treads rise more than
// the wheel's step limit. Trajectory checks: motion_checks.hpp.

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "algorithms/ground/ground_segments.hpp"
#include "algorithms/inflation/inflated_views.hpp"
#include "algorithms/map/occupancy_grid.hpp"
#include "algorithms/motion/motion_planner.hpp"
#include "algorithms/voxel_world.hpp"

namespace tabv::test {

using algorithms::BimodalMotionPlanner;
using algorithms::MotionGoal;
using algorithms::MotionPlannerOptions;
using algorithms::MotionStart;
using vehicle::Modality;

/// A painted map with its ground segments and inflated views (built by finish()).
class MotionWorld {
 public:
  MotionWorld(int nx, int ny, int nz) : grid_(make_grid(nx, ny, nz)), painter_(grid_) {}
  MotionWorld(const MotionWorld&) = delete;
  MotionWorld& operator=(const MotionWorld&) = delete;

  VoxelPainter& paint() { return painter_; }
  /// Applies the paint as one map update and builds the ground segments and views.
  void finish() {
    painter_.apply(grid_);
    ground_ = std::make_unique<algorithms::GroundSegments>(grid_);
    views_ = std::make_unique<algorithms::InflatedViews>(grid_, *ground_);
  }

  [[nodiscard]] const algorithms::OccupancyGrid& grid() const { return grid_; }
  [[nodiscard]] const algorithms::GroundSegments& ground() const { return *ground_; }
  [[nodiscard]] const algorithms::InflatedViews& views() const { return *views_; }
  [[nodiscard]] const vehicle::VehicleParams& params() const { return params_; }
  [[nodiscard]] BimodalMotionPlanner planner(const MotionPlannerOptions& o = {}) const {
    return BimodalMotionPlanner(grid_, *ground_, *views_, params_, o);
  }
  [[nodiscard]] std::int32_t index(const Eigen::Vector3i& c) const {
    return grid_.cell_to_index(c);
  }

  /// Body centre resting on ground cell c (the surface is the cell's bottom face).
  [[nodiscard]] Eigen::Vector3d rest_on(const Eigen::Vector3i& c) const {
    return {centre(c).x(), centre(c).y(), 0.1 * c.z() + params_.rest_height_m()};
  }
  [[nodiscard]] MotionStart rolling(const Eigen::Vector3i& c, double yaw = 0.0) const {
    return {rest_on(c), Eigen::Vector3d::Zero(), yaw, Modality::kTerrestrial};
  }
  [[nodiscard]] MotionStart flying(const Eigen::Vector3d& body, double yaw = 0.0) const {
    return {body, Eigen::Vector3d::Zero(), yaw, Modality::kAerial};
  }
  /// A terrestrial viewpoint over ground cell c (sensor at the rolling sensor height).
  [[nodiscard]] MotionGoal ground_goal(const Eigen::Vector3i& c, double yaw = 0.0) const {
    return {rest_on(c) + Eigen::Vector3d(0, 0, params_.sensor_mount_z_m()), yaw,
            Modality::kTerrestrial};
  }
  /// An aerial viewpoint whose body centre is at `body`.
  [[nodiscard]] MotionGoal air_goal(const Eigen::Vector3d& body, double yaw = 0.0) const {
    return {body + Eigen::Vector3d(0, 0, params_.sensor_mount_z_m()), yaw, Modality::kAerial};
  }

 private:
  algorithms::OccupancyGrid grid_;
  VoxelPainter painter_;
  std::unique_ptr<algorithms::GroundSegments> ground_;
  std::unique_ptr<algorithms::InflatedViews> views_;
  vehicle::VehicleParams params_;
};

enum class Wall { kPartition, kWithDoor, kToTheTop, kUnknownAbove };

/// 4 x 3 x 2 m (40 x 30 x 20 cells): a floor (cells z = 0, surface 0.1 m) and a wall across
/// x = 2.0 .. 2.1 m that is 1 m tall (cells z = 1..10). kWithDoor: a 1 m door at
/// y = 1.0 .. 2.0 m; kToTheTop: the wall fills the map's height; kUnknownAbove: the space above
/// the wall (x = 1.4 .. 2.7 m, z > 1.1 m) was never observed.
inline std::unique_ptr<MotionWorld> partition_world(Wall kind = Wall::kPartition) {
  auto w = std::make_unique<MotionWorld>(40, 30, 20);
  w->paint().occupied({{0, 0, 0}, {39, 29, 0}});
  if (kind == Wall::kUnknownAbove)
    w->paint()
        .free({{0, 0, 1}, {39, 29, 11}})
        .free({{0, 0, 12}, {13, 29, 19}})
        .free({{27, 0, 12}, {39, 29, 19}});
  else
    w->paint().free({{0, 0, 1}, {39, 29, 19}});
  const int top = kind == Wall::kToTheTop ? 19 : 10;
  if (kind == Wall::kWithDoor)  // occupied wins within one update: paint around the door
    w->paint().occupied({{20, 0, 1}, {20, 9, top}}).occupied({{20, 20, 1}, {20, 29, top}});
  else
    w->paint().occupied({{20, 0, 1}, {20, 29, top}});
  w->finish();
  return w;
}

/// 5 x 2 x 2.5 m (50 x 20 x 25 cells): a lower floor (x < 2.0 m, surface 0.1 m), four stair
/// treads 0.2 m deep rising 0.2 m each (x = 2.0 .. 2.8 m; surfaces 0.3, 0.5, 0.7, 0.9 m; each
/// 40 cells, too small to be ground, and twice the step limit apart), and a platform
/// (x >= 2.8 m, surface 1.1 m) with a drop edge at x = 2.8 m.
inline std::unique_ptr<MotionWorld> stair_world() {
  auto w = std::make_unique<MotionWorld>(50, 20, 25);
  w->paint().free({{0, 0, 0}, {49, 19, 24}}).occupied({{0, 0, 0}, {49, 19, 0}});
  for (int k = 0; k < 4; ++k)
    w->paint().occupied({{20 + 2 * k, 0, 0}, {21 + 2 * k, 19, 2 + 2 * k}});
  w->paint().occupied({{28, 0, 0}, {49, 19, 10}});
  w->finish();
  return w;
}

}  // namespace tabv::test
