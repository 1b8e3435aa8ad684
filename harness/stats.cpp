#include "harness/stats.hpp"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace tabv::harness {

namespace {

/// Mid-ranks (1-based) of the pooled values; the tie term sum(t^3 - t) through `tie_term`.
std::vector<double> mid_ranks(const std::vector<double>& v, double& tie_term) {
  const std::size_t n = v.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return v[a] < v[b]; });
  std::vector<double> rank(n);
  tie_term = 0;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j + 1 < n && v[order[j + 1]] == v[order[i]]) ++j;
    for (std::size_t k = i; k <= j; ++k) rank[order[k]] = (i + j) / 2.0 + 1.0;
    const double t = static_cast<double>(j - i + 1);
    tie_term += t * t * t - t;
    i = j + 1;
  }
  return rank;
}

}  // namespace

Summary summarize(const std::vector<double>& values) {
  Summary s;
  s.n = values.size();
  if (s.n == 0) return s;
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / s.n;
  s.ci95_low = s.ci95_high = s.mean;
  if (s.n < 2) return s;
  double ss = 0;
  for (double v : values) ss += (v - s.mean) * (v - s.mean);
  s.var = ss / (s.n - 1);
  s.std = std::sqrt(s.var);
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

  // Mid-ranks of |d|; ties make the null distribution non-integer: the normal approximation.
  std::vector<double> magnitude(n);
  for (std::size_t i = 0; i < n; ++i) magnitude[i] = std::abs(d[i]);
  double tie_term = 0;  // sum of (t^3 - t) over tie groups
  const std::vector<double> rank = mid_ranks(magnitude, tie_term);
  const bool ties = tie_term > 0;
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

namespace {

/// C(n, k) as a double (small arguments).
double choose(std::size_t n, std::size_t k) {
  double c = 1;
  for (std::size_t i = 1; i <= k; ++i) c = c * static_cast<double>(n - k + i) / static_cast<double>(i);
  return c;
}

}  // namespace

RankSumResult mann_whitney_greater(const std::vector<double>& a, const std::vector<double>& b) {
  RankSumResult r;
  const std::size_t na = a.size(), nb = b.size();
  if (na == 0 || nb == 0) return r;
  std::vector<double> pooled = a;
  pooled.insert(pooled.end(), b.begin(), b.end());
  double tie_term = 0;
  const std::vector<double> rank = mid_ranks(pooled, tie_term);
  // U of a from its rank sum: R_a - na (na + 1) / 2 (mid-ranks count a tie as one half).
  const auto u_of = [&](double rank_sum) { return rank_sum - na * (na + 1) / 2.0; };
  double ra = 0;
  for (std::size_t i = 0; i < na; ++i) ra += rank[i];
  r.u = u_of(ra);
  const std::size_t n = na + nb;
  if (choose(n, na) <= 200000) {
    // Every split of the pooled ranks into na and nb is equally likely under H0: count those
    // whose U is at least ours (a 1e-9 tolerance: mid-ranks are halves, sums exact).
    std::vector<std::size_t> pick(na);
    std::iota(pick.begin(), pick.end(), 0);
    double at_least = 0, total = 0;
    while (true) {
      double sum = 0;
      for (const std::size_t i : pick) sum += rank[i];
      total += 1;
      if (u_of(sum) >= r.u - 1e-9) at_least += 1;
      // Next combination in lexicographic order.
      std::size_t k = na;
      while (k > 0 && pick[k - 1] == n - na + k - 1) --k;
      if (k == 0) break;
      ++pick[k - 1];
      for (std::size_t j = k; j < na; ++j) pick[j] = pick[j - 1] + 1;
    }
    r.p_value = at_least / total;
    return r;
  }
  r.exact = false;
  const double mean = na * nb / 2.0;
  const double var = na * nb / 12.0 * ((n + 1.0) - tie_term / (static_cast<double>(n) * (n - 1.0)));
  if (var <= 0) return r;
  const double z = (r.u - mean - 0.5) / std::sqrt(var);
  r.p_value = boost::math::cdf(boost::math::complement(boost::math::normal(), z));
  return r;
}

namespace {

/// P(T > t) for a Student t with df degrees of freedom; a spread of zero is exact.
ShiftTestResult shift_p(double difference, double delta, double se2, double df) {
  ShiftTestResult r;
  r.difference = difference;
  r.df = df;
  if (!std::isfinite(difference) || std::isnan(se2)) {  // an infinite value: no t-test
    r.t = std::numeric_limits<double>::quiet_NaN();
    r.p_value = 1.0;
    return r;
  }
  if (se2 <= 0.0) {
    r.t = difference > delta ? std::numeric_limits<double>::infinity()
                             : -std::numeric_limits<double>::infinity();
    r.p_value = difference > delta ? 0.0 : 1.0;
    return r;
  }
  r.t = (difference - delta) / std::sqrt(se2);
  r.p_value = boost::math::cdf(boost::math::complement(boost::math::students_t(df), r.t));
  return r;
}

}  // namespace

ShiftTestResult welch_greater(const std::vector<double>& a, const std::vector<double>& b,
                              double delta) {
  const Summary ma = summarize(a), mb = summarize(b);
  if (ma.n < 2 || mb.n < 2) return {};
  const double va = ma.var / ma.n, vb = mb.var / mb.n;
  const double se2 = va + vb;
  // Welch-Satterthwaite degrees of freedom.
  const double df = se2 > 0 ? se2 * se2 / (va * va / (ma.n - 1) + vb * vb / (mb.n - 1)) : 1.0;
  return shift_p(ma.mean - mb.mean, delta, se2, df);
}

ShiftTestResult one_sample_greater(const std::vector<double>& a, double delta) {
  const Summary m = summarize(a);
  if (m.n < 2) return {};
  return shift_p(m.mean, delta, m.var / m.n, static_cast<double>(m.n - 1));
}

}  // namespace tabv::harness
