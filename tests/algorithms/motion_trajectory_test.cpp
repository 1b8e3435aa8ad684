// The motion planner's back end (algorithms/motion/piecewise_trajectory.hpp): rest-to-rest
// minimum-jerk pieces checked against the closed-form profile s(tau) = 10 tau^3 - 15 tau^4 +
// 6 tau^5 (peak speed 1.875 L / T at tau = 1/2, peak acceleration 10 / sqrt(3) L / T^2 at
// tau = 1/2 -+ sqrt(3) / 6).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "algorithms/motion/piecewise_trajectory.hpp"

namespace tabv::algorithms {
namespace {

using vehicle::Modality;
constexpr double kPi = std::numbers::pi;

TEST(WrapPiTest, WrapsIntoTheHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrap_pi(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrap_pi(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_pi(-kPi), kPi);
  EXPECT_NEAR(wrap_pi(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_pi(2 * kPi + 0.5), 0.5, 1e-12);
  EXPECT_NEAR(wrap_pi(-2 * kPi - 0.5), -0.5, 1e-12);
  for (double a = -20; a < 20; a += 0.37) {
    const double w = wrap_pi(a);
    EXPECT_GT(w, -kPi);
    EXPECT_LE(w, kPi);
    EXPECT_NEAR(std::remainder(w - a, 2 * kPi), 0.0, 1e-9);
  }
}

TEST(MinJerkDurationTest, TheBindingLimitSetsTheDuration) {
  const PieceLimits l{.max_speed_mps = 0.5,
                      .max_accel_mps2 = 1.0,
                      .max_yaw_rate_radps = 1.0,
                      .max_yaw_accel_radps2 = 3.0};
  EXPECT_NEAR(min_jerk_duration(1.0, 0.0, l), 1.875 * 1.0 / 0.5, 1e-12);  // speed-bound
  EXPECT_NEAR(min_jerk_duration(0.05, 0.0, l), std::sqrt(10 / std::sqrt(3.0) * 0.05),
              1e-12);                                                       // accel
  EXPECT_NEAR(min_jerk_duration(0.0, kPi / 2, l), 1.875 * kPi / 2, 1e-12);  // yaw rate
  EXPECT_NEAR(min_jerk_duration(0.0, -0.1, l), std::sqrt(10 / std::sqrt(3.0) * 0.1 / 3.0), 1e-12);
  EXPECT_GT(min_jerk_duration(0.0, 0.0, l), 0.0);  // never a zero-length piece
}

TEST(PiecewiseTrajectoryTest, OnePieceFollowsTheClosedFormMinimumJerkProfile) {
  const PieceLimits l{.max_speed_mps = 0.5, .max_accel_mps2 = 1.0};
  PiecewiseTrajectory t;
  const Eigen::Vector3d a(1, 2, 0.2), b(3, 2, 0.2);  // 2 m along +x
  t.append(a, b, 0.0, 0.0, Modality::kTerrestrial, l);
  const double T = 1.875 * 2.0 / 0.5;
  ASSERT_NEAR(t.duration(), T, 1e-12);
  for (double tau = 0; tau <= 1.0; tau += 0.05) {
    const auto s = t.sample(tau * T);
    const double pos = 10 * std::pow(tau, 3) - 15 * std::pow(tau, 4) + 6 * std::pow(tau, 5);
    const double vel = (30 * tau * tau - 60 * std::pow(tau, 3) + 30 * std::pow(tau, 4)) / T;
    EXPECT_NEAR((s.position - (a + pos * (b - a))).norm(), 0.0, 1e-12);
    EXPECT_NEAR((s.velocity - vel * (b - a)).norm(), 0.0, 1e-12);
    EXPECT_EQ(s.modality, Modality::kTerrestrial);
  }
  EXPECT_NEAR(t.sample(T / 2).velocity.norm(), 0.5, 1e-12);  // peak speed = the limit
  const double tau_a = 0.5 - std::sqrt(3.0) / 6;             // peak acceleration
  EXPECT_NEAR(t.sample(tau_a * T).acceleration.norm(), 10 / std::sqrt(3.0) * 2.0 / (T * T), 1e-9);
  // Clamped outside [0, T]; at rest at and after the end.
  EXPECT_EQ(t.sample(-1.0).position, a);
  EXPECT_EQ(t.sample(T + 5).position, b);
  EXPECT_EQ(t.sample(T).velocity.norm(), 0.0);
  EXPECT_EQ(t.sample(T).acceleration.norm(), 0.0);
}

TEST(PiecewiseTrajectoryTest, PiecesChainFromTheLastEndAndTurnTheShortWay) {
  const PieceLimits l{};
  PiecewiseTrajectory t;
  t.append({0, 0, 1}, {0, 0, 1}, 3.0, -3.0, Modality::kAerial, l);  // 3.0 -> -3.0: +0.28 rad via pi
  t.append({9, 9, 9}, {1, 0, 1}, 0.0, 0.0, Modality::kAerial, l);   // `from` and yaw0 ignored now
  ASSERT_EQ(t.pieces().size(), 2u);
  const auto& p0 = t.pieces()[0];
  EXPECT_NEAR(p0.yaw1 - p0.yaw0, 2 * kPi - 6.0, 1e-12);
  EXPECT_NEAR(t.sample(p0.duration).yaw, -3.0, 1e-12);
  EXPECT_GT(t.sample(p0.duration / 2).yaw_rate, 0.0);
  const auto& p1 = t.pieces()[1];
  EXPECT_EQ(p1.p0, Eigen::Vector3d(0, 0, 1));
  EXPECT_NEAR(p1.t0, p0.duration, 1e-15);
  EXPECT_NEAR(p1.yaw1 - p1.yaw0, 3.0, 1e-12);  // from 3.28 (= -3.0) to 0: +3.0, not -3.28
  EXPECT_NEAR(std::remainder(t.sample(t.duration()).yaw, 2 * kPi), 0.0, 1e-12);
  EXPECT_EQ(t.end_position(), Eigen::Vector3d(1, 0, 1));
  // Continuous in position across the joint.
  EXPECT_NEAR((t.sample(p1.t0 - 1e-9).position - t.sample(p1.t0 + 1e-9).position).norm(), 0.0,
              1e-9);
}

TEST(PiecewiseTrajectoryTest, HoldsLastAtLeastTheirMinimumDuration) {
  const PieceLimits l{};
  PiecewiseTrajectory t;
  t.append({0, 0, 0.2}, {0, 0, 0.65}, 0.0, 0.0, Modality::kAerial, l, 1.5);
  EXPECT_DOUBLE_EQ(t.duration(), 1.5);
  EXPECT_EQ(t.sample(0.0).modality, Modality::kAerial);
  EXPECT_NEAR(t.sample(0.75).position.z(), 0.425, 1e-12);  // half-way at half time
  t.append({}, {0, 0, 0.2}, 0.0, 0.0, Modality::kTerrestrial, l,
           0.1);  // limits bind, not the 0.1 s
  EXPECT_NEAR(t.duration() - 1.5, min_jerk_duration(0.45, 0.0, l), 1e-12);
  EXPECT_TRUE(PiecewiseTrajectory().empty());
  EXPECT_EQ(PiecewiseTrajectory().duration(), 0.0);
}

}  // namespace
}  // namespace tabv::algorithms

namespace tabv::algorithms {
namespace {

// A run through a polyline (append_run): through every vertex, speed continuous and within the
// limit, acceleration within the limit, a corner crossed no faster than vmax cos^2(turn), at
// rest at the end, the yaw turned in proportion to distance. Sampled finely, against the limits.
TEST(PiecewiseTrajectoryTest, RunKeepsMovingThroughVerticesWithinTheLimits) {
  const PieceLimits limits{1.0, 2.0, 1.0, 3.0};
  PiecewiseTrajectory traj;
  const std::vector<Eigen::Vector3d> points = {{3, 0, 1}, {4, 1, 1}, {4, 4, 1}, {4.2, 4.1, 1}};
  traj.append_run({0, 0, 1}, points, 0.0, 0.5, vehicle::Modality::kAerial, limits, 0.4);
  ASSERT_EQ(traj.pieces().size(), 4u);
  const double dt = 1e-3;
  TrajectorySample prev = traj.sample(0.0);
  EXPECT_NEAR(prev.velocity.norm(), 0.4, 1e-9);  // keeps the speed it starts with
  double travelled = 0.0;
  for (double t = dt; t <= traj.duration(); t += dt) {
    const TrajectorySample s = traj.sample(t);
    EXPECT_LE(s.velocity.norm(), limits.max_speed_mps + 1e-9);
    EXPECT_LE(s.acceleration.norm(), limits.max_accel_mps2 + 1e-9);
    EXPECT_LT(std::abs(s.velocity.norm() - prev.velocity.norm()), limits.max_accel_mps2 * dt + 1e-6);
    travelled += (s.position - prev.position).norm();
    prev = s;
  }
  double length = 3.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  EXPECT_NEAR(travelled, length, 1e-3);
  const TrajectorySample end = traj.sample(traj.duration());
  EXPECT_TRUE(end.position.isApprox(points.back()));
  EXPECT_EQ(end.velocity.norm(), 0.0);
  EXPECT_NEAR(end.yaw, 0.5, 1e-9);
  // The 45 deg corners at (3, 0) and (4, 1): at most cos^2(45 deg) = 0.5 of vmax, and moving.
  const auto& pieces = traj.pieces();
  EXPECT_LE(pieces[0].v1, 0.5 + 1e-9);
  EXPECT_GT(pieces[0].v1, 0.1);
  EXPECT_LE(pieces[1].v1, 0.5 + 1e-9);
  EXPECT_LE(pieces[2].v0, 0.5 + 1e-9);
  // Faster than stopping at every vertex: rest-to-rest pieces need 1.875 L / vmax at least.
  EXPECT_LT(traj.duration(), 1.875 * length / limits.max_speed_mps);
}

}  // namespace
}  // namespace tabv::algorithms

namespace tabv::algorithms {
namespace {

// A turn in place is a trapezoid in yaw: ramp at the yaw acceleration limit, cruise at the
// yaw-rate limit, ramp down; the closed-form duration is turn / w + w / a (w^2 / a <= turn),
// against 1.875 turn / w for a minimum-jerk turn. Short turns never reach full rate.
TEST(PiecewiseTrajectoryTest, TurnInPlaceIsATrapezoidInYaw) {
  const PieceLimits l{.max_speed_mps = 0.5, .max_accel_mps2 = 1.0, .max_yaw_rate_radps = 1.0,
                      .max_yaw_accel_radps2 = 3.0};
  const Eigen::Vector3d at(1, 2, 0.1);
  PiecewiseTrajectory t;
  t.append_turn(at, 0.2, 0.2 - 3.0, Modality::kTerrestrial, l);  // 3 rad clockwise
  EXPECT_NEAR(t.duration(), 3.0 / 1.0 + 1.0 / 3.0, 1e-12);
  EXPECT_LT(t.duration(), min_jerk_duration(0.0, 3.0, l));
  double peak = 0.0;
  double prev = 0.2;
  for (double s = 0.0; s <= t.duration(); s += 0.001) {
    const TrajectorySample x = t.sample(s);
    EXPECT_EQ(x.position, at);
    EXPECT_EQ(x.velocity.norm(), 0.0);
    EXPECT_LE(x.yaw_rate, 1e-12);  // clockwise all the way
    peak = std::max(peak, std::abs(x.yaw_rate));
    EXPECT_LE(std::abs(wrap_pi(x.yaw - prev)), 1.0 * 0.001 + 1e-9);  // never faster than w
    prev = x.yaw;
  }
  EXPECT_NEAR(peak, 1.0, 1e-9);
  EXPECT_NEAR(wrap_pi(t.sample(t.duration()).yaw - (0.2 - 3.0)), 0.0, 1e-12);
  EXPECT_EQ(t.sample(t.duration()).yaw_rate, 0.0);

  PiecewiseTrajectory short_turn;  // 0.12 rad < w^2 / a: a triangle, peak sqrt(turn a)
  short_turn.append_turn(at, 0.0, 0.12, Modality::kTerrestrial, l);
  EXPECT_NEAR(short_turn.duration(), 2.0 * std::sqrt(0.12 / 3.0), 1e-12);
  EXPECT_NEAR(short_turn.sample(short_turn.duration() / 2).yaw_rate, std::sqrt(0.12 * 3.0), 1e-9);
  EXPECT_NEAR(short_turn.sample(short_turn.duration()).yaw, 0.12, 1e-12);
}

}  // namespace
}  // namespace tabv::algorithms
