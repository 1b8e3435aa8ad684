#pragma once
// The motion planner's back end (Sec. VI): a piecewise-polynomial trajectory. Each piece is a
// rest-to-rest minimum-jerk quintic (s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5) along a straight
// line, a turn in place, or a hold (the controller's take-off or landing transition). Its
// duration is the shortest that keeps peak speed (1.875 L / T), peak acceleration
// (5.774 L / T^2) and peak yaw rate within the modality's limits, so position, velocity and
// acceleration are continuous and bounded everywhere. Terrestrial pieces are straight lines
// driven along their heading (turns happen in place): no sideways motion, and curvature is only
// ever that of a turn in place, which the two-wheeled vehicle can do.
//
// Flights through several vertices are one *run* instead (append_run): a trapezoidal speed
// profile along the polyline (accelerate, cruise, brake at the modality's limits) that keeps
// moving through its vertices at a corner speed set by the turn there, vmax cos^2(turn), so a
// flight does not stop at every vertex of its path (rest-to-rest pieces average at most
// vmax / 1.875). Speed is continuous along a run; acceleration is bounded but steps between
// phases, which the cascaded PD controller tracks.

#include <vector>

#include "algorithms/motion/drive_element.hpp"
#include "algorithms/motion/trajectory.hpp"

namespace tabv::algorithms {

struct TrajectoryPiece {
  double t0 = 0, duration = 0;
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero(), p1 = Eigen::Vector3d::Zero();
  double yaw0 = 0, yaw1 = 0;  ///< yaw1 - yaw0 is the (shortest) turn of the piece
  vehicle::Modality modality = vehicle::Modality::kTerrestrial;
  /// A segment of a run (append_run): trapezoidal from speed v0 to v1 with acceleration
  /// `accel`, cruising at `v_peak` (the other fields below); for a turn in place (p0 == p1,
  /// append_turn) the same profile in yaw (rad, rad/s, rad/s^2). Else a minimum-jerk piece.
  bool trapezoid = false;
  double v0 = 0, v1 = 0, v_peak = 0, accel = 0;
  double t_accel = 0, t_cruise = 0;  ///< phase durations (the braking phase is the rest)
  /// A trapezoid along a circular arc (append_drive) when arc.is_arc(): the position, heading
  /// and curvature come from it (p0, p1 are its ends).
  DriveElement arc;
  bool reverse = false;  ///< a drive backward (append_drive): yaw = heading of motion + pi
};

/// Limits a piece respects.
struct PieceLimits {
  double max_speed_mps = 1.0;
  double max_accel_mps2 = 2.0;
  double max_yaw_rate_radps = 1.0;
  double max_yaw_accel_radps2 = 3.0;
};

class PiecewiseTrajectory final : public BimodalTrajectory {
 public:
  /// Appends a minimum-jerk piece from the current end (or `from` for the first piece) to `to`,
  /// turning from yaw0 to yaw1; `min_duration_s` for holds.
  void append(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double yaw0, double yaw1,
              vehicle::Modality modality, const PieceLimits& limits, double min_duration_s = 0.0);

  /// Appends a run through `points` (from the current end, or `from` for the first piece),
  /// starting at speed `v_start` along the first segment (capped so that it can still stop in
  /// time) and ending at rest; the yaw turns from yaw0 to yaw1 in proportion to the distance.
  /// The run's cruise speed is lowered where the turn needs it (yaw-rate limit).
  void append_run(const Eigen::Vector3d& from, const std::vector<Eigen::Vector3d>& points,
                  double yaw0, double yaw1, vehicle::Modality modality, const PieceLimits& limits,
                  double v_start = 0.0);

  /// Appends one smooth drive through `elements` (lines and arcs whose headings join, from the
  /// current end), starting at `v_start` along the first and ending at rest: a trapezoidal
  /// speed profile within the modality's limits, slowed on each arc to what the yaw-rate and
  /// acceleration limits allow there (omega x r; sqrt(a r / sqrt 2), the centripetal share of a).
  /// The yaw is the heading of motion.
  /// `reverse`: the body faces away from the motion (yaw = heading + pi).
  void append_drive(const std::vector<DriveElement>& elements, vehicle::Modality modality,
                    const PieceLimits& limits, double v_start = 0.0, bool reverse = false);

  /// Appends a turn in place at the current end (or at `at` from `yaw0` for the first piece) to
  /// `yaw1` (the shortest way), at full yaw rate between two yaw-acceleration ramps (a
  /// trapezoid in yaw: a minimum-jerk turn takes about twice as long).
  void append_turn(const Eigen::Vector3d& at, double yaw0, double yaw1, vehicle::Modality modality,
                   const PieceLimits& limits);

  /// Appends every piece of `rest` after this trajectory's end, in order (`rest` is meant to
  /// start where this one ends: a plan from the stop point after a braking run).
  void append_trajectory(const PiecewiseTrajectory& rest);

  [[nodiscard]] double duration() const override;
  [[nodiscard]] TrajectorySample sample(double t) const override;
  [[nodiscard]] const std::vector<TrajectoryPiece>& pieces() const { return pieces_; }
  [[nodiscard]] bool empty() const { return pieces_.empty(); }
  /// End point and yaw (of the last piece).
  [[nodiscard]] Eigen::Vector3d end_position() const { return pieces_.back().p1; }
  [[nodiscard]] double end_yaw() const { return pieces_.back().yaw1; }

 private:
  /// A minimum-jerk piece's setpoint at trajectory time t.
  static void sample_min_jerk(const TrajectoryPiece& p, double t, TrajectorySample& s);

  std::vector<TrajectoryPiece> pieces_;
};

/// The shortest rest-to-rest minimum-jerk duration for a move of `length_m` and a turn of
/// `turn_rad` within `limits`.
[[nodiscard]] double min_jerk_duration(double length_m, double turn_rad, const PieceLimits& limits);

/// Wraps an angle to (-pi, pi].
[[nodiscard]] double wrap_pi(double a);

}  // namespace tabv::algorithms
