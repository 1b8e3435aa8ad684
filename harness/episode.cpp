#include "harness/episode.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <optional>
#include <stdexcept>

#include "algorithms/planner/planner_registry.hpp"
#include "harness/coverage_meter.hpp"
#include "harness/preset_follower.hpp"
#include "harness/sensor_engines.hpp"
#include "scenarios/input_error.hpp"
#include "scenarios/scene_loader.hpp"
#include "scenarios/truth.hpp"
#include "scenarios/world.hpp"

namespace tabv::harness {
namespace {

using vehicle::Modality;
using Clock = std::chrono::steady_clock;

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

vehicle::Command command_of(const algorithms::TrajectorySample& sp) {
  vehicle::Command c;
  c.mode = sp.modality;
  c.position = sp.position;
  c.velocity = sp.velocity;
  c.acceleration = sp.acceleration;
  c.yaw = sp.yaw;
  c.yaw_rate = sp.yaw_rate;
  c.track_position = true;
  c.backward = sp.backward;
  return c;
}

}  // namespace

EpisodeResult run_episode(const EpisodeOptions& eo) {
  const RunParams& p = eo.params;
  const RunOptions& opt = eo.options;
  if (!(p.energy > 0)) throw scenarios::InputError("command line", "--energy", "must be positive");
  if (!(p.time > 0)) throw scenarios::InputError("command line", "--time", "must be positive");
  if (p.iterations < 0)
    throw scenarios::InputError("command line", "--iterations", "must be positive");
  try {
    (void)algorithms::planner_traits(p.planner);
  } catch (const std::invalid_argument& e) {
    throw scenarios::InputError("command line", "--planner", e.what());
  }

  EpisodeResult result;
  EpisodeStageTimes& stages = result.stages;
  auto stage_t0 = Clock::now();
  auto lap = [&stage_t0](double& total) {
    const auto now = Clock::now();
    total += std::chrono::duration<double>(now - stage_t0).count();
    stage_t0 = now;
  };
  result.scene = scenarios::load_scene(p.scene_path.empty() ? p.scene : p.scene_path,
                                       static_cast<std::uint64_t>(p.scene_seed));
  const scenarios::Scene& scene = result.scene;
  const std::string sensor_name = p.sensor.empty() ? scene.default_sensor : p.sensor;
  const double voxel_m = opt.explorer.stack.map.resolution_m;
  const SensorChoice sensor = choose_sensor(sensor_name, p.sensor_engine, voxel_m);

  const scenarios::GroundTruth truth =
      scenarios::compute_ground_truth(scene, {.resolution_m = voxel_m});
  scenarios::World world(scene.mesh);
  auto engine = make_sensor_engine(sensor, world, scene.mesh);
  vehicle::TabvOptions tabv_options;
  tabv_options.params = opt.vehicle;
  const vehicle::VehicleParams& params = tabv_options.params;
  vehicle::Tabv tabv(world, vehicle::Tabv::on_ground(scene.home, 0.0, params), tabv_options);

  result.options = opt;
  if (p.iterations > 0) result.options.explorer.bm_mcts.iterations = p.iterations;  // --iterations
  const algorithms::ExplorerOptions& explorer_options = result.options.explorer;
  algorithms::Explorer explorer(scene.bounds(), sensor.model, scene.home, params,
                                {p.energy, p.time}, p.planner, static_cast<std::uint64_t>(p.seed),
                                explorer_options);
  CoverageMeter coverage(truth, explorer.stack().map());
  coverage.add(explorer.assume_known_pad().map, explorer.stack().map());
  lap(stages.scene_s);

  const EpisodeSettings& es = opt.episode;
  const double sim_limit = p.sim_time_limit_s > 0 ? p.sim_time_limit_s : 2 * p.time + 300;
  const double dt = tabv.step_s();
  const long sense_every = std::max(1L, std::lround(1.0 / (es.sense_hz * dt)));
  const long traj_every = std::max(1L, std::lround(es.trajectory_interval_s / dt));

  // Budget accounting starts after the preset path (issue 5).
  std::optional<PresetFollower> preset;
  if (!scene.preset_path.empty())
    preset.emplace(scene.preset_path,
                   scene.preset_aerial ? Modality::kAerial : Modality::kTerrestrial,
                   0.8 * (scene.preset_aerial ? params.max_speed_aerial_mps
                                              : params.max_speed_terrestrial_mps));
  vehicle::MeterReading at_start = tabv.meter();
  double budget_t0 = 0;
  bool budget_running = !preset;

  auto remaining = [&]() -> algorithms::Budget {
    const auto& m = tabv.meter();
    return {p.energy - (m.energy_used - at_start.energy_used),
            p.time - (budget_running ? tabv.time_s() - budget_t0 : 0.0)};
  };
  auto robot = [&]() {
    const auto s = tabv.state();
    return algorithms::RobotState{tabv.time_s(),
                                  s.body.position,
                                  s.body.linear_velocity,
                                  yaw_of(s.body.pose()),
                                  tabv.sensor_pose().translation(),
                                  s.modality,
                                  remaining()};
  };
  auto at_home = [&]() {
    const auto s = tabv.state();
    const Eigen::Vector3d ground = s.body.position - Eigen::Vector3d(0, 0, params.rest_height_m());
    return (ground - scene.home).head<2>().norm() < es.home_tolerance_m &&
           std::abs(ground.z() - scene.home.z()) < 0.3 && s.modality == Modality::kTerrestrial &&
           s.body.linear_velocity.norm() < 0.1;
  };

  vehicle::SensorModel halved_model = vehicle::planning_fov(sensor.model, Modality::kTerrestrial);
  halved_model.v_center_deg =
      sensor.model.v_center_deg;  // the withdrawn reading: about the horizon
  Eigen::Isometry3d last_scan_pose = Eigen::Isometry3d::Identity();
  bool scanned = false;
  // A 360 deg LiDAR turned about its own vertical axis sees what it saw: only its tilt counts.
  const bool yaw_free = vehicle::sees_every_yaw(sensor.model);
  auto sense = [&]() {
    const Eigen::Isometry3d pose = tabv.sensor_pose();
    const double moved = (pose.translation() - last_scan_pose.translation()).norm();
    const double turned =
        yaw_free
            ? std::acos(std::clamp(last_scan_pose.rotation().col(2).dot(pose.rotation().col(2)),
                                   -1.0, 1.0))
            : Eigen::AngleAxisd(last_scan_pose.rotation().transpose() * pose.rotation()).angle();
    if (scanned && moved < es.min_scan_translation_m && turned < es.min_scan_rotation_rad) return;
    scanned = true;
    last_scan_pose = pose;
    stage_t0 = Clock::now();
    // The same sensor and FoV in both modalities (Supp. 10, ../shared/notes/paper-gaps.md):
    // rolling, its lower half sees the nearby floor (EpisodeSettings::halve_rolling_fov).
    const bool halved = es.halve_rolling_fov && tabv.modality() == Modality::kTerrestrial;
    const auto scan = engine->scan(pose, halved ? halved_model : sensor.model);
    lap(stages.sensing_s);
    const auto integration = explorer.observe(scan, tabv.modality());
    stage_t0 = Clock::now();
    coverage.add(integration.map, explorer.stack().map());
    lap(stages.coverage_s);
    result.path.push_back(tabv.state().body.position);
    result.path_modes.push_back(tabv.modality());
  };

  if (budget_running) explorer.start(robot());
  // The current window of EpisodeMotionMetrics' gain measure (t0 < 0: none open yet).
  double gain_window_t0 = -1.0;
  std::int64_t gain_window_voxels = 0;
  const double voxel_m3 = truth.resolution_m * truth.resolution_m * truth.resolution_m;
  long step = 0;
  bool returned_home = false;
  std::string end_reason, error;  // set when the world ends the episode
  while (true) {
    const double t = tabv.time_s();
    if (step % sense_every == 0) sense();

    vehicle::Command command;
    if (preset && !budget_running) {
      // The preset path: sensing on, explorer off; the budgets start when it ends.
      if (preset->done(t)) {
        budget_running = true;
        budget_t0 = t;
        at_start = tabv.meter();
        explorer.start(robot());
      }
    } else if (step % sense_every == 0) {
      if (explorer.returning() && at_home()) {
        returned_home = true;
        break;
      }
      for (auto& d : explorer.tick(robot())) result.decisions.push_back(std::move(d));
    }
    command = preset && !budget_running ? preset->command(t) : command_of(explorer.setpoint(t));
    stage_t0 = Clock::now();
    const auto status = tabv.step(command);
    lap(stages.physics_s);
    ++step;
    if (budget_running) result.motion.add(tabv.state(), dt, explorer.goal_under_way());
    if (status != vehicle::VehicleStatus::kOk) {
      error = tabv.meter().status_message;
      end_reason = "error";
      break;
    }
    const auto rem = remaining();
    if (step % traj_every == 0) {
      const auto s = tabv.state();
      if (budget_running && !explorer.returning()) {
        const double now = tabv.time_s();
        if (gain_window_t0 < 0.0) {
          gain_window_t0 = now;
          gain_window_voxels = coverage.observed_voxels();
        } else if (now - gain_window_t0 >= EpisodeMotionMetrics::kGainWindowS - 1e-9) {
          const double gained_m3 =
              static_cast<double>(coverage.observed_voxels() - gain_window_voxels) * voxel_m3;
          result.motion.exploring_s += now - gain_window_t0;
          if (gained_m3 < EpisodeMotionMetrics::kLowGainM3)
            result.motion.low_gain_s += now - gain_window_t0;
          gain_window_t0 = now;
          gain_window_voxels = coverage.observed_voxels();
        }
      }
      result.trajectory.push_back(
          {tabv.time_s(), s.body.position.x(), s.body.position.y(), s.body.position.z(),
           yaw_of(s.body.pose()), s.modality, rem.energy, rem.time_s, coverage.coverage(),
           static_cast<int>(explorer.stack().frontiers().clusters().size())});
    }
    if (budget_running && rem.energy <= 0) {
      end_reason = "budget_exhausted";  // energy is hard: it stops where it is (paper-gaps)
      break;
    }
    if (budget_running && !explorer.budget_aware() && rem.time_s <= 0) {
      end_reason =
          "budget_exhausted";  // FUEL explores until a resource is used up (Table 1's 100*)
      break;
    }
    if (tabv.time_s() >= sim_limit) {
      end_reason = "sim_time_limit";
      break;
    }
  }

  if (explorer.divergences() > 0)
    spdlog::debug("episode: {} replans after tracking diverged", explorer.divergences());
  stages.stack = explorer.stack().stage_times();
  std::vector<double> plan_ms;  // the planner's decisions (not the re-plans of the way home)
  for (const auto& d : result.decisions) {
    stages.planner_s += d.plan_ms / 1000.0;
    stages.motion_s += d.motion_ms / 1000.0;
    if (d.decided_by != algorithms::DecidedBy::kReturning) plan_ms.push_back(d.plan_ms);
  }
  const auto& m = tabv.meter();
  SummaryRow& r = result.summary;
  r.scene = scene.name;
  r.scene_seed = p.scene_seed;
  r.planner = p.planner;
  r.seed = p.seed;
  r.sensor = sensor.model.name;
  r.iterations = p.iterations;
  r.energy_budget = p.energy;
  r.time_budget = p.time;
  r.coverage = coverage.coverage();
  result.elevated_coverage =
      region_coverage(truth, explorer.stack().map(), scene.elevated_regions);
  r.energy_used = m.energy_used - at_start.energy_used;
  r.ground_time = m.ground_time_s - at_start.ground_time_s;
  r.air_time = m.air_time_s - at_start.air_time_s;
  r.time_used = r.ground_time + r.air_time;
  r.energy_remaining = p.energy - r.energy_used;
  r.time_remaining = p.time - r.time_used;
  if (r.air_time > 0) r.modality_ratio = r.ground_time / r.air_time;
  r.mode_switches = m.mode_switches() - at_start.mode_switches();
  r.returned_home = returned_home;
  r.exit_reason = end_reason.empty() ? explorer.exit_reason() : end_reason;
  r.collisions = m.collisions - at_start.collisions;
  r.plan_calls = static_cast<int>(plan_ms.size());
  double sum = 0;
  for (double v : plan_ms) sum += v;
  r.plan_ms_mean = plan_ms.empty() ? 0 : sum / plan_ms.size();
  r.plan_ms_p95 = percentile(plan_ms, 0.95);
  r.sim_time = tabv.time_s();
  r.status = error.empty() ? "ok" : "failed";
  r.error = error;
  result.stack = explorer.release_stack();
  return result;
}

}  // namespace tabv::harness
