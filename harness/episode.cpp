#include "harness/episode.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <optional>
#include <set>
#include <stdexcept>
#include <tuple>

#include "algorithms/motion/motion_planner.hpp"
#include "algorithms/planner/planner_registry.hpp"
#include "harness/coverage_meter.hpp"
#include "harness/sensor_engines.hpp"
#include "scenarios/input_error.hpp"
#include "scenarios/scene_loader.hpp"
#include "scenarios/truth.hpp"
#include "scenarios/world.hpp"

namespace tabv::harness {
namespace {

using algorithms::Decision;
using vehicle::Modality;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double yaw_of(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d x = pose.rotation().col(0);
  return std::atan2(x.y(), x.x());
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const auto lo = static_cast<std::size_t>(pos);
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - lo) * (v[hi] - v[lo]);
}

// A viewpoint the motion planner could not reach: left out of later decisions (until its
// cluster is regrown under a new id, when it is a new viewpoint anyway).
using ViewpointKey = std::tuple<int, int, int>;  // cluster id, strategy, index

std::vector<algorithms::ViewpointGroup> without_blacklisted(
    const std::vector<algorithms::ViewpointGroup>& groups, const std::set<ViewpointKey>& blacklist) {
  std::vector<algorithms::ViewpointGroup> out;
  out.reserve(groups.size());
  for (const auto& g : groups) {
    if (g.empty()) continue;
    algorithms::ViewpointGroup f = g;
    auto filter = [&](std::vector<algorithms::Viewpoint>& set, algorithms::Strategy s) {
      std::vector<algorithms::Viewpoint> kept;
      for (std::size_t i = 0; i < set.size(); ++i)
        if (!blacklist.count({g.cluster_id, static_cast<int>(s), static_cast<int>(i)}))
          kept.push_back(set[i]);
      set = std::move(kept);
    };
    filter(f.as, algorithms::Strategy::kAerial);
    filter(f.hs, algorithms::Strategy::kHybrid);
    if (f.empty()) continue;
    algorithms::update_means(f);
    out.push_back(std::move(f));
  }
  return out;
}

// Follows the scene's preset path (Fig. 8(c), Supp. 8.3) at a constant speed: a carrot moving
// along the polyline; the planner is off meanwhile.
class PresetFollower {
 public:
  PresetFollower(std::vector<Eigen::Vector3d> points, Modality mode, double speed)
      : points_(std::move(points)), mode_(mode), speed_(speed) {
    for (std::size_t i = 1; i < points_.size(); ++i) length_ += (points_[i] - points_[i - 1]).norm();
  }
  [[nodiscard]] bool done(double t) const { return t * speed_ >= length_ + 1.0; }
  [[nodiscard]] vehicle::Command command(double t) const {
    double s = std::min(t * speed_, length_);
    for (std::size_t i = 1; i < points_.size(); ++i) {
      const Eigen::Vector3d d = points_[i] - points_[i - 1];
      const double len = d.norm();
      if (s <= len || i + 1 == points_.size()) {
        vehicle::Command c;
        c.mode = mode_;
        c.position = points_[i - 1] + d * (len > 0 ? std::min(1.0, s / len) : 0.0);
        c.velocity = (t * speed_ < length_ && len > 0) ? Eigen::Vector3d(d / len * speed_) : Eigen::Vector3d::Zero();
        c.yaw = std::atan2(d.y(), d.x());
        return c;
      }
      s -= len;
    }
    return vehicle::Command::hold(mode_, points_.back(), 0.0);
  }

 private:
  std::vector<Eigen::Vector3d> points_;
  Modality mode_;
  double speed_;
  double length_ = 0;
};

}  // namespace

