// The greedy of Alg. 1 against brute-force optimal coverage, and its stop rules
// (algorithms/viewpoint/coverage_greedy.hpp).

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "algorithms/viewpoint/coverage_greedy.hpp"

namespace tabv::algorithms {
namespace {

constexpr double kOneMinusInvE = 1.0 - 1.0 / 2.718281828459045;

ViewpointCoverage candidate(std::vector<std::int32_t> visible) {
  ViewpointCoverage c;
  c.visible = std::move(visible);
  return c;
}

CoverageState empty_state(const std::vector<std::int32_t>& weights) {
  CoverageState s;
  s.covered.assign(weights.size(), 0);
  for (const std::int32_t w : weights) s.total_weight += w;
  return s;
}

/// Weight covered by the union of `chosen` candidates on top of `initial`.
std::int32_t union_weight(const std::vector<ViewpointCoverage>& cands,
                          const std::vector<std::size_t>& chosen,
                          const std::vector<std::int32_t>& weights,
                          std::vector<std::uint8_t> covered) {
  std::int32_t total = 0;
  for (const std::size_t c : chosen)
    for (const std::int32_t t : cands[c].visible) covered[static_cast<std::size_t>(t)] = 1;
  for (std::size_t i = 0; i < covered.size(); ++i) total += covered[i] ? weights[i] : 0;
  return total;
}

/// The best union weight over all k-subsets of the candidates (brute force).
std::int32_t best_k_subset(const std::vector<ViewpointCoverage>& cands, std::size_t k,
                           const std::vector<std::int32_t>& weights,
                           const std::vector<std::uint8_t>& initial) {
  std::int32_t best = 0;
  std::vector<std::size_t> chosen;
  std::function<void(std::size_t)> rec = [&](std::size_t from) {
    if (chosen.size() == k) {
      best = std::max(best, union_weight(cands, chosen, weights, initial));
      return;
    }
    for (std::size_t i = from; i < cands.size(); ++i) {
      chosen.push_back(i);
      rec(i + 1);
      chosen.pop_back();
    }
  };
  rec(0);
  return best;
}

std::int32_t initial_weight(const std::vector<std::uint8_t>& covered,
                            const std::vector<std::int32_t>& weights) {
  std::int32_t w = 0;
  for (std::size_t i = 0; i < covered.size(); ++i) w += covered[i] ? weights[i] : 0;
  return w;
}

/// A random instance: `n` candidates over `m` weighted targets, each seeing a random subset.
struct Instance {
  std::vector<ViewpointCoverage> cands;
  std::vector<std::int32_t> weights;
};

Instance random_instance(std::mt19937_64& rng, int n, int m) {
  Instance inst;
  std::uniform_int_distribution<int> w(1, 9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int t = 0; t < m; ++t) inst.weights.push_back(w(rng));
  for (int c = 0; c < n; ++c) {
    const double density = 0.1 + 0.4 * u(rng);
    std::vector<std::int32_t> vis;
    for (int t = 0; t < m; ++t)
      if (u(rng) < density) vis.push_back(t);
    inst.cands.push_back(candidate(vis));
  }
  return inst;
}

TEST(CoverageGreedyTest, EveryPrefixReachesOneMinusInvEOfTheBestSubsetOfItsSize) {
  std::mt19937_64 rng(2025);
  int prefixes = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Instance inst = random_instance(rng, 10, 24);
    CoverageState state = empty_state(inst.weights);
    const std::vector<std::uint8_t> initial = state.covered;
    // No early stop: the whole greedy sequence, every prefix compared.
    const std::vector<GreedyPick> picks = greedy_cover(inst.cands, inst.weights, {1.0, 0.0}, state);
    std::vector<std::size_t> prefix;
    for (const GreedyPick& p : picks) {
      prefix.push_back(p.candidate);
      const std::int32_t greedy = union_weight(inst.cands, prefix, inst.weights, initial);
      const std::int32_t optimal = best_k_subset(inst.cands, prefix.size(), inst.weights, initial);
      ASSERT_GE(greedy, kOneMinusInvE * optimal) << "trial " << trial << " k " << prefix.size();
      ++prefixes;
    }
  }
  EXPECT_GT(prefixes, 100);
}

TEST(CoverageGreedyTest, WithThePaperStopRulesTheSelectionIsStillNearOptimal) {
  // AS-like (empty start) and HS-top-up-like (start from a partial coverage) runs under the
  // paper's rules (95 %, 15 %): the selected k against the best k from the same start.
  std::mt19937_64 rng(99);
  for (int trial = 0; trial < 60; ++trial) {
    const Instance inst = random_instance(rng, 12, 30);
    CoverageState state = empty_state(inst.weights);
    if (trial % 2 == 1) {  // pre-covered by "terrestrial" viewpoints
      std::uniform_real_distribution<double> u(0.0, 1.0);
      for (std::size_t t = 0; t < state.covered.size(); ++t)
        if (u(rng) < 0.3) {
          state.covered[t] = 1;
          state.covered_weight += inst.weights[t];
        }
    }
    const std::vector<std::uint8_t> initial = state.covered;
    const std::vector<GreedyPick> picks = greedy_cover(inst.cands, inst.weights, {}, state);
    std::vector<std::size_t> chosen;
    for (const GreedyPick& p : picks) chosen.push_back(p.candidate);
    const std::int32_t base = initial_weight(initial, inst.weights);
    const std::int32_t greedy = union_weight(inst.cands, chosen, inst.weights, initial) - base;
    const std::int32_t optimal =
        best_k_subset(inst.cands, chosen.size(), inst.weights, initial) - base;
    EXPECT_GE(greedy, kOneMinusInvE * optimal) << "trial " << trial;
    EXPECT_EQ(state.covered_weight, greedy + base);
  }
}

TEST(CoverageGreedyTest, StopsOnceCoverageReachesTheTarget) {
  // 20 targets of weight 1. A sees 0..18 (95 %), B sees 19: coverage 95 % after A, so stop.
  std::vector<std::int32_t> weights(20, 1);
  std::vector<std::int32_t> a;
  for (int t = 0; t < 19; ++t) a.push_back(t);
  const std::vector<ViewpointCoverage> cands = {candidate({19}), candidate(a)};
  CoverageState state = empty_state(weights);
  const auto picks = greedy_cover(cands, weights, {0.95, 0.0}, state);
  ASSERT_EQ(picks.size(), 1u);
  EXPECT_EQ(picks[0].candidate, 1u);
  EXPECT_EQ(picks[0].gain, 19);
  EXPECT_DOUBLE_EQ(state.fraction(), 0.95);
}

TEST(CoverageGreedyTest, StopsWhenTheBestGainFallsBelowTheFractionOfTheClusterSize) {
  // 100 targets. A sees 50, B 20 more, C 14 more: 14 < 15 % of 100 stops before C.
  std::vector<std::int32_t> weights(100, 1);
  auto range = [](int lo, int hi) {
    std::vector<std::int32_t> v;
    for (int t = lo; t < hi; ++t) v.push_back(t);
    return v;
  };
  const std::vector<ViewpointCoverage> cands = {candidate(range(70, 84)), candidate(range(0, 50)),
                                                candidate(range(50, 70))};
  CoverageState state = empty_state(weights);
  const auto picks = greedy_cover(cands, weights, {}, state);
  ASSERT_EQ(picks.size(), 2u);
  EXPECT_EQ(picks[0].candidate, 1u);
  EXPECT_EQ(picks[1].candidate, 2u);
  EXPECT_EQ(picks[1].gain, 20);
  EXPECT_EQ(state.covered_weight, 70);
  // Exactly 15 % is not below the threshold: taken.
  const std::vector<ViewpointCoverage> cands15 = {candidate(range(0, 50)),
                                                  candidate(range(50, 65))};
  CoverageState s15 = empty_state(weights);
  EXPECT_EQ(greedy_cover(cands15, weights, {}, s15).size(), 2u);
}

TEST(CoverageGreedyTest, ExcludedCandidatesAreSkippedAndTakenOnesFlagged) {
  std::vector<std::int32_t> weights(10, 1);
  const std::vector<ViewpointCoverage> cands = {candidate({0, 1, 2, 3, 4, 5}),
                                                candidate({0, 1, 2, 3}), candidate({6, 7, 8, 9})};
  std::vector<std::uint8_t> excluded = {1, 0, 0};
  CoverageState state = empty_state(weights);
  const auto picks = greedy_cover(cands, weights, {1.0, 0.0}, state, &excluded);
  ASSERT_EQ(picks.size(), 2u);
  EXPECT_EQ(picks[0].candidate, 1u);  // 4 = 4: tie to the lower index
  EXPECT_EQ(picks[1].candidate, 2u);
  EXPECT_EQ(excluded, (std::vector<std::uint8_t>{1, 1, 1}));
  EXPECT_EQ(state.covered_weight, 8);  // 4 and 5 never covered: their only viewer is excluded
}

TEST(CoverageGreedyTest, RejectsMismatchedInputs) {
  std::vector<std::int32_t> weights(3, 1);
  CoverageState state = empty_state({1, 1});
  EXPECT_THROW(greedy_cover({}, weights, {}, state), std::invalid_argument);
}

}  // namespace
}  // namespace tabv::algorithms
