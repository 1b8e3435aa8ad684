#pragma once
// The robot's closed-loop executive (issue 11): it keeps the exploration stack up to date from
// the scans it is given, decides on the triggers of Supp. 4 (the planner picks the goal, the
// bimodal motion planner the trajectory), returns home by the exit mechanism (Supp. 4 ii), and
// gives the controller its setpoint. It sees what the robot sees: scans, its own state and the
// metered budgets; never the world. The episode (harness/episode.cpp) calls, in this order:
//
//   Explorer explorer(...);  explorer.assume_known_pad();   // once
//   every sensing tick:      explorer.observe(scan, modality);
//                            explorer.tick(robot)           // decisions, if any trigger fired
//   every physics step:      explorer.setpoint(t)           // what the controller tracks
//
// (and explorer.start(robot) when the budgets start: at once, or after a preset path).

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "algorithms/exploration/exploration_stack.hpp"
#include "algorithms/exploration/explorer_options.hpp"
#include "algorithms/motion/motion_planner.hpp"
#include "algorithms/planner/planner.hpp"
#include "algorithms/planner/planner_registry.hpp"
#include "vehicle/model.hpp"

namespace tabv::algorithms {

/// What the explorer reads of the robot at a tick: its own state and the metered budgets.
struct RobotState {
  double t = 0.0;                                           ///< sim time, s
  Eigen::Vector3d body_position = Eigen::Vector3d::Zero();  ///< body centre, m
  Eigen::Vector3d body_velocity = Eigen::Vector3d::Zero();  ///< m/s
  double yaw = 0.0;                                         ///< rad
  Eigen::Vector3d sensor_position = Eigen::Vector3d::Zero();
  vehicle::Modality modality = vehicle::Modality::kTerrestrial;
  Budget remaining;  ///< E and T left (metered; T counts from start())
};

/// Who made a decision: the planner (its answer taken as it is) or the explorer's return rule
/// (Supp. 4 ii's check on the real way home, which overrules a planner's goal near the end of
/// a budget: the planner's own answer is kept beside it), or a re-plan of the way home.
enum class DecidedBy : std::uint8_t { kPlanner, kReturnRule, kReturning };
[[nodiscard]] const char* to_string(DecidedBy d);  // "planner", "return_rule", "returning"

/// Which Supp. 4 trigger started a decision.
enum class ReplanTrigger : std::uint8_t {
  kStart,               ///< the first decision
  kGoalCovered,         ///< i) the goal's cluster is more than goal_covered_fraction covered
  kTrajectoryFinished,  ///< ii) the trajectory was fully executed
  kInterval,            ///< iii) the interval elapsed (or the retry interval after a failure)
  kBudgetCheck,         ///< the return check was due (ReturnPolicy::min_budget_check_s)
  kDiverged,            ///< tracking diverged (ReplanOptions::divergence_m)
  /// A terrestrial-only vehicle that began a return for no_valid_node in the air has landed:
  /// from the floor it sees the ground it may roll on (Explorer::tick).
  kLanded,
};
[[nodiscard]] const char* to_string(ReplanTrigger t);

/// The first trigger that holds now, in the order of Supp. 4, or none. Pure: the explorer's
/// one implementation of the triggers. `switching`: a take-off or landing under way, which
/// triggers i), iii) and the budget check do not interrupt (a new plan from mid-landing would
/// climb back to the take-off height and land again, forever).
struct TriggerInputs {
  bool has_trajectory = false;  ///< a trajectory is being followed (or just ended)
  bool finished = false;        ///< it has ended, in its final modality (or there is none)
  bool diverged = false;
  bool switching = false;
  double goal_covered_fraction = 0.0;
  double since_decision_s = 0.0;
  bool budget_check_due = false;
};
[[nodiscard]] std::optional<ReplanTrigger> replan_trigger(const TriggerInputs& in,
                                                          const ReplanOptions& options);

/// One decision of the explorer (a row of decisions.csv).
struct DecisionRecord {
  double t = 0.0;
  ReplanTrigger trigger = ReplanTrigger::kStart;
  DecidedBy decided_by = DecidedBy::kPlanner;
  DecisionKind kind = DecisionKind::kReturnHome;  ///< what the robot does
  DecisionReason reason = DecisionReason::kNoClusters;
  /// The planner's own answer (kind, reason), unchanged even where the return rule overruled it.
  DecisionKind planner_kind = DecisionKind::kReturnHome;
  DecisionReason planner_reason = DecisionReason::kNoClusters;
  std::optional<Viewpoint> goal;                             ///< the goal viewpoint of a goto
  Eigen::Vector3d robot_position = Eigen::Vector3d::Zero();  ///< the sensor, when deciding
  int cluster_id = -1;
  /// FrontierCluster::track of the goal's cluster (-1: none); of the goal under way when this
  /// decision was taken (-1: none), and whether a cluster still carried that track then.
  int cluster_track = -1;
  int previous_track = -1;
  bool previous_track_alive = false;
  int iterations = 0, nodes = 0, clusters = 0;
  double reward_diff = std::numeric_limits<double>::quiet_NaN();  ///< Fig. 7(e)
  double expected_energy_remaining = std::numeric_limits<double>::quiet_NaN();
  double expected_time_remaining = std::numeric_limits<double>::quiet_NaN();
  /// "ok", "ok_fastest" (the fastest way home), "seek_home" (no way home known: going to
  /// `goal`, where one may open: Explorer::seek_way_home), or the failure
  std::string motion_status;
  double plan_ms = 0.0;       ///< wall time of the planner's decide() (measurement only)
  double motion_ms = 0.0;     ///< wall time of motion planning (measurement only)
};

class Explorer {
 public:
  /// `box`: the exploration box; `sensor`: the sensor as mounted in flight; `home_floor`: p_H,
  /// a point on the floor; `total`: E_all, T_all; `planner`: a registry name (throws
  /// std::invalid_argument for an unknown one or bad options); `seed`: the planner's.
  Explorer(const Eigen::AlignedBox3d& box, const vehicle::SensorModel& sensor,
           const Eigen::Vector3d& home_floor, const vehicle::VehicleParams& vehicle,
           const Budget& total, std::string_view planner, std::uint64_t seed,
           const ExplorerOptions& options = {});
  /// The same with a planner of the caller's (tests, a user's own planner) and its traits (the
  /// modalities its motion may use; whether the return rule applies).
  Explorer(const Eigen::AlignedBox3d& box, const vehicle::SensorModel& sensor,
           const Eigen::Vector3d& home_floor, const vehicle::VehicleParams& vehicle,
           const Budget& total, std::unique_ptr<Planner> planner, PlannerTraits traits,
           const ExplorerOptions& options = {});
  Explorer(const Explorer&) = delete;
  Explorer& operator=(const Explorer&) = delete;
  ~Explorer();