EpisodeResult run_episode(const EpisodeOptions& o) {
  if (!(o.energy_budget > 0)) throw scenarios::InputError("command line", "--energy", "must be positive");
  if (!(o.time_budget > 0)) throw scenarios::InputError("command line", "--time", "must be positive");
  if (o.iterations < 0) throw scenarios::InputError("command line", "--iterations", "must be positive");

  EpisodeResult result;
  EpisodeStageTimes& stages = result.stages;
  auto stage_t0 = Clock::now();
  auto lap = [&stage_t0](double& total) {
    const auto now = Clock::now();
    total += std::chrono::duration<double>(now - stage_t0).count();
    stage_t0 = now;
  };
  result.scene = scenarios::load_scene(o.scene, o.scene_seed);
  const scenarios::Scene& scene = result.scene;
  const std::string sensor_name = o.sensor.empty() ? scene.default_sensor : o.sensor;
  const SensorChoice sensor = choose_sensor(sensor_name, o.sensor_engine, o.stack.map.resolution_m);

  algorithms::PlannerOptions planner_options;
  planner_options.seed = o.seed;
  planner_options.common.return_safety = o.return_safety;
  // A 360 deg LiDAR sees the same at every yaw: no turns are planned or charged for it.
  const bool yaw_free = sensor.model.h_fov_deg >= 360.0;
  planner_options.common.yaw_free = yaw_free;
  planner_options.common.switch_time_s = o.switch_time_s;
  if (o.iterations > 0) planner_options.bm_mcts.iterations = o.iterations;
  std::unique_ptr<algorithms::Planner> planner;
  try {
    planner = algorithms::make_planner(o.planner, planner_options);
  } catch (const std::invalid_argument& e) {
    throw scenarios::InputError("command line", "--planner", e.what());
  }

  const scenarios::GroundTruth truth = scenarios::compute_ground_truth(scene, {.resolution_m = o.stack.map.resolution_m});
  scenarios::World world(scene.mesh);
  auto engine = make_sensor_engine(sensor, world, scene.mesh);
  vehicle::Tabv tabv(world, vehicle::Tabv::on_ground(scene.home, 0.0, o.vehicle.params), o.vehicle);
  const auto& params = o.vehicle.params;

  Eigen::AlignedBox3d box = scene.bounds();
  // The algorithms' p_H is where the sensor is when the vehicle rests at home: topo-graph nodes
  // and viewpoints are sensor positions, so paths home end there.
  const Eigen::Vector3d home_sensor = scene.home + Eigen::Vector3d(0, 0, params.sensor_height_ground_m);
  result.stack = std::make_unique<algorithms::ExplorationStack>(box, sensor.model, home_sensor, o.stack);
  algorithms::ExplorationStack& stack = *result.stack;
  CoverageMeter coverage(truth, stack.map());
  coverage.add(stack.assume_known_pad(scene.home, o.home_pad_radius_m, o.home_pad_clearance_m).map, stack.map());
  // `ugv-only` is the vehicle that never flies (Supp. 8.2): its motion never takes off either.
  algorithms::MotionPlannerOptions motion_options;
  motion_options.terrestrial_only = o.planner == "ugv-only";
  algorithms::BimodalMotionPlanner motion(stack.map(), stack.ground(), stack.views(), params, motion_options);
  lap(stages.scene_s);

  const double sim_limit = o.sim_time_limit_s > 0 ? o.sim_time_limit_s : 2 * o.time_budget + 300;
  const double dt = tabv.step_s();
  const long sense_every = std::max(1L, std::lround(1.0 / (o.sense_hz * dt)));
  const long traj_every = std::max(1L, std::lround(o.trajectory_interval_s / dt));

  // Budget accounting starts after the preset path (issue 5).
  std::optional<PresetFollower> preset;
  if (!scene.preset_path.empty())
    preset.emplace(scene.preset_path, scene.preset_aerial ? Modality::kAerial : Modality::kTerrestrial,
                   0.8 * (scene.preset_aerial ? params.max_speed_aerial_mps : params.max_speed_terrestrial_mps));
  vehicle::MeterReading at_start = tabv.meter();
  double budget_t0 = 0;
  bool budget_running = !preset;

  std::unique_ptr<algorithms::BimodalTrajectory> trajectory;
  double trajectory_t0 = 0;
  vehicle::Command hold = vehicle::Command::hold(Modality::kTerrestrial, tabv.state().body.position, 0.0);
  bool returning = false, returned_home = false;
  std::string exit_reason;
  double last_decision_t = -1e9;
  // When the next decision must come at the latest so that Supp. 4 ii's return check is not
  // missed between decisions (see decide()).
  double budget_check_t = 1e18;
  std::vector<std::int32_t> goal_cells;  // the goal cluster's cells (the > 50% trigger)
  std::set<ViewpointKey> blacklist;
  std::vector<double> plan_ms;
  Eigen::Isometry3d last_scan_pose = Eigen::Isometry3d::Identity();
  bool scanned = false;
  int home_attempts = 0;
  int divergences = 0;

  auto remaining = [&]() -> algorithms::Budget {
    const auto& m = tabv.meter();
    return {o.energy_budget - (m.energy_used - at_start.energy_used),
            o.time_budget - (budget_running ? tabv.time_s() - budget_t0 : 0.0)};
  };

  auto motion_start = [&]() {
    const auto s = tabv.state();
    return algorithms::MotionStart{s.body.position, s.body.linear_velocity, yaw_of(s.body.pose()), s.modality};
  };

  auto sense = [&]() {
    const Eigen::Isometry3d pose = tabv.sensor_pose();
    const double moved = (pose.translation() - last_scan_pose.translation()).norm();
    // A 360 deg LiDAR turned about its own vertical axis sees what it saw: only its tilt counts.
    const double turned =
        yaw_free ? std::acos(std::clamp(last_scan_pose.rotation().col(2).dot(pose.rotation().col(2)), -1.0, 1.0))
                 : Eigen::AngleAxisd(last_scan_pose.rotation().transpose() * pose.rotation()).angle();
    if (scanned && moved < o.min_scan_translation_m && turned < o.min_scan_rotation_rad) return;
    scanned = true;
    last_scan_pose = pose;
    stage_t0 = Clock::now();
    const auto scan = engine->scan(pose, vehicle::for_modality(sensor.model, tabv.modality()));
    lap(stages.sensing_s);
    const auto integration = stack.integrate(scan);
    stage_t0 = Clock::now();
    coverage.add(integration.map, stack.map());
    lap(stages.coverage_s);
    stack.record_pose(pose.translation(), tabv.modality());
    result.path.push_back(tabv.state().body.position);
    result.path_modes.push_back(tabv.modality());
  };

  auto goal_covered_fraction = [&]() {
    if (goal_cells.empty()) return 0.0;
    std::size_t gone = 0;
    for (auto c : goal_cells) gone += !stack.frontiers().is_frontier(c);
    return static_cast<double>(gone) / goal_cells.size();
  };

  const algorithms::MotionGoal home_goal{home_sensor, 0.0, Modality::kTerrestrial, /*any_yaw=*/true};
  // A way home from here, planned by `objective`, with the time and energy following it takes.
  struct WayHome {
    algorithms::MotionPlan plan;
    double time_s = 0.0, energy = 0.0;
  };
  auto way_home = [&](algorithms::MotionObjective objective) {
    WayHome way{motion.plan(motion_start(), home_goal, objective)};
    if (way.plan.ok()) {
      way.time_s = way.plan.trajectory->duration();
      way.energy = algorithms::trajectory_energy(*way.plan.trajectory, params, tabv.modality());
    }
    return way;
  };
  const algorithms::MotionObjective least_energy = motion.options().objective;  // Supp. 2's

  auto plan_home = [&](DecisionRow& row) {
    const auto t0 = Clock::now();
    WayHome way = way_home(least_energy);
    row.motion_status = algorithms::to_string(way.plan.status);
    // Supp. 4 ii brings the vehicle home within both budgets, but the motion planner's cost
    // is energy (Supp. 2): it rolls wherever it can, at half the aerial speed. When rolling
    // home would outlast the time left, the fastest way is planned too and taken if it is
    // faster and its energy fits: the estimate that triggered the return follows the
    // modalities of the way out (ReturnLegs), flights included. (Without it large_two_story
    // at E = 800, T = 100 rolled home for 105 s from 38 s left, 2026-12-12.)
    const algorithms::Budget left = remaining();
    if (!motion.options().terrestrial_only && !(way.plan.ok() && way.time_s <= left.time_s)) {
      WayHome fastest = way_home(algorithms::MotionObjective::kTime);
      if (fastest.plan.ok() && (!way.plan.ok() || fastest.time_s < way.time_s) && fastest.energy <= left.energy) {
        way = std::move(fastest);
        row.motion_status = "ok_fastest";
      }
    }
    row.motion_ms += ms_since(t0);
    if (way.plan.ok()) {
      trajectory = std::move(way.plan.trajectory);
      trajectory_t0 = tabv.time_s();
    } else {
      // No way home from here yet: stop (not carry on towards the last goal) and retry soon.
      trajectory.reset();
      hold = vehicle::Command::hold(tabv.modality(), tabv.state().body.position, yaw_of(tabv.state().body.pose()));
    }
    ++home_attempts;
  };

  // Near the end of a budget the planner's estimate home is made exact: the (time, energy)
  // slack of the best real way home from here (the motion planner's least-energy one, else its
  // fastest) with a margin for tracking, or nullopt when there is no way home yet. Supp. 4 ii's
  // check on what the vehicle will actually fly.
  auto planned_home_slack = [&]() -> std::optional<std::pair<double, double>> {
    const algorithms::Budget left = remaining();
    const double p_air = planner_options.common.vehicle.power_aerial;
    const auto& margin = o.home_plan_margin;
    std::optional<std::pair<double, double>> best;
    for (const auto objective : {least_energy, algorithms::MotionObjective::kTime}) {
      const WayHome way = way_home(objective);
      if (!way.plan.ok()) continue;
      const double ws = left.time_s - (margin.factor * way.time_s + margin.seconds);
      const double we = left.energy - (margin.factor * way.energy + margin.seconds * p_air);
      if (!best || std::min(ws, we / p_air) > std::min(best->first, best->second / p_air)) best = {ws, we};
      if (ws > 0.0 && we > 0.0) break;  // the least-energy way fits: no need for the fastest
    }
    return best;
  };

  auto decide = [&]() {
    last_decision_t = tabv.time_s();
    for (int attempt = 0; attempt < o.max_motion_failures_per_decision; ++attempt) {
      const auto groups = without_blacklisted(stack.groups(), blacklist);
      const auto s = tabv.state();
      algorithms::ExplorationState state;
      state.groups = groups;
      state.robot = {tabv.sensor_pose().translation(), yaw_of(s.body.pose())};
      state.robot_modality = s.modality;
      state.home = home_sensor;
      state.paths = &stack.paths();
      state.total = {o.energy_budget, o.time_budget};
      const auto t0 = Clock::now();
      algorithms::Budget budget = remaining();
      budget.energy -= o.transition_reserve_s * planner_options.common.vehicle.power_aerial;
      budget.time_s -= o.transition_reserve_s;
      Decision d = planner->decide(state, budget);
      const double decide_ms = ms_since(t0);
      double slack_s = budget.time_s - d.home_cost.time_s;
      double slack_e = budget.energy - d.home_cost.energy;
      const double p_air = planner_options.common.vehicle.power_aerial;
      const auto t_home = Clock::now();
      if (d.is_goto() && (slack_s < o.exact_home_window_s || slack_e < o.exact_home_window_s * p_air)) {
        if (const auto exact = planned_home_slack()) {
          slack_s = std::min(slack_s, exact->first);
          slack_e = std::min(slack_e, exact->second);
          if (exact->first <= 0.0 || exact->second <= 0.0) {  // no way home fits any more
            d.kind = algorithms::DecisionKind::kReturnHome;
            d.reason = algorithms::DecisionReason::kBudgetReturn;
            d.branch.clear();
            d.diagnostics.expected_energy_remaining = d.diagnostics.expected_time_remaining_s = std::nan("");
          }
        }
      }
      const double home_check_ms = ms_since(t_home);
      // The slack between the budget left and the cost home shrinks by at most 2 s per second
      // (a second spent, and a second more to come back, flying or rolling away at full speed)
      // and 2 P_A energy per second: the return check must run again before it can be gone.
      budget_check_t = tabv.time_s() + std::max(o.min_budget_check_s, std::min(slack_s / 2.0, slack_e / (2.0 * p_air)));
      DecisionRow row;
      row.plan_ms = decide_ms;
      row.motion_ms = home_check_ms;
      plan_ms.push_back(row.plan_ms);
      row.t = tabv.time_s();
      row.kind = algorithms::to_string(d.kind);
      row.reason = algorithms::to_string(d.reason);
      row.iterations = d.diagnostics.iterations;
      row.nodes = d.diagnostics.nodes;
      row.clusters = static_cast<int>(groups.size());
      row.reward_diff = d.diagnostics.aerial_minus_terrestrial_reward;
      row.expected_energy_remaining = d.diagnostics.expected_energy_remaining;
      row.expected_time_remaining = d.diagnostics.expected_time_remaining_s;
      if (!d.is_goto()) {
        returning = true;
        exit_reason = algorithms::to_string(d.reason);
        plan_home(row);
        result.decisions.push_back(row);
        return;
      }
      const auto& goal = d.goal();
      row.goal = goal.viewpoint.position;
      row.goal_yaw = goal.viewpoint.yaw_rad;
      row.goal_modality = vehicle::to_string(goal.viewpoint.modality);
      const auto t1 = Clock::now();
      // A 360 deg LiDAR sees the same at any heading: no turn to a viewpoint yaw at the end.
      auto plan = motion.plan(motion_start(), {goal.viewpoint.position, goal.viewpoint.yaw_rad,
                                               goal.viewpoint.modality, /*any_yaw=*/yaw_free});
      row.motion_ms += ms_since(t1);
      row.motion_status = algorithms::to_string(plan.status);
      result.decisions.push_back(row);
      if (plan.ok()) {
        trajectory = std::move(plan.trajectory);
        trajectory_t0 = tabv.time_s();
        const auto* cluster = stack.frontiers().find(goal.cluster_id);
        goal_cells = cluster ? cluster->cells : std::vector<std::int32_t>{};
        return;
      }
      // Only the goal's own failures rule the goal out; a start the planner cannot leave
      // (e.g. still unmapped ground under the wheels) is retried after the interval.
      if (plan.status == algorithms::MotionStatus::kStartBlocked) break;
      blacklist.insert({goal.cluster_id, static_cast<int>(goal.strategy), goal.viewpoint_index});
    }
    // Every try failed: hold still and let the map grow until the next interval.
    trajectory.reset();
    hold = vehicle::Command::hold(tabv.modality(), tabv.state().body.position, yaw_of(tabv.state().body.pose()));
  };

  long step = 0;
  std::string error;
  while (true) {
    const double t = tabv.time_s();
    if (step % sense_every == 0) sense();

    // The preset path: sensing on, planner off; the budgets start when it ends.
    if (preset && !budget_running) {
      if (preset->done(t)) {
        budget_running = true;
        budget_t0 = t;
        at_start = tabv.meter();
        hold = vehicle::Command::hold(tabv.modality(), tabv.state().body.position, yaw_of(tabv.state().body.pose()));
      }
    } else if (step % sense_every == 0) {
      // Finished: the trajectory's time is up and the vehicle is in its final modality (a
      // landing that outlasts the trajectory's landing hold is waited for, up to 3 s more).
      const bool finished =
          !trajectory || (t - trajectory_t0 >= trajectory->duration() &&
                          (trajectory->sample(trajectory->duration()).modality == tabv.modality() ||
                           t - trajectory_t0 >= trajectory->duration() + 3.0));
      // The setpoint now, read by the divergence and take-off/landing checks below.
      const std::optional<algorithms::TrajectorySample> setpoint =
          trajectory && !finished ? std::optional(trajectory->sample(t - trajectory_t0)) : std::nullopt;
      // Tracking diverged (a collision, a gust of the controller): replan from the real state.
      const bool diverged = setpoint && setpoint->modality == tabv.modality() &&
                            (setpoint->position - tabv.state().body.position).norm() > o.divergence_m;
      if (diverged) ++divergences;
      if (returning) {
        const auto s = tabv.state();
        const Eigen::Vector3d ground = s.body.position - Eigen::Vector3d(0, 0, params.rest_height_m());
        if ((ground - scene.home).head<2>().norm() < o.home_tolerance_m &&
            std::abs(ground.z() - scene.home.z()) < 0.3 && s.modality == Modality::kTerrestrial &&
            s.body.linear_velocity.norm() < 0.1) {
          returned_home = true;
          break;
        }
        if (((finished && t - last_decision_t >= (trajectory ? o.replan_interval_s : o.retry_interval_s)) ||
             diverged) &&
            home_attempts < 20) {
          last_decision_t = t;
          DecisionRow row{.t = t, .kind = "return_home", .reason = exit_reason};
          plan_home(row);
          result.decisions.push_back(row);
        }
      } else {
        // A take-off or landing under way (the vehicle is not yet in the modality the
        // trajectory commands) is not interrupted by triggers i) and iii): a new plan from
        // mid-landing would climb back to the take-off height and land again, forever.
        const bool switching = setpoint && setpoint->modality != tabv.modality();
        if ((finished && (trajectory || t - last_decision_t >= o.retry_interval_s)) || diverged ||
            (!switching && (goal_covered_fraction() > 0.5 || t - last_decision_t >= o.replan_interval_s ||
                            t >= budget_check_t))) {
          // Supp. 4: trajectory finished, goal cluster > 50% covered, or the interval elapsed;
          // and issue 5: tracking diverged.
          decide();
        }
      }
    }

    vehicle::Command command = hold;
    if (preset && !budget_running) {
      command = preset->command(t);
    } else if (trajectory) {
      const auto sp = trajectory->sample(t - trajectory_t0);
      command.mode = sp.modality;
      command.position = sp.position;
      command.velocity = sp.velocity;
      command.acceleration = sp.acceleration;
      command.yaw = sp.yaw;
      command.yaw_rate = sp.yaw_rate;
      command.track_position = true;
      hold = vehicle::Command::hold(sp.modality, sp.position, sp.yaw);
    }
    stage_t0 = Clock::now();
    const auto status = tabv.step(command);
    lap(stages.physics_s);
    ++step;
    if (status != vehicle::VehicleStatus::kOk) {
      error = tabv.meter().status_message;
      exit_reason = "error";
      break;
    }
    const auto rem = remaining();
    if (step % traj_every == 0) {
      const auto s = tabv.state();
      result.trajectory.push_back({tabv.time_s(), s.body.position.x(), s.body.position.y(), s.body.position.z(),
                                   yaw_of(s.body.pose()), s.modality, rem.energy, rem.time_s,
                                   coverage.coverage(), static_cast<int>(stack.frontiers().clusters().size())});
    }
    if (budget_running && rem.energy <= 0) {
      exit_reason = "budget_exhausted";  // energy is hard: it stops where it is (paper-gaps)
      break;
    }
    if (tabv.time_s() >= sim_limit) {
      exit_reason = "sim_time_limit";
      break;
    }
  }

  if (divergences > 0) spdlog::debug("episode: {} replans after tracking diverged", divergences);
  stages.stack = stack.stage_times();
  for (const auto& d : result.decisions) {
    stages.planner_s += d.plan_ms / 1000.0;
    stages.motion_s += d.motion_ms / 1000.0;
  }
  const auto& m = tabv.meter();
  SummaryRow& r = result.summary;
  r.scene = scene.name;
  r.scene_seed = static_cast<long long>(o.scene_seed);
  r.planner = o.planner;
  r.seed = static_cast<long long>(o.seed);
  r.sensor = sensor.model.name;
  r.iterations = o.iterations;
  r.energy_budget = o.energy_budget;
  r.time_budget = o.time_budget;
  r.coverage = coverage.coverage();
  r.energy_used = m.energy_used - at_start.energy_used;
  r.ground_time = m.ground_time_s - at_start.ground_time_s;
  r.air_time = m.air_time_s - at_start.air_time_s;
  r.time_used = r.ground_time + r.air_time;
  r.energy_remaining = o.energy_budget - r.energy_used;
  r.time_remaining = o.time_budget - r.time_used;
  if (r.air_time > 0) r.modality_ratio = r.ground_time / r.air_time;
  r.mode_switches = m.mode_switches() - at_start.mode_switches();
  r.returned_home = returned_home;
  r.exit_reason = exit_reason;
  r.collisions = m.collisions - at_start.collisions;
  r.plan_calls = static_cast<int>(plan_ms.size());
  double sum = 0;
  for (double v : plan_ms) sum += v;
  r.plan_ms_mean = plan_ms.empty() ? 0 : sum / plan_ms.size();
  r.plan_ms_p95 = percentile(plan_ms, 0.95);
  r.sim_time = tabv.time_s();
  r.status = error.empty() ? "ok" : "failed";
  r.error = error;
  return result;
}

}  // namespace tabv::harness
