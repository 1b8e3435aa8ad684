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
  PlannerTraits traits;
  Factory make;
};

// One line per planner.
constexpr Registration kPlanners[] = {
    {"bm-mcts",
     {ModalitySet::kBimodal, true},
     [](const PlannerOptions& o) -> std::unique_ptr<Planner> {
       return std::make_unique<BmMctsPlanner>("bm-mcts", o.common, o.bm_mcts, ModalitySet::kBimodal,
                                              o.seed);
     }},
    {"nbv",
     {ModalitySet::kBimodal, true},
     [](const PlannerOptions& o) -> std::unique_ptr<Planner> {
       return std::make_unique<NbvPlanner>(o.common);
     }},
    {"tsp",
     {ModalitySet::kBimodal, true},
     [](const PlannerOptions& o) -> std::unique_ptr<Planner> {
       return std::make_unique<TspPlanner>(o.common, o.tsp, o.bm_mcts.gamma_ig);
     }},
    {"uav-only",
     {ModalitySet::kAerialOnly, true},
     [](const PlannerOptions& o) -> std::unique_ptr<Planner> {
       return std::make_unique<BmMctsPlanner>("uav-only", o.common, o.bm_mcts,
                                              ModalitySet::kAerialOnly, o.seed);
     }},
    {"ugv-only",
     {ModalitySet::kTerrestrialOnly, true},
     [](const PlannerOptions& o) -> std::unique_ptr<Planner> {
       return std::make_unique<BmMctsPlanner>("ugv-only", o.common, o.bm_mcts,
                                              ModalitySet::kTerrestrialOnly, o.seed);
     }},
    {"ugv-cross",
     {ModalitySet::kBimodal, true},
     [](const PlannerOptions& o) -> std::unique_ptr<Planner> {
       return std::make_unique<UgvCrossPlanner>(o.common, o.bm_mcts, o.seed);
     }},
    {"fuel",
     {ModalitySet::kAerialOnly, false, true},
     [](const PlannerOptions& o) -> std::unique_ptr<Planner> {
       return std::make_unique<FuelPlanner>(o.common, o.fuel);
     }},
};

}  // namespace

namespace {
const Registration& registration(std::string_view name) {
  for (const Registration& r : kPlanners)
    if (name == r.name) return r;
  std::string known;
  for (const Registration& r : kPlanners) known += std::string(known.empty() ? "" : ", ") + r.name;
  throw std::invalid_argument("unknown planner '" + std::string(name) + "' (known: " + known + ")");
}
}  // namespace

std::unique_ptr<Planner> make_planner(std::string_view name, const PlannerOptions& options) {
  return registration(name).make(options);
}

PlannerTraits planner_traits(std::string_view name) { return registration(name).traits; }

std::vector<std::string> planner_names() {
  std::vector<std::string> names;
  for (const Registration& r : kPlanners) names.emplace_back(r.name);
  return names;
}

}  // namespace tabv::algorithms
