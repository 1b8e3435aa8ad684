// The explorer's way home (Supp. 4 ii): planning it, its exact slack near the end of a budget,
// the tracking margin on it, and, when the known map holds none, the search for one
// (ReturnPolicy::seek_way_home). The decisions are explorer.cpp's.

#include <algorithm>
#include <cmath>
#include <tuple>
#include <vector>

#include "algorithms/exploration/explorer.hpp"
#include "algorithms/exploration/explorer_detail.hpp"

namespace tabv::algorithms {

using vehicle::Modality;
using explorer_detail::Clock;
using explorer_detail::kLandingWaitS;
using explorer_detail::ms_since;
using explorer_detail::viewpoint_key;

Explorer::WayHome Explorer::way_home(const RobotState& robot, MotionObjective objective) const {
  return way_home(motion_start(robot), objective);
}

Explorer::WayHome Explorer::way_home(const MotionStart& from, MotionObjective objective) const {
  const MotionGoal home{home_sensor_, 0.0, Modality::kTerrestrial, /*any_yaw=*/true};
  WayHome way{motion_->plan(from, home, objective)};
  if (way.plan.ok()) {
    way.time_s = way.plan.trajectory->duration();
    way.energy = trajectory_energy(*way.plan.trajectory, vehicle_, from.modality);
  }
  return way;
}

void Explorer::plan_home(const RobotState& robot, DecisionRecord& record,
                         bool seeking_under_way) {
  const auto t0 = Clock::now();
  WayHome way = way_home(robot, motion_->options().objective);  // Supp. 2's least energy
  record.motion_status = to_string(way.plan.status);
  // Supp. 4 ii brings the vehicle home within both budgets, but the motion planner's cost is
  // energy (Supp. 2): it rolls wherever it can, at half the aerial speed. When rolling home
  // would outlast the time left, the fastest way is planned too and taken if it is faster and
  // its energy fits: the estimate that triggered the return follows the modalities of the way
  // out (ReturnLegs), flights included. (Without it large_two_story at E = 800, T = 100 rolled
  // home for 105 s from 38 s left, 2026-12-12.)
  const Budget& left = robot.remaining;
  // With ReturnPolicy::fastest_when_time_tighter the rolled way must fit with the tracking
  // margin the return rule priced: the exploration went on while the fastest way's slack lasted.
  const double needed_s = !way.plan.ok()                            ? 0.0
                          : options_.ret.fastest_when_time_tighter ? with_tracking_margin(way.time_s, way.energy).time_s
                                                                    : way.time_s;
  if (motion_->options().modalities != ModalitySet::kTerrestrialOnly &&
      !(way.plan.ok() && needed_s <= left.time_s)) {
    WayHome fastest = way_home(robot, MotionObjective::kTime);
    if (fastest.plan.ok() && (!way.plan.ok() || fastest.time_s < way.time_s) &&
        fastest.energy <= left.energy) {
      way = std::move(fastest);
      record.motion_status = "ok_fastest";
    }
  }
  // Seeking a way home (ReturnPolicy::seek_way_home) moves the robot, so it is not an attempt
  // that uses up the limit (every place is sought once, and the map is finite).
  bool seeking = false;
  if (way.plan.ok()) {
    seek_goal_.reset();
    follow(std::move(way.plan.trajectory), robot.t);
  } else if (seeking_under_way && seek_goal_) {
    // Still no way home: carry on to the goal being sought (a new pick at every interval would
    // turn the robot back and forth between places as the nearest one changes).
    record.motion_status = "seek_home";
    record.goal = *seek_goal_;
    seeking = true;
  } else if (options_.ret.seek_way_home &&
             (way.plan.status == MotionStatus::kNoPath ||
              way.plan.status == MotionStatus::kBudgetExhausted) &&
             seek_way_home(robot, record)) {
    seeking = true;
  } else {
    seek_goal_.reset();
    hold_at(robot);  // no way home from here yet: stop (not carry on) and retry soon
  }
  record.motion_ms += ms_since(t0);
  if (!seeking) ++home_attempts_;
}

// No way home is known from here: the known map holds none (a preset flight landed the robot
// beyond floor its camera never saw from close by). Holding still would learn nothing. A
// rolling robot first drives to the place nearest home where it can look at floor it has not
// seen (BimodalMotionPlanner::floor_lookout), turned toward that floor: where the way home
// would continue if there is one (single_path_elevated scene seed 4: the frontier viewpoints
// nearer home lay beyond that floor, out of reach, and the reachable ones behind the robot;
// the drivable cell nearest home was against a wall). When there is no such place, or it was
// sought already, or in the air, it goes to the reachable viewpoint nearest home (straight-line
// distance; ties by key, for determinism). Either way it plans home again from there.
bool Explorer::seek_way_home(const RobotState& robot, DecisionRecord& record) {
  struct Candidate {
    double to_home;
    ViewpointKey key;
    const Viewpoint* viewpoint;
    int cluster_id, cluster_track;
  };
  auto sought_before = [&](const Eigen::Vector3d& p) {
    return std::any_of(seek_reached_.begin(), seek_reached_.end(), [&](const Eigen::Vector3d& q) {
      return (q - p).norm() <= options_.replan.reached_goal_m;
    });
  };
  auto go = [&](const Viewpoint& v, MotionPlan& plan) {
    follow(std::move(plan.trajectory), robot.t);
    seek_goal_ = v;
    record.goal = v;
    record.motion_status = "seek_home";
  };
  if (traits_.modalities != ModalitySet::kAerialOnly) {
    if (const auto look = motion_->floor_lookout(motion_start(robot), home_sensor_);
        look && !sought_before(look->sensor_position)) {
      Viewpoint v;
      v.position = look->sensor_position;
      v.yaw_rad = look->yaw_rad;
      v.modality = Modality::kTerrestrial;
      MotionPlan plan =
          motion_->plan(motion_start(robot), {v.position, v.yaw_rad, v.modality, yaw_free_});
      if (plan.ok()) {
        go(v, plan);
        return true;
      }
    }
  }
  std::vector<Candidate> candidates;
  for (const ViewpointGroup& g : stack_->groups())
    for (const Strategy s : {Strategy::kAerial, Strategy::kHybrid})
      for (const Viewpoint& v : g.strategy(s)) {
        if (!allows(traits_.modalities, v.modality)) continue;
        const ViewpointKey key = viewpoint_key(g.cluster_id, s, v);
        if (sought_before(v.position) || blacklist_.count(key) != 0) continue;
        candidates.push_back({(v.position - home_sensor_).norm(), key, &v, g.cluster_id,
                              g.cluster_track});
      }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    return std::tie(a.to_home, a.key) < std::tie(b.to_home, b.key);
  });
  int tries = 0;
  for (const Candidate& c : candidates) {
    if (tries++ >= options_.replan.max_motion_failures) break;
    const Viewpoint& v = *c.viewpoint;
    MotionPlan plan =
        motion_->plan(motion_start(robot), {v.position, v.yaw_rad, v.modality, yaw_free_});
    if (plan.status == MotionStatus::kStartBlocked) return false;  // nothing leaves from here
    if (!plan.ok()) {
      blacklist_.insert(c.key);
      continue;
    }
    go(v, plan);
    record.cluster_id = c.cluster_id;
    record.cluster_track = c.cluster_track;
    return true;
  }
  return false;
}

