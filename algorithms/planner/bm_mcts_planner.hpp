#pragma once
// BM-MCTS as a planner (Sec. V), and its modality-restricted variants of Supp. 8.2
// (`uav-only`, `ugv-only`), which reuse the same machinery over a smaller modality set.

#include <cstdint>
#include <random>
#include <string>

#include "algorithms/planner/bm_mcts_tree.hpp"
#include "algorithms/planner/planner.hpp"
#include "algorithms/planner/planner_options.hpp"

namespace tabv::algorithms {

/// Exit checks of Supp. 4, then Alg. 1 over `ctx`, then the decision: the root's best child
/// is the goal, the best branch the planned sequence; no root child = no valid node.
/// `guidance_order`, when given: in, the previous decision's guidance order by track
/// (BmMctsOptions::carry_guidance_order); out, this decision's (unchanged when it built none
/// or the option is off).
[[nodiscard]] Decision bm_mcts_decide(const DecisionContext& ctx, const BmMctsOptions& options,
                                      std::mt19937_64& rng,
                                      std::vector<int>* guidance_order = nullptr);

class BmMctsPlanner final : public Planner {
 public:
  /// `set` restricts the viewpoints and motions; the return model follows it (bimodal: the
  /// topo-graph's recorded modality; aerial-only: fly; terrestrial-only: roll).
  BmMctsPlanner(std::string name, const PlannerCommonOptions& common, const BmMctsOptions& options,
                ModalitySet set, std::uint64_t seed);

  [[nodiscard]] std::string_view name() const override { return name_; }
  [[nodiscard]] Decision decide(const ExplorationState& state, const Budget& remaining) override;

 private:
  std::string name_;
  PlannerCommonOptions common_;
  BmMctsOptions options_;
  ModalitySet set_;
  std::mt19937_64 rng_;
  std::vector<int> guidance_order_;  ///< the last decision's guidance order, by track
};

/// The return model a modality set implies.
[[nodiscard]] ReturnModel return_model_for(ModalitySet set);

}  // namespace tabv::algorithms
