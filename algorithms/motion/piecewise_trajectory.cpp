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

void PiecewiseTrajectory::append_run(const Eigen::Vector3d& from,
                                     const std::vector<Eigen::Vector3d>& points, double yaw0,
                                     double yaw1, vehicle::Modality modality,
                                     const PieceLimits& limits, double v_start) {
  std::vector<Eigen::Vector3d> v{pieces_.empty() ? from : pieces_.back().p1};
  for (const Eigen::Vector3d& p : points)
    if ((p - v.back()).norm() > 1e-6) v.push_back(p);
  const double y0 = pieces_.empty() ? yaw0 : pieces_.back().yaw1;
  const double turn = wrap_pi(yaw1 - y0);
  const std::size_t n = v.size() - 1;  // segments
  if (n == 0) {
    if (std::abs(turn) > 1e-9) append(v[0], v[0], y0, y0 + turn, modality, limits);
    return;
  }
  std::vector<double> len(n);
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) total += len[i] = (v[i + 1] - v[i]).norm();
  // The yaw turns in proportion to distance: turn/total rad per metre, so the speed must stay
  // below yaw_rate x total / |turn|.
  double vmax = limits.max_speed_mps;
  if (std::abs(turn) > 1e-9) vmax = std::min(vmax, limits.max_yaw_rate_radps * total / std::abs(turn));
  const double a = limits.max_accel_mps2;
  // Vertex speeds: the corner limit, then what accelerating forward and braking backward allow.
  std::vector<double> speed(n + 1, vmax);
  speed[0] = std::clamp(v_start, 0.0, vmax);
  speed[n] = 0.0;
  for (std::size_t i = 1; i < n; ++i) {
    const double c = std::max(0.0, (v[i] - v[i - 1]).normalized().dot((v[i + 1] - v[i]).normalized()));
    speed[i] = vmax * c * c;
  }
  for (std::size_t i = 1; i <= n; ++i)
    speed[i] = std::min(speed[i], std::sqrt(speed[i - 1] * speed[i - 1] + 2 * a * len[i - 1]));
  for (std::size_t i = n; i-- > 0;)
    speed[i] = std::min(speed[i], std::sqrt(speed[i + 1] * speed[i + 1] + 2 * a * len[i]));
  double done = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    TrajectoryPiece p;
    p.t0 = duration();
    p.p0 = v[i];
    p.p1 = v[i + 1];
    p.yaw0 = y0 + turn * done / total;
    done += len[i];
    p.yaw1 = y0 + turn * done / total;
    p.modality = modality;
    p.trapezoid = true;
    p.accel = a;
    p.v0 = speed[i];
    p.v1 = speed[i + 1];
    const double L = len[i];
    const double d_up = (vmax * vmax - p.v0 * p.v0) / (2 * a);
    const double d_down = (vmax * vmax - p.v1 * p.v1) / (2 * a);
    if (d_up + d_down <= L) {
      p.v_peak = vmax;
      p.t_accel = (vmax - p.v0) / a;
      p.t_cruise = (L - d_up - d_down) / vmax;
    } else {
      p.v_peak = std::sqrt(std::max(0.0, (2 * a * L + p.v0 * p.v0 + p.v1 * p.v1) / 2));
      p.t_accel = (p.v_peak - p.v0) / a;
      p.t_cruise = 0.0;
    }
    p.duration = std::max(1e-3, p.t_accel + p.t_cruise + (p.v_peak - p.v1) / a);
    pieces_.push_back(p);
  }
}

