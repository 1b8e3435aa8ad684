#include "algorithms/cost/cost_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace tabv::algorithms {

const char* to_string(CostModality m) {
  switch (m) {
    case CostModality::kTerrestrial:
      return "T";
    case CostModality::kAerial:
      return "A";
    case CostModality::kAverage:
      return "(T+A)/2";
  }
  return "?";
}

void VehicleCostParams::validate() const {
  VehicleCostParams copy = *this;
  copy.visit([](const char* name, double value, const char*) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      throw std::invalid_argument(std::string("vehicle cost parameter ") + name +
                                  " must be positive and finite, got " + std::to_string(value));
    }
  });
}

double yaw_difference(double a_rad, double b_rad) {
  double d = std::fmod(std::abs(a_rad - b_rad), 2.0 * std::numbers::pi);
  return d > std::numbers::pi ? 2.0 * std::numbers::pi - d : d;
}

CostModel::CostModel(const VehicleCostParams& params) : params_(params) { params_.validate(); }

// Sec. IV-B: the average modality (T+A)/2 has v = (v_T + v_A)/2 and P = (P_T + P_A)/2; we
// average the yaw rates the same way.
double CostModel::power(CostModality m) const {
  switch (m) {
    case CostModality::kTerrestrial:
      return params_.power_terrestrial;
    case CostModality::kAerial:
      return params_.power_aerial;
    case CostModality::kAverage:
      if (params_.mean_cost_average)  // (P_T / v_T + P_A / v_A) / (1 / v_T + 1 / v_A)
        return (params_.power_terrestrial / params_.speed_terrestrial_mps +
                params_.power_aerial / params_.speed_aerial_mps) /
               (1.0 / params_.speed_terrestrial_mps + 1.0 / params_.speed_aerial_mps);
      return 0.5 * (params_.power_terrestrial + params_.power_aerial);
  }
  return 0.0;
}

double CostModel::speed_mps(CostModality m) const {
  switch (m) {
    case CostModality::kTerrestrial:
      return params_.speed_terrestrial_mps;
    case CostModality::kAerial:
      return params_.speed_aerial_mps;
    case CostModality::kAverage:
      if (params_.mean_cost_average)
        return 2.0 / (1.0 / params_.speed_terrestrial_mps + 1.0 / params_.speed_aerial_mps);
      return 0.5 * (params_.speed_terrestrial_mps + params_.speed_aerial_mps);
  }
  return 0.0;
}

double CostModel::yaw_rate_radps(CostModality m) const {
  switch (m) {
    case CostModality::kTerrestrial:
      return params_.yaw_rate_terrestrial_radps;
    case CostModality::kAerial:
      return params_.yaw_rate_aerial_radps;
    case CostModality::kAverage:
      if (params_.mean_cost_average)
        return 2.0 / (1.0 / params_.yaw_rate_terrestrial_radps + 1.0 / params_.yaw_rate_aerial_radps);
      return 0.5 * (params_.yaw_rate_terrestrial_radps + params_.yaw_rate_aerial_radps);
  }
  return 0.0;
}

double CostModel::time_s(double length_m, double dyaw_rad, CostModality m) const {
  return std::max(length_m / speed_mps(m), std::abs(dyaw_rad) / yaw_rate_radps(m));
}

Cost CostModel::move(double length_m, double dyaw_rad, CostModality m) const {
  const double t = time_s(length_m, dyaw_rad, m);
  return {t, power(m) * t};
}

}  // namespace tabv::algorithms
