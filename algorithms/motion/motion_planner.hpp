#pragma once
// The bimodal motion planner (Sec. VI, Supp. 2): a search front end with modality-aware moves
// (bimodal_search.hpp) and a smooth time-parameterised back end (piecewise_trajectory.hpp).
// For an aerial target only aerial moves are used; for a terrestrial target both, the aerial
// ones penalised so the vehicle flies only when it must (stairs, walls, gaps). Terrestrial moves
// stay on ground segments, keep a margin from their edges (ground ESDF) and never move sideways;
// aerial moves stay in the aerial inflated view. Unknown space is never free.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>

#include "algorithms/cost/modality_set.hpp"
#include "algorithms/motion/smooth_drive.hpp"
#include "algorithms/motion/trajectory.hpp"
#include "vehicle/model.hpp"

namespace tabv::algorithms {

class OccupancyGrid;
class GroundSegments;
class InflatedViews;
class SearchScratch;

/// Where the vehicle is when the plan starts.
struct MotionStart {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();            ///< body centre, m
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();            ///< m/s
  double yaw = 0.0;                                              ///< rad
  vehicle::Modality modality = vehicle::Modality::kTerrestrial;  ///< the real modality now
};

/// Where to go: a viewpoint (its SENSOR position and yaw) and the modality to sense it in.
struct MotionGoal {
  Eigen::Vector3d sensor_position = Eigen::Vector3d::Zero();
  double yaw = 0.0;
  vehicle::Modality modality = vehicle::Modality::kAerial;
  /// The heading at the goal does not matter (the home station; a 360 deg LiDAR): no turn at
  /// the end, `yaw` is ignored.
  bool any_yaw = false;
};

enum class MotionStatus : std::uint8_t {
  kOk,
  kStartBlocked,     ///< the start is not on known, free space of its modality
  kGoalBlocked,      ///< the goal is not reachable space in its modality
  kNoPath,           ///< the search ended without a path
  kBudgetExhausted,  ///< the expansion budget ran out (never wall time: determinism)
};
[[nodiscard]] const char* to_string(MotionStatus s);  // "ok", "start_blocked", ...

struct MotionPlan {
  MotionStatus status = MotionStatus::kNoPath;
  std::unique_ptr<BimodalTrajectory> trajectory;  ///< set iff status == kOk
  int expansions = 0;
  [[nodiscard]] bool ok() const { return status == MotionStatus::kOk && trajectory != nullptr; }
};

/// What the search minimises.
enum class MotionObjective : std::uint8_t {
  /// Energy, aerial moves toward a terrestrial target penalised (Supp. 2): roll whenever it can.
  kEnergy,
  /// Duration, no penalty (flying is twice as fast as rolling): the episode's way home when
  /// rolling would outlast the time budget (harness/episode.cpp).
  kTime,
};

/// Choices the paper leaves open (documented defaults; Supp. 2 gives the structure only).
struct MotionPlannerOptions {
  MotionObjective objective = MotionObjective::kEnergy;
  /// Cost factor on aerial moves toward a terrestrial target, on top of their energy
  /// (P_A x time): "penalties on aerial ones to enable switching only when necessary".
  double aerial_penalty = 3.0;
  /// Extra cost of one take-off or landing, in seconds of aerial power.
  double mode_switch_cost_s = 4.0;
  /// Terrestrial cells must be at least this far from their segment's edge (ground ESDF), m:
  /// the vehicle takes off before an edge instead of rolling off it (Supp. 2, Fig. 4).
  double edge_margin_m = 0.15;
  /// Height above the surface where a take-off hands over to flight, m (above the
  /// controller's own take-off climb; a landing starts from here too).
  double takeoff_height_m = 0.5;
  // The trajectory's take-off and landing times and the climb speed are the vehicle's
  // (VehicleParams::takeoff_time_s, landing_time_s, climb_speed_mps): one source with the
  // controller. The trajectory rises / descends vertically at the take-off cell meanwhile; its
  // next terrestrial piece must not start before the vehicle rolls.
  /// Goal tolerance: a goal cell that is blocked is replaced by the nearest free cell within this,
  /// m.
  double goal_snap_m = 0.3;
  /// Search budget: at most this many node expansions (determinism: no wall-clock limit).
  int max_expansions = 400000;
  /// Weight on the search heuristic: 1 finds the cheapest path; w > 1 (weighted A*) a path at
  /// most w times as costly, with far fewer expansions where walls make the straight-line
  /// bound loose. 1.5 (chosen; the paper's search is not A* on a grid anyway): bench_motion's
  /// flight between rooms of a 15 x 15 x 6 m map expands 37k instead of 177k nodes (6x faster)
  /// for a trajectory as long. A take-off plus a landing alone cost ~200 (the cost of ~100 m of
  /// driving), so the bound only lets a needless flight replace a drive of over ~65 m.
  double heuristic_weight = 1.5;
  /// Terrestrial stretches as one smooth drive (corners rounded by arcs where the map allows,
  /// smooth_drive.hpp); false: stop, turn in place and drive straight at every vertex.
  bool smooth_drive = true;
  SmoothDriveOptions drive;
  /// A plan from the air that starts at rest while the vehicle moves (a flight that turns back
  /// by more than 90 deg, or starts with a hover turn or a landing) brakes to rest along the
  /// velocity first, and the search starts from where it stops, when the velocity would carry
  /// the vehicle more than half a map cell (v^2 / 2a: the cell-centre error the search already
  /// accepts). A plan that keeps part of the velocity is not changed (braking to rest there
  /// cost 0.008 of coverage over every_scene's 130 runs, a flight in one_way at T60 up to
  /// 0.10: the controller sheds the rest on the way). Sec. VI's back end starts from the
  /// vehicle's state; a plan that ignores the velocity was tracked 0.3 m beside it
  /// (parking_garage scene seed 2, bm-mcts E300/T600 seed 1: a way home out of a stairwell
  /// that turned back under a slab's edge struck its underside). Off (chosen): braking only
  /// where the plan starts at rest still costs 0.006 of coverage over every_scene's 130 runs
  /// (-0.008 with the landing check below against -0.002 without it), and the landing check of
  /// ReplanOptions::landing_divergence alone brings that run home.
  bool brake_first = false;
  /// A flight that lands turns toward the drive after it only as far as the flight, timed
  /// without the turn, lets it at the aerial yaw rate; the rest is turned on the wheels after
  /// the landing. Sec. VI spreads the yaw over the flight, which is free while the flight is
  /// long; a short flight stretched by its turn hovers at P_A = 7 P_T for what costs P_T on the
  /// ground (parking_garage scene seed 7, ugv-cross E100/T600: a way home from 1 m up descended
  /// 0.9 m in 3.1 s, turning 3 rad, and ran dry 2 m from home; the yaw rates are the same in
  /// both modalities, so the time is the same). Chosen (issue 12). false: the whole turn in the
  /// air, the flight slowed to fit it.
  bool landing_turn_on_ground = true;
  /// The modalities the vehicle may use (the planner's, from the registry): kTerrestrialOnly
  /// (`ugv-only`) never takes off and aerial goals are blocked. Not an option: the explorer
  /// sets it from the planner.
  ModalitySet modalities = ModalitySet::kBimodal;