void PiecewiseTrajectory::append_turn(const Eigen::Vector3d& at, double yaw0, double yaw1,
                                      vehicle::Modality modality, const PieceLimits& limits) {
  TrajectoryPiece p;
  p.t0 = duration();
  p.p0 = p.p1 = pieces_.empty() ? at : pieces_.back().p1;
  p.yaw0 = pieces_.empty() ? yaw0 : pieces_.back().yaw1;
  p.yaw1 = p.yaw0 + wrap_pi(yaw1 - p.yaw0);
  p.modality = modality;
  p.trapezoid = true;
  const double turn = std::abs(p.yaw1 - p.yaw0);
  const double w = limits.max_yaw_rate_radps, a = limits.max_yaw_accel_radps2;
  p.accel = a;
  if (w * w / a <= turn) {  // reaches full rate: ramp up, cruise, ramp down
    p.v_peak = w;
    p.t_accel = w / a;
    p.t_cruise = (turn - w * w / a) / w;
  } else {
    p.v_peak = std::sqrt(turn * a);
    p.t_accel = p.v_peak / a;
    p.t_cruise = 0.0;
  }
  p.duration = std::max(1e-3, 2 * p.t_accel + p.t_cruise);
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
  if (p.trapezoid && p.p0 == p.p1) {  // a turn in place (append_turn): the profile in yaw
    const double turn = p.yaw1 - p.yaw0;
    const double sign = turn < 0 ? -1.0 : 1.0;
    const double local = std::clamp(t - p.t0, 0.0, p.duration);
    double angle, rate;
    if (local < p.t_accel) {
      angle = 0.5 * p.accel * local * local;
      rate = p.accel * local;
    } else if (local < p.t_accel + p.t_cruise) {
      angle = 0.5 * p.accel * p.t_accel * p.t_accel + p.v_peak * (local - p.t_accel);
      rate = p.v_peak;
    } else {
      const double b = local - p.t_accel - p.t_cruise;
      angle = 0.5 * p.accel * p.t_accel * p.t_accel + p.v_peak * p.t_cruise + p.v_peak * b -
              0.5 * p.accel * b * b;
      rate = std::max(0.0, p.v_peak - p.accel * b);
    }
    angle = std::clamp(angle, 0.0, std::abs(turn));
    s.position = p.p0;
    s.velocity.setZero();
    s.acceleration.setZero();
    s.yaw = wrap_pi(p.yaw0 + sign * angle);
    s.yaw_rate = sign * rate;
    s.modality = p.modality;
  } else if (p.trapezoid) {
    const double local = std::clamp(t - p.t0, 0.0, p.duration);
    const double L = (p.p1 - p.p0).norm();
    const Eigen::Vector3d u = L > 0 ? Eigen::Vector3d((p.p1 - p.p0) / L) : Eigen::Vector3d::Zero();
    double dist, speed, acc;
    if (local < p.t_accel) {
      dist = p.v0 * local + 0.5 * p.accel * local * local;
      speed = p.v0 + p.accel * local;
      acc = p.accel;
    } else if (local < p.t_accel + p.t_cruise) {
      dist = p.v0 * p.t_accel + 0.5 * p.accel * p.t_accel * p.t_accel + p.v_peak * (local - p.t_accel);
      speed = p.v_peak;
      acc = 0.0;
    } else {
      const double b = local - p.t_accel - p.t_cruise;
      dist = p.v0 * p.t_accel + 0.5 * p.accel * p.t_accel * p.t_accel + p.v_peak * p.t_cruise +
             p.v_peak * b - 0.5 * p.accel * b * b;
      speed = std::max(0.0, p.v_peak - p.accel * b);
      acc = -p.accel;
    }
    dist = std::clamp(dist, 0.0, L);
    const double f = L > 0 ? dist / L : 1.0;
    s.position = p.p0 + f * (p.p1 - p.p0);
    s.velocity = speed * u;
    s.acceleration = acc * u;
    s.yaw = wrap_pi(p.yaw0 + f * (p.yaw1 - p.yaw0));
    s.yaw_rate = L > 0 ? speed / L * (p.yaw1 - p.yaw0) : 0.0;
    s.modality = p.modality;
  } else {
    sample_min_jerk(p, t, s);
  }
  if (t >= duration()) {  // at rest at the end
    s.velocity.setZero();
    s.acceleration.setZero();
    s.yaw_rate = 0;
  }
  return s;
}

void PiecewiseTrajectory::sample_min_jerk(const TrajectoryPiece& p, double t, TrajectorySample& s) {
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
}

}  // namespace tabv::algorithms
