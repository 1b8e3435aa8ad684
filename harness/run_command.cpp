#include "harness/run_command.hpp"

#include <spdlog/spdlog.h>

#include <chrono>

#include "algorithms/map/map_export.hpp"
#include "harness/atomic_file.hpp"
#include "harness/csv.hpp"
#include "harness/experiment_spec.hpp"
#include "harness/final_picture.hpp"

namespace tabv::harness {
namespace {

std::string trajectory_csv(const std::vector<TrajectoryRow>& rows) {
  std::string s = "t,x,y,z,yaw,mode,energy_remaining,time_remaining,coverage,clusters\n";
  for (const auto& r : rows)
    s += csv_line({csv_number(r.t), csv_number(r.x), csv_number(r.y), csv_number(r.z), csv_number(r.yaw),
                   vehicle::to_string(r.mode), csv_number(r.energy_remaining), csv_number(r.time_remaining),
                   csv_number(r.coverage), std::to_string(r.clusters)}) + "\n";
  return s;
}

std::string decisions_csv(const std::vector<DecisionRow>& rows, const std::string& planner) {
  std::string s =
      "t,planner,kind,reason,goal_x,goal_y,goal_z,goal_yaw,goal_modality,iterations,nodes,clusters,"
      "plan_ms,reward_diff,expected_energy_remaining,expected_time_remaining,motion_status,motion_ms\n";
  for (const auto& r : rows)
    s += csv_line({csv_number(r.t), csv_field(planner), r.kind, r.reason, csv_number(r.goal.x()),
                   csv_number(r.goal.y()), csv_number(r.goal.z()), csv_number(r.goal_yaw), r.goal_modality,
                   std::to_string(r.iterations), std::to_string(r.nodes), std::to_string(r.clusters),
                   csv_number(r.plan_ms), csv_number(r.reward_diff), csv_number(r.expected_energy_remaining),
                   csv_number(r.expected_time_remaining), r.motion_status, csv_number(r.motion_ms)}) + "\n";
  return s;
}

std::string stages_csv(const EpisodeStageTimes& t, double wall_s) {
  const std::vector<std::pair<const char*, double>> rows = {
      {"scene", t.scene_s},           {"sensing", t.sensing_s},
      {"map", t.stack.map_s},         {"frontiers", t.stack.frontiers_s},
      {"ground", t.stack.ground_s},   {"inflation", t.stack.inflation_s},
      {"viewpoints", t.stack.viewpoints_s}, {"coverage", t.coverage_s},
      {"planner", t.planner_s},       {"motion", t.motion_s},
      {"physics", t.physics_s}};
  std::string s = "stage,wall_s,share\n";
  for (const auto& [name, v] : rows)
    s += csv_line({name, csv_number(v), csv_number(wall_s > 0 ? v / wall_s : 0.0)}) + "\n";
  return s;
}

}  // namespace

std::string run_id_of(const EpisodeOptions& e) {
  RunParams p;
  p.scene = e.scene;
  p.scene_seed = static_cast<long long>(e.scene_seed);
  p.planner = e.planner;
  p.energy = e.energy_budget;
  p.time = e.time_budget;
  p.iterations = e.iterations;
  p.sensor = e.sensor;
  p.sensor_engine = e.sensor_engine;
  p.seed = static_cast<long long>(e.seed);
  return p.run_id();
}

void write_episode_files(const EpisodeResult& result, const std::filesystem::path& dir, bool render) {
  auto t0 = std::chrono::steady_clock::now();
  auto lap = [&t0](const char* what) {
    const auto now = std::chrono::steady_clock::now();
    spdlog::debug("files: {} {:.1f} ms", what, std::chrono::duration<double, std::milli>(now - t0).count());
    t0 = now;
  };
  std::filesystem::create_directories(dir);
  write_file_atomically(dir / "trajectory.csv", trajectory_csv(result.trajectory));
  write_file_atomically(dir / "decisions.csv", decisions_csv(result.decisions, result.summary.planner));
  // Not in CONTRACTS.md's list: an extra file, the per-stage wall time of the README's breakdown.
  write_file_atomically(dir / "stages.csv", stages_csv(result.stages, result.summary.wall_s));
  lap("csv");
  algorithms::write_octomap_bt(result.stack->map(), dir / "map.bt");
  lap("map.bt");
  if (render) write_final_picture(result, dir / "final.png");
  lap("final.png");
  // summary.csv last: its presence means the run's files are all there.
  write_file_atomically(dir / "summary.csv", summary_csv({result.summary}));
}

int run_run_command(const RunCommandOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  EpisodeResult result = run_episode(options.episode);
  result.summary.run_id = run_id_of(options.episode);
  result.summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_episode_files(result, options.out, options.render);
  const auto& s = result.summary;
  spdlog::info("run {}: coverage {:.3f}, E used {:.1f}, T used {:.1f}, {} ({}), sim {:.1f} s in {:.2f} s wall",
               s.run_id, s.coverage, s.energy_used, s.time_used, s.exit_reason,
               s.returned_home ? "home" : "not home", s.sim_time, s.wall_s);
  if (s.status != "ok") {
    spdlog::error("run {} failed: {}", s.run_id, s.error);
    return 1;
  }
  return 0;
}

}  // namespace tabv::harness