// Near the end of a budget the planner's estimate home is made exact: the (time, energy) slack
// of the best real way home from here (the least-energy one, else the fastest) with a margin
// for tracking, or none when there is no way home yet. Supp. 4 ii's check on what the vehicle
// will actually fly.
std::optional<std::pair<double, double>> Explorer::planned_home_slack(
    const RobotState& robot) const {
  const Budget& left = robot.remaining;
  const double p_air = vehicle_.power_aerial;
  std::optional<std::pair<double, double>> best;
  for (const auto objective : {motion_->options().objective, MotionObjective::kTime}) {
    const WayHome way = way_home(robot, objective);
    if (!way.plan.ok()) continue;
    // From the air, the way home lands: its landing may take kLandingWaitS longer, at P_A
    // (office_partition E200/T600 ran dry 0.5 m from home after a 5 s landing, 2026-12-16).
    const double landing_s = robot.modality == Modality::kAerial ? kLandingWaitS : 0.0;
    const Cost needed = with_tracking_margin(way.time_s, way.energy, landing_s);
    const double ws = left.time_s - needed.time_s;
    const double we = left.energy - needed.energy;
    if (!best || std::min(ws, we / p_air) > std::min(best->first, best->second / p_air))
      best = {ws, we};
    // The least-energy way fits: no need for the fastest, unless time is its tighter slack
    // (ReturnPolicy::fastest_when_time_tighter: flying home may leave more time to explore).
    if (ws > 0.0 && we > 0.0 && (!options_.ret.fastest_when_time_tighter || we / p_air <= ws))
      break;
  }
  return best;
}

