// Bimodal motion planning time (issue 5, algorithms/motion/): BimodalMotionPlanner::plan for
// typical cross-room queries in a synthetic, fully observed 15 x 15 x 6 m map at 0.1 m
// (150 x 150 x 60 cells). Four rooms split by full-height walls at x = 7.5 m and y = 7.5 m
// with three 1.2 m x 2.2 m doors (A-C, A-B, C-D); room B (x < 7.5, y > 7.5) is split again by
// a 1 m partition at x = 5.5 m, so its far part B2 is reachable only over the partition; a
// table-like box in room A.
//
//   BM_Plan/terrestrial_cross_room  rolling A -> D through two doors (~16 m of driving)
//   BM_Plan/terrestrial_over_wall   rolling B1 -> B2: flies over the 1 m partition
//   BM_Plan/aerial_cross_room       flying A -> an aerial viewpoint in D through the doors
//   BM_Plan/takeoff_cross_room      rolling A -> an aerial viewpoint in D (take-off, then air)
//   BM_Plan/aerial_only_home        an aerial-only vehicle (uav-only, fuel) flying A -> home, a
//                                   terrestrial goal in D: it flies there and lands on it
// The second argument is MotionPlannerOptions::heuristic_weight x 10 (10: optimal A*; 15: the
// default; 20). Counters: expansions, trajectory duration (s) and its aerial part (s).
// Run: build/bench_motion --benchmark_repetitions=3 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>
#include <string>

#include "algorithms/ground/ground_segments.hpp"
#include "algorithms/inflation/inflated_views.hpp"
#include "algorithms/map/occupancy_grid.hpp"
#include "algorithms/motion/motion_planner.hpp"
#include "algorithms/motion/piecewise_trajectory.hpp"
#include "algorithms/voxel_world.hpp"

namespace {

namespace alg = tabv::algorithms;
using tabv::test::CellBox;
using tabv::vehicle::Modality;

struct House {
  alg::OccupancyGrid grid = tabv::test::make_grid(150, 150, 60);
  std::unique_ptr<alg::GroundSegments> ground;
  std::unique_ptr<alg::InflatedViews> views;
  tabv::vehicle::VehicleParams params;

  House() {
    tabv::test::VoxelPainter p(grid);
    p.free({{1, 1, 1}, {148, 148, 58}});
    p.occupied({{0, 0, 0}, {149, 149, 0}})
        .occupied({{0, 0, 59}, {149, 149, 59}});  // floor, ceiling
    p.occupied({{0, 0, 1}, {0, 149, 58}}).occupied({{149, 0, 1}, {149, 149, 58}});
    p.occupied({{0, 0, 1}, {149, 0, 58}}).occupied({{0, 149, 1}, {149, 149, 58}});
    // Wall x = 7.5 m with the A-C door at y = 3.0 .. 4.2 m; wall y = 7.5 m with the A-B door at
    // x = 3.0 .. 4.2 m and the C-D door at x = 11.0 .. 12.2 m (doors 2.2 m tall).
    auto wall_with_doors = [&](int axis, std::initializer_list<int> doors) {
      for (int a = 1; a <= 148; ++a) {
        bool door = false;
        for (int d : doors) door = door || (a >= d && a < d + 12);
        Eigen::Vector3i lo(75, 75, door ? 23 : 1), hi(75, 75, 58);
        lo[1 - axis] = hi[1 - axis] = a;
        p.occupied(CellBox{lo, hi});
      }
    };
    wall_with_doors(0, {30});                  // the wall at x = 7.5 m runs along y
    wall_with_doors(1, {30, 110});             // the wall at y = 7.5 m runs along x
    p.occupied({{55, 76, 1}, {55, 148, 10}});  // the 1 m partition in room B
    p.occupied({{20, 45, 1}, {32, 55, 7}});    // a table-like box in room A
    p.apply(grid);
    ground = std::make_unique<alg::GroundSegments>(grid);
    views = std::make_unique<alg::InflatedViews>(grid, *ground);
  }

  [[nodiscard]] Eigen::Vector3d rest(double x, double y) const {
    return {x, y, 0.1 + params.rest_height_m()};
  }
};

const House& house() {
  static const House h;
  return h;
}

struct Query {
  const char* name;
  alg::MotionStart start;
  alg::MotionGoal goal;
};

Query query(int which) {
  const House& h = house();
  const double sensor = h.params.sensor_mount_z_m();
  const Eigen::Vector3d z(0, 0, 1);
  switch (which) {
    case 0:
      return {"terrestrial_cross_room",
              {h.rest(2.05, 2.05), {}, 0.0, Modality::kTerrestrial},
              {h.rest(12.55, 12.55) + sensor * z, 1.0, Modality::kTerrestrial}};
    case 1:
      return {"terrestrial_over_wall",
              {h.rest(3.05, 11.05), {}, 0.0, Modality::kTerrestrial},
              {h.rest(6.55, 11.05) + sensor * z, 0.0, Modality::kTerrestrial}};
    case 2:
      return {"aerial_cross_room",
              {{2.05, 2.05, 1.55}, {}, 0.0, Modality::kAerial},
              {Eigen::Vector3d(12.55, 12.55, 1.55) + sensor * z, 1.0, Modality::kAerial}};
    case 3:
      return {"takeoff_cross_room",
              {h.rest(2.05, 2.05), {}, 0.0, Modality::kTerrestrial},
              {Eigen::Vector3d(12.55, 12.55, 1.55) + sensor * z, 1.0, Modality::kAerial}};
    default:
      return {"aerial_only_home",
              {{2.05, 2.05, 1.55}, {}, 0.0, Modality::kAerial},
              {h.rest(12.55, 12.55) + sensor * z, 1.0, Modality::kTerrestrial}};
  }
}

void BM_Plan(benchmark::State& state) {
  const House& h = house();
  const Query q = query(static_cast<int>(state.range(0)));
  alg::MotionPlannerOptions options;
  options.heuristic_weight = static_cast<double>(state.range(1)) / 10.0;
  if (state.range(0) == 4) options.modalities = alg::ModalitySet::kAerialOnly;
  const alg::BimodalMotionPlanner planner(h.grid, *h.ground, *h.views, h.params, options);
  alg::MotionPlan plan;
  for (auto _ : state) {
    plan = planner.plan(q.start, q.goal);
    benchmark::DoNotOptimize(plan.trajectory.get());
  }
  state.counters["expansions"] = plan.expansions;
  double duration = 0, aerial = 0;
  if (const auto* pw = dynamic_cast<const alg::PiecewiseTrajectory*>(plan.trajectory.get())) {
    duration = pw->duration();
    for (const auto& piece : pw->pieces())
      if (piece.modality == Modality::kAerial) aerial += piece.duration;
  }
  state.counters["duration_s"] = duration;
  state.counters["aerial_s"] = aerial;
  state.SetLabel(std::string(q.name) +
                 " w=" + std::to_string(options.heuristic_weight).substr(0, 3) + " (" +
                 alg::to_string(plan.status) + ")");
}
BENCHMARK(BM_Plan)
    ->ArgsProduct({{0, 1, 2, 3, 4}, {10}})
    ->ArgsProduct({{0, 1, 2, 3, 4}, {15, 20}})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
