#pragma once
// The one small planner interface (issue 4, ARCHITECTURE.md): from the exploration state and
// the remaining budget, decide the next goal or the return home.

#include <Eigen/Core>
#include <optional>
#include <span>
#include <string_view>

#include "algorithms/cost/path_estimator.hpp"
#include "algorithms/planner/decision.hpp"
#include "algorithms/viewpoint/viewpoint.hpp"
#include "vehicle/model.hpp"

namespace tabv::algorithms {

/// What the robot knows when it decides. Views only: the caller owns everything and keeps it
/// alive during decide().
struct ExplorationState {
  std::span<const ViewpointGroup> groups;  ///< one per frontier cluster (Sec. IV-A)
  ViewPose robot;                          ///< current pose
  vehicle::Modality robot_modality = vehicle::Modality::kTerrestrial;
  Eigen::Vector3d home = Eigen::Vector3d::Zero();  ///< p_H (the estimator's home, too)
  const PathEstimator* paths = nullptr;            ///< the path-estimate service (required)
  Budget total;                                    ///< E_all and T_all (Sec. III)
  /// The goal the robot is on its way to (the previous decision's), if it has not reached it:
  /// a planner may keep it rather than turn away for a marginally better one (issue 12).
  std::optional<Viewpoint> current_goal;
  /// The frontier (FrontierCluster::track) the current goal's cluster continues; -1: unknown.
  int current_goal_track = -1;
  /// The real way home from the robot (a planned trajectory with its tracking margins), when
  /// the executive has planned one: it replaces the conservative estimate as the robot's way
  /// home (DecisionContext::robot_return; the groups' ways home stay estimates).
  std::optional<Cost> home_planned;
  /// The executive plans the real way home before the robot could miss it (Explorer's exact
  /// return rule): the groups' ways home are then priced as estimated, without ReturnSafety's
  /// factor (eq. (9) as the paper writes it; the factor is Supp. 4 ii's margin on a return
  /// that nothing else would check).
  bool home_guarded = false;
  /// The map's volume not yet observed, m^3 (cells neither free nor occupied in the map's box):
  /// what PlannerCommonOptions::unexplored_rate_m3_per_m prices.
  double unknown_volume_m3 = 0.0;

  /// Throws std::invalid_argument for a missing estimator or non-positive total budgets.
  void validate() const;
};

/// A decision-making method: BM-MCTS (Sec. V) or a baseline (Supp. 8). Not thread-safe; a
/// planner keeps its seeded generator across decisions, so a run's decisions depend only on
/// the seed and the states it is given.
class Planner {
 public:
  virtual ~Planner() = default;

  /// The registry name (`bm-mcts`, `nbv`, ...).
  [[nodiscard]] virtual std::string_view name() const = 0;

  /// Decide from `state` with `remaining` energy and time. Throws std::invalid_argument for
  /// an invalid state (ExplorationState::validate).
  [[nodiscard]] virtual Decision decide(const ExplorationState& state, const Budget& remaining) = 0;
};

}  // namespace tabv::algorithms
