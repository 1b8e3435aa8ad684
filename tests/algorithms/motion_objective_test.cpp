// What the motion planner minimises and where it may turn (the episode's way home): the time
// objective against the energy one, a goal whose heading does not matter, the turn of a
// flight that lands, and trajectory_energy against the pieces' own durations.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "algorithms/motion/motion_planner.hpp"
#include "algorithms/motion/piecewise_trajectory.hpp"
#include "algorithms/motion_checks.hpp"

namespace tabv::test {
namespace {

using algorithms::MotionObjective;
using algorithms::PiecewiseTrajectory;
using algorithms::to_string;
using algorithms::trajectory_energy;

const double kMargin = MotionPlannerOptions{}.edge_margin_m;

const PiecewiseTrajectory& pieces_of(const algorithms::MotionPlan& plan) {
  const auto* pw = dynamic_cast<const PiecewiseTrajectory*>(plan.trajectory.get());
  if (pw == nullptr) throw std::logic_error("not a PiecewiseTrajectory");
  return *pw;
}

/// Energy from the pieces: P_T or P_A by modality, a landing (terrestrial after aerial, or first
/// from the air) aerial.
double energy_by_pieces(const PiecewiseTrajectory& traj, const vehicle::VehicleParams& p,
                        bool start_in_air = false) {
  double e = 0.0;
  bool was_air = start_in_air;
  for (const auto& piece : traj.pieces()) {
    const bool air = piece.modality == Modality::kAerial;
    e += (air || was_air ? p.power_aerial : p.power_terrestrial) * piece.duration;
    was_air = air;
  }
  return e;
}

/// 6 x 3 x 2 m: a floor and a 1 m wall across x = 3.0 .. 3.1 m with a door at y = 0.1 .. 0.9 m.
std::unique_ptr<MotionWorld> long_detour_world() {
  auto w = std::make_unique<MotionWorld>(60, 30, 20);
  w->paint().occupied({{0, 0, 0}, {59, 29, 0}}).free({{0, 0, 1}, {59, 29, 19}});
  w->paint().occupied({{30, 0, 1}, {30, 0, 10}}).occupied({{30, 10, 1}, {30, 29, 10}});
  w->finish();
  return w;
}

// Behind a wall whose door is 2 m aside: the least-energy way drives round through the door
// (5.5 m at 0.5 m/s, 11 energy); the fastest flies the 4 m over the wall (with a take-off and
// a landing, ~8 s, ~56 energy).
TEST(MotionObjectiveTest, FastestFliesOverWhatTheLeastEnergyWayDrivesRound) {
  const auto w = long_detour_world();
  const auto start = w->rolling({10, 25, 1});
  const auto goal = w->ground_goal({50, 25, 1});
  const auto cheap = w->planner().plan(start, goal);
  const auto fast = w->planner().plan(start, goal, MotionObjective::kTime);
  ASSERT_TRUE(cheap.ok()) << to_string(cheap.status);
  ASSERT_TRUE(fast.ok()) << to_string(fast.status);
  const Sampled xc = sample_all(*cheap.trajectory, Modality::kTerrestrial);
  const Sampled xf = sample_all(*fast.trajectory, Modality::kTerrestrial);
  EXPECT_FALSE(xc.any(Modality::kAerial));
  EXPECT_TRUE(xf.any(Modality::kAerial));
  EXPECT_LT(fast.trajectory->duration(), cheap.trajectory->duration());
  EXPECT_LT(trajectory_energy(*cheap.trajectory, w->params(), Modality::kTerrestrial),
            trajectory_energy(*fast.trajectory, w->params(), Modality::kTerrestrial));
  for (const Sampled* x : {&xc, &xf}) {
    EXPECT_TRUE(stays_safe(*x, *w, kMargin));
    EXPECT_TRUE(respects_limits(*x, w->params()));
  }
  // The options' objective is the default of plan(start, goal).
  MotionPlannerOptions by_time;
  by_time.objective = MotionObjective::kTime;
  EXPECT_DOUBLE_EQ(w->planner(by_time).plan(start, goal).trajectory->duration(),
                   fast.trajectory->duration());
}

TEST(MotionObjectiveTest, TrajectoryEnergyIsPowerTimesTimePerModality) {
  const auto w = partition_world();
  const auto& p = w->params();
  // Rolling only: P_T x duration.
  const auto drive = w->planner().plan(w->rolling({10, 15, 1}, 2.0), w->ground_goal({5, 25, 1}));
  ASSERT_TRUE(drive.ok());
  EXPECT_NEAR(trajectory_energy(*drive.trajectory, p, Modality::kTerrestrial), p.power_terrestrial * drive.trajectory->duration(),
              1e-9);
  // Over the wall: take-off, flight and landing at P_A, the drives at P_T.
  const auto over = w->planner().plan(w->rolling({10, 15, 1}), w->ground_goal({30, 15, 1}));
  ASSERT_TRUE(over.ok());
  const double e = trajectory_energy(*over.trajectory, p, Modality::kTerrestrial);
  EXPECT_NEAR(e, energy_by_pieces(pieces_of(over), p), 1e-9);
  EXPECT_GT(e, p.power_terrestrial * over.trajectory->duration());
  EXPECT_LT(e, p.power_aerial * over.trajectory->duration());
  // From the air just above the ground: the plan starts with its landing, metered aerial.
  const auto down = w->planner().plan(w->flying({1.05, 1.55, 0.65}), w->ground_goal({15, 15, 1}));
  ASSERT_TRUE(down.ok());
  ASSERT_EQ(pieces_of(down).pieces().front().modality, Modality::kTerrestrial) << "lands first";
  const double from_air = trajectory_energy(*down.trajectory, p, Modality::kAerial);
  EXPECT_NEAR(from_air, energy_by_pieces(pieces_of(down), p, /*start_in_air=*/true), 1e-9);
  EXPECT_NEAR(from_air - trajectory_energy(*down.trajectory, p, Modality::kTerrestrial),
              (p.power_aerial - p.power_terrestrial) * pieces_of(down).pieces().front().duration, 1e-9);
}

// A goal whose heading does not matter ends with the drive: no turn in place at the end.
TEST(MotionObjectiveTest, AnyYawGoalEndsWithoutATurn) {
  const auto w = partition_world();
  const auto start = w->rolling({10, 15, 1}, 2.0);
  auto goal = w->ground_goal({5, 25, 1}, -1.0);
  const auto facing = w->planner().plan(start, goal);
  goal.any_yaw = true;
  const auto any = w->planner().plan(start, goal);
  ASSERT_TRUE(facing.ok());
  ASSERT_TRUE(any.ok());
  // The start is 2 deg off the line: no turn in place at the start (the tracker takes it out).
  EXPECT_EQ(pieces_of(facing).pieces().size(), 2u);  // drive, turn
  EXPECT_EQ(pieces_of(any).pieces().size(), 1u);     // drive
  const Eigen::Vector3d d = w->rest_on({5, 25, 1}) - w->rest_on({10, 15, 1});
  EXPECT_NEAR(angle_diff(pieces_of(any).end_yaw(), std::atan2(d.y(), d.x())), 0.0, 1e-9);
  EXPECT_LT(any.trajectory->duration(), facing.trajectory->duration());
}

// A flight that lands turns in the air to the heading of the drive after it: after the
// landing the vehicle drives off at once, without a turn in place.
TEST(MotionObjectiveTest, AFlightThatLandsArrivesFacingTheDriveAfterIt) {
  const auto w = partition_world();
  const auto plan = w->planner().plan(w->flying({1.05, 1.55, 1.05}, 2.5), w->ground_goal({30, 15, 1}));
  ASSERT_TRUE(plan.ok()) << to_string(plan.status);
  const auto& pieces = pieces_of(plan).pieces();
  std::size_t landing = 0;
  while (landing < pieces.size() && pieces[landing].modality == Modality::kAerial) ++landing;
  ASSERT_LT(landing + 1, pieces.size()) << "a landing and a drive after it";
  const auto& drive = pieces[landing + 1];
  EXPECT_GT((drive.p1 - drive.p0).head<2>().norm(), 0.05) << "the first piece after landing drives";
  const Eigen::Vector3d d = drive.p1 - drive.p0;
  EXPECT_NEAR(angle_diff(pieces[landing].yaw0, std::atan2(d.y(), d.x())), 0.0, 1e-6);
  const Sampled x = sample_all(*plan.trajectory, Modality::kAerial);
  EXPECT_TRUE(stays_safe(x, *w, kMargin));
  EXPECT_TRUE(respects_limits(x, w->params()));
}

// A short flight that lands (1.55 m up, the goal on the floor behind): it turns in the air only
// what its descent's own duration covers at the yaw rate (MotionPlannerOptions::
// landing_turn_on_ground), the rest on the wheels at P_T; the whole turn in the air stretches
// the descent at P_A. A long flight's turn fits in it either way: the same plan.
TEST(MotionObjectiveTest, AShortFlightThatLandsTurnsOnTheWheelsWhatItCannotCover) {
  const auto w = partition_world();
  const auto& p = w->params();
  MotionPlannerOptions on, off;
  off.landing_turn_on_ground = false;
  const auto start = w->flying({1.05, 1.55, 1.55}, 0.0);
  const auto goal = w->ground_goal({3, 15, 1});
  const auto a = w->planner(on).plan(start, goal);
  const auto b = w->planner(off).plan(start, goal);
  ASSERT_TRUE(a.ok() && b.ok()) << to_string(a.status) << " " << to_string(b.status);
  // Time metered in the air: every piece up to and with the landing (the first terrestrial one).
  const auto air_s = [](const algorithms::MotionPlan& plan) {
    double t = 0.0;
    for (const auto& piece : pieces_of(plan).pieces()) {
      t += piece.duration;
      if (piece.modality == Modality::kTerrestrial) break;
    }
    return t;
  };
  EXPECT_LT(air_s(a) + 1.0, air_s(b));
  EXPECT_LT(trajectory_energy(*a.trajectory, p, Modality::kAerial) + 5.0,
            trajectory_energy(*b.trajectory, p, Modality::kAerial));
  EXPECT_LE(a.trajectory->duration(), b.trajectory->duration() + 0.5);
  const Sampled x = sample_all(*a.trajectory, Modality::kAerial);
  EXPECT_TRUE(stays_safe(x, *w, kMargin));
  EXPECT_TRUE(respects_limits(x, p));
  const auto end = a.trajectory->sample(a.trajectory->duration());
  EXPECT_LT((end.position - w->rest_on({3, 15, 1})).norm(), 0.06);
  EXPECT_EQ(end.modality, Modality::kTerrestrial);

  const auto long_start = w->flying({1.05, 1.55, 1.05}, 2.5);
  const auto far = w->ground_goal({30, 15, 1});
  EXPECT_EQ(w->planner(on).plan(long_start, far).trajectory->duration(),
            w->planner(off).plan(long_start, far).trajectory->duration());
}

}  // namespace
}  // namespace tabv::test
