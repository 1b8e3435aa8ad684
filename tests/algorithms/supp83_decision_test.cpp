// The Supp. 8.3 situation, built synthetically and executed with the cost model as the world:
// a single corridor, home at its start, a normal stretch where both modalities reach the
// clusters, then an elevated stretch only aerial viewpoints reach. E = 700, T = 300.
// NBV flies greedily, runs out of energy and leaves clusters unexplored; TSP and BM-MCTS see
// the aerial-only stretch coming, roll early and come home with everything covered.
#include <gtest/gtest.h>

#include <cstdio>

#include "algorithms/cost/euclidean_path_estimator.hpp"
#include "algorithms/planner/planner_registry.hpp"
#include "planner_fixtures.hpp"

namespace tabv::algorithms {
namespace {

using test::aerial;
using test::ground;
using test::group;

constexpr Budget kBudget{700, 300};

/// Normal stretch: clusters at x = 10..40 m, each with an aerial viewpoint (1.5 m up, 100
/// visible voxels) and a terrestrial one (60 voxels, the rolling FoV is half as tall).
/// Elevated stretch x in [48, 76] m: clusters at x = 52..72 m with aerial viewpoints only
/// (HS = the same aerial viewpoint: no ground viewpoint exists there).
std::vector<ViewpointGroup> corridor() {
  std::vector<ViewpointGroup> groups;
  int id = 0;
  for (double x : {10.0, 20.0, 30.0, 40.0})
    groups.push_back(group(id++, {aerial(x, 0, 1.5, 100)}, {ground(x, -1, 60)}));
  for (double x : {52.0, 56.0, 60.0, 64.0, 68.0, 72.0})
    groups.push_back(group(id++, {aerial(x, 0, 2.5, 100)}, {aerial(x, 0, 2.5, 100)}));
  return groups;
}

EuclideanPathEstimator corridor_paths() {
  EuclideanPathOptions o;
  o.home = Eigen::Vector3d(0, 0, 0.25);
  o.terrestrial_blocked.emplace_back(Eigen::Vector2d(48, -5), Eigen::Vector2d(76, 5));
  return EuclideanPathEstimator(o);
}

test::WorldRun run(const std::string& name, int iterations = 100, std::uint64_t seed = 7) {
  PlannerOptions o;
  o.bm_mcts.iterations = iterations;
  o.seed = seed;
  auto planner = make_planner(name, o);
  const EuclideanPathEstimator paths = corridor_paths();
  const test::WorldRun r =
      test::execute(*planner, corridor(), paths, ViewPose{{0, 0, 0.25}, 0.0}, kBudget);
  int rolled = 0;
  for (vehicle::Modality m : r.travel) rolled += m == vehicle::Modality::kTerrestrial;
  std::printf(
      "%-8s covered_all=%d home=%d exhausted=%d E_left=%.1f T_left=%.1f moves=%zu "
      "rolled=%d exit=%s\n",
      name.c_str(), r.covered_all, r.returned_home, r.exhausted, r.left.energy, r.left.time_s,
      r.travel.size(), rolled, to_string(r.exit));
  return r;
}

TEST(Supp83DecisionTest, NbvRunsOutOfEnergyBeforeCoveringTheCorridor) {
  const test::WorldRun r = run("nbv");
  EXPECT_FALSE(r.covered_all);
  EXPECT_TRUE(r.exhausted);
  EXPECT_FALSE(r.returned_home);
  ASSERT_FALSE(r.travel.empty());
  EXPECT_EQ(r.travel.front(), vehicle::Modality::kAerial);  // shortsighted: flies at once
}

TEST(Supp83DecisionTest, TspRollsEarlyAndFinishes) {
  const test::WorldRun r = run("tsp");
  EXPECT_TRUE(r.covered_all);
  EXPECT_TRUE(r.returned_home);
  EXPECT_GE(r.left.energy, 0.0);
  ASSERT_FALSE(r.travel.empty());
  EXPECT_EQ(r.travel.front(), vehicle::Modality::kTerrestrial);
}

TEST(Supp83DecisionTest, BmMctsRollsEarlyAndFinishes) {
  for (int iterations : {100, 1000}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const test::WorldRun r = run("bm-mcts", iterations, seed);
      EXPECT_TRUE(r.covered_all) << iterations << " iterations, seed " << seed;
      EXPECT_TRUE(r.returned_home) << iterations << " iterations, seed " << seed;
      EXPECT_GE(r.left.energy, 0.0);
      ASSERT_FALSE(r.travel.empty());
      EXPECT_EQ(r.travel.front(), vehicle::Modality::kTerrestrial);
    }
  }
}

TEST(Supp83DecisionTest, BmMctsRollsFirstEvenWithTheComparisonsTenIterations) {
  // Supp. 8.1/8.3 compare planners at 10 iterations. The first move is already terrestrial;
  // whether the whole run finishes depends on which root children the 10 draws sample
  // (measured: 28 of 40 seeds; see BmMctsOptions::iterations), so only the first is checked.
  int finished = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const test::WorldRun r = run("bm-mcts", 10, seed);
    ASSERT_FALSE(r.travel.empty());
    EXPECT_EQ(r.travel.front(), vehicle::Modality::kTerrestrial) << "seed " << seed;
    finished += r.covered_all && r.returned_home;
  }
  std::printf("bm-mcts at 10 iterations finished %d of 5 seeds\n", finished);
}

}  // namespace
}  // namespace tabv::algorithms
