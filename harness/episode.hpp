#pragma once
// One closed-loop episode (issue 5, "The episode"): physics at a fixed step, sensing at a
// fixed rate (scans skipped while the pose has not changed enough to matter), map and frontier
// updates, the planner on its triggers (Supp. 4), motion planning, control; until the vehicle is
// home after a return decision, the energy budget is exhausted, or a sim-time limit passes.

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "algorithms/exploration/exploration_stack.hpp"
#include "algorithms/planner/planner_options.hpp"
#include "harness/summary_row.hpp"
#include "scenarios/scene.hpp"
#include "vehicle/tabv.hpp"

namespace tabv::harness {

struct EpisodeOptions {
  std::string scene = "two_story_house";  ///< built-in name or spec path
  std::uint64_t scene_seed = 1;
  std::string planner = "bm-mcts";
  double energy_budget = 1000;            ///< E_all (Sec. III), energy units
  double time_budget = 600;               ///< T_all, s
  std::uint64_t seed = 1;                 ///< planner and everything random in the run
  int iterations = 0;                     ///< BM-MCTS iterations; 0: the planner's default
  std::string sensor;                     ///< depth, lidar, livox; empty: the scene's default
  std::string sensor_engine;              ///< bullet, gl; empty: the sensor's default
  double sense_hz = 10;                   ///< sensing rate (issue 5 default)
  double min_scan_translation_m = 0.1;    ///< skip a scan unless the sensor moved this much (a voxel) ...
  double min_scan_rotation_rad = 0.035;   ///< ... or turned this much (2 deg)
  double trajectory_interval_s = 1.0;     ///< trajectory.csv row spacing, sim s
  /// Supp. 4 iii "a predefined time interval" (not given): replan at least this often, sim s.
  double replan_interval_s = 3.0;
  /// After a decision that produced no trajectory, wait this long before deciding again, sim s.
  double retry_interval_s = 1.0;
  /// Replan from the real state when the body is this far from the trajectory's setpoint, m
  /// (issue 5: "when tracking diverges"; chosen: a metre, far beyond the controllers'
  /// tracking error of a few cm, tests/vehicle/controller_test.cpp).
  double divergence_m = 1.0;
  double home_tolerance_m = 0.35;         ///< "home" = within this of p_H, rolling and still
  /// The home station is a known pad of this radius (ExplorationStack::assume_known_pad), m.
  double home_pad_radius_m = 1.0;
  /// Free space assumed above the pad, m: above the 0.5 m take-off height, so a take-off cell
  /// is known at home.
  double home_pad_clearance_m = 1.0;
  double sim_time_limit_s = 0;            ///< 0: 2 x time budget + 300 s
  int max_motion_failures_per_decision = 4;  ///< goals blacklisted before waiting for the map
  /// Supp. 4 ii's "conservative" cost home in the closed loop (the paper gives no numbers):
  /// x1.25 and one take-off plus one landing of 2 s each at P_A when the route flies (chosen:
  /// without it large_two_story at E = 900 ran dry 5.6 m short of home, 2026-12-12).
  algorithms::ReturnSafety return_safety{.factor = 1.25, .switch_time_s = 2.0};
  /// The planner decides with the remaining budgets less one take-off and one landing
  /// (this long at P_A, and this long in time), s: eq. (3)-(4) price neither, and a flight
  /// started with its bare cost in hand cannot land again (chosen: the motion planner's holds,
  /// 1.5 + 2.5 s; without it two_rooms at E = 150 ran dry in the air 1 m from home).
  double transition_reserve_s = 4.0;
  /// Near the end (the planner's estimated slack home below this, s, or this many seconds of
  /// P_A in energy) every decision also plans the real ways home (least energy and fastest)
  /// and returns when neither fits what is left with home_plan_margin. Chosen: the estimate
  /// alone let tight-time runs end 2-10% over T (2026-12-12).
  double exact_home_window_s = 20.0;
  /// The return check reruns before the slack home can be gone, but not more often than this,
  /// s (each check is a planner decision). The slack shrinks by at most 2 s per second, so this
  /// may cost up to twice as much slack; home_plan_margin's second covers it.
  double min_budget_check_s = 0.5;
  /// Margin on a planned way home for tracking (the controllers lag and brake): x factor, plus
  /// this many seconds (and seconds of P_A in energy).
  struct HomePlanMargin {
    double factor = 1.1;
    double seconds = 1.0;
  } home_plan_margin;
  /// What the planners charge for one take-off or landing, s at P_A (PlannerCommonOptions::
  /// switch_time_s; eq. 3-4 price none): 2 s, the mean of the vehicle's take-off (1.2 s) and
  /// landing (2.0 s) measured in Bullet. Chosen: without it BM-MCTS on large_two_story spent a
  /// third of its energy on 18 transitions (2026-12-12).
  double switch_time_s = 2.0;
  algorithms::ExplorationStackOptions stack;
  vehicle::TabvOptions vehicle;
};

struct TrajectoryRow {
  double t = 0, x = 0, y = 0, z = 0, yaw = 0;
  vehicle::Modality mode = vehicle::Modality::kTerrestrial;
  double energy_remaining = 0, time_remaining = 0, coverage = 0;
  int clusters = 0;
};

struct DecisionRow {
  double t = 0;
  std::string kind, reason;
  Eigen::Vector3d goal = Eigen::Vector3d::Constant(std::nan(""));
  double goal_yaw = std::nan("");
  std::string goal_modality;
  int iterations = 0, nodes = 0, clusters = 0;
  double plan_ms = 0;                      ///< wall time of the planner's decide() only
  double reward_diff = std::nan("");       ///< Fig. 7(e)
  double expected_energy_remaining = std::nan(""), expected_time_remaining = std::nan("");
  std::string motion_status;
  double motion_ms = 0;
};

/// Wall time per stage of one episode, s (the README's per-stage breakdown; measurement only).
struct EpisodeStageTimes {
  double scene_s = 0;    ///< scene build, ground truth, Bullet world, sensor engine
  double sensing_s = 0;  ///< range-sensor scans
  algorithms::StackStageTimes stack;  ///< map, frontiers, ground, inflation, viewpoints
  double coverage_s = 0;  ///< coverage against the ground truth
  double planner_s = 0;   ///< the planner's decide()
  double motion_s = 0;    ///< bimodal motion planning
  double physics_s = 0;   ///< vehicle control and Bullet steps
};

struct EpisodeResult {
  SummaryRow summary;
  std::vector<TrajectoryRow> trajectory;
  std::vector<DecisionRow> decisions;
  scenarios::Scene scene;
  std::unique_ptr<algorithms::ExplorationStack> stack;  ///< the final map (map.bt, final.png)
  std::vector<Eigen::Vector3d> path;                    ///< body centre at every sensing tick
  std::vector<vehicle::Modality> path_modes;
  EpisodeStageTimes stages;
};

/// Runs one episode. Bad input (unknown scene, planner, sensor, engine; bad budgets) throws
/// scenarios::InputError before anything runs; a vehicle failure (inside geometry, fell through
/// the floor) ends the episode with status "failed" and exit_reason "error".
[[nodiscard]] EpisodeResult run_episode(const EpisodeOptions& options);

}  // namespace tabv::harness
