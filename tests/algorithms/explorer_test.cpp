// The explorer (algorithms/exploration/explorer.hpp) without Bullet or GL: analytic scans of a
// box office (synthetic_scans.hpp) and a scripted robot that is wherever its setpoint says,
// metering P_T or P_A per second of its modality. Checked: it decides on each trigger, returns
// home when the return rule fires (and says so beside the planner's own answer), gives up a goal
// the motion planner cannot reach and never offers it to the planner again.

#include "algorithms/exploration/explorer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <tuple>

#include "algorithms/synthetic_scans.hpp"

namespace tabv::algorithms {
namespace {

using vehicle::Modality;

constexpr double kDt = 0.1;  // one tick: a scan and a chance to decide, s

struct ScriptedRun {
  std::vector<DecisionRecord> decisions;
  Budget remaining;
  RobotState last;
  bool home = false;
  double t_end = 0.0;
};

// The robot is its setpoint (perfect tracking), in the modality its phase would be;
// `nudge(t)` may displace it (a collision).
template <class Nudge>
ScriptedRun run_scripted(Explorer& explorer, const test::BoxWorld& world,
                         const vehicle::SensorModel& sensor, const vehicle::VehicleParams& vp,
                         const Budget& total, double t_max, Nudge nudge) {
  ScriptedRun run;
  RobotState robot;
  robot.body_position = explorer.home_sensor() - Eigen::Vector3d(0, 0, vp.sensor_mount_z_m());
  robot.remaining = total;
  explorer.assume_known_pad();
  explorer.start(robot);
  for (double t = 0.0; t < t_max; t += kDt) {
    robot.t = t;
    robot.sensor_position = robot.body_position + Eigen::Vector3d(0, 0, vp.sensor_mount_z_m());
    explorer.observe(world.scan(test::sensor_pose(robot.sensor_position, robot.yaw), sensor), robot.modality);
    if (explorer.returning() && robot.modality == Modality::kTerrestrial &&
        (robot.sensor_position - explorer.home_sensor()).norm() < 0.35) {
      run.home = true;
      break;
    }
    for (auto& d : explorer.tick(robot)) run.decisions.push_back(std::move(d));
    const TrajectorySample sp = explorer.setpoint(t + kDt);
    robot.body_position = sp.position + nudge(t, sp);
    robot.body_velocity = sp.velocity;
    robot.yaw = sp.yaw;
    // As the vehicle's phases: a take-off is aerial at once, a landing stays aerial until the
    // descent is over (the wheels touch down).
    if (sp.modality == Modality::kAerial || std::abs(sp.velocity.z()) < 1e-9)
      robot.modality = sp.modality;
    robot.remaining.energy -=
        kDt * (robot.modality == Modality::kAerial ? vp.power_aerial : vp.power_terrestrial);
    robot.remaining.time_s -= kDt;
  }
  if (std::getenv("EXPLORER_DUMP"))  // EXPLORER_DUMP=1: the decisions on stderr, for debugging
    for (const auto& d : run.decisions)
      std::fprintf(
          stderr, "%6.1f %-20s %-12s %-8s %-14s %-14s g=%s\n", d.t, to_string(d.trigger),
          to_string(d.decided_by), to_string(d.kind), to_string(d.reason), d.motion_status.c_str(),
          d.goal
              ? (std::to_string(d.goal->position.x()) + "," + std::to_string(d.goal->position.y()) +
                 "," + std::to_string(d.goal->position.z()) + " " +
                 vehicle::to_string(d.goal->modality))
                    .c_str()
              : "-");
  run.remaining = robot.remaining;
  run.last = robot;
  run.t_end = robot.t;
  return run;
}

ScriptedRun run_scripted(Explorer& explorer, const test::BoxWorld& world,
                         const vehicle::SensorModel& sensor, const vehicle::VehicleParams& vp,
                         const Budget& total, double t_max) {
  return run_scripted(explorer, world, sensor, vp, total, t_max,
                      [](double, const TrajectorySample&) { return Eigen::Vector3d(Eigen::Vector3d::Zero()); });
}

const Eigen::Vector3d kHomeFloor(1.0, 1.0, 0.0);

// The map's box: the room and its walls, floor and ceiling (a hit lands just beyond the
// room's inner face, in the wall's voxel layer).
Eigen::AlignedBox3d map_box(const test::BoxWorld& w) {
  return {w.room.min() - Eigen::Vector3d::Constant(0.2),
          w.room.max() + Eigen::Vector3d::Constant(0.2)};
}

std::set<ReplanTrigger> triggers_of(const ScriptedRun& run) {
  std::set<ReplanTrigger> s;
  for (const auto& d : run.decisions) s.insert(d.trigger);
  return s;
}

TEST(ExplorerTest, ExploresTheOfficeAndComesHomeDecidingOnSupp4Triggers) {
  const auto world = test::small_office();
  const auto sensor = vehicle::sensor_by_name("depth");
  const vehicle::VehicleParams vp;
  const Budget total{3000, 900};
  Explorer explorer(map_box(world), sensor, kHomeFloor, vp, total, "bm-mcts", 1);
  const ScriptedRun run = run_scripted(explorer, world, sensor, vp, total, 900);
  ASSERT_FALSE(run.decisions.empty());
  EXPECT_TRUE(run.home) << "ended at t = " << run.t_end;
  EXPECT_EQ(explorer.exit_reason(), "no_clusters");
  EXPECT_EQ(run.decisions.front().trigger, ReplanTrigger::kStart);
  const auto triggers = triggers_of(run);
  EXPECT_TRUE(triggers.count(ReplanTrigger::kInterval) ||
              triggers.count(ReplanTrigger::kGoalCovered) ||
              triggers.count(ReplanTrigger::kTrajectoryFinished));
  // iii): no two planner decisions while following a trajectory are further apart than the
  // interval, unless a take-off or landing was under way (not interrupted) or a way home.
  const ReplanOptions o;
  double previous_t = -1.0;  // the tick of the previous decision
  for (std::size_t i = 1; i < run.decisions.size(); ++i) {
    const auto& d = run.decisions[i];
    if (d.t != run.decisions[i - 1].t) previous_t = run.decisions[i - 1].t;
    if (d.trigger == ReplanTrigger::kInterval && previous_t >= 0.0)
      EXPECT_GE(d.t - previous_t + 1e-9, std::min(o.interval_s, o.retry_interval_s))
          << "at t = " << d.t;
  }
  // The planner's answers stand as they were.
  for (const auto& d : run.decisions) {
    if (d.decided_by != DecidedBy::kPlanner) continue;
    EXPECT_EQ(d.kind, d.planner_kind);
    EXPECT_EQ(d.reason, d.planner_reason);
    EXPECT_EQ(d.goal.has_value(), d.kind == DecisionKind::kGoto);
  }
}

TEST(ExplorerTest, TrackingThatDivergesIsReplannedAtOnce) {
  const auto world = test::small_office();
  const auto sensor = vehicle::sensor_by_name("depth");
  const vehicle::VehicleParams vp;
  const Budget total{3000, 900};
  Explorer explorer(map_box(world), sensor, kHomeFloor, vp, total, "bm-mcts", 1);
  // The first time the robot moves horizontally after t = 2 s it is pushed 1.5 m sideways for one tick
  // (a collision): the next tick replans from where it is.
  double pushed_at = -1.0;
  const ScriptedRun run = run_scripted(explorer, world, sensor, vp, total, 12.0,
                                       [&](double t, const TrajectorySample& sp) -> Eigen::Vector3d {
                                         if (pushed_at >= 0.0 || t < 2.0 || sp.velocity.head<2>().norm() < 0.1) return Eigen::Vector3d::Zero();
                                         pushed_at = t;
                                         return Eigen::Vector3d(0, 1.5, 0);
                                       });
  ASSERT_GE(pushed_at, 0.0) << "the robot never drove";
  bool replanned = false;
  for (const auto& d : run.decisions)
    replanned = replanned || (d.trigger == ReplanTrigger::kDiverged && std::abs(d.t - (pushed_at + kDt)) < 0.06);
  EXPECT_TRUE(replanned);
  EXPECT_GE(explorer.divergences(), 1);
}

// A landing that comes down below the surface it was planned on (the body under a slab's edge:
// the controller lands straight down wherever it is) is a divergence
// (ReplanOptions::landing_divergence): the next tick replans from where the body is. Off, as the
// control: the setpoint on the wheels is not compared with a body in the air, and no divergence
// is seen at that tick.
TEST(ExplorerTest, ALandingBelowItsSurfaceIsReplannedAtOnce) {
  const auto world = test::small_office();
  const auto sensor = vehicle::sensor_by_name("depth");
  const vehicle::VehicleParams vp;
  const Budget total{3000, 900};
  for (const bool on : {true, false}) {
    ExplorerOptions o;
    o.replan.landing_divergence = on;
    Explorer explorer(map_box(world), sensor, kHomeFloor, vp, total, "bm-mcts", 1, o);
    // The first landing's descent: the body is put 1 m below the setpoint for one tick (the
    // setpoint descends from the take-off height, ~0.5 m above the body's rest height: the
    // body is then ~0.5 m below its rest height at least).
    double pushed_at = -1.0;
    const ScriptedRun run = run_scripted(
        explorer, world, sensor, vp, total, 60.0,
        [&](double t, const TrajectorySample& sp) -> Eigen::Vector3d {
          if (pushed_at >= 0.0 || sp.modality != Modality::kTerrestrial || sp.velocity.z() > -0.05)
            return Eigen::Vector3d::Zero();
          pushed_at = t;
          return Eigen::Vector3d(0, 0, -1.0);
        });
    ASSERT_GE(pushed_at, 0.0) << "the robot never landed";
    bool replanned = false;
    for (const auto& d : run.decisions)
      replanned = replanned ||
                  (d.trigger == ReplanTrigger::kDiverged && std::abs(d.t - (pushed_at + kDt)) < 0.06);
    EXPECT_EQ(replanned, on) << "landing_divergence " << on << ", pushed at " << pushed_at;
  }
}

// A planner that ignores budgets: always the farthest viewpoint from home, no cost home.
class FarthestPlanner : public Planner {
 public:
  std::string_view name() const override { return "farthest"; }
  Decision decide(const ExplorationState& state, const Budget&) override {
    Decision d;
    d.kind = DecisionKind::kGoto;
    d.reason = DecisionReason::kExplore;
    double best = -1.0;
    for (std::size_t g = 0; g < state.groups.size(); ++g) {
      const auto& group = state.groups[g];
      for (int s = 0; s < 2; ++s) {
        const auto& set = s == 0 ? group.as : group.hs;
        for (std::size_t i = 0; i < set.size(); ++i) {
          const double dist = (set[i].position - state.home).norm();
          if (dist <= best) continue;
          best = dist;
          PlannedStep step;
          step.group_index = static_cast<int>(g);
          step.cluster_id = group.cluster_id;
          step.strategy = s == 0 ? Strategy::kAerial : Strategy::kHybrid;
          step.viewpoint_index = static_cast<int>(i);
          step.viewpoint = set[i];
          d.branch = {step};
        }
      }
    }
    if (d.branch.empty()) d = Decision{};  // nothing left: return (no_clusters)
    offered.push_back(state.groups.size());
    return d;
  }
  std::vector<std::size_t> offered;
};

TEST(ExplorerTest, TheReturnRuleBringsABudgetBlindPlannerHomeAndSaysSo) {
  const auto world = test::small_office();
  const auto sensor = vehicle::sensor_by_name("depth");
  const vehicle::VehicleParams vp;
  const Budget total{3000, 30};  // time binds: 30 s
  Explorer explorer(map_box(world), sensor, kHomeFloor, vp, total,
                    std::make_unique<FarthestPlanner>(), PlannerTraits{});
  const ScriptedRun run = run_scripted(explorer, world, sensor, vp, total, 60);
  int rule = 0;
  for (const auto& d : run.decisions) {
    if (d.decided_by != DecidedBy::kReturnRule) continue;
    ++rule;
    // Overruled, not rewritten: the planner's goto is kept beside the return.
    EXPECT_EQ(d.planner_kind, DecisionKind::kGoto);
    EXPECT_EQ(d.planner_reason, DecisionReason::kExplore);
    EXPECT_EQ(d.kind, DecisionKind::kReturnHome);
    EXPECT_EQ(d.reason, DecisionReason::kBudgetReturn);
  }
  EXPECT_EQ(rule, 1);
  EXPECT_TRUE(explorer.returning());
  EXPECT_EQ(explorer.exit_reason(), "budget_return");
  EXPECT_TRUE(run.home);
  EXPECT_GE(run.remaining.time_s, 0.0) << "home only after the time budget";
}

// FUEL plans without budgets (PlannerTraits::budget_aware = false): the explorer's return rule
// leaves it alone, so it is still exploring when the time is spent (the episode ends it there).
TEST(ExplorerTest, ABudgetUnawarePlannerIsNotBroughtHomeByTheReturnRule) {
  const auto world = test::small_office();
  const auto sensor = vehicle::sensor_by_name("depth");
  const vehicle::VehicleParams vp;
  const Budget total{3000, 30};
  Explorer explorer(map_box(world), sensor, kHomeFloor, vp, total, std::make_unique<FarthestPlanner>(),
                    PlannerTraits{.budget_aware = false});
  EXPECT_FALSE(explorer.budget_aware());
  const ScriptedRun run = run_scripted(explorer, world, sensor, vp, total, 40);
  for (const auto& d : run.decisions) EXPECT_NE(d.decided_by, DecidedBy::kReturnRule) << "at t = " << d.t;
  EXPECT_FALSE(explorer.returning());
  EXPECT_LT(run.remaining.time_s, 0.0);
}

// A decision to go to the i-th aerial viewpoint of state group g (test planners below).
Decision aerial_goto(const ExplorationState& state, std::size_t g, std::size_t i) {
  const auto& group = state.groups[g];
  PlannedStep step;
  step.group_index = static_cast<int>(g);
  step.cluster_id = group.cluster_id;
  step.strategy = Strategy::kAerial;
  step.viewpoint_index = static_cast<int>(i);
  step.viewpoint = group.as[i];
  Decision d;
  d.kind = DecisionKind::kGoto;
  d.reason = DecisionReason::kExplore;
  d.branch = {step};
  return d;
}

Decision no_valid_node() {
  Decision d;
  d.kind = DecisionKind::kReturnHome;
  d.reason = DecisionReason::kNoValidNode;
  return d;
}

// A planner that always picks an aerial viewpoint when one is offered, for a vehicle whose
// motion may only roll: every aerial goal is blocked for the motion planner.
class AerialFirstPlanner : public Planner {
 public:
  std::string_view name() const override { return "aerial-first"; }
  Decision decide(const ExplorationState& state, const Budget&) override {
    Decision d = no_valid_node();
    for (std::size_t g = 0; g < state.groups.size() && !d.is_goto(); ++g) {
      const auto& group = state.groups[g];
      for (std::size_t i = 0; i < group.as.size(); ++i) {
        offered.insert(key(group.cluster_id, group.as[i]));
        if (!d.is_goto()) {
          d = aerial_goto(state, g, i);
          chosen.push_back(key(group.cluster_id, group.as[i]));
        }
      }
    }
    return d;
  }
  using Key = std::tuple<int, long, long, long>;
  static Key key(int cluster, const Viewpoint& v) {
    return {cluster, std::lround(v.position.x() * 1000), std::lround(v.position.y() * 1000),
            std::lround(v.position.z() * 1000)};
  }
  std::vector<Key> chosen;
  std::set<Key> offered;
};

TEST(ExplorerTest, AGoalTheMotionCannotReachIsGivenUpAndNeverOfferedAgain) {
  const auto world = test::small_office();
  const auto sensor = vehicle::sensor_by_name("depth");
  const vehicle::VehicleParams vp;
  const Budget total{3000, 900};
  auto owned = std::make_unique<AerialFirstPlanner>();
  AerialFirstPlanner* planner = owned.get();
  ExplorerOptions o;
  Explorer explorer(map_box(world), sensor, kHomeFloor, vp, total, std::move(owned),
                    PlannerTraits{.modalities = ModalitySet::kTerrestrialOnly}, o);
  const ScriptedRun run = run_scripted(explorer, world, sensor, vp, total, 20);
  ASSERT_GE(planner->chosen.size(), 2u);
  // Each aerial goal fails (goal_blocked) and is chosen once only.
  std::set<AerialFirstPlanner::Key> seen;
  for (const auto& k : planner->chosen)
    EXPECT_TRUE(seen.insert(k).second) << "a failed goal was offered again";
  int failed = 0;
  for (const auto& d : run.decisions)
    if (d.kind == DecisionKind::kGoto) {
      EXPECT_EQ(d.motion_status, "goal_blocked");
      ++failed;
    }
  EXPECT_EQ(failed, static_cast<int>(planner->chosen.size()));
  // A decision tries at most max_motion_failures goals, then holds still and waits.
  std::map<double, int> per_tick;
  for (const auto& d : run.decisions) ++per_tick[d.t];
  for (const auto& [t, n] : per_tick) EXPECT_LE(n, o.replan.max_motion_failures) << "at t = " << t;
}

// A goal reached whose cluster is still there is not chosen again (drop_reached_goals). The
// planner takes the first aerial viewpoint offered but faces the depth camera away from its
// cluster, so reaching it sees nothing of the cluster; without the rule the same viewpoint of
// the same cluster is taken again at once (checked below with the rule off).
class LookAwayPlanner : public Planner {
 public:
  std::string_view name() const override { return "look-away"; }
  Decision decide(const ExplorationState& state, const Budget&) override {
    for (std::size_t g = 0; g < state.groups.size(); ++g) {
      if (state.groups[g].as.empty()) continue;
      Decision d = aerial_goto(state, g, 0);
      d.branch.front().viewpoint.yaw_rad += M_PI;
      return d;
    }
    return no_valid_node();
  }
};

int goals_chosen_again(bool drop_reached_goals, int* reached) {
  const auto world = test::small_office();
  const auto sensor = vehicle::sensor_by_name("depth");
  const vehicle::VehicleParams vp;
  const Budget total{3000, 900};
  ExplorerOptions o;
  o.replan.drop_reached_goals = drop_reached_goals;
  Explorer explorer(map_box(world), sensor, kHomeFloor, vp, total,
                    std::make_unique<LookAwayPlanner>(),
                    PlannerTraits{.modalities = ModalitySet::kAerialOnly}, o);
  const ScriptedRun run = run_scripted(explorer, world, sensor, vp, total, 60);
  int again = 0;
  *reached = 0;
  const DecisionRecord* previous = nullptr;
  for (const auto& d : run.decisions) {
    if (d.kind != DecisionKind::kGoto || !d.goal) continue;
    if (previous && d.trigger == ReplanTrigger::kTrajectoryFinished &&
        (d.robot_position - previous->goal->position).norm() <= o.replan.reached_goal_m) {
      ++*reached;
      again += d.cluster_id == previous->cluster_id &&
               (d.goal->position - previous->goal->position).norm() < 1e-3;
    }
    previous = &d;
  }
  return again;
}

TEST(ExplorerTest, AGoalReachedIsNotChosenAgain) {
  int reached = 0;
  EXPECT_EQ(goals_chosen_again(true, &reached), 0);
  EXPECT_GE(reached, 1) << "no goal was reached: the test saw nothing";
  EXPECT_GE(goals_chosen_again(false, &reached), 1) << "without the rule the goal is taken again";
}

}  // namespace
}  // namespace tabv::algorithms
