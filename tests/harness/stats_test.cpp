// Statistics against hand-computed and brute-force answers.

#include "harness/stats.hpp"

#include <gtest/gtest.h>

#include <cmath>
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

}  // namespace
}  // namespace tabv::harness