  /// The home station is a known pad (ExplorerOptions::home_pad_radius_m); the cells it set.
  ScanIntegration assume_known_pad();
  /// Integrates one scan taken in `modality` and records the pose on the topo-graph.
  ScanIntegration observe(const vehicle::Scan& scan, vehicle::Modality modality);
  /// The budgets start now (at once, or after a preset path): hold where the robot is.
  void start(const RobotState& robot);
  /// Decides if a trigger fired (Supp. 4); the decisions made (usually none; a goal the
  /// motion planner cannot reach is followed by the next one).
  std::vector<DecisionRecord> tick(const RobotState& robot);
  /// The setpoint at sim time `t`: the trajectory's, or a hold where it ended.
  [[nodiscard]] TrajectorySample setpoint(double t);

  /// A return decision was made (by the planner or the return rule): going home.
  [[nodiscard]] bool returning() const { return returning_; }
  /// The viewpoint the robot is on its way to (ExplorationState::current_goal); nullptr when
  /// there is none (before the first decision, returning home, after a goal was dropped).
  [[nodiscard]] const Viewpoint* goal_under_way() const {
    return current_goal_ && !returning_ ? &current_goal_->viewpoint : nullptr;
  }
  /// Why it returns ("no_clusters", "no_valid_node", "budget_return"); empty while exploring.
  [[nodiscard]] std::string exit_reason() const { return returning_ ? to_string(reason_) : ""; }
  /// p_H as the algorithms see it: the sensor position of the robot resting at home.
  [[nodiscard]] const Eigen::Vector3d& home_sensor() const { return home_sensor_; }
  [[nodiscard]] ExplorationStack& stack() { return *stack_; }
  [[nodiscard]] const ExplorationStack& stack() const { return *stack_; }
  [[nodiscard]] std::unique_ptr<ExplorationStack> release_stack() { return std::move(stack_); }
  [[nodiscard]] const BimodalMotionPlanner& motion() const { return *motion_; }
  [[nodiscard]] const ExplorerOptions& options() const { return options_; }
  [[nodiscard]] int divergences() const { return divergences_; }
  /// The planner plans within the budgets (PlannerTraits): if not, nothing brings it home
  /// before a budget is spent.
  [[nodiscard]] bool budget_aware() const { return traits_.budget_aware; }

 private:
  /// A viewpoint the motion planner could not reach: left out of later decisions (until its
  /// cluster is regrown under a new id, when it is a new viewpoint anyway). Keyed by cluster,
  /// strategy and position to the millimetre (explorer.cpp's viewpoint_key).
  using ViewpointKey = std::tuple<int, int, long, long, long>;
  struct WayHome {
    MotionPlan plan;
    double time_s = 0.0, energy = 0.0;
  };

