#include "algorithms/planner/planner_registry.hpp"

#include <stdexcept>

#include "algorithms/planner/bm_mcts_planner.hpp"
#include "algorithms/planner/nbv_planner.hpp"
#include "algorithms/planner/ugv_cross_planner.hpp"

namespace tabv::algorithms {
namespace {

using Factory = std::unique_ptr<Planner> (*)(const PlannerOptions&);

struct Registration {
  const char* name;
  Factory make;
};

// One line per planner.
constexpr Registration kPlanners[] = {
    {"bm-mcts",
     [](const PlannerOptions& o) -> std::unique_ptr<Planner> {
       return std::make_unique<BmMctsPlanner>("bm-mcts", o.common, o.bm_mcts, ModalitySet::kBimodal,
                                              o.seed);
     }},
    {"nbv",
     [](const PlannerOptions& o) -> std::unique_ptr<Planner> {
       return std::make_unique<NbvPlanner>(o.common);
     }},
    {"tsp",
     [](const PlannerOptions& o) -> std::unique_ptr<Planner> {
       return std::make_unique<TspPlanner>(o.common, o.tsp, o.bm_mcts.gamma_ig);
     }},
    {"uav-only",
     [](const PlannerOptions& o) -> std::unique_ptr<Planner> {
       return std::make_unique<BmMctsPlanner>("uav-only", o.common, o.bm_mcts,
                                              ModalitySet::kAerialOnly, o.seed);
     }},
    {"ugv-only",
     [](const PlannerOptions& o) -> std::unique_ptr<Planner> {
       return std::make_unique<BmMctsPlanner>("ugv-only", o.common, o.bm_mcts,
                                              ModalitySet::kTerrestrialOnly, o.seed);
     }},
    {"ugv-cross",
     [](const PlannerOptions& o) -> std::unique_ptr<Planner> {
       return std::make_unique<UgvCrossPlanner>(o.common, o.bm_mcts, o.seed);
     }},
    {"fuel",
     [](const PlannerOptions& o) -> std::unique_ptr<Planner> {
       return std::make_unique<FuelPlanner>(o.common, o.fuel);
     }},
};

}  // namespace

std::unique_ptr<Planner> make_planner(std::string_view name, const PlannerOptions& options) {
  for (const Registration& r : kPlanners)
    if (name == r.name) return r.make(options);
  std::string known;
  for (const Registration& r : kPlanners) known += std::string(known.empty() ? "" : ", ") + r.name;
  throw std::invalid_argument("unknown planner '" + std::string(name) + "' (known: " + known + ")");
}

std::vector<std::string> planner_names() {
  std::vector<std::string> names;
  for (const Registration& r : kPlanners) names.emplace_back(r.name);
  return names;
}

}  // namespace tabv::algorithms
