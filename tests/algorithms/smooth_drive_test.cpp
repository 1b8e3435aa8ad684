// Tests of the smooth terrestrial drive (algorithms/motion/smooth_drive, append_drive): the
// geometry against closed forms (a fillet's tangent points at r tan(theta / 2) from the
// corner, a start arc whose line is tangent and ends on the target), continuity of position
// and heading between elements, the fall-backs (turn in place where no arc is allowed, a
// reversal, a line behind the vehicle driven backward), and the trajectory's samples within
// the limits, integrating to the path's length.

#include "algorithms/motion/smooth_drive.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "algorithms/motion/piecewise_trajectory.hpp"

namespace tabv::algorithms {
namespace {

const DriveCurveCheck kOpen = [](const std::vector<Eigen::Vector3d>&) { return true; };
const DriveCurveCheck kWalled = [](const std::vector<Eigen::Vector3d>&) { return false; };

double angle_diff(double a, double b) { return std::abs(wrap_pi(a - b)); }

/// Every element starts where the last ended, heading the way it ended.
void expect_continuous(const std::vector<DriveElement>& e) {
  for (std::size_t i = 1; i < e.size(); ++i) {
    EXPECT_LT((e[i].p0 - e[i - 1].p1).norm(), 1e-9) << "element " << i;
    EXPECT_LT(angle_diff(e[i].heading(0), e[i - 1].heading(e[i - 1].length())), 1e-9)
        << "element " << i;
  }
}

TEST(SmoothDriveTest, ARightAngleCornerIsOneArcTangentAtRTanHalfTheTurn) {
  const SmoothDriveOptions o;  // radius 0.5
  const auto steps = plan_smooth_drive({0, 0, 0.1}, 0.0, {{3, 0, 0.1}, {3, 3, 0.1}}, o, kOpen);
  ASSERT_EQ(steps.size(), 1u);
  ASSERT_FALSE(steps[0].turn_in_place);
  const auto& e = steps[0].elements;
  ASSERT_EQ(e.size(), 3u);  // line, arc, line
  ASSERT_TRUE(e[1].is_arc());
  EXPECT_DOUBLE_EQ(e[1].radius, 0.5);
  // tan(45 deg) = 1: the arc meets the lines 0.5 m from the corner, centre at (2.5, 0.5).
  EXPECT_LT((e[1].p0 - Eigen::Vector3d(2.5, 0, 0.1)).norm(), 1e-9);
  EXPECT_LT((e[1].p1 - Eigen::Vector3d(3, 0.5, 0.1)).norm(), 1e-9);
  EXPECT_LT((e[1].center - Eigen::Vector2d(2.5, 0.5)).norm(), 1e-9);
  EXPECT_NEAR(e[1].sweep, std::numbers::pi / 2, 1e-9);  // a left turn
  EXPECT_LT((e[2].p1 - Eigen::Vector3d(3, 3, 0.1)).norm(), 1e-9);
  expect_continuous(e);
  // The arc's midpoint is r (sqrt 2 - 1) inside the corner.
  const Eigen::Vector3d mid = e[1].at(e[1].length() / 2);
  EXPECT_NEAR((mid.head<2>() - Eigen::Vector2d(3, 0)).norm(), 0.5 * (std::sqrt(2.0) - 1.0), 1e-9);
}

TEST(SmoothDriveTest, ShortLinesShrinkTheArcToWhatFits) {
  SmoothDriveOptions o;
  o.corner_radius_m = 2.0;
  // Two corners 0.6 m apart: each may use half of the line between them (0.3 m).
  const auto steps =
      plan_smooth_drive({0, 0, 0}, 0.0, {{2, 0, 0}, {2, 0.6, 0}, {4, 0.6, 0}}, o, kOpen);
  ASSERT_EQ(steps.size(), 1u);
  const auto& e = steps[0].elements;
  expect_continuous(e);
  int arcs = 0;
  for (const DriveElement& x : e)
    if (x.is_arc()) {
      ++arcs;
      EXPECT_NEAR(x.radius, 0.3, 1e-9);  // d = r tan(45 deg) = 0.3
    }
  EXPECT_EQ(arcs, 2);
  EXPECT_LT((e.back().p1 - Eigen::Vector3d(4, 0.6, 0)).norm(), 1e-9);
}

TEST(SmoothDriveTest, WhereNoArcIsAllowedEveryCornerIsAStopAndATurnInPlace) {
  const auto steps = plan_smooth_drive({0, 0, 0}, std::numbers::pi / 2, {{3, 0, 0}, {3, 3, 0}},
                                       SmoothDriveOptions{}, kWalled);
  // Turn to +x, drive, turn to +y, drive: the simple planner's stop, turn, drive.
  ASSERT_EQ(steps.size(), 4u);
  EXPECT_TRUE(steps[0].turn_in_place);
  EXPECT_NEAR(steps[0].yaw, 0.0, 1e-9);
  EXPECT_FALSE(steps[1].turn_in_place);
  EXPECT_TRUE(steps[2].turn_in_place);
  EXPECT_NEAR(steps[2].yaw, std::numbers::pi / 2, 1e-9);
  EXPECT_LT((steps[3].elements.back().p1 - Eigen::Vector3d(3, 3, 0)).norm(), 1e-9);
}

TEST(SmoothDriveTest, ANearReversalTurnsInPlace) {
  const auto steps =
      plan_smooth_drive({0, 0, 0}, 0.0, {{3, 0, 0}, {0, 0.2, 0}}, SmoothDriveOptions{}, kOpen);
  ASSERT_EQ(steps.size(), 3u);  // drive, turn (about 176 deg > 120), drive
  EXPECT_TRUE(steps[1].turn_in_place);
  for (const DriveStep& s : steps) EXPECT_FALSE(s.reverse);
}

TEST(SmoothDriveTest, AStartOffTheLineArcsIntoALineTangentToItThatEndsOnTheTarget) {
  const Eigen::Vector3d target(2, 1.5, 0);
  const auto steps = plan_smooth_drive({0, 0, 0}, 0.0, {target}, SmoothDriveOptions{}, kOpen);
  ASSERT_EQ(steps.size(), 1u);
  const auto& e = steps[0].elements;
  ASSERT_EQ(e.size(), 2u);
  ASSERT_TRUE(e[0].is_arc());
  EXPECT_NEAR(e[0].heading(0), 0.0, 1e-9);  // leaves along the vehicle's heading
  EXPECT_GT(e[0].sweep, 0.0);               // turning left, toward the target
  expect_continuous(e);
  EXPECT_LT((e[1].p1 - target).norm(), 1e-9);
  // Tangent: the line's heading is the arc's final heading (expect_continuous) and points at
  // the target from the tangent point.
  const Eigen::Vector3d d = target - e[0].p1;
  EXPECT_LT(angle_diff(std::atan2(d.y(), d.x()), e[0].heading(e[0].length())), 1e-9);
}

TEST(SmoothDriveTest, ARollingStartBrakesAlongItsHeadingBeforeATightArc) {
  // At 0.45 m/s toward +x, the first line 60 deg to the left and close: an arc of 0.5 m does not
  // reach the target's line (it is inside the circle), so a smaller one is needed, whose speed
  // (omega r) is below 0.45: first a straight lead-in of (v^2 - v_arc^2) / 2a.
  const DriveStartMotion moving{0.45, 1.0, 1.0};
  const Eigen::Vector3d target(0.45, 0.6, 0);
  const auto steps =
      plan_smooth_drive({0, 0, 0}, 0.0, {target}, SmoothDriveOptions{}, kOpen, moving);
  ASSERT_EQ(steps.size(), 1u);
  const auto& e = steps[0].elements;
  ASSERT_GE(e.size(), 2u);
  ASSERT_FALSE(e[0].is_arc());
  ASSERT_TRUE(e[1].is_arc());
  const double v_arc =
      std::min(1.0 * e[1].radius, std::sqrt(1.0 / std::numbers::sqrt2 * e[1].radius));
  ASSERT_LT(v_arc, 0.45);
  EXPECT_NEAR(e[0].length(), (0.45 * 0.45 - v_arc * v_arc) / 2.0, 1e-9);
  EXPECT_NEAR(e[0].heading(0), 0.0, 1e-9);  // along the vehicle's heading
  expect_continuous(e);
  EXPECT_LT((e.back().p1 - target).norm(), 1e-9);
  // At rest the same start needs no lead-in.
  const auto still = plan_smooth_drive({0, 0, 0}, 0.0, {target}, SmoothDriveOptions{}, kOpen);
  ASSERT_FALSE(still.empty());
  EXPECT_TRUE(still[0].elements.front().is_arc());
}

TEST(SmoothDriveTest, ALineBehindTheVehicleIsDrivenBackwardWithoutATurn) {
  const auto steps = plan_smooth_drive({0, 0, 0}, 0.0, {{-3, 0, 0}}, SmoothDriveOptions{}, kOpen);
  ASSERT_EQ(steps.size(), 1u);
  EXPECT_TRUE(steps[0].reverse);
  ASSERT_EQ(steps[0].elements.size(), 1u);
  EXPECT_FALSE(steps[0].elements[0].is_arc());

  SmoothDriveOptions forward_only;
  forward_only.reverse_start = false;
  const auto turned = plan_smooth_drive({0, 0, 0}, 0.0, {{-3, 0, 0}}, forward_only, kOpen);
  ASSERT_EQ(turned.size(), 2u);
  EXPECT_TRUE(turned[0].turn_in_place);
}

TEST(SmoothDriveTest, ABlockedStartArcTurnsInPlaceBackwardWhenReversing) {
  // Behind and to the side: reverse, but no arc is allowed, so face away from the line first.
  const auto steps =
      plan_smooth_drive({0, 0, 0}, 0.0, {{-3, -1.5, 0}}, SmoothDriveOptions{}, kWalled);
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_TRUE(steps[0].turn_in_place);
  EXPECT_NEAR(wrap_pi(steps[0].yaw - std::atan2(1.5, 3.0)), 0.0, 1e-9);
  EXPECT_TRUE(steps[1].reverse);
}

/// A trajectory of one drive, sampled: every sample within the limits, the heading along the
/// motion (opposite when reversing), the distance travelled the path's length, at rest at the end.
void expect_drive_within_limits(const std::vector<DriveElement>& elements, bool reverse,
                                double v_start) {
  const PieceLimits limits{0.5, 1.0, 1.0, 3.0};
  PiecewiseTrajectory traj;
  traj.append_drive(elements, vehicle::Modality::kTerrestrial, limits, v_start, reverse);
  double length = 0.0;
  for (const DriveElement& e : elements) length += e.length();
  const double dt = 0.001;
  double travelled = 0.0;
  Eigen::Vector3d last = traj.sample(0).position;
  EXPECT_LT((last - elements.front().p0).norm(), 1e-9);
  for (double t = dt; t <= traj.duration() + 1e-9; t += dt) {
    const TrajectorySample s = traj.sample(t);
    const double v = s.velocity.head<2>().norm();
    EXPECT_LE(v, limits.max_speed_mps + 1e-9);
    EXPECT_LE(std::abs(s.yaw_rate), limits.max_yaw_rate_radps + 1e-9);
    if (v > 1e-3) {
      const double motion = std::atan2(s.velocity.y(), s.velocity.x());
      EXPECT_LT(angle_diff(s.yaw, motion + (reverse ? std::numbers::pi : 0.0)), 1e-6) << t;
    }
    travelled += (s.position - last).norm();
    EXPECT_LT((s.position - last).norm(), limits.max_speed_mps * dt * 1.01 + 1e-9) << t;
    last = s.position;
  }
  EXPECT_NEAR(travelled, length, 1e-3);
  EXPECT_LT((traj.end_position() - elements.back().p1).norm(), 1e-9);
  const TrajectorySample end = traj.sample(traj.duration());
  EXPECT_EQ(end.velocity.norm(), 0.0);
  // No faster than the speed limit allows, and an arc of 0.5 m needs no slowing down.
  EXPECT_GE(traj.duration(), length / limits.max_speed_mps);
  if (v_start == 0.0) EXPECT_LT(traj.duration(), length / limits.max_speed_mps + 0.6);
}

TEST(AppendDriveTest, SamplesStayWithinTheLimitsAndCoverThePath) {
  const auto steps = plan_smooth_drive({0, 0, 0}, 0.0, {{3, 0, 0}, {3, 3, 0}, {0, 3, 0}},
                                       SmoothDriveOptions{}, kOpen);
  ASSERT_EQ(steps.size(), 1u);
  expect_drive_within_limits(steps[0].elements, false, 0.0);
  expect_drive_within_limits(steps[0].elements, false, 0.4);  // a replan while rolling
  expect_drive_within_limits(steps[0].elements, true, 0.0);
}

TEST(AppendDriveTest, ATightArcIsDrivenAtTheYawRateLimitTimesItsRadius) {
  SmoothDriveOptions o;
  o.corner_radius_m = 0.2;
  const auto steps = plan_smooth_drive({0, 0, 0}, 0.0, {{3, 0, 0}, {3, 3, 0}}, o, kOpen);
  ASSERT_EQ(steps.size(), 1u);
  PiecewiseTrajectory traj;
  traj.append_drive(steps[0].elements, vehicle::Modality::kTerrestrial, {0.5, 1.0, 1.0, 3.0});
  const TrajectoryPiece& arc = traj.pieces()[1];
  ASSERT_TRUE(arc.arc.is_arc());
  EXPECT_NEAR(arc.v0, 0.2, 1e-9);  // omega x r = 1 x 0.2 (below sqrt(a r / sqrt 2) = 0.38)
  EXPECT_NEAR(arc.v_peak, 0.2, 1e-9);
  const TrajectorySample mid = traj.sample(arc.t0 + arc.duration / 2);
  EXPECT_NEAR(mid.yaw_rate, 1.0, 1e-9);
  EXPECT_NEAR(mid.acceleration.head<2>().norm(), 0.2 * 0.2 / 0.2, 1e-9);  // v^2 / r, centripetal
}

// The terminal heading (SmoothDriveOptions::end_heading): the drive leaves the body facing the
// viewpoint's yaw with no turn in place, through an approach line along that yaw.
SmoothDriveOptions with_end_heading() {
  SmoothDriveOptions o;
  o.end_heading = true;
  return o;
}

TEST(SmoothDriveToHeadingTest, TurnInPlaceCountsEachTurnAndTheLastOneToTheEndYaw) {
  const auto steps = plan_smooth_drive({0, 0, 0}, std::numbers::pi / 2, {{3, 0, 0}, {3, 3, 0}},
                                       SmoothDriveOptions{}, kWalled);
  EXPECT_NEAR(turn_in_place_rad(steps, std::numbers::pi / 2, std::nullopt), std::numbers::pi, 1e-9);
  EXPECT_NEAR(turn_in_place_rad(steps, std::numbers::pi / 2, 0.0), 1.5 * std::numbers::pi, 1e-9);
}

TEST(SmoothDriveToHeadingTest, OnAnOpenFloorTheDriveEndsAtTheGoalFacingItsYawWithoutATurn) {
  const Eigen::Vector3d goal(3, 0, 0);
  const double yaw = std::numbers::pi / 2;
  const auto plain = plan_smooth_drive({0, 0, 0}, 0.0, {goal}, SmoothDriveOptions{}, kOpen);
  EXPECT_NEAR(turn_in_place_rad(plain, 0.0, yaw), yaw, 1e-9);  // arrives along +x, then turns
  const auto steps =
      plan_smooth_drive_to_heading({0, 0, 0}, 0.0, {goal}, yaw, with_end_heading(), kOpen, kOpen);
  ASSERT_EQ(steps.size(), 1u);
  ASSERT_FALSE(steps[0].turn_in_place);
  const auto& e = steps[0].elements;
  expect_continuous(e);
  EXPECT_LT((e.back().p1 - goal).norm(), 1e-9);
  EXPECT_LT(angle_diff(e.back().heading(e.back().length()), yaw), 1e-9);
  EXPECT_LT(turn_in_place_rad(steps, 0.0, yaw), 1e-9);
  // Approached from 0.5 m south of the goal: the corner there (99.5 deg) is an arc whose
  // tangent length is the whole approach line, r = 0.5 / tan(49.7 deg).
  ASSERT_TRUE(e.back().is_arc());
  const double turn = std::numbers::pi / 2 + std::atan2(0.5, 3.0);
  EXPECT_NEAR(e.back().radius, 0.5 / std::tan(turn / 2), 1e-9);
}

TEST(SmoothDriveToHeadingTest, WhereTheApproachIsNotDrivableOrTheOptionIsOffItIsThePlainDrive) {
  const Eigen::Vector3d goal(3, 0, 0);
  const double yaw = std::numbers::pi / 2;
  const auto plain = plan_smooth_drive({0, 0, 0}, 0.0, {goal}, SmoothDriveOptions{}, kOpen);
  // A wall along y = 0: nothing south of the goal's line can be driven.
  const DriveCurveCheck north_only = [](const std::vector<Eigen::Vector3d>& pts) {
    for (const auto& p : pts)
      if (p.y() < -1e-9) return false;
    return true;
  };
  for (const auto& steps :
       {plan_smooth_drive_to_heading({0, 0, 0}, 0.0, {goal}, yaw, with_end_heading(), kOpen, north_only),
        plan_smooth_drive_to_heading({0, 0, 0}, 0.0, {goal}, yaw, SmoothDriveOptions{}, kOpen, kOpen)}) {
    ASSERT_EQ(steps.size(), plain.size());
    ASSERT_EQ(steps[0].elements.size(), plain[0].elements.size());
    EXPECT_LT((steps[0].elements.back().p1 - plain[0].elements.back().p1).norm(), 1e-12);
    EXPECT_NEAR(turn_in_place_rad(steps, 0.0, yaw), yaw, 1e-9);
  }
}

}  // namespace
}  // namespace tabv::algorithms
