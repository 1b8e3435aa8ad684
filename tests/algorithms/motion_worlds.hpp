#pragma once
// Hand-built maps and independent trajectory checks for the bimodal motion planner tests
// (algorithms/motion/). Maps are 0.1 m grids painted cell by cell (voxel_world.hpp): a floor
// with a 1 m partition wall (optionally with a door, or reaching the top of the map), and a
// two-level map whose stair treads rise more than the wheel's step limit. The checks sample a
// trajectory densely and test every sample against the map and the vehicle's limits.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <sstream>
#include <vector>

#include "algorithms/ground/ground_segments.hpp"
#include "algorithms/inflation/inflated_views.hpp"
#include "algorithms/map/occupancy_grid.hpp"
#include "algorithms/motion/motion_planner.hpp"
#include "algorithms/motion/piecewise_trajectory.hpp"
#include "algorithms/voxel_world.hpp"

namespace tabv::test {

using algorithms::BimodalMotionPlanner;
using algorithms::BimodalTrajectory;
using algorithms::MotionGoal;
using algorithms::MotionPlannerOptions;
using algorithms::MotionStart;
using algorithms::TrajectorySample;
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
  [[nodiscard]] std::int32_t index(const Eigen::Vector3i& c) const { return grid_.cell_to_index(c); }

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
    return {rest_on(c) + Eigen::Vector3d(0, 0, params_.sensor_mount_z_m()), yaw, Modality::kTerrestrial};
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
    w->paint().free({{0, 0, 1}, {39, 29, 11}}).free({{0, 0, 12}, {13, 29, 19}}).free({{27, 0, 12}, {39, 29, 19}});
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
  for (int k = 0; k < 4; ++k) w->paint().occupied({{20 + 2 * k, 0, 0}, {21 + 2 * k, 19, 2 + 2 * k}});
  w->paint().occupied({{28, 0, 0}, {49, 19, 10}});
  w->finish();
  return w;
}

/// A trajectory sampled every dt, each sample tagged as part of a take-off or landing hold
/// (the piece where the modality changes: the vertical transition the controller flies).
struct Sampled {
  std::vector<double> t;
  std::vector<TrajectorySample> s;
  std::vector<bool> hold;
  double dt = 0.0;

  [[nodiscard]] std::size_t size() const { return s.size(); }
  [[nodiscard]] int switches() const {
    int n = 0;
    for (std::size_t i = 1; i < s.size(); ++i) n += s[i].modality != s[i - 1].modality;
    return n;
  }
  [[nodiscard]] bool any(Modality m) const {
    return std::any_of(s.begin(), s.end(), [&](const TrajectorySample& x) { return x.modality == m; });
  }
};

inline Sampled sample_all(const BimodalTrajectory& traj, Modality start_mode, double dt = 0.01) {
  Sampled out;
  out.dt = dt;
  const auto* pw = dynamic_cast<const algorithms::PiecewiseTrajectory*>(&traj);
  const int n = static_cast<int>(std::ceil(traj.duration() / dt));
  for (int k = 0; k <= n; ++k) {
    const double t = std::min(k * dt, traj.duration());
    out.t.push_back(t);
    out.s.push_back(traj.sample(t));
    bool hold = false;
    if (pw != nullptr) {
      const auto& pieces = pw->pieces();
      for (std::size_t i = 0; i < pieces.size(); ++i) {
        if (t < pieces[i].t0 || t > pieces[i].t0 + pieces[i].duration) continue;
        const Modality before = i ? pieces[i - 1].modality : start_mode;
        hold = hold || pieces[i].modality != before;
      }
    }
    out.hold.push_back(hold);
  }
  return out;
}

inline double speed_limit(const vehicle::VehicleParams& p, Modality m) {
  return m == Modality::kAerial ? p.max_speed_aerial_mps : p.max_speed_terrestrial_mps;
}
inline double accel_limit(const vehicle::VehicleParams& p, Modality m) {
  return m == Modality::kAerial ? p.max_accel_aerial_mps2 : p.max_accel_terrestrial_mps2;
}
inline double yaw_rate_limit(const vehicle::VehicleParams& p, Modality m) {
  return m == Modality::kAerial ? p.max_yaw_rate_aerial_radps : p.max_yaw_rate_terrestrial_radps;
}

inline double angle_diff(double a, double b) {
  return std::remainder(a - b, 2.0 * std::numbers::pi);
}

