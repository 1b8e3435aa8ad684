#include "algorithms/motion/piecewise_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tabv::algorithms {
namespace {

// Peak |ds/dtau| and |d2s/dtau2| of the minimum-jerk profile.
constexpr double kPeakVel = 1.875;
constexpr double kPeakAcc = 5.7735026918962575;  // 10 / sqrt(3)

}  // namespace

double wrap_pi(double a) {
  a = std::fmod(a + std::numbers::pi, 2 * std::numbers::pi);
  if (a <= 0) a += 2 * std::numbers::pi;
  return a - std::numbers::pi;
}

double min_jerk_duration(double length_m, double turn_rad, const PieceLimits& l) {
  const double turn = std::abs(turn_rad);
  return std::max({kPeakVel * length_m / l.max_speed_mps,
                   std::sqrt(kPeakAcc * length_m / l.max_accel_mps2),
                   kPeakVel * turn / l.max_yaw_rate_radps,
                   std::sqrt(kPeakAcc * turn / l.max_yaw_accel_radps2), 1e-3});
}

void PiecewiseTrajectory::append(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                 double yaw0, double yaw1, vehicle::Modality modality,
                                 const PieceLimits& limits, double min_duration_s) {
  TrajectoryPiece p;
  p.t0 = duration();
  p.p0 = pieces_.empty() ? from : pieces_.back().p1;
  p.p1 = to;
  p.yaw0 = pieces_.empty() ? yaw0 : pieces_.back().yaw1;
  p.yaw1 = p.yaw0 + wrap_pi(yaw1 - p.yaw0);
  p.modality = modality;
  p.duration =
      std::max(min_duration_s, min_jerk_duration((p.p1 - p.p0).norm(), p.yaw1 - p.yaw0, limits));
  pieces_.push_back(p);
}

double PiecewiseTrajectory::duration() const {
  return pieces_.empty() ? 0.0 : pieces_.back().t0 + pieces_.back().duration;
}

TrajectorySample PiecewiseTrajectory::sample(double t) const {
  TrajectorySample s;
  if (pieces_.empty()) return s;
  t = std::clamp(t, 0.0, duration());
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), t,
                             [](double time, const TrajectoryPiece& p) { return time < p.t0; });
  const TrajectoryPiece& p = *std::prev(it == pieces_.begin() ? std::next(it) : it);
  const double tau = std::clamp((t - p.t0) / p.duration, 0.0, 1.0);
  const double tau2 = tau * tau, tau3 = tau2 * tau;
  const double pos = 10 * tau3 - 15 * tau3 * tau + 6 * tau3 * tau2;
  const double vel = (30 * tau2 - 60 * tau3 + 30 * tau3 * tau) / p.duration;
  const double acc = (60 * tau - 180 * tau2 + 120 * tau3) / (p.duration * p.duration);
  const Eigen::Vector3d d = p.p1 - p.p0;
  s.position = p.p0 + pos * d;
  s.velocity = vel * d;
  s.acceleration = acc * d;
  s.yaw = wrap_pi(p.yaw0 + pos * (p.yaw1 - p.yaw0));
  s.yaw_rate = vel * (p.yaw1 - p.yaw0);
  s.modality = p.modality;
  if (t >= duration()) {
    s.velocity.setZero();
    s.acceleration.setZero();
    s.yaw_rate = 0;
  }
  return s;
}

}  // namespace tabv::algorithms
