#pragma once
// Options every planner shares: the cost model, penalties, normalisation and guidance TSP.

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "algorithms/cost/cost_model.hpp"
#include "algorithms/cost/normalization.hpp"
#include "algorithms/cost/penalty.hpp"
#include "algorithms/planner/guidance_costs.hpp"

namespace tabv::algorithms {

/// Which number a viewpoint contributes as IG (../shared/notes/paper-gaps.md "Viewpoints").
enum class IgSource : std::uint8_t {
  kVisibleFrontiers,  ///< the visible frontier count (Sec. V-C): the paper's reading
  kMarginalGain,      ///< the greedy's marginal gain (Alg. 1): an experiment worth reporting
};

/// How conservative the cost home is (Supp. 4 ii asks for "conservative estimates" and gives no
/// numbers). The estimate is a path length at full speed; a real vehicle accelerates, tracks
/// with a lag, detours around what the topo-graph route cuts, and takes off and lands. The
/// defaults are the paper's bare formula (eq. 3-4 over the route); the closed-loop episode uses
/// the explorer's ReturnPolicy (x1.25, the rolled legs; explorer_options.hpp).
struct ReturnSafety {
  /// Factor on the estimated time and energy of the route home. Every flight on the route also
  /// pays a take-off and a landing of PlannerCommonOptions::switch_time_s each.
  double factor = 1.0;
  /// kRecorded returns: also price the route with its flights over rollable floor rolled, and
  /// take whichever strains the tighter budget less (ReturnLegs). false: the recorded modalities.
  bool roll_where_possible = false;
  /// kRecorded returns: also price the whole route flown (one take-off and one landing), and
  /// take whichever strains the tighter budget least (a stretch rolled out is flown home where
  /// time binds; issue 12). false: only the recorded and the rolled variants.
  bool fly_where_faster = false;

  void validate() const;
};

struct PlannerCommonOptions {
  VehicleCostParams vehicle;          ///< eq. (3)-(4), PARAMETERS.md "Vehicle and cost model"
  PenaltyParams penalty;              ///< kappa_E, kappa_T, Supp. 9.1
  NormalizationParams normalization;  ///< N(), Supp. 9.2
  GuidanceOptions guidance;           ///< the guidance TSP, Sec. V-C
  IgSource ig_source = IgSource::kVisibleFrontiers;
  ReturnSafety return_safety;  ///< E(G_i, p_H), T(G_i, p_H) of Supp. 4 ii
  /// The sensor sees all around (the 360 deg LiDAR): a viewpoint's yaw does not matter, so
  /// the dyaw / omega_M term of eq. (3) is dropped (every yaw sees the same).
  bool yaw_free = false;
  /// Time of one take-off or landing at P_A, s, charged on a move whose modality differs from
  /// the one before it (the robot's, or the parent node's). 0: eq. (3)-(4) as in the paper,
  /// which prices none; the closed-loop episode sets the vehicle's real transition time.
  double switch_time_s = 0.0;
  /// Leave out of the decision every group the robot could not come home from in the planner's
  /// modalities (an infeasible E(G_i, p_H), Supp. 4 ii: e.g. a ground cluster behind a door the
  /// wheels do not fit through, for a planner that only rolls), or not reach from where it is in
  /// the guidance path's modality. Eq. (9) prunes each of its viewpoints anyway (an infeasible
  /// move or way home); left in, it is one more stop of every guidance path (Sec. V-C), whose
  /// infeasible legs (~1e6 s) saturate kappa_E and kappa_T for every child alike, so that G ties
  /// and the decision falls to the tie-break. false: every group with a viewpoint takes part.
  bool skip_unreachable_groups = true;
  /// Price E_r and T_r no lower than physics allows (an experiment, issue 12; the paper is
  /// silent on a guidance path that cannot be travelled within the other budget): no modality
  /// draws more than the set's highest power, so the energy left at the end is at least
  /// E_R - P_max T_R; every second draws at least the lowest power, so the time left is at
  /// least T_R - E_R / P_min (DecisionContext). A budget that cannot bind then costs every node
  /// the same instead of the price of a tour it could not fly in time (large house E800/T100 at
  /// 60 s: E_r -229 from a 33-cluster tour, kappa_E 48-56 against kappa_T 17, so the robot landed
  /// in a time-tight cell, where flying all of the 36 s left still leaves 100). Off: over every
  /// scene's cells it changes coverage by -0.004 (-0.008 .. +0.001; README "Decision-layer
  /// variants"): eq. (5b) over the estimates as they come.
  bool resource_floor = false;
  /// Price the space not yet seen (an experiment, issue 12; Supp. 10 i names the tree's
  /// "locally myopic resource estimation" as its limit): E_r and T_r are lowered by the cost of
  /// seeing the map's unknown volume (ExplorationState::unknown_volume_m3) at this many m^3 of
  /// new space per metre travelled, at the guidance path's speed and power (DecisionContext).
  /// A constant for the decision, so it steepens kappa_E by exp(a1 E_f / E_all) and kappa_T by
  /// exp(a2 T_f / T_all): the budget the unseen building would exhaust first weighs most from
  /// the first decision on, not once the known clusters' tour has used it up. 0: off (eq. (8)
  /// prices the known clusters only): over every scene's cells it changes coverage by -0.012
  /// (-0.035 .. +0.011) at 17 m^3/m and +0.005 (-0.016 .. +0.025) at 50 (README "Decision-layer
  /// variants").
  double unexplored_rate_m3_per_m = 0.0;
  /// (T+A)/2 read as the mean of the two modalities' time and energy per metre
  /// (VehicleCostParams::mean_cost_average; an experiment, issue 12). false: the mean speed and
  /// power (Sec. IV-B's reading so far).
  bool mean_cost_average = false;

