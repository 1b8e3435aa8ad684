#include "algorithms/viewpoint/yaw_optimizer.hpp"

#include <cmath>
#include <numbers>

namespace tabv::algorithms {
namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kSlackRad = 1e-9;
}  // namespace

double wrap_angle(double rad) {
  double a = std::fmod(rad + kPi, 2.0 * kPi);
  if (a < 0.0) a += 2.0 * kPi;
  a -= kPi;  // [-pi, pi)
  return a == -kPi ? kPi : a;
}

bool window_contains(const YawWindow& window, double yaw_rad) {
  if (window.half_width_rad >= kPi) return true;
  return std::abs(wrap_angle(yaw_rad - window.azimuth_rad)) <= window.half_width_rad + kSlackRad;
}

YawChoice best_yaw(std::span<const YawWindow> windows, std::span<const std::int32_t> weights,
                   double reference_yaw_rad, double step_rad) {
  // Candidates k = 0, +1, -1, +2, -2, ... until the circle is covered once.
  const int count = std::max(1, static_cast<int>(std::ceil(2.0 * kPi / step_rad - 1e-9)));
  YawChoice best{wrap_angle(reference_yaw_rad), -1};
  for (int i = 0; i < count; ++i) {
    const int k = (i % 2 == 1) ? (i + 1) / 2 : -(i / 2);
    const double yaw = wrap_angle(reference_yaw_rad + k * step_rad);
    std::int32_t ig = 0;
    for (const YawWindow& w : windows)
      if (window_contains(w, yaw)) ig += weights[static_cast<std::size_t>(w.target)];
    if (ig > best.ig) best = {yaw, ig};  // strict: earlier (smaller |k|) wins ties
  }
  return best;
}

}  // namespace tabv::algorithms
