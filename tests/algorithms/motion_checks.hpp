#pragma once
// Independent checks of planned trajectories for the motion planner tests: a trajectory is
// sampled densely and every sample is tested against the vehicle's limits (as reported and by
// finite differences) and against the map (known free; drivable ground while rolling; the
// aerial view, by brute force, while flying), outside the take-off and landing holds.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <vector>

#include "algorithms/motion/piecewise_trajectory.hpp"
#include "algorithms/motion_worlds.hpp"

namespace tabv::test {

using algorithms::BimodalTrajectory;
using algorithms::TrajectorySample;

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
    return std::any_of(s.begin(), s.end(),
                       [&](const TrajectorySample& x) { return x.modality == m; });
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
inline ::testing::AssertionResult respects_limits(const Sampled& x,
                                                  const vehicle::VehicleParams& p) {
  std::ostringstream bad;
  int failures = 0;
  auto fail = [&](std::size_t i, const char* what, double value, double limit) {
    if (++failures <= 5)
      bad << "t=" << x.t[i] << " " << what << " " << value << " > " << limit << "; ";
  };
  const double tol = 1e-6;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const TrajectorySample& s = x.s[i];
    const Modality m = s.modality;
    if (s.velocity.norm() > speed_limit(p, m) + tol)
      fail(i, "speed", s.velocity.norm(), speed_limit(p, m));
    if (s.acceleration.norm() > accel_limit(p, m) + tol)
      fail(i, "accel", s.acceleration.norm(), accel_limit(p, m));
    if (std::abs(s.yaw_rate) > yaw_rate_limit(p, m) + tol)
      fail(i, "yaw rate", std::abs(s.yaw_rate), yaw_rate_limit(p, m));
    if (m == Modality::kTerrestrial) {
      const Eigen::Vector2d v = s.velocity.head<2>(), h(std::cos(s.yaw), std::sin(s.yaw));
      const double sideways = std::abs(v.x() * h.y() - v.y() * h.x());
      if (sideways > 1e-6) fail(i, "sideways velocity", sideways, 1e-6);
      if (!s.backward && v.dot(h) < -1e-6) fail(i, "backward velocity", -v.dot(h), 0.0);
      if (s.backward && v.dot(h) > 1e-6) fail(i, "forward velocity backing up", v.dot(h), 0.0);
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
    if (a.modality == Modality::kTerrestrial && m == Modality::kTerrestrial && !x.hold[i] &&
        !x.hold[i - 1]) {
      const Eigen::Vector2d dh = d.head<2>();
      auto across = [&](double yaw) {
        return std::abs(dh.x() * std::sin(yaw) - dh.y() * std::cos(yaw));
      };
      // A chord of an arc leaves both end headings by half the turn between them: on a
      // curve the step may be that far off the heading, on a straight line not at all.
      const double side = std::min(across(a.yaw), across(s.yaw));
      const double chord = dh.norm() * std::abs(std::sin(0.5 * angle_diff(s.yaw, a.yaw))) + 1e-6;
      if (side > chord) fail(i, "finite-difference sideways motion", side, chord);
    }
  }
  if (failures == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << failures << " limit violations: " << bad.str();
}

/// Brute force of the aerial view at a cell: known free and every occupied cell centre
/// farther than the aerial radius (independent of InflatedViews).
inline bool brute_flyable(const algorithms::OccupancyGrid& g,
                          const std::vector<Eigen::Vector3d>& occupied, const Eigen::Vector3d& p,
                          double radius) {
  const auto i = g.coord_to_index(p);
  if (!i || g.state(*i) != algorithms::CellState::kFree) return false;
  const Eigen::Vector3d c = g.index_to_coord(*i);
  return std::none_of(occupied.begin(), occupied.end(),
                      [&](const Eigen::Vector3d& o) { return (o - c).norm() <= radius + 1e-9; });
}

/// The ground cell a rolling body centre at p stands on (its surface cell), or -1.
inline std::int32_t stand_cell(const MotionWorld& w, const Eigen::Vector3d& p) {
  const auto i =
      w.grid().coord_to_index(p - Eigen::Vector3d(0, 0, w.params().rest_height_m() - 0.05));
  return i ? *i : -1;
}

/// Every sample in known free space; every terrestrial sample outside the transition holds
/// stands on a drivable ground cell (ground, free in the terrestrial view, at least
/// `edge_margin` from its segment's edge) at rest height; every aerial sample outside the
/// holds in a cell that is free in the aerial view (brute force).
inline ::testing::AssertionResult stays_safe(const Sampled& x, const MotionWorld& w,
                                             double edge_margin) {
  const auto& g = w.grid();
  std::vector<Eigen::Vector3d> occupied;
  for (std::int32_t i = 0; i < g.cell_count(); ++i)
    if (g.state(i) == algorithms::CellState::kOccupied) occupied.push_back(g.index_to_coord(i));
  const double radius = w.views().options().aerial_radius_m;
  std::ostringstream bad;
  int failures = 0;
  auto fail = [&](std::size_t i, const char* what) {
    if (++failures <= 5)
      bad << "t=" << x.t[i] << " at " << x.s[i].position.transpose() << ": " << what << "; ";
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
        if (w.ground().edge_distance(c) < edge_margin)
          fail(i, "terrestrial, within the edge margin");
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
