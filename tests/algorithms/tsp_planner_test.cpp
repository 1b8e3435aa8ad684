// The TSP baseline (Supp. 8.3): 2^n assignments really enumerated, the best by eq. (2)-(3).
#include "algorithms/planner/tsp_planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <limits>
#include <numeric>
#include <random>

#include "algorithms/cost/euclidean_path_estimator.hpp"
#include "algorithms/cost/normalization.hpp"
#include "algorithms/cost/penalty.hpp"
#include "planner_fixtures.hpp"

namespace tabv::algorithms {
namespace {

using test::aerial;
using test::ground;
using test::group;

std::vector<ViewpointGroup> random_groups(int n, std::uint64_t seed) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> xy(-8, 8);
  std::uniform_int_distribution<int> ig(20, 200);
  std::vector<ViewpointGroup> groups;
  for (int g = 0; g < n; ++g) {
    const double x = xy(gen), y = xy(gen);
    groups.push_back(group(g, {aerial(x, y, 1.5, ig(gen))}, {ground(x + 0.3, y, ig(gen))}));
  }
  return groups;
}

TEST(TspPlannerTest, EnumeratesEveryAssignment) {
  const EuclideanPathEstimator paths;
  TspPlanner tsp(PlannerCommonOptions{}, TspOptions{});
  std::vector<ViewpointGroup> groups = random_groups(6, 1);
  Decision d = tsp.decide(test::state_of(groups, paths, ViewPose{}, {700, 300}), {700, 300});
  EXPECT_EQ(d.diagnostics.assignments, 64);
  EXPECT_FALSE(d.diagnostics.truncated);
  // A cluster without an HS set has one option only.
  groups[2].hs.clear();
  d = tsp.decide(test::state_of(groups, paths, ViewPose{}, {700, 300}), {700, 300});
  EXPECT_EQ(d.diagnostics.assignments, 32);
}

TEST(TspPlannerTest, CapsTheEnumerationAtTheNearestClusters) {
  const EuclideanPathEstimator paths;
  TspOptions o;
  o.max_clusters = 4;
  TspPlanner tsp(PlannerCommonOptions{}, o);
  const std::vector<ViewpointGroup> groups = random_groups(9, 2);
  const Decision d = tsp.decide(test::state_of(groups, paths, ViewPose{}, {700, 300}), {700, 300});
  EXPECT_TRUE(d.diagnostics.truncated);
  EXPECT_EQ(d.diagnostics.assignments, 16);
  EXPECT_EQ(d.branch.size(), 4u);
  EXPECT_THROW(TspPlanner(PlannerCommonOptions{}, TspOptions{.max_clusters = 0}),
               std::invalid_argument);
}

TEST(TspPlannerTest, MatchesABruteForceOverAssignmentsAndOrders) {
  // Independent answer: every assignment and every visiting order, scored by Supp. eq. (2)-(3)
  // with one viewpoint per set (so the set's mean pose is its viewpoint). The robot starts
  // away from home, so no tour ties with its own reversal.
  const CostModel model;
  const EuclideanPathEstimator paths;
  for (std::uint64_t seed = 3; seed < 9; ++seed) {
    const std::vector<ViewpointGroup> groups = random_groups(4, seed);
    const Budget total{300, 200};
    const ViewPose start{{1.0, -2.0, 0.25}, 0.3};
    struct Candidate {
      double ig_d, e_r, t_r;
      int first_cluster;
      Strategy first_strategy;
    };
    std::vector<Candidate> all;
    for (int mask = 0; mask < 16; ++mask) {
      std::vector<int> order(4);
      std::iota(order.begin(), order.end(), 0);
      double best_time = std::numeric_limits<double>::infinity();
      Candidate best{};
      do {
        ViewPose at = start;
        Cost used;
        double ig = 0, w = 0, wk = 1;
        for (int j : order) {
          const Viewpoint& v = (mask >> j) & 1 ? groups[j].hs[0] : groups[j].as[0];
          const CostModality m = to_cost_modality(v.modality);
          used += model.move(paths.length(at.position, v.position, m),
                             yaw_difference(at.yaw_rad, v.yaw_rad), m);
          ig += wk * v.ig;
          w += wk;
          wk *= 0.8;
          at = v.pose();
        }
        used += return_cost(paths.return_home(at.position), model);
        if (used.time_s < best_time - 1e-9) {
          best_time = used.time_s;
          best = {ig / w, total.energy - used.energy, total.time_s - used.time_s, order[0],
                  (mask >> order[0]) & 1 ? Strategy::kHybrid : Strategy::kAerial};
        }
      } while (std::next_permutation(order.begin(), order.end()));
      all.push_back(best);
    }
    std::vector<double> igs;
    for (const Candidate& c : all) igs.push_back(c.ig_d);
    const Normalizer n = Normalizer::over(igs, NormalizationParams{});
    const Candidate* win = nullptr;
    double win_g = std::numeric_limits<double>::infinity();
    for (const Candidate& c : all) {
      const double g =
          -n(c.ig_d) + kappa_energy(c.e_r, total.energy) + kappa_time(c.t_r, total.time_s);
      if (g < win_g) {
        win_g = g;
        win = &c;
      }
    }
    TspPlanner tsp(PlannerCommonOptions{}, TspOptions{});
    const Decision d = tsp.decide(test::state_of(groups, paths, start, total), total);
    ASSERT_TRUE(d.is_goto());
    EXPECT_EQ(d.goal().cluster_id, win->first_cluster) << "seed " << seed;
    EXPECT_EQ(d.goal().strategy, win->first_strategy) << "seed " << seed;
    EXPECT_NEAR(d.diagnostics.expected_energy_remaining, win->e_r, 1e-6) << "seed " << seed;
  }
}

}  // namespace
}  // namespace tabv::algorithms
