#include "algorithms/viewpoint/yaw_optimizer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace tabv::algorithms {
namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kSlackRad = 1e-9;
}  // namespace

double wrap_angle(double rad) {
  if (rad > -kPi && rad <= kPi) return rad;  // the common case, exact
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
  // Candidates k = 0, +1, -1, +2, -2, ... until the circle is covered once: k in [k_min,
  // k_max]. Rather than testing every (yaw, window) pair, each window adds its weight to the
  // k range it spans (for each of its three 2 pi images); only a range's two end candidates
  // are checked with window_contains, so the scores equal the pairwise test exactly.
  const int count = std::max(1, static_cast<int>(std::ceil(2.0 * kPi / step_rad - 1e-9)));
  const int k_max = count / 2;           // i = count - 1 (odd) or the last +k
  const int k_min = -((count - 1) / 2);  // the last -k
  const auto slots = static_cast<std::size_t>(k_max - k_min + 1);
  // Scores and candidate yaws per k (slot k - k_min); on the stack for the usual steps.
  constexpr std::size_t kStackSlots = 72;  // steps down to 5 deg
  std::array<std::int32_t, kStackSlots> score_stack{};
  std::array<double, kStackSlots> yaw_stack{};
  std::vector<std::int32_t> score_heap;
  std::vector<double> yaw_heap;
  std::int32_t* score = score_stack.data();
  double* yaw = yaw_stack.data();
  if (slots > kStackSlots) {
    score_heap.assign(slots, 0);
    yaw_heap.assign(slots, 0.0);
    score = score_heap.data();
    yaw = yaw_heap.data();
  }
  for (int k = k_min; k <= k_max; ++k)
    yaw[k - k_min] = wrap_angle(reference_yaw_rad + k * step_rad);
  const double inv_step = 1.0 / step_rad;
  std::int32_t everywhere = 0;  // windows holding every yaw
  constexpr double kMargin = 1e-6;
  for (const YawWindow& w : windows) {
    const std::int32_t weight = weights[static_cast<std::size_t>(w.target)];
    if (w.half_width_rad >= kPi) {
      everywhere += weight;
      continue;
    }
    const double centre = wrap_angle(w.azimuth_rad - reference_yaw_rad);
    const double reach = w.half_width_rad + kMargin;
    for (const double shift : {-2.0 * kPi, 0.0, 2.0 * kPi}) {
      // The candidates' offsets k * step lie in [-pi, pi]: an image beyond it holds none.
      if ((shift < 0.0 && centre + reach < kPi) || (shift > 0.0 && centre - reach > -kPi)) continue;
      const int lo =
          std::max(k_min, static_cast<int>(std::ceil((centre + shift - reach) * inv_step)));
      const int hi =
          std::min(k_max, static_cast<int>(std::floor((centre + shift + reach) * inv_step)));
      for (int k = lo; k <= hi; ++k) {
        if ((k == lo || k == hi) && !window_contains(w, yaw[k - k_min])) continue;
        score[k - k_min] += weight;
      }
    }
  }
  YawChoice best{wrap_angle(reference_yaw_rad), -1};
  for (int i = 0; i < count; ++i) {
    const int k = (i % 2 == 1) ? (i + 1) / 2 : -(i / 2);
    const std::int32_t ig = score[k - k_min] + everywhere;
    if (ig > best.ig) best = {yaw[k - k_min], ig};  // strict: earlier (smaller |k|) wins ties
  }
  return best;
}

}  // namespace tabv::algorithms
