#include "algorithms/cost/normalization.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tabv::algorithms {

void NormalizationParams::validate() const {
  if (!(epsilon >= 0.0 && epsilon < 1.0)) {
    throw std::invalid_argument("normalization epsilon must be in [0, 1), got " +
                                std::to_string(epsilon));
  }
  if (!(dead_zone >= 0.0) || !std::isfinite(dead_zone)) {
    throw std::invalid_argument("normalization dead_zone must be >= 0, got " +
                                std::to_string(dead_zone));
  }
}

Normalizer::Normalizer(double min_value, double max_value, const NormalizationParams& params)
    : min_(min_value),
      range_(max_value - min_value),
      epsilon_(params.epsilon),
      dead_(std::abs(max_value - min_value) <= params.dead_zone) {}

Normalizer Normalizer::over(std::span<const double> values, const NormalizationParams& params) {
  if (values.empty()) return Normalizer(0.0, 0.0, params);
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  return Normalizer(*lo, *hi, params);
}

double Normalizer::operator()(double x) const {
  if (dead_) return 0.5;
  return epsilon_ + (1.0 - epsilon_) * (x - min_) / range_;
}

}  // namespace tabv::algorithms