// A rolling robot's plan to a goal it decided to roll to takes off all the same (the estimate
// rolled there; the inflated map does not let the wheels through). It decided without the take-off
// and landing reserve (ReturnPolicy::reserve_only_to_fly), and the slack home then shrinks by both
// transitions at once, faster than the budget check assumes. When the slack home is under that
// reserve, the plan and the real way home from its end must fit together with the exact return
// rule's margins (ReturnPolicy::reserve_unforeseen_flight). A plan takes off when it meters more
// than rolling all the way would. The same test serves a goal the decision flies to
// (ReturnPolicy::check_foreseen_flight): the transition reserve it was decided with covers the
// take-off and landing, not the estimate of the way home from the goal.
bool Explorer::flight_home_unaffordable(const RobotState& robot,
                                        const BimodalTrajectory& to_goal, double reserve_s,
                                        std::pair<double, double> home_slack) const {
  const double p_air = vehicle_.power_aerial;
  // Energy is what a flight spends 7x as fast as rolling: its slack is checked from the exact
  // rule's window on (ReturnPolicy::check_flights_in_energy_window), time's under the reserve.
  const double near_energy_s = options_.ret.check_flights_in_energy_window
                                   ? std::max(reserve_s, options_.ret.exact_home_window_s)
                                   : reserve_s;
  if (home_slack.first >= reserve_s && home_slack.second >= near_energy_s * p_air) return false;
  const double to_goal_s = to_goal.duration();
  const double to_goal_e = trajectory_energy(to_goal, vehicle_, robot.modality);
  if (to_goal_e <= vehicle_.power_terrestrial * to_goal_s + 1e-6) return false;  // rolls only
  const TrajectorySample end = to_goal.sample(to_goal_s);
  const WayHome back =
      way_home(MotionStart{end.position, Eigen::Vector3d::Zero(), end.yaw, end.modality},
               motion_->options().objective);
  if (!back.plan.ok()) return true;
  const Cost needed = with_tracking_margin(to_goal_s + back.time_s, to_goal_e + back.energy);
  return robot.remaining.time_s < needed.time_s || robot.remaining.energy < needed.energy;
}

Cost Explorer::with_tracking_margin(double time_s, double energy, double extra_s) const {
  const auto& r = options_.ret;
  const double allowance_s = r.check_interval_allowance ? 2.0 * r.min_budget_check_s : 0.0;
  return {.time_s = r.margin_factor * time_s + r.margin_s + extra_s + allowance_s,
          .energy = r.margin_factor * energy + (r.margin_s + extra_s) * vehicle_.power_aerial};
}

}  // namespace tabv::algorithms
