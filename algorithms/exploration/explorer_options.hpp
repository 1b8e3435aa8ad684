#pragma once
// Every option of the robot's executive (issue 11): the exploration stack, the planners, the
// motion planner, the replanning triggers (Supp. 4 i, iii) and the return policy (Supp. 4 ii).
// One aggregate, one visit list per struct (the Drake pattern): the lists drive reading
// (`--set`, an experiment's [options]), writing (options.json) and the listing of
// `tabvbench options`. A visit list names every field with its source: the paper's section,
// PARAMETERS.md, ../shared/notes/paper-gaps.md, or "chosen" with the reason at the field.

#include "algorithms/exploration/exploration_stack.hpp"
#include "algorithms/motion/motion_planner.hpp"
#include "algorithms/planner/planner_registry.hpp"

namespace tabv::algorithms {

/// When a new decision is made (Supp. 4): i) the goal's cluster is mostly covered, ii) the
/// trajectory is finished, iii) a predefined interval elapsed; plus a decision from the real
/// state when tracking diverges (issue 5).
struct ReplanOptions {
  /// i) "more than half of the goal cluster is covered": the fraction of the goal cluster's
  /// cells (at the decision) that are no longer frontier cells.
  double goal_covered_fraction = 0.5;
  /// ... counted only this long after the decision, sim s (not in the paper, which gives no
  /// hold-off; FUEL's replan_thresh2 is 0.5 s). With the 360 deg LiDAR a goal cluster at the
  /// range limit is a shell one voxel thick, "covered" 0.1-0.2 s after the decision: without a
  /// hold-off bm-mcts decided every 0.1-0.2 s and abandoned 54-71% of its goals on
  /// large_two_story. Chosen: 2 s, with BmMctsOptions::goal_keep_margin 0.5; measured together
  /// in the README's chosen parameters (issue 12, 5 seeds per cell).
  double goal_covered_min_s = 2.0;
  /// The same for a planner that follows a global tour (PlannerTraits::tour_follower: fuel):
  /// FUEL's own FSM value (exploration_fsm replan_thresh2 = 0.5 s: a covered frontier
  /// triggers a replan only 0.5 s after the last one). With FUEL's pairwise search
  /// (FuelOptions::pairwise_search) it also covers more than 0 s (large_two_story E800/T100:
  /// 0.603 against 0.585; fuel is deterministic over planner seeds) in half the decisions.
  double tour_goal_covered_min_s = 0.5;
  /// iii) "a predefined time interval" (not given): replan at least this often, sim s
  /// (chosen: 3 s, a few decisions per room at v_A = 1 m/s).
  double interval_s = 3.0;
  /// After a decision that produced no trajectory, wait this long before deciding again, sim s
  /// (chosen: the map grows by ~10 scans meanwhile).
  double retry_interval_s = 1.0;
  /// Replan from the real state when the body is this far from the trajectory's setpoint, m
  /// (chosen: a metre, far beyond the controllers' tracking error of a few cm,
  /// tests/vehicle/controller_test.cpp).
  double divergence_m = 1.0;
  /// A landing diverges too (chosen, issue 12): while the plan has the vehicle on its wheels
  /// and it is still in the air, the body below the surface it is to land on (by more than the
  /// wheel radius, the body's half height, and one map cell, the surface's quantization; not
  /// the xy distance: the drive after a landing runs ahead of a descent that slows near the
  /// ground). The
  /// controller lands straight down wherever it is: a landing begun under a slab's edge
  /// (parking_garage scene seed 2, bm-mcts E300/T600 seed 1, its way home struck the slab's
  /// underside) came down on the floor below and ran dry there. Off: only a setpoint in the
  /// vehicle's own modality is compared.
  bool landing_divergence = true;
  /// Goals the motion planner could not reach, tried per decision before holding still and
  /// waiting for the map (chosen). A failed goal's viewpoint is never chosen again.
  int max_motion_failures = 4;
  /// A goal the robot reached (within reached_goal_m, sensor to viewpoint, when its trajectory
  /// finished) is never offered again (chosen, issue 12: FUEL's dormant frontiers; without it a
  /// viewpoint whose cluster it cannot see is chosen again and again).
  bool drop_reached_goals = true;
  double reached_goal_m = 0.3;

  void validate() const;

