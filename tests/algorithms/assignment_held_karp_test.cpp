// The tsp baseline's shared Held-Karp over every modality assignment (Supp. 8.2): for each
// assignment the same tour, cost and ties as a HeldKarpTable built for that assignment alone,
// and the cost of the best permutation (brute force) on small instances.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <vector>

#include "algorithms/planner/assignment_held_karp.hpp"
#include "algorithms/planner/held_karp.hpp"

namespace tabv::algorithms {
namespace {

/// Strategy-dependent legs, home costs and start costs. Integer costs from a small range
/// (`coarse`) make many ties, so the tie rule is checked as well as the minimum.
struct Instance {
  int k = 0;
  std::vector<double> between, home, start;  // 4k^2, 2k, 2k
  double start_home = 0.0;
};

Instance random_instance(int k, std::mt19937_64& rng, bool coarse) {
  std::uniform_real_distribution<double> fine(0.5, 20.0);
  std::uniform_int_distribution<int> small(1, 4);
  auto draw = [&] { return coarse ? static_cast<double>(small(rng)) : fine(rng); };
  Instance in;
  in.k = k;
  in.between.resize(static_cast<std::size_t>(4) * k * k);
  for (double& c : in.between) c = draw();
  in.home.resize(2 * k);
  for (double& c : in.home) c = draw();
  in.start.resize(2 * k);
  for (double& c : in.start) c = draw();
  in.start_home = draw();
  return in;
}

/// The per-assignment problem, as the tsp planner posed it before the shared table.
struct Posed {
  GuidanceCosts costs;
  std::vector<double> start_to;
};
Posed pose(const Instance& in, std::uint32_t a) {
  const int k = in.k;
  auto s = [&](int i) { return static_cast<int>((a >> i) & 1u); };
  Posed p;
  p.costs.n = k;
  p.costs.between.assign(static_cast<std::size_t>(k) * k, 0.0);
  p.costs.home.resize(k);
  p.start_to.resize(k);
  for (int j = 0; j < k; ++j) {
    p.costs.home[j] = in.home[2 * j + s(j)];
    p.start_to[j] = in.start[2 * j + s(j)];
    for (int i = 0; i < k; ++i)
      if (i != j) p.costs.between[i * k + j] = in.between[((i * 2 + s(i)) * k + j) * 2 + s(j)];
  }
  return p;
}

double brute_force(const Posed& p, double start_home) {
  const int k = p.costs.n;
  if (k == 0) return start_home;
  std::vector<int> order(k);
  std::iota(order.begin(), order.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  do {
    best = std::min(best, path_cost(p.costs, {p.start_to, start_home}, order));
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

TEST(AssignmentHeldKarpTest, EveryAssignmentGetsThePerAssignmentTableTour) {
  std::mt19937_64 rng(20261222);
  int compared = 0;
  for (int k = 0; k <= 8; ++k) {
    for (const bool coarse : {false, true}) {
      const Instance in = random_instance(k, rng, coarse);
      const AssignmentHeldKarp shared(k, in.between, in.home);
      EXPECT_EQ(shared.size(), k);
      std::vector<int> all(k);
      std::iota(all.begin(), all.end(), 0);
      for (std::uint32_t a = 0; a < (1u << k); ++a) {
        const Posed p = pose(in, a);
        std::vector<double> start_to(k);
        for (int j = 0; j < k; ++j) start_to[j] = in.start[2 * j + ((a >> j) & 1u)];
        const GuidancePath got = shared.best_path(a, {start_to, in.start_home});
        const GuidancePath want =
            HeldKarpTable(p.costs, all).best_path({p.start_to, in.start_home}, all);
        ASSERT_EQ(got.order, want.order) << "k " << k << " assignment " << a;
        ASSERT_EQ(got.cost, want.cost);  // bit for bit: the same sums in the same order
        EXPECT_TRUE(got.exact);
        EXPECT_DOUBLE_EQ(got.cost, path_cost(p.costs, {p.start_to, in.start_home}, got.order));
        if (k <= 6) EXPECT_DOUBLE_EQ(got.cost, brute_force(p, in.start_home));
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 2 * ((1 << 9) - 1));
}

TEST(AssignmentHeldKarpTest, RejectsTooManyGroupsAndMismatchedSizes) {
  const std::vector<double> none;
  EXPECT_THROW(AssignmentHeldKarp(AssignmentHeldKarp::kMaxGroups + 1, none, none),
               std::invalid_argument);
  EXPECT_THROW(AssignmentHeldKarp(-1, none, none), std::invalid_argument);
  const std::vector<double> legs(4 * 3 * 3, 1.0), home(5, 1.0);
  EXPECT_THROW(AssignmentHeldKarp(3, legs, home), std::invalid_argument);
}

}  // namespace
}  // namespace tabv::algorithms
