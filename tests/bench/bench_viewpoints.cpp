// Viewpoint generation for one changed cluster (issue 3, "Speed": median under 2 ms), on
// large_two_story mid-exploration: a replayed scan sequence (Bullet ray casts from a
// deterministic collision-free walk from the home station) builds the map, frontier clusters,
// ground segments and inflated views; then Alg. 1 runs for one cluster per iteration, round
// robin over all clusters of the map.
//
//   BM_GenerateOneCluster/sensor:0|1   0 = the scene's LiDAR (360 x 60 deg, 4.5 m; the paper's
//                                      sensor for this scene), 1 = the depth camera
// Counters: median_ms / p90_ms / max_ms over the per-cluster wall times of the run, cpu_median_ms
// the same for the thread's CPU time (what a call costs on an idle core; the wall time also
// holds the waits of a shared, loaded machine), clusters,
// cells (mean cluster size), candidates (raw viewpoints sampled per cluster), evaluated (of
// them, those whose rays the lazy greedy cast), viewpoints (|AS| + |HS|).
// Run: build/bench_viewpoints --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "algorithms/frontier/frontier_finder.hpp"
#include "algorithms/ground/ground_segments.hpp"
#include "algorithms/inflation/inflated_views.hpp"
#include "algorithms/map/occupancy_grid.hpp"
#include "algorithms/viewpoint/ground_viewpoint_world.hpp"
#include "algorithms/viewpoint/raw_viewpoints.hpp"
#include "algorithms/viewpoint/viewpoint_generator.hpp"
#include "scenarios/scene_loader.hpp"
#include "scenarios/world.hpp"
#include "vehicle/bullet_ray_engine.hpp"

namespace {

using namespace tabv;
using Eigen::Vector3d;

double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

/// The replayed mid-exploration state of large_two_story.
struct Replay {
  scenarios::Scene scene;
  std::unique_ptr<scenarios::World> world;
  std::unique_ptr<algorithms::OccupancyGrid> grid;
  std::unique_ptr<algorithms::FrontierFinder> finder;
  std::unique_ptr<algorithms::GroundSegments> ground;
  std::unique_ptr<algorithms::InflatedViews> views;
  std::unique_ptr<algorithms::GroundViewpointWorld> vp_world;
  std::string label;

  Replay() {
    scene = scenarios::load_scene("large_two_story", 1);
    world = std::make_unique<scenarios::World>(scene.mesh);
    vehicle::BulletRayEngine engine(*world);
    const vehicle::SensorModel lidar = vehicle::sensor_by_name("lidar");

    Eigen::AlignedBox3d box = world->bounds();
    box.min() -= Vector3d::Constant(0.3);
    box.max() += Vector3d::Constant(0.3);
    grid = std::make_unique<algorithms::OccupancyGrid>(box);
    finder = std::make_unique<algorithms::FrontierFinder>(*grid);
    ground = std::make_unique<algorithms::GroundSegments>(*grid);
    views = std::make_unique<algorithms::InflatedViews>(*grid, *ground);
    vp_world = std::make_unique<algorithms::GroundViewpointWorld>(*ground, *views);

    // A deterministic walk at 1 m above home: 1 m steps, turning 90 deg whenever the step
    // (with 0.4 m clearance) would hit the building; one LiDAR scan per pose.
    Vector3d p = scene.home + Vector3d(0, 0, 1.0);
    double heading = 0.0;
    int scans = 0;
    for (int step = 0; step < 40 && scans < 16; ++step) {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.translate(p);
      pose.rotate(Eigen::AngleAxisd(heading, Vector3d::UnitZ()));
      const algorithms::MapUpdate u = grid->update(engine.scan(pose, lidar));
      finder->update(u);
      views->update(u, ground->update(u));
      ++scans;
      for (int turn = 0; turn < 4; ++turn) {
        const Vector3d dir(std::cos(heading), std::sin(heading), 0.0);
        if (!world->cast(p, p + 1.4 * dir).has_value()) {
          p += dir;
          break;
        }
        heading += std::numbers::pi / 2.0;
      }
    }
    std::size_t cells = 0;
    for (const auto& c : finder->clusters()) cells += c.cells.size();
    label = "large_two_story, " + std::to_string(scans) + " LiDAR scans, " +
            std::to_string(finder->clusters().size()) + " clusters, " + std::to_string(cells) +
            " frontier cells";
  }
};

Replay& replay() {
  static Replay r;
  return r;
}

void BM_GenerateOneCluster(benchmark::State& state) {
  Replay& r = replay();
  const vehicle::SensorModel sensor =
      vehicle::sensor_by_name(state.range(0) == 0 ? "lidar" : "depth");
  const algorithms::ViewpointGenerator gen(*r.grid, *r.vp_world, sensor);
  const auto& clusters = r.finder->clusters();
  if (clusters.empty()) {
    state.SkipWithError("no clusters in the replayed map");
    return;
  }
  std::vector<double> ms, cpu_ms;
  std::size_t next = 0, viewpoints = 0, candidates = 0, evaluated = 0, cells = 0;
  for (auto _ : state) {
    const algorithms::FrontierCluster& c = clusters[next++ % clusters.size()];
    const double c0 = thread_cpu_ms();
    const auto t0 = std::chrono::steady_clock::now();
    algorithms::GenerationStats stats;
    const algorithms::ViewpointGroup g = gen.generate(c, &stats);
    const auto t1 = std::chrono::steady_clock::now();
    cpu_ms.push_back(thread_cpu_ms() - c0);
    benchmark::DoNotOptimize(g);
    ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    viewpoints += g.as.size() + g.hs.size();
    candidates += stats.candidates;
    evaluated += stats.evaluated;
    cells += c.cells.size();
  }
  std::sort(ms.begin(), ms.end());
  std::sort(cpu_ms.begin(), cpu_ms.end());
  const auto at = [&](double q) {
    return ms[std::min(ms.size() - 1, static_cast<std::size_t>(q * ms.size()))];
  };
  state.counters["median_ms"] = at(0.5);
  state.counters["p90_ms"] = at(0.9);
  state.counters["max_ms"] = ms.back();
  state.counters["cpu_median_ms"] = cpu_ms[cpu_ms.size() / 2];
  state.counters["clusters"] = static_cast<double>(clusters.size());
  state.counters["cells"] = static_cast<double>(cells) / static_cast<double>(ms.size());
  state.counters["viewpoints"] = static_cast<double>(viewpoints) / static_cast<double>(ms.size());
  state.counters["candidates"] = static_cast<double>(candidates) / static_cast<double>(ms.size());
  state.counters["evaluated"] = static_cast<double>(evaluated) / static_cast<double>(ms.size());
  state.SetLabel(r.label + (state.range(0) == 0 ? ", lidar" : ", depth"));
}
BENCHMARK(BM_GenerateOneCluster)
    ->ArgName("sensor")
    ->Arg(0)
    ->Arg(1)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
