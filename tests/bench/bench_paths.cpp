// Path estimates on a mid-exploration map (issue 3, "Speed"): targets one group-to-group
// estimate from the cache < 1 us, a fresh topo-graph A* < 100 us. Also, for scale, the per-frame
// ground + inflation update and uncached voxel estimates.
//
// The map: large_two_story recorded along a snake path (bench/house_map.hpp).
//
//   BM_GroundAndInflationUpdate  GroundSegments::update + InflatedViews::update per frame
//   BM_GroupLengthCached         MapPathEstimator::group_length, every pair already cached
//   BM_TopoAstarFresh            topo_astar between two random nodes
//   BM_TopoRouteFresh            topo_route between two random points (attach + A*)
//   BM_EstimateUncached/0|1      MapPathEstimator::estimate, aerial (0) / terrestrial (1),
//                                random viewpoint-like pairs under dis_thres (voxel stage)
// Run: build/bench_paths --benchmark_repetitions=3 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <exception>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "algorithms/graph/topo_astar.hpp"
#include "bench/house_map.hpp"

namespace {

namespace alg = tabv::algorithms;
using tabv::bench::model;
using tabv::bench::Model;
using tabv::bench::recording;
using tabv::bench::Recording;
using tabv::vehicle::Modality;
using tabv::vehicle::Scan;

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

/// This thread's CPU time, us: per-frame figures that do not count time the scheduler gave
/// to other processes (the benchmark shares 2 cores with builds).
double thread_cpu_us() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e6 * static_cast<double>(t.tv_sec) + 1e-3 * static_cast<double>(t.tv_nsec);
}

void BM_GroundAndInflationUpdate(benchmark::State& state) {
  const Recording& rec = recording();
  std::vector<double> ground_us, views_us, total_us;
  for (auto _ : state) {
    state.PauseTiming();
    auto grid = std::make_unique<alg::OccupancyGrid>(rec.box);
    auto ground = std::make_unique<alg::GroundSegments>(*grid);
    auto views = std::make_unique<alg::InflatedViews>(*grid, *ground);
    state.ResumeTiming();
    for (const Scan& s : rec.scans) {
      const auto mu = grid->update(s);
      const double t0 = thread_cpu_us();
      const auto gu = ground->update(mu);
      const double t1 = thread_cpu_us();
      views->update(mu, gu);
      const double t2 = thread_cpu_us();
      ground_us.push_back(t1 - t0);
      views_us.push_back(t2 - t1);
      total_us.push_back(t2 - t0);
    }
  }
  state.counters["ground_median_us"] = percentile(ground_us, 0.5);
  state.counters["ground_p90_us"] = percentile(ground_us, 0.9);
  state.counters["views_median_us"] = percentile(views_us, 0.5);
  state.counters["views_p90_us"] = percentile(views_us, 0.9);
  state.counters["median_us"] = percentile(total_us, 0.5);
  state.counters["p90_us"] = percentile(total_us, 0.9);
  state.SetLabel(rec.label);
}
BENCHMARK(BM_GroundAndInflationUpdate)->Unit(benchmark::kMillisecond)->Iterations(2);

/// Random points near topo nodes (viewpoint-like: 0-1 m off a node, in known free space).
std::vector<Eigen::Vector3d> sample_points(const Model& m, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> node(0, m.graph->size() - 1);
  std::uniform_real_distribution<double> off(-1.0, 1.0);
  std::vector<Eigen::Vector3d> out;
  while (static_cast<int>(out.size()) < count) {
    const Eigen::Vector3d p =
        m.graph->node(node(rng)).position + Eigen::Vector3d(off(rng), off(rng), 0.3 * off(rng));
    if (m.views->aerial_free(p)) out.push_back(p);
  }
  return out;
}

void BM_GroupLengthCached(benchmark::State& state) {
  const Model& m = model();
  const auto points = sample_points(m, 40, 1);  // 40 "groups": 780 pairs
  for (int a = 0; a < 40; ++a)
    for (int b = a + 1; b < 40; ++b)
      (void)m.estimator->group_length(a, points[a], b, points[b], alg::CostModality::kAverage);
  int a = 0, b = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        m.estimator->group_length(a, points[a], b, points[b], alg::CostModality::kAverage));
    if (++b == 40) b = ++a + 1;
    if (a >= 39) a = 0, b = 1;
  }
  state.SetLabel(m.label);
}
BENCHMARK(BM_GroupLengthCached);

