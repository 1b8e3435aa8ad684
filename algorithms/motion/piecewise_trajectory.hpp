#pragma once
// The motion planner's back end (Sec. VI): a piecewise-polynomial trajectory. Each piece is a
// rest-to-rest minimum-jerk quintic (s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5) along a straight
// line, a turn in place, or a hold (the controller's take-off or landing transition). Its
// duration is the shortest that keeps peak speed (1.875 L / T), peak acceleration
// (5.774 L / T^2) and peak yaw rate within the modality's limits, so position, velocity and
// acceleration are continuous and bounded everywhere. Terrestrial pieces are straight lines
// driven along their heading (turns happen in place): no sideways motion, and curvature is only
// ever that of a turn in place, which the two-wheeled vehicle can do.

#include <vector>

#include "algorithms/motion/trajectory.hpp"

namespace tabv::algorithms {

struct TrajectoryPiece {
  double t0 = 0, duration = 0;
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero(), p1 = Eigen::Vector3d::Zero();
  double yaw0 = 0, yaw1 = 0;  ///< yaw1 - yaw0 is the (shortest) turn of the piece
  vehicle::Modality modality = vehicle::Modality::kTerrestrial;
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

  [[nodiscard]] double duration() const override;
  [[nodiscard]] TrajectorySample sample(double t) const override;
  [[nodiscard]] const std::vector<TrajectoryPiece>& pieces() const { return pieces_; }
  [[nodiscard]] bool empty() const { return pieces_.empty(); }
  /// End point and yaw (of the last piece).
  [[nodiscard]] Eigen::Vector3d end_position() const { return pieces_.back().p1; }
  [[nodiscard]] double end_yaw() const { return pieces_.back().yaw1; }

 private:
  std::vector<TrajectoryPiece> pieces_;
};

/// The shortest rest-to-rest minimum-jerk duration for a move of `length_m` and a turn of
/// `turn_rad` within `limits`.
[[nodiscard]] double min_jerk_duration(double length_m, double turn_rad, const PieceLimits& limits);

/// Wraps an angle to (-pi, pi].
[[nodiscard]] double wrap_pi(double a);

}  // namespace tabv::algorithms