/// Speed, acceleration and yaw rate within each sample's modality limits, both as the samples
/// report them and by finite differences of consecutive samples; terrestrial motion only along
/// the heading (horizontal velocity parallel to (cos yaw, sin yaw), forward).
inline ::testing::AssertionResult respects_limits(const Sampled& x, const vehicle::VehicleParams& p) {
  std::ostringstream bad;
  int failures = 0;
  auto fail = [&](std::size_t i, const char* what, double value, double limit) {
    if (++failures <= 5) bad << "t=" << x.t[i] << " " << what << " " << value << " > " << limit << "; ";
  };
  const double tol = 1e-6;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const TrajectorySample& s = x.s[i];
    const Modality m = s.modality;
    if (s.velocity.norm() > speed_limit(p, m) + tol) fail(i, "speed", s.velocity.norm(), speed_limit(p, m));
    if (s.acceleration.norm() > accel_limit(p, m) + tol)
      fail(i, "accel", s.acceleration.norm(), accel_limit(p, m));
    if (std::abs(s.yaw_rate) > yaw_rate_limit(p, m) + tol)
      fail(i, "yaw rate", std::abs(s.yaw_rate), yaw_rate_limit(p, m));
    if (m == Modality::kTerrestrial) {
      const Eigen::Vector2d v = s.velocity.head<2>(), h(std::cos(s.yaw), std::sin(s.yaw));
      const double sideways = std::abs(v.x() * h.y() - v.y() * h.x());
      if (sideways > 1e-6) fail(i, "sideways velocity", sideways, 1e-6);
      if (v.dot(h) < -1e-6) fail(i, "backward velocity", -v.dot(h), 0.0);
    }
    if (i == 0) continue;
    const TrajectorySample& a = x.s[i - 1];
    const double dt = x.t[i] - x.t[i - 1];
    if (dt <= 0) continue;
    const double v_lim = std::max(speed_limit(p, a.modality), speed_limit(p, m));
    const double w_lim = std::max(yaw_rate_limit(p, a.modality), yaw_rate_limit(p, m));
    const Eigen::Vector3d d = s.position - a.position;
    if (d.norm() / dt > v_lim + 1e-3) fail(i, "finite-difference speed", d.norm() / dt, v_lim);
    if (std::abs(angle_diff(s.yaw, a.yaw)) / dt > w_lim + 1e-3)
      fail(i, "finite-difference yaw rate", std::abs(angle_diff(s.yaw, a.yaw)) / dt, w_lim);
    if (a.modality == Modality::kTerrestrial && m == Modality::kTerrestrial && !x.hold[i] && !x.hold[i - 1]) {
      const Eigen::Vector2d dh = d.head<2>();
      auto across = [&](double yaw) { return std::abs(dh.x() * std::sin(yaw) - dh.y() * std::cos(yaw)); };
      const double side = std::min(across(a.yaw), across(s.yaw));
      if (side > 1e-6) fail(i, "finite-difference sideways motion", side, 1e-6);
    }
  }
  if (failures == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << failures << " limit violations: " << bad.str();
}

/// Brute force of the aerial view at a cell: known free and every occupied cell centre
/// farther than the aerial radius (independent of InflatedViews).
inline bool brute_flyable(const algorithms::OccupancyGrid& g, const std::vector<Eigen::Vector3d>& occupied,
                          const Eigen::Vector3d& p, double radius) {
  const auto i = g.coord_to_index(p);
  if (!i || g.state(*i) != algorithms::CellState::kFree) return false;
  const Eigen::Vector3d c = g.index_to_coord(*i);
  return std::none_of(occupied.begin(), occupied.end(),
                      [&](const Eigen::Vector3d& o) { return (o - c).norm() <= radius + 1e-9; });
}

/// The ground cell a rolling body centre at p stands on (its surface cell), or -1.
inline std::int32_t stand_cell(const MotionWorld& w, const Eigen::Vector3d& p) {
  const auto i = w.grid().coord_to_index(p - Eigen::Vector3d(0, 0, w.params().rest_height_m() - 0.05));
  return i ? *i : -1;
}

/// Every sample in known free space; every terrestrial sample outside the transition holds
/// stands on a drivable ground cell (ground, free in the terrestrial view, at least
/// `edge_margin` from its segment's edge) at rest height; every aerial sample outside the
/// holds in a cell that is free in the aerial view (brute force).
inline ::testing::AssertionResult stays_safe(const Sampled& x, const MotionWorld& w, double edge_margin) {
  const auto& g = w.grid();
  std::vector<Eigen::Vector3d> occupied;
  for (std::int32_t i = 0; i < g.cell_count(); ++i)
    if (g.state(i) == algorithms::CellState::kOccupied) occupied.push_back(g.index_to_coord(i));
  const double radius = w.views().options().aerial_radius_m;
  std::ostringstream bad;
  int failures = 0;
  auto fail = [&](std::size_t i, const char* what) {
    if (++failures <= 5) bad << "t=" << x.t[i] << " at " << x.s[i].position.transpose() << ": " << what << "; ";
  };
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Eigen::Vector3d& p = x.s[i].position;
    if (g.state(p) != algorithms::CellState::kFree) fail(i, "not in known free space");
    if (x.hold[i]) continue;
    if (x.s[i].modality == Modality::kTerrestrial) {
      const std::int32_t c = stand_cell(w, p);
      if (c < 0 || !w.ground().is_ground(c)) {
        fail(i, "terrestrial, not on ground");
      } else {
        if (!w.views().traversable(c)) fail(i, "terrestrial, not traversable");
        if (w.ground().edge_distance(c) < edge_margin) fail(i, "terrestrial, within the edge margin");
        if (std::abs(p.z() - w.ground().surface_height(c) - w.params().rest_height_m()) > 1e-6)
          fail(i, "terrestrial, not at rest height");
      }
    } else if (!brute_flyable(g, occupied, p, radius)) {
      fail(i, "aerial, in an aerial-inflated cell");
    }
  }
  if (failures == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << failures << " unsafe samples: " << bad.str();
}

}  // namespace tabv::test