  /// Throws std::invalid_argument naming the first bad field: a negative or non-finite value,
  /// a non-positive aerial_penalty or takeoff_height_m, or heuristic_weight below 1.
  void validate() const;

  template <class Visitor>
  void visit(Visitor&& v) {
    v("aerial_penalty", aerial_penalty, "Supp. 2 (\"penalties on aerial ones\"; chosen 3)");
    v("mode_switch_cost_s", mode_switch_cost_s,
      "chosen: search penalty per take-off or landing, s of P_A");
    v("edge_margin_m", edge_margin_m, "Supp. 2, Fig. 4 (margin chosen)");
    v("takeoff_height_m", takeoff_height_m, "chosen: take-off hand-over height");
    v("goal_snap_m", goal_snap_m, "chosen");
    v("max_expansions", max_expansions, "chosen: search budget (expansions, never wall time)");
    v("heuristic_weight", heuristic_weight, "chosen: weighted A* (1.5)");
    v("smooth_drive", smooth_drive,
      "Sec. VI back end: one smooth nonholonomic drive per stretch (chosen: lines and arcs)");
    v("drive_corner_radius_m", drive.corner_radius_m,
      "chosen: v_T,max / omega_T,max (corners at full speed)");
    v("drive_min_corner_radius_m", drive.min_corner_radius_m, "chosen");
    v("drive_reverse", drive.reverse_start, "chosen: a line behind the heading is driven backward");
    v("drive_end_heading", drive.end_heading,
      "Sec. VI back end's terminal heading (chosen off: costs coverage with a 90 deg camera)");
    v("drive_max_corner_turn_rad", drive.max_corner_turn_rad,
      "chosen: 120 deg; sharper corners turn in place");
    v("brake_first", brake_first,
      "experiment (issue 12, off): a flight that starts at rest while the vehicle moves brakes first");
    v("landing_turn_on_ground", landing_turn_on_ground,
      "chosen (issue 12): a flight that lands turns in the air only what its own duration allows, the rest on the wheels");
  }
};

class BimodalMotionPlanner {
 public:
  /// The map views must outlive the planner (and are read at each plan()). Throws
  /// std::invalid_argument for bad options (MotionPlannerOptions::validate) or parameters.
  BimodalMotionPlanner(const OccupancyGrid& map, const GroundSegments& ground,
                       const InflatedViews& views, const vehicle::VehicleParams& params,
                       const MotionPlannerOptions& options = {});
  BimodalMotionPlanner(BimodalMotionPlanner&&) noexcept;
  ~BimodalMotionPlanner();

