#include "algorithms/motion/piecewise_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tabv::algorithms {
namespace {

// Peak |ds/dtau| and |d2s/dtau2| of the minimum-jerk profile.
constexpr double kPeakVel = 1.875;
constexpr double kPeakAcc = 5.7735026918962575;  // 10 / sqrt(3)

/// Sets a trapezoid piece's profile over length L from speed v0 to v1, cruising at most at
/// cap with acceleration a (v0, v1 <= cap and reachable within L).
void set_profile(TrajectoryPiece& p, double L, double cap, double a) {
  p.trapezoid = true;
  p.accel = a;
  const double d_up = (cap * cap - p.v0 * p.v0) / (2 * a);
  const double d_down = (cap * cap - p.v1 * p.v1) / (2 * a);
  if (d_up + d_down <= L) {
    p.v_peak = cap;
    p.t_accel = (cap - p.v0) / a;
    p.t_cruise = (L - d_up - d_down) / cap;
  } else {
    p.v_peak = std::sqrt(std::max(0.0, (2 * a * L + p.v0 * p.v0 + p.v1 * p.v1) / 2));
    p.t_accel = (p.v_peak - p.v0) / a;
    p.t_cruise = 0.0;
  }
  p.duration = std::max(1e-3, p.t_accel + p.t_cruise + (p.v_peak - p.v1) / a);
}

/// Joint speeds of a chain of segments with lengths `len` and speed caps `cap`: each joint
/// at most the caps of both sides, then what accelerating forward from the first and braking
/// backward to the last allow.
std::vector<double> joint_speeds(const std::vector<double>& len, const std::vector<double>& cap,
                                 std::vector<double> speed, const std::vector<double>& a) {
  const std::size_t n = len.size();
  for (std::size_t i = 0; i < n; ++i) {
    speed[i] = std::min(speed[i], cap[i]);
    speed[i + 1] = std::min(speed[i + 1], cap[i]);
  }
  for (std::size_t i = 1; i <= n; ++i)
    speed[i] =
        std::min(speed[i], std::sqrt(speed[i - 1] * speed[i - 1] + 2 * a[i - 1] * len[i - 1]));
  for (std::size_t i = n; i-- > 0;)
    speed[i] = std::min(speed[i], std::sqrt(speed[i + 1] * speed[i + 1] + 2 * a[i] * len[i]));
  return speed;
}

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
  if (std::abs(turn) > 1e-9)
    vmax = std::min(vmax, limits.max_yaw_rate_radps * total / std::abs(turn));
  const double a = limits.max_accel_mps2;
  // Vertex speeds: the corner limit, then what accelerating forward and braking backward allow.
  std::vector<double> speed(n + 1, vmax);
  speed[0] = std::clamp(v_start, 0.0, vmax);
  speed[n] = 0.0;
  for (std::size_t i = 1; i < n; ++i) {
    const double c =
        std::max(0.0, (v[i] - v[i - 1]).normalized().dot((v[i + 1] - v[i]).normalized()));
    speed[i] = vmax * c * c;
  }
  speed = joint_speeds(len, std::vector<double>(n, vmax), speed, std::vector<double>(n, a));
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
    p.v0 = speed[i];
    p.v1 = speed[i + 1];
    set_profile(p, len[i], vmax, a);
    pieces_.push_back(p);
  }
}

void PiecewiseTrajectory::append_drive(const std::vector<DriveElement>& elements,
                                       vehicle::Modality modality, const PieceLimits& limits,
                                       double v_start, bool reverse) {
  const std::size_t n = elements.size();
  if (n == 0) return;
  // On an arc the acceleration limit is shared: tangential and centripetal each at most
  // a / sqrt(2), so their sum stays within a.
  std::vector<double> len(n), cap(n), accel(n, limits.max_accel_mps2);
  for (std::size_t i = 0; i < n; ++i) {
    len[i] = std::max(1e-6, elements[i].length());
    cap[i] = limits.max_speed_mps;
    if (elements[i].is_arc()) {
      accel[i] = limits.max_accel_mps2 / std::numbers::sqrt2;
      cap[i] = std::min({cap[i], limits.max_yaw_rate_radps * elements[i].radius,
                         std::sqrt(accel[i] * elements[i].radius)});
    }
  }
  std::vector<double> speed(n + 1, limits.max_speed_mps);
  speed[0] = std::max(0.0, v_start);
  speed[n] = 0.0;
  speed = joint_speeds(len, cap, speed, accel);
  const double facing = reverse ? std::numbers::pi : 0.0;  // body yaw minus heading of motion
  double yaw = pieces_.empty() ? elements[0].heading(0) + facing : pieces_.back().yaw1;
  for (std::size_t i = 0; i < n; ++i) {
    const DriveElement& e = elements[i];
    TrajectoryPiece p;
    p.t0 = duration();
    p.p0 = e.p0;
    p.p1 = e.p1;
    p.yaw0 =
        yaw + wrap_pi(e.heading(0) + facing - yaw);  // unwrapped: continuous with the last piece
    p.yaw1 = p.yaw0 + (e.is_arc() ? e.sweep : 0.0);
    yaw = p.yaw1;
    p.modality = modality;
    if (e.is_arc()) p.arc = e;
    p.reverse = reverse;
    p.v0 = speed[i];
    p.v1 = speed[i + 1];
    set_profile(p, len[i], cap[i], accel[i]);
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

void PiecewiseTrajectory::append_trajectory(const PiecewiseTrajectory& rest) {
  const double t0 = duration();
  for (TrajectoryPiece p : rest.pieces_) {
    p.t0 += t0;
    pieces_.push_back(p);
  }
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
      dist =
          p.v0 * p.t_accel + 0.5 * p.accel * p.t_accel * p.t_accel + p.v_peak * (local - p.t_accel);
      speed = p.v_peak;
      acc = 0.0;
    } else {
      const double b = local - p.t_accel - p.t_cruise;
      dist = p.v0 * p.t_accel + 0.5 * p.accel * p.t_accel * p.t_accel + p.v_peak * p.t_cruise +
             p.v_peak * b - 0.5 * p.accel * b * b;
      speed = std::max(0.0, p.v_peak - p.accel * b);
      acc = -p.accel;
    }
    if (p.arc.is_arc()) {  // along the arc: heading of motion, centripetal acceleration
      const double arc_len = p.arc.length();
      dist = std::clamp(dist, 0.0, arc_len);
      const double h = p.arc.heading(dist);
      const Eigen::Vector3d tangent(std::cos(h), std::sin(h), 0.0);
      const Eigen::Vector3d left(-std::sin(h), std::cos(h), 0.0);
      const double k = p.arc.curvature();
      s.position = p.arc.at(dist);
      s.velocity = speed * tangent;
      s.velocity.z() = speed * (p.p1.z() - p.p0.z()) / arc_len;
      s.acceleration = acc * tangent + speed * speed * k * left;
      s.yaw = wrap_pi(h + (p.reverse ? std::numbers::pi : 0.0));
      s.yaw_rate = speed * k;
      s.modality = p.modality;
    } else {
      dist = std::clamp(dist, 0.0, L);
      const double f = L > 0 ? dist / L : 1.0;
      s.position = p.p0 + f * (p.p1 - p.p0);
      s.velocity = speed * u;
      s.acceleration = acc * u;
      s.yaw = wrap_pi(p.yaw0 + f * (p.yaw1 - p.yaw0));
      s.yaw_rate = L > 0 ? speed / L * (p.yaw1 - p.yaw0) : 0.0;
      s.modality = p.modality;
    }
  } else {
    sample_min_jerk(p, t, s);
  }
  s.backward = p.reverse;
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
