// The guidance-path TSP (Sec. V-C): Held-Karp against brute force, the heuristic against
// Held-Karp, the many-query solver against the one-off function.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cstdio>
#include <numeric>
#include <random>
#include <vector>

#include "algorithms/cost/cost_model.hpp"
#include "algorithms/planner/guidance_path.hpp"

namespace tabv::algorithms {
namespace {

/// A random instance: n groups and a start as poses in a 20 x 20 x 3 m box, home at the
/// origin; costs are the guidance path's T(Gi, Gj, (T+A)/2) of eq. (3) over straight lines.
struct Instance {
  GuidanceCosts costs;
  std::vector<double> start_to;
  double start_home = 0.0;
  [[nodiscard]] GuidanceStart start() const { return {start_to, start_home}; }
};

Instance random_instance(int n, std::mt19937_64& rng, bool asymmetric = false) {
  std::uniform_real_distribution<double> xy(-10.0, 10.0);
  std::uniform_real_distribution<double> z(0.0, 3.0);
  std::uniform_real_distribution<double> yaw(-3.14159, 3.14159);
  std::uniform_real_distribution<double> noise(0.0, 5.0);
  const CostModel model;
  auto pose = [&] { return std::pair{Eigen::Vector3d(xy(rng), xy(rng), z(rng)), yaw(rng)}; };
  std::vector<std::pair<Eigen::Vector3d, double>> g(n);
  for (auto& p : g) p = pose();
  const auto s = pose();
  auto t = [&](const auto& a, const auto& b) {
    return model.time_s((a.first - b.first).norm(), yaw_difference(a.second, b.second),
                        CostModality::kAverage);
  };
  Instance in;
  in.costs.n = n;
  in.costs.between.resize(static_cast<std::size_t>(n) * n);
  in.costs.home.resize(n);
  in.start_to.resize(n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j)
      in.costs.between[i * n + j] = i == j ? 0.0 : t(g[i], g[j]) + (asymmetric ? noise(rng) : 0);
    in.costs.home[i] = g[i].first.norm() / model.speed_mps(CostModality::kAverage);
    in.start_to[i] = t(s, g[i]);
  }
  in.start_home = s.first.norm() / model.speed_mps(CostModality::kAverage);
  return in;
}

double brute_force(const Instance& in, std::vector<int> groups) {
  std::sort(groups.begin(), groups.end());
  double best = std::numeric_limits<double>::infinity();
  do {
    best = std::min(best, path_cost(in.costs, in.start(), groups));
  } while (std::next_permutation(groups.begin(), groups.end()));
  return best;
}

std::vector<int> iota_groups(int n) {
  std::vector<int> g(n);
  std::iota(g.begin(), g.end(), 0);
  return g;
}

TEST(GuidancePathTest, HeldKarpEqualsBruteForceUpToEightGroups) {
  std::mt19937_64 rng(11);
  for (int n = 0; n <= 8; ++n) {
    for (int trial = 0; trial < 12; ++trial) {
      const Instance in = random_instance(n, rng, /*asymmetric=*/trial % 2 == 1);
      const std::vector<int> groups = iota_groups(n);
      const GuidancePath path = solve_guidance_path(in.costs, in.start(), groups);
      ASSERT_TRUE(path.exact);
      EXPECT_NEAR(path.cost, brute_force(in, groups), 1e-9) << "n = " << n;
      // The order is a permutation of the groups and its cost is what was reported.
      std::vector<int> sorted = path.order;
      std::sort(sorted.begin(), sorted.end());
      EXPECT_EQ(sorted, groups);
      EXPECT_NEAR(path_cost(in.costs, in.start(), path.order), path.cost, 1e-9);
    }
  }
}

TEST(GuidancePathTest, HeldKarpTableAnswersEverySubsetLikeBruteForce) {
  std::mt19937_64 rng(5);
  const Instance in = random_instance(7, rng, /*asymmetric=*/true);
  const HeldKarpTable table(in.costs, iota_groups(7));
  for (std::uint32_t mask = 0; mask < (1u << 7); ++mask) {
    std::vector<int> subset;
    for (int j = 0; j < 7; ++j)
      if (mask & (1u << j)) subset.push_back(j);
    const GuidancePath path = table.best_path(in.start(), subset);
    EXPECT_NEAR(path.cost, subset.empty() ? in.start_home : brute_force(in, subset), 1e-9);
    EXPECT_NEAR(path_cost(in.costs, in.start(), path.order), path.cost, 1e-9);
  }
}

TEST(GuidancePathTest, HeuristicStaysWithinFivePercentOfHeldKarpOnTwelveGroups) {
  std::mt19937_64 rng(2024);
  GuidanceOptions heuristic;
  heuristic.exact_max_groups = 0;  // force the heuristic
  double sum_gap = 0.0;
  double worst_gap = 0.0;
  constexpr int kInstances = 200;
  for (int trial = 0; trial < kInstances; ++trial) {
    const Instance in = random_instance(12, rng);
    const std::vector<int> groups = iota_groups(12);
    const double exact = solve_guidance_path(in.costs, in.start(), groups).cost;
    const GuidancePath h = solve_guidance_path(in.costs, in.start(), groups, heuristic);
    ASSERT_FALSE(h.exact);
    EXPECT_NEAR(path_cost(in.costs, in.start(), h.order), h.cost, 1e-9);
    const double gap = (h.cost - exact) / exact;
    ASSERT_GE(gap, -1e-12);
    sum_gap += gap;
    worst_gap = std::max(worst_gap, gap);
  }
  std::printf("heuristic vs Held-Karp, 12 groups, %d instances: mean gap %.3f%%, worst %.3f%%\n",
              kInstances, 100.0 * sum_gap / kInstances, 100.0 * worst_gap);
  EXPECT_LE(worst_gap, 0.05);
}

TEST(GuidancePathTest, SolverWithNeighbourListsMatchesFullSearchClosely) {
  std::mt19937_64 rng(7);
  const Instance in = random_instance(60, rng);
  GuidanceOptions options;
  const GuidanceSolver solver(in.costs, options);
  ASSERT_FALSE(solver.exact());
  const std::vector<int> groups = iota_groups(60);
  const GuidancePath full = solve_guidance_path(in.costs, in.start(), groups, options);
  const GuidancePath listed = solver.solve(in.start(), groups);
  EXPECT_NEAR(path_cost(in.costs, in.start(), listed.order), listed.cost, 1e-9);
  EXPECT_LE(listed.cost, 1.05 * full.cost);
  // A warm start from the full answer, minus some groups, stays a valid, no worse path.
  std::vector<int> subset;
  for (int g : groups)
    if (g % 3 != 0) subset.push_back(g);
  const GuidancePath warm = solver.solve(in.start(), subset, full.order);
  std::vector<int> sorted = warm.order;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, subset);
  EXPECT_NEAR(path_cost(in.costs, in.start(), warm.order), warm.cost, 1e-9);
}

TEST(GuidancePathTest, SolverWithTableIsExactForEveryStart) {
  std::mt19937_64 rng(9);
  const Instance in = random_instance(6, rng);
  const GuidanceSolver solver(in.costs, GuidanceOptions{});
  ASSERT_TRUE(solver.exact());
  for (int g = 0; g < 6; ++g) {
    // Start at group g (its row of the matrix), the remaining five groups.
    std::vector<double> row(6);
    for (int j = 0; j < 6; ++j) row[j] = in.costs.at(g, j);
    std::vector<int> rest;
    for (int j = 0; j < 6; ++j)
      if (j != g) rest.push_back(j);
    const GuidanceStart start{row, in.costs.home[g]};
    const GuidancePath path = solver.solve(start, rest);
    Instance copy = in;
    copy.start_to = row;
    EXPECT_NEAR(path.cost, brute_force(copy, rest), 1e-9);
  }
}

TEST(GuidancePathTest, BadOptionsAreRejectedWithTheValue) {
  GuidanceOptions o;
  o.exact_max_groups = 40;
  EXPECT_THROW(
      {
        try {
          o.validate();
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("40"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
}

}  // namespace
}  // namespace tabv::algorithms
