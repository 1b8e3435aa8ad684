// The motion planner's search (issue 5): statuses for blocked and unreachable queries, unknown
// space treated as blocked, determinism, the expansion budget, and many random queries whose
// every plan is checked against the map and the vehicle's limits.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <queue>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "algorithms/motion/bimodal_search.hpp"
#include "algorithms/motion/motion_planner.hpp"
#include "algorithms/motion_checks.hpp"

namespace tabv::test {
namespace {

using algorithms::MotionPlan;
using algorithms::MotionStatus;
using algorithms::to_string;

const double kMargin = MotionPlannerOptions{}.edge_margin_m;

TEST(MotionStatusTest, NamesEveryStatus) {
  EXPECT_STREQ(to_string(MotionStatus::kOk), "ok");
  EXPECT_STREQ(to_string(MotionStatus::kStartBlocked), "start_blocked");
  EXPECT_STREQ(to_string(MotionStatus::kGoalBlocked), "goal_blocked");
  EXPECT_STREQ(to_string(MotionStatus::kNoPath), "no_path");
  EXPECT_STREQ(to_string(MotionStatus::kBudgetExhausted), "budget_exhausted");
}

void expect_status(const MotionPlan& plan, MotionStatus want) {
  EXPECT_EQ(plan.status, want) << to_string(plan.status) << " instead of " << to_string(want);
  EXPECT_EQ(plan.trajectory, nullptr);
  EXPECT_FALSE(plan.ok());
}

TEST(MotionStatusTest, BlockedStarts) {
  const auto w = partition_world();
  const auto planner = w->planner();
  const MotionGoal goal = w->ground_goal({30, 15, 1});
  // Rolling 0.85 m above the floor: no ground under the wheels.
  MotionStart s = w->rolling({10, 15, 1});
  s.position.z() = 1.05;
  expect_status(planner.plan(s, goal), MotionStatus::kStartBlocked);
  // Outside the map.
  s = w->rolling({10, 15, 1});
  s.position.x() = -1.0;
  expect_status(planner.plan(s, goal), MotionStatus::kStartBlocked);
  // Flying in space never observed (above the wall), no flyable cell within the goal's snap
  // (a start inside the wall plans out: MotionAerialTest.AStartInAnOccupiedCellBesideFreeSpace...).
  const auto unseen = partition_world(Wall::kUnknownAbove);
  expect_status(unseen->planner().plan(unseen->flying({2.05, 1.55, 1.65}), goal),
                MotionStatus::kStartBlocked);
}

TEST(MotionStatusTest, BlockedGoals) {
  const auto w = partition_world();
  const auto planner = w->planner();
  const MotionStart start = w->rolling({10, 15, 1});
  // A terrestrial viewpoint on top of the 1-cell wall: a ridge, not ground.
  expect_status(
      planner.plan(start, {Eigen::Vector3d(2.05, 1.55, 1.35), 0.0, Modality::kTerrestrial}),
      MotionStatus::kGoalBlocked);
  // A terrestrial viewpoint in mid-air.
  expect_status(
      planner.plan(start, {Eigen::Vector3d(3.05, 1.55, 1.5), 0.0, Modality::kTerrestrial}),
      MotionStatus::kGoalBlocked);
  // An aerial viewpoint inside the wall, and one outside the map.
  expect_status(planner.plan(start, w->air_goal({2.05, 1.55, 0.55})), MotionStatus::kGoalBlocked);
  expect_status(planner.plan(start, w->air_goal({5.5, 1.55, 1.0})), MotionStatus::kGoalBlocked);
}

TEST(MotionStatusTest, GoalsWithinTheEdgeMarginSnapToTheNearestDrivableCell) {
  const auto w = partition_world();
  const MotionStart start = w->rolling({10, 15, 1});
  // A border cell of the floor is ground but on its segment's edge (ESDF 0); (2, 10) is the
  // nearest cell at least 0.15 m from the edge, 0.2 m away: within the default 0.3 m snap.
  const auto plan = w->planner().plan(start, w->ground_goal({0, 10, 1}));
  ASSERT_TRUE(plan.ok()) << to_string(plan.status);
  EXPECT_LE((plan.trajectory->sample(plan.trajectory->duration()).position - w->rest_on({2, 10, 1}))
                .norm(),
            1e-9);
  MotionPlannerOptions o;
  o.goal_snap_m = 0.1;
  expect_status(w->planner(o).plan(start, w->ground_goal({0, 10, 1})), MotionStatus::kGoalBlocked);
}

TEST(MotionStatusTest, NoPathWhenTheWallReachesTheTopOfTheMap) {
  const auto w = partition_world(Wall::kToTheTop);
  const auto planner = w->planner();
  expect_status(planner.plan(w->rolling({10, 15, 1}), w->ground_goal({30, 15, 1})),
                MotionStatus::kNoPath);
  expect_status(planner.plan(w->rolling({10, 15, 1}), w->air_goal({3.05, 1.55, 1.05})),
                MotionStatus::kNoPath);
  expect_status(planner.plan(w->flying({1.05, 1.55, 1.05}), w->air_goal({3.05, 1.55, 1.05})),
                MotionStatus::kNoPath);
}

TEST(MotionStatusTest, UnknownSpaceIsNotFree) {
  // The space above the wall was never observed: no flight over it.
  const auto w = partition_world(Wall::kUnknownAbove);
  const auto planner = w->planner();
  expect_status(planner.plan(w->rolling({10, 15, 1}), w->ground_goal({30, 15, 1})),
                MotionStatus::kNoPath);
  // A viewpoint in the unobserved space is blocked.
  expect_status(planner.plan(w->rolling({10, 15, 1}), w->air_goal({2.05, 1.55, 1.65})),
                MotionStatus::kGoalBlocked);
  // Once observed free, the same query plans.
  const auto known = partition_world();
  EXPECT_TRUE(
      known->planner().plan(known->rolling({10, 15, 1}), known->ground_goal({30, 15, 1})).ok());
}

std::vector<TrajectorySample> samples(const BimodalTrajectory& t) {
  std::vector<TrajectorySample> out;
  for (double s = 0; s <= t.duration() + 0.05; s += 0.05) out.push_back(t.sample(s));
  return out;
}

void expect_same(const MotionPlan& a, const MotionPlan& b) {
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a.expansions, b.expansions);
  ASSERT_EQ(a.trajectory->duration(), b.trajectory->duration());
  const auto sa = samples(*a.trajectory), sb = samples(*b.trajectory);
  ASSERT_EQ(sa.size(), sb.size());
  for (std::size_t i = 0; i < sa.size(); ++i) {
    EXPECT_EQ(sa[i].position, sb[i].position);
    EXPECT_EQ(sa[i].velocity, sb[i].velocity);
    EXPECT_EQ(sa[i].yaw, sb[i].yaw);
    EXPECT_EQ(sa[i].modality, sb[i].modality);
  }
}

TEST(MotionSearchTest, DeterministicAcrossCallsAndPlanners) {
  const auto w = stair_world();
  const MotionStart start = w->rolling({8, 10, 1});
  const MotionGoal goal = w->ground_goal({40, 10, 11});
  const auto p1 = w->planner();
  const auto p2 = w->planner();
  const MotionPlan a = p1.plan(start, goal);
  expect_same(a, p1.plan(start, goal));
  expect_same(a, p2.plan(start, goal));
}

TEST(MotionSearchTest, ExpansionBudgetIsRespectedExactly) {
  const auto w = partition_world();
  const MotionStart start = w->rolling({10, 15, 1});
  const MotionGoal goal = w->ground_goal({30, 15, 1});
  const MotionPlan full = w->planner().plan(start, goal);
  ASSERT_TRUE(full.ok());
  const int needed = full.expansions;
  ASSERT_GT(needed, 10);
  EXPECT_LE(needed, MotionPlannerOptions{}.max_expansions);

  MotionPlannerOptions o;
  o.max_expansions = needed;  // just enough: the same plan
  expect_same(full, w->planner(o).plan(start, goal));
  o.max_expansions = needed - 1;
  MotionPlan short_one = w->planner(o).plan(start, goal);
  expect_status(short_one, MotionStatus::kBudgetExhausted);
  EXPECT_EQ(short_one.expansions, needed - 1);
  o.max_expansions = 10;  // a tiny budget
  short_one = w->planner(o).plan(start, goal);
  expect_status(short_one, MotionStatus::kBudgetExhausted);
  EXPECT_EQ(short_one.expansions, 10);
}

TEST(MotionSearchTest, AerialMovesArePenalisedOnlyTowardTerrestrialTargets) {
  const auto w = partition_world();
  const algorithms::BimodalSearch search(w->grid(), w->ground(), w->views(), w->params(), {});
  // A ground cell far from walls and edges is drivable and has a take-off cell 0.5 m above it.
  const std::int32_t g = w->index({10, 15, 1});
  EXPECT_TRUE(search.drivable(g));
  EXPECT_EQ(search.takeoff_cell(g), w->index({10, 15, 6}));
  EXPECT_FALSE(search.drivable(w->index({18, 15, 1})));  // within 0.3 m of the wall
  EXPECT_FALSE(search.drivable(w->index({1, 15, 1})));   // within the edge margin (map border)
  EXPECT_FALSE(search.flyable(w->index({10, 15, 3})));   // 0.3 m above the floor: inflated
  EXPECT_TRUE(search.flyable(w->index({10, 15, 4})));
  // Toward a terrestrial goal on the same side the search never leaves the ground.
  const auto r = search.search({g, Modality::kTerrestrial},
                               {w->index({5, 25, 1}), Modality::kTerrestrial}, false);
  ASSERT_EQ(r.status, MotionStatus::kOk);
  for (const auto& p : r.path) EXPECT_EQ(p.modality, Modality::kTerrestrial);
  // Toward an aerial goal above the same cell, only a take-off and aerial moves.
  const auto a =
      search.search({g, Modality::kTerrestrial}, {w->index({5, 25, 8}), Modality::kAerial}, true);
  ASSERT_EQ(a.status, MotionStatus::kOk);
  EXPECT_EQ(a.path.front().modality, Modality::kTerrestrial);
  for (std::size_t i = 1; i < a.path.size(); ++i) EXPECT_EQ(a.path[i].modality, Modality::kAerial);
  EXPECT_EQ(a.path[1].cell, search.takeoff_cell(g));
}

// A vehicle that only flies lands on nothing but its goal, so its search toward a terrestrial
// goal bounds the rest by the flight to the take-off cell above the goal (not by rolling).
// Checked against Dijkstra over the flyable cells (26 neighbours, lengths): at w = 1 the
// flown part is the shortest flight, and at the default weight within it times w.
TEST(MotionSearchTest, AnAerialOnlyWayHomeIsTheShortestFlightThenOneLanding) {
  const auto w = partition_world();
  const auto& grid = w->grid();
  const double res = grid.resolution();
  MotionPlannerOptions o;
  o.modalities = algorithms::ModalitySet::kAerialOnly;
  const std::int32_t goal = w->index({35, 15, 1});  // beyond the wall, on the floor
  const algorithms::BimodalSearch probe(grid, w->ground(), w->views(), w->params(), o);
  const std::int32_t top = probe.takeoff_cell(goal);
  ASSERT_GE(top, 0);
  // Dijkstra from `top` over flyable cells: the exact shortest flight to it from anywhere.
  std::vector<double> dist(grid.cell_count(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, std::int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[top] = 0.0;
  open.push({0.0, top});
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[i]) continue;
    const Eigen::Vector3i c = grid.index_to_cell(i);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const Eigen::Vector3i n = c + Eigen::Vector3i(dx, dy, dz);
          if ((dx == 0 && dy == 0 && dz == 0) || !grid.contains_cell(n)) continue;
          const std::int32_t ni = grid.cell_to_index(n);
          if (!probe.flyable(ni)) continue;
          const double nd = d + res * std::sqrt(double(dx * dx + dy * dy + dz * dz));
          if (nd < dist[ni]) {
            dist[ni] = nd;
            open.push({nd, ni});
          }
        }
  }
  auto flown = [&](const algorithms::SearchResult& r) {
    double length = 0.0;
    for (std::size_t k = 1; k + 1 < r.path.size(); ++k)
      length += res * (grid.index_to_cell(r.path[k].cell) - grid.index_to_cell(r.path[k - 1].cell))
                          .cast<double>()
                          .norm();
    return length;
  };
  int checked = 0;
  for (const Eigen::Vector3i start : {Eigen::Vector3i(8, 8, 8), Eigen::Vector3i(10, 22, 14),
                                      Eigen::Vector3i(15, 12, 6), Eigen::Vector3i(6, 20, 12)}) {
    const std::int32_t s = grid.cell_to_index(start);
    ASSERT_TRUE(probe.flyable(s));
    for (const double weight : {1.0, MotionPlannerOptions{}.heuristic_weight}) {
      o.heuristic_weight = weight;
      const algorithms::BimodalSearch search(grid, w->ground(), w->views(), w->params(), o);
      const auto r = search.search({s, Modality::kAerial}, {goal, Modality::kTerrestrial}, false);
      ASSERT_EQ(r.status, MotionStatus::kOk);
      // Flown all the way to the cell above the goal, then the one landing onto it.
      ASSERT_GE(r.path.size(), 3u);
      EXPECT_EQ(r.path.back().cell, goal);
      EXPECT_EQ(r.path.back().modality, Modality::kTerrestrial);
      EXPECT_EQ(r.path[r.path.size() - 2].cell, top);
      for (std::size_t k = 0; k + 1 < r.path.size(); ++k)
        EXPECT_EQ(r.path[k].modality, Modality::kAerial);
      const double shortest = dist[s];
      EXPECT_GE(flown(r), shortest - 1e-6);
      // Weighted A*'s bound on the whole cost, the landing (in metres of flight) included.
      const MotionPlannerOptions defaults;
      const double landing_m = defaults.mode_switch_cost_s * w->params().max_speed_aerial_mps +
                               defaults.takeoff_height_m;
      EXPECT_LE(flown(r), weight * (shortest + landing_m) - landing_m + 1e-4) << "weight " << weight;
      if (weight == 1.0) EXPECT_NEAR(flown(r), shortest, 1e-4);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 8);
}

/// Random drivable ground cells and flyable cells of a world.
struct Places {
  std::vector<std::int32_t> ground, air;
};
Places places(const MotionWorld& w) {
  const algorithms::BimodalSearch search(w.grid(), w.ground(), w.views(), w.params(), {});
  Places p;
  for (std::int32_t i = 0; i < w.grid().cell_count(); ++i) {
    if (search.drivable(i)) p.ground.push_back(i);
    if (search.flyable(i)) p.air.push_back(i);
  }
  return p;
}

void random_queries(const MotionWorld& w, std::uint64_t seed, int count, double weight) {
  const Places pl = places(w);
  ASSERT_FALSE(pl.ground.empty());
  ASSERT_FALSE(pl.air.empty());
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> yaw(-3.14, 3.14);
  auto pick = [&](const std::vector<std::int32_t>& v) { return v[rng() % v.size()]; };
  MotionPlannerOptions o;
  o.heuristic_weight = weight;
  const auto planner = w.planner(o);
  int ok = 0;
  for (int q = 0; q < count; ++q) {
    const bool start_air = rng() % 3 == 0, goal_air = rng() % 2 == 0;
    const Eigen::Vector3i sc = w.grid().index_to_cell(pick(start_air ? pl.air : pl.ground));
    const Eigen::Vector3i gc = w.grid().index_to_cell(pick(goal_air ? pl.air : pl.ground));
    const MotionStart start = start_air ? w.flying(centre(sc), yaw(rng)) : w.rolling(sc, yaw(rng));
    const MotionGoal goal =
        goal_air ? w.air_goal(centre(gc), yaw(rng)) : w.ground_goal(gc, yaw(rng));
    const MotionPlan plan = planner.plan(start, goal);
    SCOPED_TRACE("query " + std::to_string(q) + ": " + to_string(plan.status));
    if (!plan.ok()) {
      // Every drivable and flyable cell of these worlds is reachable from every other.
      ADD_FAILURE() << "no plan from " << sc.transpose() << " to " << gc.transpose();
      continue;
    }
    ++ok;
    const Sampled x = sample_all(*plan.trajectory, start.modality, 0.02);
    EXPECT_TRUE(stays_safe(x, w, kMargin));
    EXPECT_TRUE(respects_limits(x, w.params()));
    EXPECT_EQ(x.s.back().modality, goal.modality);
    if (goal_air && start_air) {
      EXPECT_FALSE(x.any(Modality::kTerrestrial));
    }
  }
  EXPECT_EQ(ok, count);
}

TEST(MotionSearchTest, RandomQueriesOnThePartitionMapAreSafeAndWithinLimits) {
  const auto w = partition_world();
  random_queries(*w, 11, 12, 1.0);  // optimal A*
  random_queries(*w, 11, 12, MotionPlannerOptions{}.heuristic_weight);
}

TEST(MotionSearchTest, RandomQueriesOnTheStairMapAreSafeAndWithinLimits) {
  const auto w = stair_world();
  random_queries(*w, 12, 12, 1.0);
  random_queries(*w, 12, 12, MotionPlannerOptions{}.heuristic_weight);
}

TEST(MotionSearchTest, OptionsAreValidated) {
  const auto w = partition_world();
  EXPECT_NO_THROW(MotionPlannerOptions{}.validate());
  auto bad = [&](auto&& edit, const std::string& field) {
    MotionPlannerOptions o;
    edit(o);
    try {
      (void)w->planner(o);
      ADD_FAILURE() << field << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  bad([](MotionPlannerOptions& o) { o.heuristic_weight = 0.5; }, "heuristic_weight");
  bad([](MotionPlannerOptions& o) { o.aerial_penalty = 0.0; }, "aerial_penalty");
  bad([](MotionPlannerOptions& o) { o.edge_margin_m = -0.1; }, "edge_margin_m");
  bad([](MotionPlannerOptions& o) { o.takeoff_height_m = 0.0; }, "takeoff_height_m");
  bad([](MotionPlannerOptions& o) { o.goal_snap_m = std::nan(""); }, "goal_snap_m");
  bad([](MotionPlannerOptions& o) { o.max_expansions = -1; }, "max_expansions");
}

}  // namespace
}  // namespace tabv::test