void BM_TopoAstarFresh(benchmark::State& state) {
  const Model& m = model();
  std::mt19937_64 rng(2);
  std::uniform_int_distribution<int> node(0, m.graph->size() - 1);
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < 1000; ++i) pairs.emplace_back(node(rng), node(rng));
  std::size_t k = 0, found = 0;
  double expansions = 0;
  for (auto _ : state) {
    const auto& [s, g] = pairs[k++ % pairs.size()];
    const alg::TopoRoute r = alg::topo_astar(*m.graph, s, g);
    found += r.found;
    expansions += r.expansions;
    benchmark::DoNotOptimize(r.length_m);
  }
  state.counters["found_pct"] = 100.0 * found / std::max<double>(1, state.iterations());
  state.counters["expansions"] = expansions / std::max<double>(1, state.iterations());
  state.SetLabel(m.label);
}
BENCHMARK(BM_TopoAstarFresh)->Unit(benchmark::kMicrosecond);

void BM_TopoRouteFresh(benchmark::State& state) {
  const Model& m = model();
  const auto points = sample_points(m, 400, 3);
  std::size_t k = 0, found = 0;
  for (auto _ : state) {
    const auto& a = points[k % points.size()];
    const auto& b = points[(k * 7 + 13) % points.size()];
    ++k;
    const alg::TopoRoute r = alg::topo_route(*m.graph, a, b);
    found += r.found;
    benchmark::DoNotOptimize(r.length_m);
  }
  state.counters["found_pct"] = 100.0 * found / std::max<double>(1, state.iterations());
  state.SetLabel(m.label);
}
BENCHMARK(BM_TopoRouteFresh)->Unit(benchmark::kMicrosecond);

void BM_EstimateUncached(benchmark::State& state) {
  const Model& m = model();
  const auto modality =
      state.range(0) == 0 ? alg::CostModality::kAerial : alg::CostModality::kTerrestrial;
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> pairs;
  if (modality == alg::CostModality::kAerial) {
    const auto points = sample_points(m, 400, 4);
    for (std::size_t i = 0; i < points.size() && pairs.size() < 200; ++i)
      for (std::size_t j = i + 1; j < points.size() && pairs.size() < 200; ++j)
        if ((points[i] - points[j]).norm() < 5.0 && (points[i] - points[j]).norm() > 2.0)
          pairs.emplace_back(points[i], points[j]);
  } else {
    std::vector<Eigen::Vector3d> cells;  // sensor positions over ground cells
    m.ground->for_each_ground_cell(m.grid->box(), [&](std::int32_t i) {
      if (i % 97 == 0) cells.push_back(m.ground->sensor_position(i));
    });
    for (std::size_t i = 0; i < cells.size() && pairs.size() < 200; i += 3)
      for (std::size_t j = i + 1; j < cells.size() && pairs.size() < 200; j += 5)
        if ((cells[i] - cells[j]).norm() < 5.0 && (cells[i] - cells[j]).norm() > 2.0)
          pairs.emplace_back(cells[i], cells[j]);
  }
  if (pairs.empty()) {
    state.SkipWithError("no pairs");
    return;
  }
  std::size_t k = 0;
  double voxel = 0, topo = 0, infeasible = 0, straight = 0;
  for (auto _ : state) {
    const auto& [a, b] = pairs[k++ % pairs.size()];
    const alg::PathEstimate e = m.estimator->estimate(a, b, modality);
    voxel += e.stage == alg::EstimateStage::kVoxel;
    topo += e.stage == alg::EstimateStage::kTopoGraph;
    straight += e.stage == alg::EstimateStage::kStraightLine;
    infeasible += e.stage == alg::EstimateStage::kInfeasible;
    benchmark::DoNotOptimize(e.length_m);
  }
  const double n = std::max<double>(1, state.iterations());
  state.counters["straight_pct"] = 100 * straight / n;
  state.counters["voxel_pct"] = 100 * voxel / n;
  state.counters["topo_pct"] = 100 * topo / n;
  state.counters["infeasible_pct"] = 100 * infeasible / n;
  state.SetLabel(m.label);
}
BENCHMARK(BM_EstimateUncached)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
