#pragma once
// What every planner derives from one ExplorationState before it decides: the candidate
// viewpoints for its modality set, each group's stand-in pose, the conservative costs home,
// and the cost of a move (eq. 3-4 over the path-estimate service).

#include <limits>
#include <span>
#include <vector>

#include "algorithms/cost/cost_model.hpp"
#include "algorithms/cost/modality_set.hpp"
#include "algorithms/planner/planner.hpp"
#include "algorithms/planner/planner_options.hpp"

namespace tabv::algorithms {

/// How the conservative cost home is estimated.
enum class ReturnModel : std::uint8_t {
  kRecorded,     ///< the topo-graph path, each stretch in its recorded modality (Supp. 4 ii)
  kAerial,       ///< fly the aerial path home (a vehicle that never rolls)
  kTerrestrial,  ///< roll the terrestrial path home (a vehicle that never flies)
};

/// One viewpoint a planner may choose.
struct CandidateViewpoint {
  int group = -1;  ///< index into ExplorationState::groups
  Strategy strategy = Strategy::kAerial;
  int index = -1;  ///< index into the group's strategy set
  const Viewpoint* viewpoint = nullptr;
  CostModality travel = CostModality::kAerial;  ///< the move into it (eq. 7)
  double ig = 0.0;                              ///< IG per PlannerCommonOptions::ig_source
};

/// Views into an ExplorationState: the state (and what it points to) must outlive the context.
class DecisionContext {
 public:
  /// Validates state, remaining budget and options (std::invalid_argument on bad input),
  /// collects the candidates of `set` and the costs home of every group that has any.
  DecisionContext(const ExplorationState& state, const Budget& remaining,
                  const PlannerCommonOptions& options, ModalitySet set, ReturnModel ret);

  [[nodiscard]] const ExplorationState& state() const { return state_; }
  [[nodiscard]] const Budget& remaining() const { return remaining_; }
  [[nodiscard]] const PlannerCommonOptions& options() const { return options_; }
  [[nodiscard]] const CostModel& model() const { return model_; }
  [[nodiscard]] ModalitySet modality_set() const { return set_; }

  [[nodiscard]] std::span<const CandidateViewpoint> candidates() const { return candidates_; }
  /// Groups (indices into state().groups) with at least one candidate, ascending. With
  /// PlannerCommonOptions::skip_unreachable_groups, a group without a feasible way home has
  /// neither candidates nor a place here.
  [[nodiscard]] std::span<const int> active_groups() const { return active_; }
  /// True when the state holds no group with any viewpoint ("no frontier clusters").
  [[nodiscard]] bool no_clusters() const { return no_clusters_; }

  /// The group's stand-in: mean position and yaw of its candidates (Sec. IV-B).
  [[nodiscard]] const ViewPose& group_pose(int group) const { return group_pose_[group]; }
  /// E(G_i, p_H), T(G_i, p_H) from the group's stand-in (Supp. 4 ii, Sec. V-E).
  [[nodiscard]] const Cost& group_return(int group) const { return group_return_[group]; }
  /// The conservative cost home from the robot's pose.
  [[nodiscard]] const Cost& robot_return() const { return robot_return_; }
  /// The conservative cost home from any point, per the return model.
  [[nodiscard]] Cost return_from(const Eigen::Vector3d& p) const;
  /// As return_from; `feasible` says whether a way home is known at all.
  [[nodiscard]] Cost return_from(const Eigen::Vector3d& p, bool& feasible) const;

  /// Eq. (3)-(4) for a move from `from` into candidate `to` in the candidate's modality.
  [[nodiscard]] Cost move(const ViewPose& from, const CandidateViewpoint& to) const;
  /// Eq. (3)-(4) for a move between two poses in modality m (path from the estimator).
  [[nodiscard]] Cost move(const ViewPose& from, const ViewPose& to, CostModality m) const;

  /// A take-off or landing between moves in modalities `from` and `to` (none when they
  /// agree): PlannerCommonOptions::switch_time_s at P_A.
  [[nodiscard]] Cost switch_cost(CostModality from, CostModality to) const;

  /// The turn between two yaws that eq. (3) charges: 0 for a yaw-free sensor.
  [[nodiscard]] double turn(double from_yaw, double to_yaw) const;

  /// The modality of the guidance path: (T+A)/2 for the bimodal set (Sec. V-C), else the
  /// set's only modality.
  [[nodiscard]] CostModality guidance_modality() const;

  /// kappa_E(E_r) and kappa_T(T_r) of Supp. 9.1 over the state's total budgets, the
  /// remainders raised to their physical floors (PlannerCommonOptions::resource_floor) and
  /// lowered by unexplored() (PlannerCommonOptions::unexplored_rate_m3_per_m).
  [[nodiscard]] double kappa_energy(double energy_remaining) const;
  [[nodiscard]] double kappa_time(double time_remaining_s) const;
  /// The least energy and time the robot can have left at the end, whatever it does from now:
  /// E_R - P_max T_R and T_R - E_R / P_min over the set's modalities (-inf when the option is off).
  [[nodiscard]] double energy_floor() const { return energy_floor_; }
  [[nodiscard]] double time_floor_s() const { return time_floor_s_; }
  /// Whether the energy left cannot pay for the set's highest power over all of the time left
  /// (E_R < P_max T_R): energy, not time, may end the episode.
  [[nodiscard]] bool energy_can_bind() const { return energy_can_bind_; }
  /// Whether time can run out before energy: T_R < E_R / P_min (rolling, the cheapest way to
  /// spend a second, would still leave energy when the time is up).
  [[nodiscard]] bool time_can_bind() const { return time_can_bind_; }
  /// The cost of seeing the unknown volume at the option's rate in the guidance modality (zero
  /// when the option is off).
  [[nodiscard]] const Cost& unexplored() const { return unexplored_; }

 private:
  const ExplorationState& state_;
  Budget remaining_;
  PlannerCommonOptions options_;
  CostModel model_;
  ModalitySet set_;
  ReturnModel return_model_;
  bool no_clusters_ = true;
  std::vector<CandidateViewpoint> candidates_;
  std::vector<int> active_;
  std::vector<ViewPose> group_pose_;
  std::vector<Cost> group_return_;
  Cost robot_return_;
  double energy_floor_ = -std::numeric_limits<double>::infinity();
  double time_floor_s_ = -std::numeric_limits<double>::infinity();
  Cost unexplored_;
  bool energy_can_bind_ = false;
  bool time_can_bind_ = true;
};

/// The plan step for candidate `c` reached with E_R = `energy`, T_R = `time_s`, moving in
/// `travel`.
[[nodiscard]] PlannedStep planned_step(const DecisionContext& ctx, const CandidateViewpoint& c,
                                       double energy, double time_s, CostModality travel);

/// vehicle::Modality of a terrestrial or aerial cost modality (kAverage maps to aerial).
[[nodiscard]] vehicle::Modality to_vehicle_modality(CostModality m);
[[nodiscard]] CostModality to_cost_modality(vehicle::Modality m);

}  // namespace tabv::algorithms
