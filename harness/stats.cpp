#include "harness/stats.hpp"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace tabv::harness {

Summary summarize(const std::vector<double>& values) {
  Summary s;
  s.n = values.size();
  if (s.n == 0) return s;
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / s.n;
  s.ci95_low = s.ci95_high = s.mean;
  if (s.n < 2) return s;
  double ss = 0;
  for (double v : values) ss += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(ss / (s.n - 1));
  const boost::math::students_t t(static_cast<double>(s.n - 1));
  const double half = boost::math::quantile(t, 0.975) * s.std / std::sqrt(static_cast<double>(s.n));
  s.ci95_low = s.mean - half;
  s.ci95_high = s.mean + half;
  return s;
}

SignedRankResult wilcoxon_signed_rank(const std::vector<double>& before,
                                      const std::vector<double>& after) {
  if (before.size() != after.size())
    throw std::invalid_argument("wilcoxon_signed_rank: unpaired samples");
  std::vector<double> d;
  for (std::size_t i = 0; i < before.size(); ++i)
    if (after[i] != before[i]) d.push_back(after[i] - before[i]);
  SignedRankResult r;
  r.n_nonzero = d.size();
  if (d.empty()) return r;
  const std::size_t n = d.size();

  // Mid-ranks of |d|.
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](auto a, auto b) { return std::abs(d[a]) < std::abs(d[b]); });
  std::vector<double> rank(n);
  bool ties = false;
  double tie_term = 0;  // sum of (t^3 - t) over tie groups
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j + 1 < n && std::abs(d[order[j + 1]]) == std::abs(d[order[i]])) ++j;
    const double mid = (i + j) / 2.0 + 1.0;
    for (std::size_t k = i; k <= j; ++k) rank[order[k]] = mid;
    const double t = static_cast<double>(j - i + 1);
    if (t > 1) {
      ties = true;
      tie_term += t * t * t - t;
    }
    i = j + 1;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (d[i] > 0) r.w_plus += rank[i];

  const double max_w = n * (n + 1) / 2.0;
  if (!ties && n <= 30) {
    // Exact null distribution: count subsets of {1..n} by their rank sum.
    const auto top = static_cast<std::size_t>(max_w);
    std::vector<double> count(top + 1, 0.0);
    count[0] = 1;
    for (std::size_t k = 1; k <= n; ++k)
      for (std::size_t w = top; w >= k; --w) count[w] += count[w - k];
    const double total = std::pow(2.0, static_cast<double>(n));
    const auto w = static_cast<std::size_t>(std::llround(r.w_plus));
    const std::size_t lo = std::min(w, top - w);
    double tail = 0;
    for (std::size_t k = 0; k <= lo; ++k) tail += count[k];
    r.p_value = std::min(1.0, 2.0 * tail / total);
    return r;
  }
  const double mean = max_w / 2.0;
  const double var = n * (n + 1.0) * (2.0 * n + 1.0) / 24.0 - tie_term / 48.0;
  if (var <= 0) return r;
  // Continuity correction toward the mean.
  const double z = (std::abs(r.w_plus - mean) - 0.5) / std::sqrt(var);
  const boost::math::normal normal;
  r.p_value =
      std::min(1.0, 2.0 * boost::math::cdf(boost::math::complement(normal, std::max(0.0, z))));
  return r;
}

std::vector<double> holm_adjust(const std::vector<double>& p) {
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return p[a] < p[b]; });
  std::vector<double> adjusted(m);
  double running = 0;
  for (std::size_t i = 0; i < m; ++i) {
    running = std::max(running, std::min(1.0, (m - i) * p[order[i]]));
    adjusted[order[i]] = running;
  }
  return adjusted;
}

}  // namespace tabv::harness
