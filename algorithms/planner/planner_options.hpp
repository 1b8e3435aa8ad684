#pragma once
// Options every planner shares: the cost model, penalties, normalisation and guidance TSP.

#include <cstdint>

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

struct PlannerCommonOptions {
  VehicleCostParams vehicle;          ///< eq. (3)-(4), PARAMETERS.md "Vehicle and cost model"
  PenaltyParams penalty;              ///< kappa_E, kappa_T, Supp. 9.1
  NormalizationParams normalization;  ///< N(), Supp. 9.2
  GuidanceOptions guidance;           ///< the guidance TSP, Sec. V-C
  IgSource ig_source = IgSource::kVisibleFrontiers;

  /// Throws std::invalid_argument naming the first bad value.
  void validate() const {
    vehicle.validate();
    penalty.validate();
    normalization.validate();
    guidance.validate();
  }
};

}  // namespace tabv::algorithms
