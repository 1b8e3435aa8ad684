#pragma once
// The UGV-cross baseline of Supp. 8.2: a ground robot that flies only when no viewpoint can be
// reached by terrestrial paths.

#include <cstdint>
#include <random>
#include <string_view>

#include "algorithms/planner/bm_mcts_tree.hpp"
#include "algorithms/planner/planner.hpp"
#include "algorithms/planner/planner_options.hpp"

namespace tabv::algorithms {

/// Exit checks of Supp. 4 first. Then BM-MCTS restricted to terrestrial viewpoints and
/// terrestrial motion (unreachable ones are pruned by their infeasible cost); only when that
/// finds no valid node does it fly: to the nearest viewpoint (least aerial time) that needs
/// flight (an aerial viewpoint, or a terrestrial one no terrestrial path reaches) and from
/// which it can still get home (Sec. V-E). The return uses the recorded modality, since the
/// robot may have flown.
class UgvCrossPlanner final : public Planner {
 public:
  UgvCrossPlanner(const PlannerCommonOptions& common, const BmMctsOptions& options,
                  std::uint64_t seed);

  [[nodiscard]] std::string_view name() const override { return "ugv-cross"; }
  [[nodiscard]] Decision decide(const ExplorationState& state, const Budget& remaining) override;

 private:
  PlannerCommonOptions common_;
  BmMctsOptions options_;
  std::mt19937_64 rng_;
};

}  // namespace tabv::algorithms