  /// Plans from `start` to `goal`. Never throws for an ordinary failure: the status says why.
  /// Reuses the planner's search state (allocated at the first call, 12 bytes per map cell and
  /// modality): one planner must not plan on two threads at once.
  [[nodiscard]] MotionPlan plan(const MotionStart& start, const MotionGoal& goal) const;
  /// The same with another objective than the options' (the same search state is reused).
  [[nodiscard]] MotionPlan plan(const MotionStart& start, const MotionGoal& goal,
                                MotionObjective objective) const;

  /// Where a rolling vehicle can look at floor it has not seen: a drivable cell it can reach
  /// from `start` (on the ground) with unknown floor within a few cells of it in one of the 8
  /// xy directions and no occupied cell between (so a camera there, turned that way, sees
  /// that floor: not the unknown room behind a wall), the one nearest `target` (straight
  /// line; ties by cell index). `yaw_rad` faces the unknown floor (of several directions, the
  /// one nearest the direction of `target`). Reach is a breadth-first walk of the search's own
  /// terrestrial moves (the same neighbours, step limit, edge margin and corner rule) over at
  /// most options().max_expansions cells. nullopt when the start is not on drivable ground, or
  /// no reachable cell looks at unknown floor. What a return that knows no way home drives to.
  struct FloorLookout {
    Eigen::Vector3d sensor_position;
    double yaw_rad = 0.0;
  };
  [[nodiscard]] std::optional<FloorLookout> floor_lookout(const MotionStart& start,
                                                          const Eigen::Vector3d& target) const;

  [[nodiscard]] const MotionPlannerOptions& options() const { return options_; }

 private:
  /// plan() without the braking start (MotionPlannerOptions::brake_first).
  [[nodiscard]] MotionPlan plan_from(const MotionStart& start, const MotionGoal& goal,
                                     MotionObjective objective) const;

  const OccupancyGrid& map_;
  const GroundSegments& ground_;
  const InflatedViews& views_;
  vehicle::VehicleParams params_;
  MotionPlannerOptions options_;
  std::unique_ptr<SearchScratch> scratch_;  ///< search state reused by every plan()
};

/// The energy following one of this planner's trajectories meters by eq. (3)-(4)'s power
/// terms: P_T or P_A by the modality commanded, a landing aerial until it ends, `start` the
/// modality the vehicle is in when it starts (a plan from the air may begin with its landing).
/// Throws std::invalid_argument for a trajectory that is not a PiecewiseTrajectory.
[[nodiscard]] double trajectory_energy(const BimodalTrajectory& trajectory,
                                       const vehicle::VehicleParams& params,
                                       vehicle::Modality start);

}  // namespace tabv::algorithms
