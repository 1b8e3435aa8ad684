// Statistics against hand-computed and brute-force answers.

#include "harness/stats.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace tabv::harness {
namespace {

TEST(StatsTest, SummaryMatchesHandComputedValues) {
  const auto s = summarize({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_EQ(s.n, 8u);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_NEAR(s.std, std::sqrt(32.0 / 7.0), 1e-12);
  // t_{0.975, 7} = 2.364624...
  EXPECT_NEAR(s.ci95_high - s.mean, 2.3646242510 * s.std / std::sqrt(8.0), 1e-6);
  const auto one = summarize({3});
  EXPECT_EQ(one.std, 0);
  EXPECT_EQ(one.ci95_low, 3);
}

// Brute force: enumerate all 2^n sign assignments of the ranks.
double brute_force_p(const std::vector<double>& d) {
  const std::size_t n = d.size();
  std::vector<std::size_t> idx(n);
  for (std::size_t i = 0; i < n; ++i) idx[i] = i;
  std::sort(idx.begin(), idx.end(), [&](auto a, auto b) { return std::abs(d[a]) < std::abs(d[b]); });
  std::vector<int> rank(n);
  for (std::size_t i = 0; i < n; ++i) rank[idx[i]] = static_cast<int>(i + 1);
  int w = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (d[i] > 0) w += rank[i];
  const int max_w = static_cast<int>(n * (n + 1) / 2);
  const int lo = std::min(w, max_w - w);
  int extreme = 0;
  for (unsigned mask = 0; mask < (1u << n); ++mask) {
    int s = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (mask & (1u << i)) s += static_cast<int>(i + 1);
    if (std::min(s, max_w - s) <= lo) ++extreme;
  }
  return std::min(1.0, static_cast<double>(extreme) / (1u << n));
}

TEST(StatsTest, ExactSignedRankEqualsBruteForce) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.3, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    const std::size_t n = 3 + trial % 10;
    std::vector<double> before(n), after(n), d(n);
    for (std::size_t i = 0; i < n; ++i) {
      before[i] = 10.0 + i;
      d[i] = noise(rng);
      after[i] = before[i] + d[i];
    }
    const auto r = wilcoxon_signed_rank(before, after);
    EXPECT_NEAR(r.p_value, brute_force_p(d), 1e-12) << "n=" << n;
  }
}

TEST(StatsTest, SignedRankKnownCase) {
  // All 6 differences positive: exact two-sided p = 2 / 2^6 = 0.03125.
  const auto r = wilcoxon_signed_rank({1, 2, 3, 4, 5, 6}, {2, 4, 6, 8, 10, 12});
  EXPECT_EQ(r.w_plus, 21);
  EXPECT_DOUBLE_EQ(r.p_value, 0.03125);
  EXPECT_EQ(wilcoxon_signed_rank({1, 2}, {1, 2}).p_value, 1.0);
}

TEST(StatsTest, HolmMatchesHandComputedValues) {
  const auto adj = holm_adjust({0.01, 0.04, 0.03, 0.005});
  // Sorted: 0.005*4=0.02, 0.01*3=0.03, 0.03*2=0.06, 0.04*1=0.04 -> max-accumulated 0.06.
  EXPECT_NEAR(adj[3], 0.02, 1e-12);
  EXPECT_NEAR(adj[0], 0.03, 1e-12);
  EXPECT_NEAR(adj[2], 0.06, 1e-12);
  EXPECT_NEAR(adj[1], 0.06, 1e-12);
}

// The classical null distribution of U without ties (Mann and Whitney 1947): the number of
// arrangements of m a's and n b's with U = u obeys N(u; m, n) = N(u - n; m - 1, n) + N(u; m,
// n - 1), an independent route to the exact p the enumeration of splits gives.
double arrangements(int u, int m, int n) {
  if (u < 0) return 0;
  if (m == 0 || n == 0) return u == 0 ? 1 : 0;
  return arrangements(u - n, m - 1, n) + arrangements(u, m, n - 1);
}

TEST(StatsTest, ExactRankSumWithoutTiesEqualsTheRecursiveNullDistribution) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(0.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    const int m = 2 + trial % 5, n = 2 + (trial / 5) % 5;
    std::vector<double> a(m), b(n);
    for (auto& v : a) v = x(rng) + 0.1 * (trial % 3);
    for (auto& v : b) v = x(rng);
    const RankSumResult r = mann_whitney_greater(a, b);
    ASSERT_TRUE(r.exact);
    double u = 0;  // by definition: pairs with a_i > b_j
    for (const double ai : a)
      for (const double bj : b) u += ai > bj;
    EXPECT_DOUBLE_EQ(r.u, u);
    double tail = 0, total = 0;
    for (int k = 0; k <= m * n; ++k) {
      total += arrangements(k, m, n);
      if (k >= u) tail += arrangements(k, m, n);
    }
    EXPECT_NEAR(r.p_value, tail / total, 1e-12) << "trial " << trial;
  }
}

