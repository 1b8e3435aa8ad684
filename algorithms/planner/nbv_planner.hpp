#pragma once
// The NBV baseline of Supp. 8.3: the greedy score of Supp. eq. (1) over every candidate
// viewpoint; no look-ahead and no return leg in the score.

#include <string_view>

#include "algorithms/planner/planner.hpp"
#include "algorithms/planner/planner_options.hpp"

namespace tabv::algorithms {

/// G(P) = -N(IG(P)) + kappa_E(E_r(P)) + kappa_T(T_r(P)) (Supp. eq. 1), N over all
/// candidates, E_r and T_r what remains after reaching P from the current pose
/// (../shared/notes/paper-gaps.md "Baselines"); the minimum is the goal. The exit mechanism
/// of Supp. 4 still applies before scoring; viewpoints without a known path are skipped.
class NbvPlanner final : public Planner {
 public:
  explicit NbvPlanner(const PlannerCommonOptions& common);

  [[nodiscard]] std::string_view name() const override { return "nbv"; }
  [[nodiscard]] Decision decide(const ExplorationState& state, const Budget& remaining) override;

 private:
  PlannerCommonOptions common_;
};

}  // namespace tabv::algorithms