  /// The options a run may set (`tabvbench options`). Not listed: `vehicle` (from
  /// vehicle::VehicleParams), `return_safety` (the explorer's ReturnPolicy and the vehicle's
  /// transition time), `yaw_free` (from the sensor) and `switch_time_s` (the vehicle's): the
  /// explorer fills them, so each has one source.
  template <class Visitor>
  void visit(Visitor&& v) {
    v("penalty", penalty, "kappa_E, kappa_T (Supp. 9.1)");
    v("normalization", normalization, "N() (Supp. 9.2)");
    v("guidance", guidance, "the guidance TSP (Sec. V-C)");
    v("ig_source", ig_source,
      "IG of a viewpoint: visible_frontiers (Sec. V-C) or marginal_gain (Alg. 1)");
    v("skip_unreachable_groups", skip_unreachable_groups,
      "chosen (issue 12): groups with no feasible way home take no part in a decision");
    v("resource_floor", resource_floor,
      "experiment (issue 12): E_r, T_r priced no lower than E_R - P_max T_R and T_R - E_R / P_min");
    v("mean_cost_average", mean_cost_average,
      "experiment (issue 12): (T+A)/2 as the mean of the two modalities' time and energy per metre");
    v("unexplored_rate_m3_per_m", unexplored_rate_m3_per_m,
      "experiment (issue 12): E_r, T_r lowered by the cost of seeing the unknown volume at this "
      "rate, m^3 per m (0: off)");
  }

  /// Throws std::invalid_argument naming the first bad value.
  void validate() const {
    if (!(switch_time_s >= 0.0)) throw std::invalid_argument("switch_time_s must be >= 0");
    return_safety.validate();
    vehicle.validate();
    penalty.validate();
    normalization.validate();
    guidance.validate();
    if (!(unexplored_rate_m3_per_m >= 0.0) || !std::isfinite(unexplored_rate_m3_per_m))
      throw std::invalid_argument("unexplored_rate_m3_per_m must be finite and >= 0");
  }
};

}  // namespace tabv::algorithms
