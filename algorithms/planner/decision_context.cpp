#include "algorithms/planner/decision_context.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "algorithms/cost/penalty.hpp"

namespace tabv::algorithms {
namespace {

void require_finite(double v, const char* what) {
  if (!std::isfinite(v)) {
    throw std::invalid_argument(std::string(what) + " must be finite, got " + std::to_string(v));
  }
}

}  // namespace

void ExplorationState::validate() const {
  if (paths == nullptr) throw std::invalid_argument("exploration state: no path estimator");
  if (!(total.energy > 0.0) || !std::isfinite(total.energy)) {
    throw std::invalid_argument("exploration state: total energy budget E_all must be > 0, got " +
                                std::to_string(total.energy));
  }
  if (!(total.time_s > 0.0) || !std::isfinite(total.time_s)) {
    throw std::invalid_argument("exploration state: total time budget T_all must be > 0, got " +
                                std::to_string(total.time_s));
  }
  if (!robot.position.allFinite() || !std::isfinite(robot.yaw_rad)) {
    throw std::invalid_argument("exploration state: robot pose is not finite");
  }
}

vehicle::Modality to_vehicle_modality(CostModality m) {
  return m == CostModality::kTerrestrial ? vehicle::Modality::kTerrestrial
                                         : vehicle::Modality::kAerial;
}

CostModality to_cost_modality(vehicle::Modality m) {
  return m == vehicle::Modality::kTerrestrial ? CostModality::kTerrestrial : CostModality::kAerial;
}

PlannedStep planned_step(const DecisionContext& ctx, const CandidateViewpoint& c, double energy,
                         double time_s, CostModality travel) {
  PlannedStep step;
  step.group_index = c.group;
  step.cluster_id = ctx.state().groups[c.group].cluster_id;
  step.strategy = c.strategy;
  step.viewpoint_index = c.index;
  step.viewpoint = *c.viewpoint;
  step.travel_modality = to_vehicle_modality(travel);
  step.energy_at_arrival = energy;
  step.time_at_arrival_s = time_s;
  return step;
}

DecisionContext::DecisionContext(const ExplorationState& state, const Budget& remaining,
                                 const PlannerCommonOptions& options, ModalitySet set,
                                 ReturnModel ret)
    : state_(state),
      remaining_(remaining),
      options_(options),
      model_([&] {
        VehicleCostParams v = options.vehicle;
        v.mean_cost_average = options.mean_cost_average;
        return v;
      }()),
      set_(set),
      return_model_(ret) {
  state.validate();
  options.validate();
  require_finite(remaining.energy, "remaining energy");
  require_finite(remaining.time_s, "remaining time");
  const int n = static_cast<int>(state.groups.size());
  group_pose_.resize(n);
  group_return_.resize(n);
  std::vector<Viewpoint> members;
  for (int g = 0; g < n; ++g) {
    const ViewpointGroup& group = state.groups[g];
    if (!group.empty()) no_clusters_ = false;
    members.clear();
    const std::size_t first_candidate = candidates_.size();
    for (Strategy s : {Strategy::kAerial, Strategy::kHybrid}) {
      if (set == ModalitySet::kAerialOnly && s != Strategy::kAerial) continue;
      if (set == ModalitySet::kTerrestrialOnly && s != Strategy::kHybrid) continue;
      const std::vector<Viewpoint>& vps = group.strategy(s);
      for (int i = 0; i < static_cast<int>(vps.size()); ++i) {
        const Viewpoint& vp = vps[i];
        // AS holds aerial viewpoints by construction; keep only what the set may fly/roll to.
        if (!allows(set, vp.modality)) continue;
        CandidateViewpoint c;
        c.group = g;
        c.strategy = s;
        c.index = i;
        c.viewpoint = &vp;
        c.travel = to_cost_modality(vp.modality);
        c.ig = options.ig_source == IgSource::kMarginalGain ? vp.gain : vp.ig;
        candidates_.push_back(c);
        members.push_back(vp);
      }
    }
    if (members.empty()) continue;
    group_pose_[g] = mean_pose(members);
    bool way_home = true;
    group_return_[g] = return_from(group_pose_[g].position, way_home);
    // Out of reach: no way home, or no path from the robot in the guidance path's modality (a
    // ground cluster behind a narrow door for a decision that only rolls but may fly home).
    if (options.skip_unreachable_groups &&
        (!way_home || !is_feasible_length(state.paths->length(
                          state.robot.position, group_pose_[g].position, guidance_modality())))) {
      candidates_.resize(first_candidate);
      continue;
    }
    active_.push_back(g);
  }
  robot_return_ = state.home_planned ? *state.home_planned : return_from(state.robot.position);
  // Energy is metered at P_M every second in the modality M (vehicle::Meter), so whatever the
  // robot does for the T_R left it spends between P_min T_R and P_max T_R.
  const double pt = options.vehicle.power_terrestrial, pa = options.vehicle.power_aerial;
  const double p_max = set == ModalitySet::kTerrestrialOnly ? pt : std::max(pt, pa);
  const double p_min = set == ModalitySet::kAerialOnly ? pa : std::min(pt, pa);
  energy_can_bind_ = remaining.energy < p_max * remaining.time_s;
  time_can_bind_ = remaining.energy > p_min * remaining.time_s;
  if (options.resource_floor) {
    energy_floor_ = remaining.energy - p_max * std::max(remaining.time_s, 0.0);
    time_floor_s_ = remaining.time_s - std::max(remaining.energy, 0.0) / p_min;
  }
  if (options.unexplored_rate_m3_per_m > 0.0) {
    const CostModality m = guidance_modality();
    unexplored_.time_s = std::max(state.unknown_volume_m3, 0.0) /
                         (options.unexplored_rate_m3_per_m * model_.speed_mps(m));
    unexplored_.energy = model_.energy_for(unexplored_.time_s, m);
  }
}

void ReturnSafety::validate() const {
  if (!(factor >= 1.0) || !std::isfinite(factor))
    throw std::invalid_argument("return_safety.factor must be >= 1, got " + std::to_string(factor));
}

Cost DecisionContext::return_from(const Eigen::Vector3d& p) const {
  bool feasible = true;
  return return_from(p, feasible);
}

Cost DecisionContext::return_from(const Eigen::Vector3d& p, bool& feasible) const {
  const ReturnSafety& safety = options_.return_safety;
  // Supp. 4 ii: a conservative estimate (ReturnSafety): a factor on the route, and a take-off
  // and a landing for every flight on it.
  const double factor = state_.home_guarded ? 1.0 : safety.factor;
  auto conservative = [&](Cost c, int flights) {
    c.time_s *= factor;
    c.energy *= factor;
    c.time_s += 2.0 * flights * options_.switch_time_s;
    c.energy += model_.energy_for(2.0 * flights * options_.switch_time_s, CostModality::kAerial);
    return c;
  };
  switch (return_model_) {
    case ReturnModel::kRecorded: {
      const ReturnLegs legs = state_.paths->return_home(p);
      feasible = legs.feasible;
      if (!legs.feasible) return conservative(return_cost(legs, model_), 1);
      // Each leg in the cheapest feasible modality: the recorded route, or the one that rolls
      // the flights over rollable floor, whichever leaves more of the tighter budget.
      const Cost recorded = conservative(return_cost(legs, model_), legs.flights);
      const Cost rolled = conservative(return_cost(legs, model_, true), legs.rolled_flights);
      auto strain = [&](const Cost& c) {
        return std::max(c.energy / std::max(remaining_.energy, 1e-9),
                        c.time_s / std::max(remaining_.time_s, 1e-9));
      };
      Cost best = safety.roll_where_possible && strain(rolled) < strain(recorded) ? rolled : recorded;
      // The same route flown end to end: the aerial vehicle can follow any stretch it rolled,
      // at twice the speed and 7x the power (eq. 3-4), so where time binds it is the cheaper way.
      if (safety.fly_where_faster && set_ != ModalitySet::kTerrestrialOnly && legs.terrestrial_m > 0.0) {
        const Cost flown = conservative(
            model_.move(legs.terrestrial_m + legs.aerial_m, 0.0, CostModality::kAerial), 1);
        if (strain(flown) < strain(best)) best = flown;
      }
      return best;
    }
    case ReturnModel::kAerial: {
      const double length = state_.paths->length(p, state_.home, CostModality::kAerial);
      feasible = is_feasible_length(length);
      return conservative(model_.move(length, 0.0, CostModality::kAerial), 1);
    }
    case ReturnModel::kTerrestrial: {
      const double length = state_.paths->length(p, state_.home, CostModality::kTerrestrial);
      feasible = is_feasible_length(length);
      return conservative(model_.move(length, 0.0, CostModality::kTerrestrial), 0);
    }
  }
  return {};
}

Cost DecisionContext::move(const ViewPose& from, const CandidateViewpoint& to) const {
  return move(from, to.viewpoint->pose(), to.travel);
}

Cost DecisionContext::move(const ViewPose& from, const ViewPose& to, CostModality m) const {
  const double length = state_.paths->length(from.position, to.position, m);
  return model_.move(length, turn(from.yaw_rad, to.yaw_rad), m);
}

Cost DecisionContext::switch_cost(CostModality from, CostModality to) const {
  if (from == to || options_.switch_time_s <= 0.0) return {};
  return {options_.switch_time_s, model_.energy_for(options_.switch_time_s, CostModality::kAerial)};
}

double DecisionContext::turn(double from_yaw, double to_yaw) const {
  return options_.yaw_free ? 0.0 : yaw_difference(from_yaw, to_yaw);
}

CostModality DecisionContext::guidance_modality() const {
  switch (set_) {
    case ModalitySet::kBimodal:
      return CostModality::kAverage;
    case ModalitySet::kAerialOnly:
      return CostModality::kAerial;
    case ModalitySet::kTerrestrialOnly:
      return CostModality::kTerrestrial;
  }
  return CostModality::kAverage;
}

double DecisionContext::kappa_energy(double energy_remaining) const {
  return algorithms::kappa_energy(std::max(energy_remaining, energy_floor_) - unexplored_.energy,
                                  state_.total.energy, options_.penalty);
}

double DecisionContext::kappa_time(double time_remaining_s) const {
  return algorithms::kappa_time(std::max(time_remaining_s, time_floor_s_) - unexplored_.time_s,
                                state_.total.time_s, options_.penalty);
}

}  // namespace tabv::algorithms
