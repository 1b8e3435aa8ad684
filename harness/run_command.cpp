#include "harness/run_command.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "algorithms/map/map_export.hpp"
#include "harness/atomic_file.hpp"
#include "harness/csv.hpp"
#include "harness/experiment_spec.hpp"
#include "harness/final_picture.hpp"
#include "harness/input_limits.hpp"

namespace tabv::harness {
namespace {

std::string trajectory_csv(const std::vector<TrajectoryRow>& rows) {
  std::string s = "t,x,y,z,yaw,mode,energy_remaining,time_remaining,coverage,clusters\n";
  for (const auto& r : rows)
    s += csv_line({csv_number(r.t), csv_number(r.x), csv_number(r.y), csv_number(r.z),
                   csv_number(r.yaw), vehicle::to_string(r.mode), csv_number(r.energy_remaining),
                   csv_number(r.time_remaining), csv_number(r.coverage),
                   std::to_string(r.clusters)}) +
         "\n";
  return s;
}

// kind and reason: what the robot does; decided_by says whether the planner or the explorer's
// return rule chose it, planner_kind and planner_reason keep the planner's own answer.
std::string decisions_csv(const std::vector<algorithms::DecisionRecord>& rows,
                          const std::string& planner) {
  std::string s =
      "t,planner,kind,reason,goal_x,goal_y,goal_z,goal_yaw,goal_modality,iterations,nodes,clusters,"
      "plan_ms,reward_diff,expected_energy_remaining,expected_time_remaining,motion_status,motion_"
      "ms,"
      "trigger,decided_by,planner_kind,planner_reason,goal_cluster,robot_x,robot_y,robot_z,goal_track\n";
  const double nan = std::nan("");
  for (const auto& r : rows) {
    const Eigen::Vector3d goal = r.goal ? r.goal->position : Eigen::Vector3d::Constant(nan);
    s += csv_line({csv_number(r.t),
                   csv_field(planner),
                   algorithms::to_string(r.kind),
                   algorithms::to_string(r.reason),
                   csv_number(goal.x()),
                   csv_number(goal.y()),
                   csv_number(goal.z()),
                   csv_number(r.goal ? r.goal->yaw_rad : nan),
                   r.goal ? vehicle::to_string(r.goal->modality) : "",
                   std::to_string(r.iterations),
                   std::to_string(r.nodes),
                   std::to_string(r.clusters),
                   csv_number(r.plan_ms),
                   csv_number(r.reward_diff),
                   csv_number(r.expected_energy_remaining),
                   csv_number(r.expected_time_remaining),
                   r.motion_status,
                   csv_number(r.motion_ms),
                   algorithms::to_string(r.trigger),
                   algorithms::to_string(r.decided_by),
                   algorithms::to_string(r.planner_kind),
                   algorithms::to_string(r.planner_reason),
                   std::to_string(r.cluster_id),
                   csv_number(r.robot_position.x()),
                   csv_number(r.robot_position.y()),
                   csv_number(r.robot_position.z()),
                   std::to_string(r.cluster_track)}) +
         "\n";
  }
  return s;
}

// metrics.csv: how the robot decided and moved (beyond CONTRACTS.md): the goal-abandon rate
// (a planner goto that leaves the previous goal while it is still > 1 m away, for one > 2 m
// away), the track-switch rate (a planner goto, not on arrival nor on the goal's cluster being
// covered, to a frontier other than the one under way while that one is still there:
// FrontierCluster::track), the median time between decisions, rolling speed (while moving; over drives of 3 m or
// more, from start to stop), turning in place (and the part of it at a terrestrial goal, facing
// the viewpoint), and the share of exploring time whose 2 s windows observed under 0.5 m^3 of
// new explorable space (EpisodeMotionMetrics), and, for a scene with elevated regions, the share
// of them observed (elevated_coverage).
std::string metrics_csv(const EpisodeResult& r) {
  int gotos = 0, changes = 0, abandoned = 0;  // changes: gotos after the first
  int track_switches = 0;  // gotos to another frontier while the one under way is still there
  const Eigen::Vector3d* previous_goal = nullptr;
  std::vector<double> intervals;
  double last_t = -1.0;
  for (const auto& d : r.decisions) {
    if (d.decided_by != algorithms::DecidedBy::kPlanner) continue;
    if (last_t >= 0.0 && d.t > last_t) intervals.push_back(d.t - last_t);
    last_t = d.t;
    if (!d.goal) continue;
    if (previous_goal && (*previous_goal - d.robot_position).norm() > 1.0 &&
        (d.goal->position - d.robot_position).norm() > 2.0 &&
        (d.goal->position - *previous_goal).norm() > 1e-3)
      ++abandoned;
    // Not on arrival or once the goal's cluster is covered (Supp. 4's triggers ii and i): there
    // the robot is done with that viewpoint, and a remnant of its frontier may stay behind.
    if (previous_goal && d.previous_track_alive && d.cluster_track != d.previous_track &&
        d.trigger != algorithms::ReplanTrigger::kGoalCovered &&
        d.trigger != algorithms::ReplanTrigger::kTrajectoryFinished)
      ++track_switches;
    ++gotos;
    if (previous_goal) ++changes;
    previous_goal = &d.goal->position;
  }
  std::sort(intervals.begin(), intervals.end());
  const auto& m = r.motion;
  const double ground = r.summary.ground_time;
  std::vector<std::pair<const char*, double>> rows = {
      {"goto_decisions", static_cast<double>(gotos)},
      {"goal_abandon_rate", changes ? static_cast<double>(abandoned) / changes : 0.0},
      {"goal_track_switch_rate", changes ? static_cast<double>(track_switches) / changes : 0.0},
      {"median_decision_interval_s", intervals.empty() ? 0.0 : intervals[intervals.size() / 2]},
      {"ground_distance_m", m.ground_distance_m},
      {"air_distance_m", m.air_distance_m},
      {"ground_drive_speed_mps",
       m.ground_drive_s > 0 ? m.ground_distance_m / m.ground_drive_s : 0.0},
      {"ground_long_drive_speed_mps", m.long_drive_speed_mps()},
      {"ground_turn_in_place_share", ground > 0 ? m.ground_turn_s / ground : 0.0},
      {"ground_turn_at_goal_share", ground > 0 ? m.ground_turn_at_goal_s / ground : 0.0},
      {"exploring_s", m.exploring_s},
      {"low_gain_share", m.exploring_s > 0 ? m.low_gain_s / m.exploring_s : 0.0}};
  // Supp. 8.3's "covers the elevated region": only for scenes that have one.
  if (r.elevated_coverage) rows.emplace_back("elevated_coverage", *r.elevated_coverage);
  std::string s = "metric,value\n";
  for (const auto& [name, v] : rows) s += csv_line({name, csv_number(v)}) + "\n";
  return s;
}

std::string stages_csv(const EpisodeStageTimes& t, double wall_s) {
  const std::vector<std::pair<const char*, double>> rows = {{"scene", t.scene_s},
                                                            {"sensing", t.sensing_s},
                                                            {"map", t.stack.map_s},
                                                            {"frontiers", t.stack.frontiers_s},
                                                            {"ground", t.stack.ground_s},
                                                            {"inflation", t.stack.inflation_s},
                                                            {"viewpoints", t.stack.viewpoints_s},
                                                            {"coverage", t.coverage_s},
                                                            {"planner", t.planner_s},
                                                            {"motion", t.motion_s},
                                                            {"physics", t.physics_s}};
  std::string s = "stage,wall_s,share\n";
  for (const auto& [name, v] : rows)
    s += csv_line({name, csv_number(v), csv_number(wall_s > 0 ? v / wall_s : 0.0)}) + "\n";
  return s;
}

}  // namespace

EpisodeOptions episode_options(const RunCommandOptions& o) {
  EpisodeOptions e;
  e.params = o.params;
  if (e.params.scene_path.empty()) e.params.scene_path = e.params.scene;
  OptionOverrides given;
  for (const auto& text : o.sets) given.push_back(parse_assignment(text));
  e.params.options = apply_options(e.options, given, "command line --set");
  return e;
}

void write_episode_files(const EpisodeResult& result, const std::filesystem::path& dir,
                         bool render) {
  auto t0 = std::chrono::steady_clock::now();
  auto lap = [&t0](const char* what) {
    const auto now = std::chrono::steady_clock::now();
    spdlog::debug("files: {} {:.1f} ms", what,
                  std::chrono::duration<double, std::milli>(now - t0).count());
    t0 = now;
  };
  std::filesystem::create_directories(dir);
  write_file_atomically(dir / "trajectory.csv", trajectory_csv(result.trajectory));
  write_file_atomically(dir / "decisions.csv",
                        decisions_csv(result.decisions, result.summary.planner));
  // Not in CONTRACTS.md's list: an extra file, the per-stage wall time of the README's breakdown.
  write_file_atomically(dir / "stages.csv", stages_csv(result.stages, result.summary.wall_s));
  write_file_atomically(dir / "options.json", options_json(result.options).dump(2) + "\n");
  write_file_atomically(dir / "metrics.csv", metrics_csv(result));
  lap("csv");
  write_file_atomically(dir / "map.bt", [&](std::ostream& out) {
    algorithms::write_octomap_bt(result.stack->map(), out);
  });
  lap("map.bt");
  if (render) write_final_picture(result, dir / "final.png");
  lap("final.png");
  // summary.csv last: its presence means the run's files are all there.
  write_file_atomically(dir / "summary.csv", summary_csv({result.summary}));
}

int run_run_command(const RunCommandOptions& options) {
  options.params.validate("command line", "--");
  require_output_folder(options.out, "--out");
  const auto t0 = std::chrono::steady_clock::now();
  const EpisodeOptions episode = episode_options(options);
  EpisodeResult result = run_episode(episode);
  result.summary.run_id = episode.params.run_id();
  result.summary.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_episode_files(result, options.out, options.render);
  const auto& s = result.summary;
  spdlog::info(
      "run {}: coverage {:.3f}, E used {:.1f}, T used {:.1f}, {} ({}), sim {:.1f} s in {:.2f} s "
      "wall",
      s.run_id, s.coverage, s.energy_used, s.time_used, s.exit_reason,
      s.returned_home ? "home" : "not home", s.sim_time, s.wall_s);
  if (s.status != "ok") {
    spdlog::error("run {} failed: {}", s.run_id, s.error);
    return 1;
  }
  return 0;
}

}  // namespace tabv::harness

namespace tabv::harness {

int print_options(bool as_json) {
  if (as_json) {
    std::printf("%s\n", options_json(RunOptions{}).dump(2).c_str());
    return 0;
  }
  std::printf(
      "# every option: key, type, default, source (set with run --set KEY=VALUE or a spec's "
      "[options])\n");
  for (const auto& o : list_options())
    std::printf("%s\t%s\t%s\t%s\n", o.key.c_str(), o.type.c_str(), o.value.c_str(),
                o.source.c_str());
  return 0;
}

}  // namespace tabv::harness
