#pragma once
// One closed-loop episode (issue 5, "The episode"): the world (scene, Bullet, sensors, the
// ground-truth coverage), physics at a fixed step and sensing at a fixed rate (scans skipped
// while the pose has not changed enough to matter) around the robot's executive
// (algorithms::Explorer: map, decisions, motion), until the vehicle is home after a return
// decision, the energy budget is exhausted, or a sim-time limit passes.

#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "algorithms/exploration/explorer.hpp"
#include "harness/run_params.hpp"
#include "harness/summary_row.hpp"
#include "scenarios/scene.hpp"
#include "vehicle/tabv.hpp"

namespace tabv::harness {

/// One episode: the run's parameters and its options (harness/run_options.hpp). The vehicle's
/// simulation beyond its physical parameters (body, controller gains, meter) keeps
/// vehicle::TabvOptions' defaults.
struct EpisodeOptions {
  RunParams params;
  RunOptions options;
};

struct TrajectoryRow {
  double t = 0, x = 0, y = 0, z = 0, yaw = 0;
  vehicle::Modality mode = vehicle::Modality::kTerrestrial;
  double energy_remaining = 0, time_remaining = 0, coverage = 0;
  int clusters = 0;
};

/// Wall time per stage of one episode, s (the README's per-stage breakdown; measurement only).
struct EpisodeStageTimes {
  double scene_s = 0;                 ///< scene build, ground truth, Bullet world, sensor engine
  double sensing_s = 0;               ///< range-sensor scans
  algorithms::StackStageTimes stack;  ///< map, frontiers, ground, inflation, viewpoints
  double coverage_s = 0;              ///< coverage against the ground truth
  double planner_s = 0;               ///< the planner's decide()
  double motion_s = 0;                ///< bimodal motion planning
  double physics_s = 0;               ///< vehicle control and Bullet steps
};

/// How the robot moved and decided (metrics.csv; issue 12's measures of breadth and rolling).
struct EpisodeMotionMetrics {
  double ground_drive_s = 0;     ///< rolling with |v| >= 0.05 m/s
  double ground_turn_s = 0;      ///< rolling slower than that while turning faster than 0.1 rad/s
  /// Of ground_turn_s, the turns within kAtGoalM (in x and y) of a terrestrial goal under way:
  /// facing the viewpoint's yaw on arrival, the sensing turn of a narrow camera, not the drive's.
  double ground_turn_at_goal_s = 0;
  static constexpr double kAtGoalM = 0.5;
  double ground_distance_m = 0;  ///< rolled
  double air_distance_m = 0;     ///< flown
  /// Drives of 3 m or more (a drive: rolling at >= 0.05 m/s without a stop), their length and
  /// duration: issue 12's "effective speed on drives over 3 m".
  double long_drive_m = 0, long_drive_s = 0;
  /// Exploring time (the budgets running, before the return home) in consecutive windows of
  /// kGainWindowS, and the windows among them in which the observed explorable volume grew by
  /// less than kLowGainM3 (issue 12 item 3's lingering, measured by what the time bought, so
  /// it needs no room segmentation and holds for any scene and sensor).
  double exploring_s = 0, low_gain_s = 0;
  static constexpr double kGainWindowS = 2.0;
  /// 0.25 m^3/s, under 2% of what a 4.5 m LiDAR can see flying at 1 m/s (~17 m^3/s,
  /// ../shared/notes/exploration-diagnosis.md) and under 10% of rolling at 0.45 m/s: time that
  /// bought next to nothing (chosen).
  static constexpr double kLowGainM3 = 0.5;

  /// Accounts one physics step of `dt` s ending in `state`, the explorer heading for `goal`
  /// (nullptr: none).
  void add(const vehicle::VehicleState& state, double dt,
           const algorithms::Viewpoint* goal = nullptr) {
    const double speed = state.body.linear_velocity.norm();
    if (state.modality == vehicle::Modality::kAerial) {
      air_distance_m += speed * dt;
      end_drive();
      return;
    }
    if (speed >= 0.05) {
      ground_drive_s += dt;
      drive_m_ += speed * dt;
      drive_s_ += dt;
    } else {
      end_drive();
      if (std::abs(state.body.angular_velocity.z()) > 0.1) {
        ground_turn_s += dt;
        if (goal && goal->modality == vehicle::Modality::kTerrestrial &&
            (goal->position - state.body.position).head<2>().norm() <= kAtGoalM)
          ground_turn_at_goal_s += dt;
      }
    }
    ground_distance_m += speed * dt;
  }
  /// Mean speed over the drives of 3 m or more (the one under way included); 0 if none.
  [[nodiscard]] double long_drive_speed_mps() const {
    const bool open = drive_m_ >= kLongDriveM;
    const double m = long_drive_m + (open ? drive_m_ : 0.0),
                 s = long_drive_s + (open ? drive_s_ : 0.0);
    return s > 0 ? m / s : 0.0;
  }

 private:
  static constexpr double kLongDriveM = 3.0;
  double drive_m_ = 0, drive_s_ = 0;  ///< the drive under way
  void end_drive() {
    if (drive_m_ >= kLongDriveM) {
      long_drive_m += drive_m_;
      long_drive_s += drive_s_;
    }
    drive_m_ = drive_s_ = 0;
  }
};

struct EpisodeResult {
  SummaryRow summary;
  RunOptions options;  ///< every option's effective value (options.json)
  std::vector<TrajectoryRow> trajectory;
  std::vector<algorithms::DecisionRecord> decisions;
  scenarios::Scene scene;
  std::unique_ptr<algorithms::ExplorationStack> stack;  ///< the final map (map.bt, final.png)
  std::vector<Eigen::Vector3d> path;                    ///< body centre at every sensing tick
  std::vector<vehicle::Modality> path_modes;
  EpisodeStageTimes stages;
  EpisodeMotionMetrics motion;
  /// The observed share of the scene's elevated regions (Scene::elevated_regions) at the end;
  /// nullopt for a scene without any.
  std::optional<double> elevated_coverage;
};

/// Runs one episode. Bad input (unknown scene, planner, sensor, engine; bad budgets) throws
/// scenarios::InputError before anything runs; a vehicle failure (inside geometry, fell through
/// the floor) ends the episode with status "failed" and exit_reason "error".
[[nodiscard]] EpisodeResult run_episode(const EpisodeOptions& options);

}  // namespace tabv::harness