TEST(StatsTest, RankSumKnownCases) {
  // Fully separated groups of 5: one split in C(10, 5) = 252 is as extreme.
  const auto sep = mann_whitney_greater({6, 7, 8, 9, 10}, {1, 2, 3, 4, 5});
  EXPECT_DOUBLE_EQ(sep.u, 25);
  EXPECT_NEAR(sep.p_value, 1.0 / 252, 1e-12);
  EXPECT_NEAR(mann_whitney_greater({1, 2, 3, 4, 5}, {6, 7, 8, 9, 10}).p_value, 1.0, 1e-12);
  // Ties, by hand: pooled {1, 1 | 0, 1}, mid-ranks {3, 3 | 1, 3}; U_a = 6 - 3 = 3; of the 6
  // splits, the 3 without the 0 have U = 3: p = 1/2.
  const auto tie = mann_whitney_greater({1, 1}, {0, 1});
  EXPECT_DOUBLE_EQ(tie.u, 3);
  EXPECT_NEAR(tie.p_value, 0.5, 1e-12);
  // Every value equal: no evidence at all.
  EXPECT_NEAR(mann_whitney_greater({2, 2, 2}, {2, 2, 2}).p_value, 1.0, 1e-12);
  // Large groups use the normal approximation.
  std::vector<double> hi, lo;
  for (int i = 0; i < 12; ++i) hi.push_back(100 + i), lo.push_back(i);
  const auto big = mann_whitney_greater(hi, lo);
  EXPECT_FALSE(big.exact);
  EXPECT_LT(big.p_value, 1e-4);
}

TEST(StatsTest, WelchMatchesAHandComputedT) {
  // Means 3 and 2, variances 2.5 each, n 5: se^2 = 0.5 + 0.5, t = 1, df = 1 / (2 (0.25 / 4)) = 8;
  // P(T_8 > 1) = 0.1732968 (Simpson integration of the t density, independent of Boost)
  const auto r = welch_greater({1, 2, 3, 4, 5}, {0, 1, 2, 3, 4}, 0.0);
  EXPECT_DOUBLE_EQ(r.difference, 1.0);
  EXPECT_NEAR(r.t, 1.0, 1e-12);
  EXPECT_NEAR(r.df, 8.0, 1e-12);
  EXPECT_NEAR(r.p_value, 0.1732968, 1e-6);
  // Shifting the hypothesis by the difference leaves t = 0: p = 1/2.
  EXPECT_NEAR(welch_greater({1, 2, 3, 4, 5}, {0, 1, 2, 3, 4}, 1.0).p_value, 0.5, 1e-12);
  // Without spread the comparison is exact.
  EXPECT_EQ(welch_greater({0.4, 0.4}, {0.3, 0.3}, 0.05).p_value, 0.0);
  EXPECT_EQ(welch_greater({0.4, 0.4}, {0.3, 0.3}, 0.15).p_value, 1.0);
  EXPECT_EQ(welch_greater({1}, {0, 0}, 0.0).p_value, 1.0);  // one value: no test
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(welch_greater({inf, inf}, {0, 1}, 0.0).p_value, 1.0);  // infinite: no test
  // One sample: mean 3, se^2 = 2.5 / 5, H0 mean <= 2: t = sqrt 2, df 4.
  const auto one = one_sample_greater({1, 2, 3, 4, 5}, 2.0);
  EXPECT_NEAR(one.t, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(one.p_value, 0.1150998, 1e-6);
}

}  // namespace
}  // namespace tabv::harness
