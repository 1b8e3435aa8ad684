#include "algorithms/exploration/explorer.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <tuple>

#include "algorithms/exploration/explorer_detail.hpp"
#include "algorithms/planner/planner_registry.hpp"

namespace tabv::algorithms {
namespace {

using vehicle::Modality;
using explorer_detail::Clock;
using explorer_detail::kLandingWaitS;
using explorer_detail::ms_since;
using explorer_detail::viewpoint_key;

// The groups with every blacklisted viewpoint removed (and groups left empty dropped).
template <class Blacklist>
std::vector<ViewpointGroup> without_blacklisted(const std::vector<ViewpointGroup>& groups,
                                                const Blacklist& blacklist) {
  std::vector<ViewpointGroup> out;
  out.reserve(groups.size());
  for (const auto& g : groups) {
    if (g.empty()) continue;
    ViewpointGroup f = g;
    auto filter = [&](std::vector<Viewpoint>& set, Strategy s) {
      std::vector<Viewpoint> kept;
      for (std::size_t i = 0; i < set.size(); ++i)
        if (!blacklist.count(viewpoint_key(g.cluster_id, s, set[i]))) kept.push_back(set[i]);
      set = std::move(kept);
    };
    filter(f.as, Strategy::kAerial);
    filter(f.hs, Strategy::kHybrid);
    if (f.empty()) continue;
    update_means(f);
    out.push_back(std::move(f));
  }
  return out;
}

TrajectorySample hold_sample(Modality modality, const Eigen::Vector3d& position, double yaw) {
  TrajectorySample s;
  s.modality = modality;
  s.position = position;
  s.yaw = yaw;
  return s;
}

// Eq. (3)-(4)'s vehicle terms, from the vehicle's own parameters (one source).
VehicleCostParams cost_params_of(const vehicle::VehicleParams& p) {
  return {.power_terrestrial = p.power_terrestrial,
          .power_aerial = p.power_aerial,
          .speed_terrestrial_mps = p.max_speed_terrestrial_mps,
          .speed_aerial_mps = p.max_speed_aerial_mps,
          .yaw_rate_terrestrial_radps = p.max_yaw_rate_terrestrial_radps,
          .yaw_rate_aerial_radps = p.max_yaw_rate_aerial_radps};
}

// The named planner, configured from the explorer's options and the vehicle (one source for
// eq. 3-4's vehicle terms, the transition time and the return safety).
std::unique_ptr<Planner> configured_planner(std::string_view name, std::uint64_t seed,
                                            const ExplorerOptions& o,
                                            const vehicle::VehicleParams& vehicle, bool yaw_free) {
  PlannerOptions p;
  p.seed = seed;
  p.common = o.planner;
  p.common.vehicle = cost_params_of(vehicle);
  p.common.yaw_free = yaw_free;
  p.common.switch_time_s = vehicle.transition_time_s();
  p.common.return_safety = {.factor = o.ret.factor,
                            .roll_where_possible = o.ret.roll_rollable_flights,
                            .fly_where_faster = o.ret.fly_rolled_legs_when_faster};
  p.bm_mcts = o.bm_mcts;
  p.tsp = o.tsp;
  p.fuel = o.fuel;
  return make_planner(name, p);
}

}  // namespace

const char* to_string(DecidedBy d) {
  switch (d) {
    case DecidedBy::kPlanner:
      return "planner";
    case DecidedBy::kReturnRule:
      return "return_rule";
    case DecidedBy::kReturning:
      return "returning";
  }
  return "?";
}

const char* to_string(ReplanTrigger t) {
  switch (t) {
    case ReplanTrigger::kStart:
      return "start";
    case ReplanTrigger::kGoalCovered:
      return "goal_covered";
    case ReplanTrigger::kTrajectoryFinished:
      return "trajectory_finished";
    case ReplanTrigger::kInterval:
      return "interval";
    case ReplanTrigger::kBudgetCheck:
      return "budget_check";
    case ReplanTrigger::kDiverged:
      return "diverged";
    case ReplanTrigger::kLanded:
      return "landed";
  }
  return "?";
}

std::optional<ReplanTrigger> replan_trigger(const TriggerInputs& in, const ReplanOptions& o) {
  if (in.finished && in.has_trajectory) return ReplanTrigger::kTrajectoryFinished;  // ii)
  if (in.finished && in.since_decision_s >= o.retry_interval_s) return ReplanTrigger::kInterval;
  if (in.diverged) return ReplanTrigger::kDiverged;
  if (in.switching) return std::nullopt;
  if (in.goal_covered_fraction > o.goal_covered_fraction &&
      in.since_decision_s >= o.goal_covered_min_s)
    return ReplanTrigger::kGoalCovered;                                      // i)
  if (in.since_decision_s >= o.interval_s) return ReplanTrigger::kInterval;  // iii)
  if (in.budget_check_due) return ReplanTrigger::kBudgetCheck;
  return std::nullopt;
}

Explorer::Explorer(const Eigen::AlignedBox3d& box, const vehicle::SensorModel& sensor,
                   const Eigen::Vector3d& home_floor, const vehicle::VehicleParams& vehicle,
                   const Budget& total, std::string_view planner, std::uint64_t seed,
                   const ExplorerOptions& options)
    : Explorer(box, sensor, home_floor, vehicle, total,
               configured_planner(planner, seed, options, vehicle, vehicle::sees_every_yaw(sensor)),
               planner_traits(planner), options) {}

Explorer::Explorer(const Eigen::AlignedBox3d& box, const vehicle::SensorModel& sensor,
                   const Eigen::Vector3d& home_floor, const vehicle::VehicleParams& vehicle,
                   const Budget& total, std::unique_ptr<Planner> planner, PlannerTraits traits,
                   const ExplorerOptions& options)
    : options_(options),
      vehicle_(vehicle),
      total_(total),
      home_floor_(home_floor),
      // Topo-graph nodes and viewpoints are sensor positions, so paths home end there.
      home_sensor_(home_floor + Eigen::Vector3d(0, 0, vehicle.sensor_height_ground_m)),
      // A 360 deg LiDAR sees the same at every yaw: no turns are planned or charged for it.
      yaw_free_(vehicle::sees_every_yaw(sensor)),
      traits_(traits),
      planner_(std::move(planner)) {
  options_.validate();
  vehicle_.validate();
  if (!planner_) throw std::invalid_argument("Explorer: no planner");
  stack_ = std::make_unique<ExplorationStack>(box, sensor, home_sensor_, options_.stack,
                                              options_.motion.edge_margin_m);
  MotionPlannerOptions motion = options_.motion;
  motion.modalities = traits.modalities;
  motion_ = std::make_unique<BimodalMotionPlanner>(stack_->map(), stack_->ground(), stack_->views(),
                                                   vehicle_, motion);
}

Explorer::~Explorer() = default;

ScanIntegration Explorer::assume_known_pad() {
  return stack_->assume_known_pad(home_floor_, options_.home_pad_radius_m,
                                  options_.home_pad_clearance_m);
}

ScanIntegration Explorer::observe(const vehicle::Scan& scan, Modality modality) {
  ScanIntegration integration = stack_->integrate(scan);
  stack_->record_pose(scan.sensor_pose.translation(), modality);
  return integration;
}

void Explorer::start(const RobotState& robot) { hold_at(robot); }

TrajectorySample Explorer::setpoint(double t) {
  if (!trajectory_) return hold_;
  const TrajectorySample sp = trajectory_->sample(t - trajectory_t0_);
  hold_ = hold_sample(sp.modality, sp.position, sp.yaw);
  return sp;
}

bool Explorer::tracking_diverged(const TrajectorySample& sp, const RobotState& robot) const {
  const ReplanOptions& o = options_.replan;
  if (sp.modality == robot.modality)
    return (sp.position - robot.body_position).norm() > o.divergence_m;
  // A landing under way, or one the plan expects done (sp on the wheels, the body in the air).
  if (!o.landing_divergence || sp.modality != Modality::kTerrestrial) return false;
  // Only the height: a landing lags its plan (the drive after it runs ahead in xy; the real
  // descent slows near the ground), but a body below the surface is under something. The
  // landing setpoint descends to the body's rest height over landing_time_s: the surface's
  // rest height is the lower of the setpoint now and one landing time later. The plan's
  // surface is a cell's face, up to one cell above the real one (a floor on a cell boundary
  // whose hits fill the cell above it: uav-only on office_partition scene seed 2 rested 0.1 m
  // below its planned landing at home, and a check without that cell held it hovering there
  // until it ran dry): below by more than the wheel radius and one cell.
  const double later = robot.t - trajectory_t0_ + vehicle_.landing_time_s;
  const double rest_z = std::min(sp.position.z(), trajectory_->sample(later).position.z());
  return robot.body_position.z() <
         rest_z - vehicle_.wheel_radius_m - stack_->map().resolution();
}

std::vector<DecisionRecord> Explorer::tick(const RobotState& robot) {
  std::vector<DecisionRecord> out;
  const double t = robot.t;
  // Finished: the trajectory's time is up and the vehicle is in its final modality (a landing
  // that outlasts the trajectory's landing hold is waited for, up to 3 s more).
  const bool finished =
      !trajectory_ || (t - trajectory_t0_ >= trajectory_->duration() &&
                       (trajectory_->sample(trajectory_->duration()).modality == robot.modality ||
                        t - trajectory_t0_ >= trajectory_->duration() + kLandingWaitS));
  const std::optional<TrajectorySample> sp =
      trajectory_ && !finished ? std::optional(trajectory_->sample(t - trajectory_t0_))
                               : std::nullopt;
  // Tracking diverged (a collision, a gust of the controller): replan from the real state.
  const bool diverged = sp && tracking_diverged(*sp, robot);
  if (diverged) ++divergences_;
  const double since = t - last_decision_t_;

  if (returning_) {
    // A vehicle that may only roll and found no group within reach while it hovered (a preset
    // flight leaves it over floor its camera has not seen, so no rolling path is known) decides
    // again once, when the return has brought it down: from the floor it sees where it can
    // roll. Every budget rule of the decision applies as before.
    if (options_.ret.redecide_on_landing && reason_ == DecisionReason::kNoValidNode &&
        return_began_airborne_ && traits_.modalities == ModalitySet::kTerrestrialOnly &&
        robot.modality == Modality::kTerrestrial) {
      returning_ = false;  // decide() sets return_began_airborne_ again if it returns
      decide(robot, ReplanTrigger::kLanded, out);
      return out;
    }
    // A viewpoint sought for a way home (ReturnPolicy::seek_way_home) and reached without one
    // opening is not sought again.
    if (finished && seek_goal_) {
      seek_reached_.push_back(seek_goal_->position);
      seek_goal_.reset();
      seek_arrived_ = options_.ret.replan_on_seek_arrival;
    }
    // Re-plan the way home when it ended short of home, or tracking diverged; while seeking
    // one, also at every replan interval (the map grows on the way); at a sought place reached,
    // soon (what it was sought for is seen on arrival).
    const double wait = trajectory_ && !seek_arrived_ ? options_.replan.interval_s
                                                      : options_.replan.retry_interval_s;
    const bool seek_due = seek_goal_ && since >= options_.replan.interval_s;
    if (((finished && since >= wait) || diverged || seek_due) &&
        home_attempts_ < options_.ret.max_home_attempts) {
      last_decision_t_ = t;
      seek_arrived_ = false;
      DecisionRecord r;
      r.t = t;
      r.robot_position = robot.sensor_position;
      r.trigger = diverged ? ReplanTrigger::kDiverged : ReplanTrigger::kInterval;
      r.decided_by = DecidedBy::kReturning;
      r.kind = r.planner_kind = DecisionKind::kReturnHome;
      r.reason = r.planner_reason = reason_;
      plan_home(robot, r, /*seeking_under_way=*/seek_due && !finished && !diverged);
      out.push_back(std::move(r));
    }
    return out;
  }

  TriggerInputs in;
  in.has_trajectory = trajectory_ != nullptr;
  in.finished = finished;
  in.diverged = diverged;
  // A take-off or landing under way (the vehicle is not yet in the modality commanded).
  in.switching = sp && sp->modality != robot.modality;
  in.goal_covered_fraction = goal_covered_fraction();
  in.since_decision_s = since;
  in.budget_check_due = t >= budget_check_t_;
  ReplanOptions rule = options_.replan;
  if (traits_.tour_follower) rule.goal_covered_min_s = rule.tour_goal_covered_min_s;
  if (auto trigger = replan_trigger(in, rule)) {
    if (last_decision_t_ < -1e8) trigger = ReplanTrigger::kStart;
    decide(robot, *trigger, out);
  }
  return out;
}

double Explorer::goal_covered_fraction() const {
  if (!goal_cluster_ || goal_cluster_->cells.empty()) return 0.0;
  return static_cast<double>(stack_->frontiers().covered_count(*goal_cluster_)) /
         goal_cluster_->cells.size();
}

MotionStart Explorer::motion_start(const RobotState& robot) const {
  return {robot.body_position, robot.body_velocity, robot.yaw, robot.modality};
}

void Explorer::follow(std::unique_ptr<BimodalTrajectory> trajectory, double t) {
  trajectory_ = std::move(trajectory);
  trajectory_t0_ = t;
}

void Explorer::hold_at(const RobotState& robot) {
  trajectory_.reset();
  hold_ = hold_sample(robot.modality, robot.body_position, robot.yaw);
}

void Explorer::decide(const RobotState& robot, ReplanTrigger trigger,
                      std::vector<DecisionRecord>& out) {
  last_decision_t_ = robot.t;
  const double p_air = vehicle_.power_aerial;
  // Eq. (3)-(4) price no take-off or landing: a robot that flies, or is about to, decides with
  // one of each held back. A robot on the ground that keeps rolling needs no such reserve (its
  // way home prices every flight on it with both), so the first try from the ground decides
  // with the whole budget and is repeated with the reserve only if it chose to fly.
  // A robot that can never take off (ugv-only) needs none.
  const bool can_fly = traits_.modalities != ModalitySet::kTerrestrialOnly;
  const double reserve_s = options_.ret.reserve_transitions && traits_.budget_aware && can_fly
                               ? vehicle_.takeoff_time_s + vehicle_.landing_time_s
                               : 0.0;
  const bool airborne = robot.modality == Modality::kAerial;
  // A goal reached (its trajectory finished within reached_goal_m of it) has been seen from;
  // if its cluster is still there, that viewpoint cannot see the rest (FUEL moves such
  // frontiers to its dormant list): choosing it again would hold the robot there, deciding
  // every 0.1 s (fuel on two_story_house hovered 130 s on one, 2026-12-16).
  if (options_.replan.drop_reached_goals && trigger == ReplanTrigger::kTrajectoryFinished &&
      current_goal_ &&
      (robot.sensor_position - current_goal_->viewpoint.position).norm() <=
          options_.replan.reached_goal_m)
    blacklist_.insert(current_goal_->key);
  auto reserved = [&](bool hold_back) {
    Budget b = robot.remaining;
    if (hold_back) {
      b.energy -= reserve_s * p_air;
      b.time_s -= reserve_s;
    }
    return b;
  };
  const bool keep_reserve = airborne || !options_.ret.reserve_only_to_fly;
  // The frontier the goal under way continues, and whether it is still there: a goto to another
  // leaves it unfinished (metrics.csv's goal_track_switch_rate).
  const int previous_track = current_goal_ && goal_cluster_ ? goal_cluster_->track : -1;
  const auto& clusters = stack_->frontiers().clusters();
  const bool previous_track_alive =
      previous_track >= 0 && std::any_of(clusters.begin(), clusters.end(), [&](const auto& c) {
        return c.track == previous_track;
      });
  // The map's unseen volume (PlannerCommonOptions::unexplored_rate_m3_per_m): the same for
  // every try, the map does not change between them.
  const OccupancyGrid& grid = stack_->map();
  const double res = grid.resolution();
  const double unknown_volume_m3 = double(grid.cell_count() - grid.known_count()) * res * res * res;
  // The viewpoints this decision may not choose: the blacklist, and the goals it has ruled
  // out on the way (a flight declined for the budget is out of reach for this decision only).
  std::set<ViewpointKey> excluded = blacklist_;
  for (int attempt = 0; attempt < options_.replan.max_motion_failures; ++attempt) {
    const auto groups = without_blacklisted(stack_->groups(), excluded);
    ExplorationState state;
    state.groups = groups;
    state.robot = {robot.sensor_position, robot.yaw};
    state.robot_modality = robot.modality;
    state.home = home_sensor_;
    state.paths = &stack_->paths();
    state.total = total_;
    state.unknown_volume_m3 = unknown_volume_m3;
    // A finished trajectory reached its goal: nothing is under way to be kept.
    if (trigger != ReplanTrigger::kTrajectoryFinished && current_goal_) {
      state.current_goal = current_goal_->viewpoint;
      state.current_goal_track = previous_track;
    }
    Budget budget = reserved(keep_reserve);
    const auto t0 = Clock::now();
    Decision d = planner_->decide(state, budget);
    if (!keep_reserve && reserve_s > 0.0 && d.is_goto() &&
        d.goal().travel_modality == Modality::kAerial) {
      budget = reserved(true);
      d = planner_->decide(state, budget);
    }
    // The real way home from here, planned at most once per try (it serves the retry below and
    // the return rule after it; the robot's state is the same for both).
    std::optional<std::optional<std::pair<double, double>>> planned;
    const auto planned_slack = [&]() -> const std::optional<std::pair<double, double>>& {
      if (!planned) planned = planned_home_slack(robot);
      return *planned;
    };
    // The conservative estimate says go home, because the robot's own way home no longer fits
    // it (budget_return) or every group's does (no_valid_node, eq. (9)); the real way home may
    // still leave time to explore (ReturnOptions::plan_before_return): decide again with it,
    // and, the exact rule below guarding it, the groups priced without the safety factor.
    if (options_.ret.plan_before_return && traits_.budget_aware &&
        d.kind == DecisionKind::kReturnHome &&
        (d.reason == DecisionReason::kBudgetReturn || d.reason == DecisionReason::kNoValidNode)) {
      if (const auto& exact = planned_slack(); exact && exact->first > 0.0 && exact->second > 0.0) {
        // As the planner compares it with `budget` (the reserve already held back), the way
        // home that leaves exactly the planned slack: it returns when the real way home with
        // its margins no longer fits, as the rule below does.
        state.home_planned = Cost{.time_s = budget.time_s - exact->first,
                                  .energy = budget.energy - exact->second};
        state.home_guarded = true;
        d = planner_->decide(state, budget);
      }
    }
    DecisionRecord r;
    r.plan_ms = ms_since(t0);
    r.t = robot.t;
    r.robot_position = robot.sensor_position;
    r.trigger = trigger;  // every try of one decision
    r.previous_track = previous_track;
    r.previous_track_alive = previous_track_alive;
    r.planner_kind = r.kind = d.kind;
    r.planner_reason = r.reason = d.reason;
    r.iterations = d.diagnostics.iterations;
    r.nodes = d.diagnostics.nodes;
    r.clusters = static_cast<int>(groups.size());
    r.reward_diff = d.diagnostics.aerial_minus_terrestrial_reward;
    r.expected_energy_remaining = d.diagnostics.expected_energy_remaining;
    r.expected_time_remaining = d.diagnostics.expected_time_remaining_s;

    // The return rule (Supp. 4 ii, made exact near the end): when no real way home fits what
    // is left, the robot returns whatever the planner chose.
    double slack_s = budget.time_s - d.home_cost.time_s;
    double slack_e = budget.energy - d.home_cost.energy;
    const auto t_home = Clock::now();
    const double window = options_.ret.exact_home_window_s;
    if (traits_.budget_aware && d.is_goto() && (slack_s < window || slack_e < window * p_air)) {
      const auto& exact = planned_slack();
      if (exact) {
        slack_s = std::min(slack_s, exact->first);
        slack_e = std::min(slack_e, exact->second);
      }
      // No way home the motion planner can find is known: the estimate's slack is what seeking
      // one may take (ReturnOptions::unplanned_way_home_returns).
      if (exact ? exact->first <= 0.0 || exact->second <= 0.0
                : options_.ret.unplanned_way_home_returns) {
        r.decided_by = DecidedBy::kReturnRule;
        r.kind = DecisionKind::kReturnHome;
        r.reason = DecisionReason::kBudgetReturn;
        r.expected_energy_remaining = r.expected_time_remaining = std::nan("");
      }
    }
    r.motion_ms = ms_since(t_home);
    // The slack between the budget left and the cost home shrinks by at most 2 s per second
    // (a second spent, and a second more to come back, flying or rolling away at full speed)
    // and 2 P_A energy per second: the return check must run again before it can be gone.
    budget_check_t_ = robot.t + std::max(options_.ret.min_budget_check_s,
                                         std::min(slack_s / 2.0, slack_e / (2.0 * p_air)));
    if (r.kind == DecisionKind::kReturnHome) {
      returning_ = true;
      reason_ = r.reason;
      return_began_airborne_ = robot.modality == Modality::kAerial;
      plan_home(robot, r);
      out.push_back(std::move(r));
      return;
    }
    const PlannedStep& goal = d.goal();
    r.goal = goal.viewpoint;
    r.cluster_id = goal.cluster_id;
    if (const auto* cluster = stack_->frontiers().find(goal.cluster_id))
      r.cluster_track = cluster->track;
    const auto t1 = Clock::now();
    // A 360 deg LiDAR sees the same at any heading: no turn to a viewpoint yaw at the end.
    MotionPlan plan =
        motion_->plan(motion_start(robot), {goal.viewpoint.position, goal.viewpoint.yaw_rad,
                                            goal.viewpoint.modality, /*any_yaw=*/yaw_free_});
    r.motion_ms += ms_since(t1);
    // The slack home is the real way home's where it was planned (near the end it always is:
    // the reserve is under exact_home_window_s), else the estimate's.
    const bool unforeseen = !keep_reserve && goal.travel_modality == Modality::kTerrestrial;
    const bool checked = unforeseen || options_.ret.check_foreseen_flight;
    const bool flight_unaffordable =
        options_.ret.reserve_unforeseen_flight && plan.ok() && reserve_s > 0.0 && checked &&
        flight_home_unaffordable(
            robot, *plan.trajectory, reserve_s,
            planned && *planned ? **planned : std::pair<double, double>{slack_s, slack_e});
    r.motion_status = flight_unaffordable ? "flight_unaffordable" : to_string(plan.status);
    out.push_back(std::move(r));
    if (plan.ok() && !flight_unaffordable) {
      follow(std::move(plan.trajectory), robot.t);
      current_goal_ = {goal.viewpoint,
                       viewpoint_key(goal.cluster_id, goal.strategy, goal.viewpoint)};
      const auto* cluster = stack_->frontiers().find(goal.cluster_id);
      goal_cluster_ = cluster ? std::optional(*cluster) : std::nullopt;
      return;
    }
    // Only the goal's own failures rule the goal out; a start the planner cannot leave (e.g.
    // still unmapped ground under the wheels) is retried after the interval.
    if (plan.status == MotionStatus::kStartBlocked) break;
    const ViewpointKey key = viewpoint_key(goal.cluster_id, goal.strategy, goal.viewpoint);
    excluded.insert(key);
    // A flight the decision chose whose way home does not fit now may fit from nearer by, and
    // is not the goal's failure: it is left out of this decision only (with the return rule
    // still to bring a budget-blind planner home). An unforeseen flight and the motion
    // planner's failures rule the goal out for good.
    if (!flight_unaffordable || unforeseen) blacklist_.insert(key);
  }
  hold_at(robot);  // every try failed: hold still and let the map grow
  current_goal_.reset();
}

}  // namespace tabv::algorithms