  void decide(const RobotState& robot, ReplanTrigger trigger, std::vector<DecisionRecord>& out);
  /// `seeking_under_way`: a replan on the way to a viewpoint sought for a way home
  /// (seek_way_home); with still no way home, the robot carries on there.
  void plan_home(const RobotState& robot, DecisionRecord& record, bool seeking_under_way = false);
  /// ReturnPolicy::seek_way_home: follows a plan to the place nearest home where a rolling
  /// robot looks at floor it has not seen (BimodalMotionPlanner::floor_lookout), else to the
  /// reachable viewpoint nearest home (the vehicle's own modalities; none already reached
  /// while seeking); false when there is none.
  bool seek_way_home(const RobotState& robot, DecisionRecord& record);
  [[nodiscard]] WayHome way_home(const RobotState& robot, MotionObjective objective) const;
  [[nodiscard]] WayHome way_home(const MotionStart& from, MotionObjective objective) const;
  /// A planned way's time and energy as the exact return rule counts them: x margin_factor,
  /// plus margin_s (and `extra_s`, e.g. a landing's wait) in time and the same seconds at P_A.
  [[nodiscard]] Cost with_tracking_margin(double time_s, double energy, double extra_s = 0.0) const;
  /// ReturnPolicy::reserve_unforeseen_flight's test of a plan to a goal decided as rolled
  /// (and check_foreseen_flight's of one decided as flown): near the end, a plan that takes off
  /// must leave a real way home from its end.
  [[nodiscard]] bool flight_home_unaffordable(const RobotState& robot,
                                              const BimodalTrajectory& to_goal, double reserve_s,
                                              std::pair<double, double> home_slack) const;
  /// The (time, energy) slack of the best real way home with the tracking margin, or none.
  [[nodiscard]] std::optional<std::pair<double, double>> planned_home_slack(
      const RobotState& robot) const;
  [[nodiscard]] double goal_covered_fraction() const;
  [[nodiscard]] MotionStart motion_start(const RobotState& robot) const;
  void follow(std::unique_ptr<BimodalTrajectory> trajectory, double t);
  void hold_at(const RobotState& robot);
  /// Whether the body is off its trajectory's setpoint `sp` by enough to replan from where it
  /// is (ReplanOptions::divergence_m, landing_divergence).
  [[nodiscard]] bool tracking_diverged(const TrajectorySample& sp, const RobotState& robot) const;

  ExplorerOptions options_;
  vehicle::VehicleParams vehicle_;
  Budget total_;
  Eigen::Vector3d home_floor_;
  Eigen::Vector3d home_sensor_;
  bool yaw_free_ = false;
  PlannerTraits traits_;
  std::unique_ptr<ExplorationStack> stack_;
  std::unique_ptr<BimodalMotionPlanner> motion_;
  std::unique_ptr<Planner> planner_;

  std::unique_ptr<BimodalTrajectory> trajectory_;
  double trajectory_t0_ = 0.0;
  TrajectorySample hold_;
  bool returning_ = false;
  DecisionReason reason_ = DecisionReason::kNoClusters;  ///< of the return decision
  bool return_began_airborne_ = false;  ///< the vehicle was in the air when the return began
  double last_decision_t_ = -1e9;
  double budget_check_t_ = 1e18;                 ///< the next decision must come by then (decide())
  std::optional<FrontierCluster> goal_cluster_;  ///< as it was at the decision (trigger i)
  /// Viewpoints never offered again: the motion planner could not reach them, or the robot
  /// reached them and their cluster was still there (ReplanOptions::drop_reached_goals).
  std::set<ViewpointKey> blacklist_;
  /// The goal under way (ExplorationState::current_goal) and its blacklist_ key.
  struct GoalUnderWay {
    Viewpoint viewpoint;
    ViewpointKey key;
  };
  std::optional<GoalUnderWay> current_goal_;
  int home_attempts_ = 0;
  int divergences_ = 0;
  /// The viewpoint a return that knows no way home is on its way to (seek_way_home), and where
  /// the seeks so far ended: a place reached without a way home opening is not sought again
  /// (nor any viewpoint within ReplanOptions::reached_goal_m of it, whatever cluster offers it).
  std::optional<Viewpoint> seek_goal_;
  std::vector<Eigen::Vector3d> seek_reached_;
  /// A sought place was reached: the way home is planned again after the retry interval
  /// (ReturnPolicy::replan_on_seek_arrival).
  bool seek_arrived_ = false;
};

}  // namespace tabv::algorithms