  template <class Visitor>
  void visit(Visitor&& v) {
    v("goal_covered_fraction", goal_covered_fraction, "Supp. 4 i (\"more than half\")");
    v("goal_covered_min_s", goal_covered_min_s, "chosen (issue 12; not in the paper): trigger i) only after this, s");
    v("tour_goal_covered_min_s", tour_goal_covered_min_s, "FUEL's replan_thresh2: the same for fuel (a global tour), s");
    v("interval_s", interval_s, "Supp. 4 iii (interval not given; chosen 3 s)");
    v("retry_interval_s", retry_interval_s, "chosen: retry after a decision without trajectory");
    v("divergence_m", divergence_m, "chosen: replan when tracking diverges (issue 5)");
    v("landing_divergence", landing_divergence,
      "chosen (issue 12): a landing below its surface is a divergence");
    v("max_motion_failures", max_motion_failures, "chosen: unreachable goals tried per decision");
    v("drop_reached_goals", drop_reached_goals, "chosen (issue 12): a goal reached is never offered again");
    v("reached_goal_m", reached_goal_m, "chosen: a goal this close when its trajectory ends is reached, m");
  }
};

/// The exit mechanism's return home (Supp. 4 ii: "conservative estimates"; the paper gives no
/// numbers). Take-off and landing times come from vehicle::VehicleParams (one source).
struct ReturnPolicy {
  /// Factor on the estimated time and energy of the route home (ReturnSafety::factor; chosen:
  /// without it large_two_story at E = 900 ran dry 5.6 m short of home, 2026-12-12). A route
  /// home with a flown stretch also pays one take-off and one landing
  /// (VehicleParams::transition_time_s() each, at P_A).
  double factor = 1.25;
  /// Each leg home in the cheapest feasible modality (issue 12): a flown run over one connected
  /// ground segment is priced rolled when that strains the tighter budget less. false: every
  /// stretch in the modality the robot used there (the literal recorded return).
  bool roll_rollable_flights = true;
  /// ... and the whole route flown (one take-off, one landing) when that strains the tighter
  /// budget less: where time binds a stretch rolled out is flown home at twice the speed
  /// (issue 12 item 4, "the cheapest modality feasible there"). Experiment: over every scene's
  /// cells at 10 seeds -0.004 (-0.009 .. +0.002), the time-tight cells lose (README
  /// "Decision-layer variants"). false: rolled stretches priced rolled.
  bool fly_rolled_legs_when_faster = false;
  /// The planner decides with the remaining budgets less one take-off and one landing
  /// (VehicleParams::takeoff_time_s + landing_time_s, at P_A): eq. (3)-(4) price neither, and a
  /// flight started with its bare cost in hand cannot land again (chosen: without it two_rooms
  /// at E = 150 ran dry in the air 1 m from home).
  bool reserve_transitions = true;
  /// ... held back only when the robot flies or the decision would take off (chosen, issue
  /// 12 item 4: a rolling robot's way home already prices each flight on it with a take-off
  /// and a landing, and the fixed 4 s reserve, 28 energy at P_A, kept s6-extreme's robot,
  /// E = 25, on its pad). false: held back at every decision.
  bool reserve_only_to_fly = true;
  /// Near the end (the planner's estimated slack home below this, s, or this many seconds of
  /// P_A in energy) every decision also plans the real ways home (least energy and fastest) and
  /// returns when neither fits what is left with the margin below. Chosen: the estimate alone
  /// let tight-time runs end 2-10% over T (2026-12-12).
  double exact_home_window_s = 20.0;
  /// The return check reruns before the slack home can be gone, but not more often than this,
  /// s (each check is a planner decision). The slack shrinks by at most 2 s per second, so this
  /// may cost up to twice as much slack; margin_s covers it.
  double min_budget_check_s = 0.5;
  /// Margin on a planned way home for tracking (the controllers lag and brake): x factor, plus
  /// this many seconds (and seconds of P_A in energy). Chosen.
  double margin_factor = 1.1;
  double margin_s = 1.0;
  /// The planned way home's time also keeps what the return check's shortest interval can
  /// cost, 2 x min_budget_check_s, on top of margin_s (which then covers tracking alone): a
  /// slack under it may be gone before the next check (two_story_house scene seed 5, ugv-only
  /// E400/T300: slack 0.09 s at one check, -1.42 s at the next, home 0.8 s after T). Time
  /// only: energy's margin_s in seconds of P_A already exceeds a rolling robot's loss. Chosen.
  bool check_interval_allowance = true;
  /// Ways home planned at most this often before the vehicle holds where it is (chosen).
  int max_home_attempts = 20;
  /// When the planner returns for the budget (its conservative way home, Supp. 4 ii, no longer
  /// fits), the real way home is planned first; while that fits with the margin above, the
  /// planner decides again with it as the way home from here (ExplorationState::home_planned),
  /// and the exact return rule brings the robot back once it no longer fits (issue 12 item 4:
  /// the estimate, x factor plus a take-off and landing per flight, sent uav-only home from
  /// the large house's case 2 with 16.5 of its 100 s unused). Chosen.
  bool plan_before_return = true;
  /// A vehicle that may only roll, returning because no group was within reach while it was in
  /// the air (single_path_elevated and one_way: the preset flight ends over floor its camera
  /// has not seen, so no rolling path is known), decides again once the return has landed it.
  /// Chosen: a UGV-only system starts on the floor; ours is put in the air by the preset.
  bool redecide_on_landing = true;
  /// A rolling robot's plan to a goal that takes off although the decision rolled there (the
  /// estimate found a rolling path; the inflated map does not let the wheels through) was
  /// decided without the reserve of reserve_only_to_fly: near the end (the slack home under
  /// that reserve) the goal's plan and the real way home from its end must fit together (with
  /// margin_factor and margin_s), else the goal is out of reach and the next one is tried. false: it is flown
  /// to, and the slack home can drop by both transitions at once (one_way E300/T300 at 400
  /// iterations, seed 3: dry 0.5 energy short of home).
  bool reserve_unforeseen_flight = true;
  /// The same check for a goal the decision flies to, from the ground or in the air (chosen,
  /// issue 12): the transition reserve covers the take-off and landing, not the estimate of the
  /// way home from the goal, and a real way home from the air can cost more than the estimate
  /// (it flies on to where it can land). single_path_elevated scene seed 2, bm-mcts E300/T400
  /// seed 2 (with stack.ground.measured_step_heights): 1 m from an aerial goal, its real way
  /// home was 79 energy from the ground and 105 once it had taken off, 101 left: it ran dry 1 m
  /// from home. false: only goals the decision rolls to are checked.
  bool check_foreseen_flight = true;
  /// The two checks above run while the energy slack home is under exact_home_window_s
  /// seconds of P_A (where the real ways home are planned anyway) instead of under the take-off
  /// and landing reserve; the time slack still under the reserve. Chosen (issue 12): a take-off
  /// and landing take longer than the reserve's two switch times (parking_garage scene seed 7,
  /// ugv-cross E100/T600: a rolled goal 1.1 m ahead whose plan took off with 38 energy of slack
  /// over the way home, above the 28 of the reserve; 2.1 s of climb and a 4.6 s landing back:
  /// dry 2 m from home). false: only under the reserve.
  bool check_flights_in_energy_window = true;
  /// A return that finds no way home in the known map (the motion planner's search ends
  /// without a path) goes, instead of holding, where a way there is most likely to open: a
  /// rolling robot to the place nearest home where it looks at floor it has not seen, else the
  /// reachable viewpoint nearest home; it plans home again on arriving and at every replan
  /// interval on the way (Explorer::seek_way_home). Chosen (issue 12): a preset flight
  /// lands ugv-only beyond floor its camera never saw from close by (single_path_elevated,
  /// scene seed 3), and it held there until the run's time limit. false: hold and retry.
  bool seek_way_home = true;
  /// Near the end (within exact_home_window_s of slack), a way home that the motion planner
  /// cannot plan in the known map is not relied on: the robot returns then, seeking one
  /// (seek_way_home), while the estimate's slack still lasts, instead of exploring on until
  /// the estimate alone says go. Chosen (issue 12): the estimate prices a route through floor
  /// the map has not seen as if it were known; single_path_elevated scene seed 3, ugv-only
  /// E2000/T100 seeds 1, 3, 4 returned on the estimate (44 s) with no planned way home since
  /// 17 s before, sought it for 25 s and were home 6-8 s after T. false: the estimate's slack
  /// rules until a way home is planned.
  bool unplanned_way_home_returns = true;
  /// A place sought for a way home (seek_way_home), once reached, is planned home from after
  /// replan.retry_interval_s since the last plan, not replan.interval_s: the look it went for
  /// is in the map on arrival. Chosen (issue 12): single_path_elevated scene seed 3, ugv-only
  /// E2000/T100 seed 1 stood at each reached lookout until the 3 s interval ran out and came home
  /// 9.5 s after T. false: the replan interval.
  bool replan_on_seek_arrival = true;
  /// Near the end the fastest way home is planned too whenever time is the tighter slack of the
  /// least-energy one, and the slack that leaves more is the one explored on (Supp. 4 ii brings the
  /// robot home within both budgets); a return then rolls only where rolling fits the time left
  /// with the tracking margin, else flies. Experiment (issue 12): the large house's case 2 (seed
  /// 1) stopped exploring with 30.6 s and 311 energy left, priced by its 28 s rolled way home,
  /// when flying home took about 12 s; with it the robot flies home but explores no longer (its
  /// groups' recorded ways home still prune every node), and over every scene's cells at 10
  /// seeds -0.0009 (-0.0028 .. +0.0010). false: the least-energy way whenever it fits, without margin.
  bool fastest_when_time_tighter = false;

