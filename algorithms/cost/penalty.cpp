#include "algorithms/cost/penalty.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace tabv::algorithms {
namespace {

double bounded_exp(double x) { return std::exp(std::min(x, kMaxPenaltyExponent)); }

void require_budget(double total, const char* what) {
  if (!(total > 0.0) || !std::isfinite(total)) {
    throw std::invalid_argument(std::string(what) + " must be positive and finite, got " +
                                std::to_string(total));
  }
}

}  // namespace

void PenaltyParams::validate() const {
  PenaltyParams copy = *this;
  copy.visit([](const char* name, double value, const char*) {
    if (!std::isfinite(value)) {
      throw std::invalid_argument(std::string("penalty parameter ") + name +
                                  " must be finite, got " + std::to_string(value));
    }
  });
}

double kappa_energy(double energy_remaining, double energy_all, const PenaltyParams& p) {
  require_budget(energy_all, "total energy budget E_all");
  return bounded_exp(-p.a1 * energy_remaining / energy_all + p.b1);
}

double kappa_time(double time_remaining_s, double time_all_s, const PenaltyParams& p) {
  require_budget(time_all_s, "total time budget T_all");
  return bounded_exp(-p.a2 * time_remaining_s / time_all_s + p.b2);
}

}  // namespace tabv::algorithms