  void validate() const;

  template <class Visitor>
  void visit(Visitor&& v) {
    v("factor", factor, "Supp. 4 ii (\"conservative\"; chosen 1.25)");
    v("roll_rollable_flights", roll_rollable_flights, "Supp. 4 ii: legs flown over rollable floor priced rolled (chosen)");
    v("fly_rolled_legs_when_faster", fly_rolled_legs_when_faster, "experiment (issue 12): the route home also priced flown end to end, where that strains the tighter budget less");
    v("reserve_transitions", reserve_transitions,
      "chosen: eq. (3)-(4) price no take-off or landing");
    v("reserve_only_to_fly", reserve_only_to_fly, "chosen (issue 12): the reserve only when flying or taking off");
    v("exact_home_window_s", exact_home_window_s, "chosen: plan the real way home near the end");
    v("min_budget_check_s", min_budget_check_s, "chosen: the return check's shortest interval");
    v("margin_factor", margin_factor, "chosen: tracking margin on a planned way home");
    v("margin_s", margin_s, "chosen: tracking margin on a planned way home, s");
    v("check_interval_allowance", check_interval_allowance,
      "chosen: a planned way home's time also keeps 2 x min_budget_check_s");
    v("max_home_attempts", max_home_attempts, "chosen");
    v("plan_before_return", plan_before_return,
      "chosen (issue 12): plan the real way home before a budget return");
    v("redecide_on_landing", redecide_on_landing,
      "chosen: a rolling-only vehicle returning from the air for no_valid_node decides again once landed");
    v("reserve_unforeseen_flight", reserve_unforeseen_flight,
      "chosen: near the end, a goal whose plan takes off unforeseen needs the transition reserve");
    v("check_foreseen_flight", check_foreseen_flight,
      "chosen (issue 12): near the end, a goal flown to needs a real way home from it too");
    v("check_flights_in_energy_window", check_flights_in_energy_window,
      "chosen (issue 12): the flight checks run within exact_home_window_s of P_A of energy slack, not only under the reserve");
    v("seek_way_home", seek_way_home,
      "chosen (issue 12): with no way home known, go where one may open (unseen floor nearest home, else the viewpoint nearest home)");
    v("unplanned_way_home_returns", unplanned_way_home_returns,
      "chosen (issue 12): near the end, no planned way home means return (and seek one) while the estimate's slack lasts");
    v("replan_on_seek_arrival", replan_on_seek_arrival,
      "chosen (issue 12): a place sought for a way home is planned home from on arrival (after the retry interval)");
    v("fastest_when_time_tighter", fastest_when_time_tighter,
      "experiment (issue 12): near the end, the fastest way home when time is the tighter slack; a return rolls only where that fits with the margin");
  }
};

/// Everything the explorer is configured with (the vehicle's physics come separately, from
/// vehicle::VehicleParams, and so do the planner's seed and the budgets: they are the run's).
struct ExplorerOptions {
  ExplorationStackOptions stack;
  PlannerCommonOptions planner;  ///< shared by every planner
  BmMctsOptions bm_mcts;         ///< also `uav-only`, `ugv-only`, `ugv-cross`
  TspOptions tsp;
  FuelOptions fuel;
  MotionPlannerOptions motion;
  ReplanOptions replan;
  ReturnPolicy ret;
  /// The home station is a known pad of this radius (ExplorationStack::assume_known_pad), m
  /// (chosen: the terrestrial FoV meets the floor about 1 m ahead).
  double home_pad_radius_m = 1.0;
  /// Free space assumed above the pad, m: above the 0.5 m take-off height, so a take-off cell
  /// is known at home (chosen).
  double home_pad_clearance_m = 1.0;

  /// Throws std::invalid_argument naming the first bad value.
  void validate() const;

  template <class Visitor>
  void visit(Visitor&& v) {
    v("stack", stack, "the exploration stack (Sec. IV, Supp. 1-3)");
    v("planner", planner, "shared by every planner (Sec. V, Supp. 9)");
    v("bm_mcts", bm_mcts, "BM-MCTS (Sec. V); also uav-only, ugv-only, ugv-cross");
    v("tsp", tsp, "the tsp baseline (Supp. 8.2)");
    v("fuel", fuel, "the fuel baseline (Supp. 8.2)");
    v("motion", motion, "the bimodal motion planner (Sec. VI, Supp. 2)");
    v("replan", replan, "replanning triggers (Supp. 4)");
    v("return", ret, "the return home (Supp. 4 ii)");
    v("home_pad_radius_m", home_pad_radius_m, "chosen: the home station is a known pad");
    v("home_pad_clearance_m", home_pad_clearance_m, "chosen: free space known above the pad");
  }
};

}  // namespace tabv::algorithms
