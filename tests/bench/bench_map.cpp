// The robot's map per voxel-matched depth frame (56 x 38 rays, 3.5 m) over an 18 x 24 x 4 m box
// (issue 3, "Speed"): targets median map update < 1 ms, map + frontier update < 2 ms.
//
// A scan sequence is recorded once with the Bullet ray engine along a path through
// large_two_story (both storeys), or, if the scene loader or Bullet world fails, by the analytic
// stand-in below (the label says which); sensing is not timed. Each iteration replays the
// whole sequence into a fresh map, timing every frame (thread CPU time): counters give the
// per-frame median, 90th percentile and the median over the second half (mid-exploration),
// in microseconds.
//
//   BM_MapUpdate/0|1        OccupancyGrid::update per frame: depth frames (0), LiDAR scans
//                           (1: 283 x 49 rays, 4.5 m, the large house's sensor) on the same path
//   BM_MapAndFrontierUpdate OccupancyGrid::update + FrontierFinder::update per frame
//   BM_OcTreeInsert         octomap::OcTree::insertPointCloud(discretize) per frame, for scale
//   BM_RayKeys/0|1|2        one frame's rays: the grid's index walk (0), OcTree::computeRayKeys
//                           (1), the key-vector RayKeyTracer::compute_ray_keys (2)
//   BM_StateQuery           OccupancyGrid::state(index) on the explored map
//   BM_WriteOctomapBt       write_octomap_bt of the explored map (end of a run)
// Run: build/bench_map --benchmark_repetitions=3 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <fstream>
#include <octomap/OcTree.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <exception>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "algorithms/frontier/frontier_finder.hpp"
#include "algorithms/map/map_export.hpp"
#include "algorithms/map/occupancy_grid.hpp"
#include "algorithms/synthetic_scans.hpp"
#include "scenarios/scene_loader.hpp"
#include "scenarios/world.hpp"
#include "vehicle/bullet_ray_engine.hpp"

namespace {

using tabv::algorithms::FrontierFinder;
using tabv::algorithms::OccupancyGrid;
using tabv::vehicle::Scan;

/// Analytic stand-in for large_two_story: an 18 x 24 x 4 m shell with a slab at 2 m over two
/// thirds of the plan, interior walls with door gaps, and furniture blocks.
tabv::test::BoxWorld stand_in_house() {
  tabv::test::BoxWorld w;
  w.room = Eigen::AlignedBox3d(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(18, 24, 4));
  auto add = [&](double x0, double y0, double z0, double x1, double y1, double z1) {
    w.solids.emplace_back(Eigen::Vector3d(x0, y0, z0), Eigen::Vector3d(x1, y1, z1));
  };
  add(0, 0, 1.9, 6, 24, 2.1);    // upper floor west
  add(12, 0, 1.9, 18, 24, 2.1);  // upper floor east; the hall between is two storeys high
  for (const double x : {6.0, 12.0})
    for (const double z : {0.0, 2.1}) {
      add(x - 0.1, 0, z, x + 0.1, 3.0, z + 1.9);  // walls with door gaps at y 3-4, 11-13, 19-20
      add(x - 0.1, 4.0, z, x + 0.1, 11.0, z + 1.9);
      add(x - 0.1, 13.0, z, x + 0.1, 19.0, z + 1.9);
      add(x - 0.1, 20.0, z, x + 0.1, 24.0, z + 1.9);
    }
  for (int i = 0; i < 5; ++i)
    add(1.0 + 3.5 * i, 5.0 + 3.0 * i, 0.0, 1.8 + 3.5 * i, 5.8 + 3.0 * i, 0.8);
  return w;
}

struct Sequence {
  std::string label;
  Eigen::AlignedBox3d box;
  std::vector<Scan> scans;
};

/// Poses on a snake path over both storeys (sensor 1.0 m above each floor), kept where the
/// point has 0.3 m clearance in the six axis directions; yaw turns 0.6 rad per frame.
template <class Clearance>
std::vector<Eigen::Isometry3d> snake_path(const Eigen::AlignedBox3d& box, Clearance clearance) {
  std::vector<Eigen::Isometry3d> poses;
  int k = 0;
  for (const double z : {1.0, 3.1}) {
    int row = 0;
    for (double y = box.min().y() + 1.0; y < box.max().y() - 0.5; y += 1.5, ++row) {
      for (int i = 0; i <= 10; ++i) {
        const double t = (row % 2 == 0) ? i / 10.0 : 1.0 - i / 10.0;
        const Eigen::Vector3d p(box.min().x() + 1.0 + t * (box.sizes().x() - 2.0), y,
                                box.min().z() + z);
        if (!clearance(p)) continue;
        poses.push_back(tabv::test::sensor_pose(p, 0.6 * k, 0.15 * std::sin(0.5 * k)));
        ++k;
      }
    }
  }
  return poses;
}

Sequence record(const std::string& sensor_name) {
  Sequence seq;
  const tabv::vehicle::SensorModel depth = tabv::vehicle::sensor_by_name(sensor_name);
  try {
    const tabv::scenarios::Scene scene = tabv::scenarios::load_scene("large_two_story", 0);
    const tabv::scenarios::World world(scene.mesh);
    tabv::vehicle::BulletRayEngine engine(world);
    seq.box = world.bounds();
    auto clearance = [&](const Eigen::Vector3d& p) {
      for (int a = 0; a < 6; ++a) {
        Eigen::Vector3d d = Eigen::Vector3d::Zero();
        d[a / 2] = (a % 2) ? -1.0 : 1.0;
        const auto hit = world.cast(p, p + 40.0 * d);
        if (!hit || *hit < 0.3) return false;  // outside the building or too close
      }
      return true;
    };
    for (const auto& pose : snake_path(seq.box, clearance))
      seq.scans.push_back(engine.scan(pose, depth));
    seq.label = "large_two_story (Bullet)";
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_map: large_two_story unavailable (%s); analytic stand-in\n",
                 e.what());
    seq.scans.clear();
    const tabv::test::BoxWorld w = stand_in_house();
    seq.box = w.room;
    auto clearance = [&](const Eigen::Vector3d& p) {
      for (const auto& s : w.solids)
        if (s.exteriorDistance(p) < 0.3) return false;
      return true;
    };
    for (const auto& pose : snake_path(seq.box, clearance))
      seq.scans.push_back(w.scan(pose, depth));
    seq.label = "analytic stand-in house";
  }
  std::size_t hits = 0, rays = 0;
  for (const Scan& s : seq.scans) {
    rays += s.size();
    for (const auto h : s.hit) hits += h;
  }
  seq.label += ", " + std::to_string(seq.scans.size()) + " " + sensor_name + " frames, " +
               std::to_string(100 * hits / std::max<std::size_t>(rays, 1)) + "% hits";
  return seq;
}

const Sequence& sequence() {
  static const Sequence s = record("depth");
  return s;
}

/// The same path scanned by the 360 deg LiDAR (283 x 49 rays, 4.5 m): the large house's sensor
/// in the episodes, whose map update is the episode's largest stage (issue 14).
const Sequence& lidar_sequence() {
  static const Sequence s = record("lidar");
  return s;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

void report(benchmark::State& state, const std::vector<double>& us, std::size_t per_run,
            const char* prefix = "") {
  std::vector<double> late;
  for (std::size_t i = 0; i < us.size(); ++i)
    if (i % per_run >= per_run / 2) late.push_back(us[i]);
  const std::string p(prefix);
  state.counters[p + "median_us"] = percentile(us, 0.5);
  state.counters[p + "p90_us"] = percentile(us, 0.9);
  state.counters[p + "late_median_us"] = percentile(late, 0.5);
}

/// Per-frame times are this thread's CPU time (CLOCK_THREAD_CPUTIME_ID): on a machine shared
/// with builds and other runs, wall time mostly measures the scheduler.
struct Clock {
  using time_point = double;  // microseconds
  static double now() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return 1e6 * static_cast<double>(ts.tv_sec) + 1e-3 * static_cast<double>(ts.tv_nsec);
  }
};
double micros(double us) { return us; }

void BM_MapUpdate(benchmark::State& state) {
  const Sequence& seq = state.range(0) == 0 ? sequence() : lidar_sequence();
  std::vector<double> us;
  for (auto _ : state) {
    state.PauseTiming();
    auto grid = std::make_unique<OccupancyGrid>(seq.box);
    state.ResumeTiming();
    for (const Scan& s : seq.scans) {
      const auto t0 = Clock::now();
      const auto update = grid->update(s);
      us.push_back(micros(Clock::now() - t0));
      benchmark::DoNotOptimize(update.changed.data());
    }
  }
  report(state, us, seq.scans.size());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * seq.scans.size()));
  state.SetLabel(seq.label);
}
BENCHMARK(BM_MapUpdate)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_MapAndFrontierUpdate(benchmark::State& state) {
  const Sequence& seq = sequence();
  std::vector<double> total_us, frontier_us;
  std::size_t clusters = 0, changed = 0, touched = 0, removed_cells = 0, added_cells = 0, grown = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto grid = std::make_unique<OccupancyGrid>(seq.box);
    auto finder = std::make_unique<FrontierFinder>(*grid);
    state.ResumeTiming();
    for (const Scan& s : seq.scans) {
      const auto t0 = Clock::now();
      const auto update = grid->update(s);
      const auto t1 = Clock::now();
      const auto fu = finder->update(update);
      const auto t2 = Clock::now();
      total_us.push_back(micros(t2 - t0));
      frontier_us.push_back(micros(t2 - t1));
      benchmark::DoNotOptimize(fu.added_ids.data());
      changed += update.changed.size();
      touched += static_cast<std::size_t>(update.updated_cells);
      for (const auto& r : fu.removed) removed_cells += r.cells.size();
      grown += static_cast<std::size_t>(fu.grown_cells);
      for (const int id : fu.added_ids) added_cells += finder->find(id)->cells.size();
    }
    clusters = finder->clusters().size();
  }
  report(state, total_us, seq.scans.size());
  report(state, frontier_us, seq.scans.size(), "frontier_");
  state.counters["clusters_at_end"] = static_cast<double>(clusters);
  const double frames = static_cast<double>(state.iterations() * seq.scans.size());
  state.counters["cells_updated_per_frame"] = static_cast<double>(touched) / frames;
  state.counters["cells_changed_per_frame"] = static_cast<double>(changed) / frames;
  state.counters["cluster_cells_regrown_per_frame"] = static_cast<double>(added_cells) / frames;
  state.counters["cluster_cells_dropped_per_frame"] = static_cast<double>(removed_cells) / frames;
  state.counters["cells_grown_per_frame"] = static_cast<double>(grown) / frames;
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * seq.scans.size()));
  state.SetLabel(seq.label);
}
BENCHMARK(BM_MapAndFrontierUpdate)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_OcTreeInsert(benchmark::State& state) {
  const Sequence& seq = sequence();
  std::vector<double> us;
  for (auto _ : state) {
    state.PauseTiming();
    auto tree = std::make_unique<octomap::OcTree>(0.1);
    state.ResumeTiming();
    for (const Scan& s : seq.scans) {
      const auto t0 = Clock::now();
      const Eigen::Vector3f o = s.sensor_pose.translation().cast<float>();
      octomap::Pointcloud cloud;
      for (std::size_t i = 0; i < s.size(); ++i) {
        Eigen::Vector3f e = s.endpoints[i];
        if (!s.hit[i]) e = o + (e - o) * 1.1f;  // misses just past max range
        cloud.push_back(e.x(), e.y(), e.z());
      }
      tree->insertPointCloud(cloud, octomap::point3d(o.x(), o.y(), o.z()), s.max_range_m + 0.09,
                             false, true);
      us.push_back(micros(Clock::now() - t0));
    }
  }
  report(state, us, seq.scans.size());
  state.SetLabel(sequence().label);
}
BENCHMARK(BM_OcTreeInsert)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_RayKeys(benchmark::State& state) {
  const Sequence& seq = sequence();
  const tabv::algorithms::RayKeyTracer tracer(0.1);
  const octomap::OcTree tree(0.1);
  const OccupancyGrid grid(seq.box);  // for the index walk's box and strides
  const std::int32_t strides[3] = {1, grid.stride(1), grid.stride(2)};
  octomap::KeyRay ray;
  std::vector<octomap::OcTreeKey> keys;
  std::size_t frame = 0;
  std::int64_t n = 0;
  for (auto _ : state) {
    const Scan& s = seq.scans[frame++ % seq.scans.size()];
    const Eigen::Vector3f o = s.sensor_pose.translation().cast<float>();
    for (const auto& e : s.endpoints) {
      switch (state.range(0)) {
        case 0:
          tracer.trace_indices(o, e, grid.key_box(), strides, [&n](std::int32_t i) { n += i; });
          break;
        case 1:
          tree.computeRayKeys(octomap::point3d(o.x(), o.y(), o.z()),
                              octomap::point3d(e.x(), e.y(), e.z()), ray);
          n += static_cast<std::int64_t>(ray.size());
          break;
        default:
          tracer.compute_ray_keys(o, e, keys);
          n += static_cast<std::int64_t>(keys.size());
      }
    }
  }
  benchmark::DoNotOptimize(n);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * seq.scans[0].size()));
  state.SetLabel(state.range(0) == 0   ? "grid index walk (trace_indices)"
                 : state.range(0) == 1 ? "OcTree::computeRayKeys"
                                       : "RayKeyTracer::compute_ray_keys");
}
BENCHMARK(BM_RayKeys)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

void BM_StateQuery(benchmark::State& state) {
  static const std::unique_ptr<OccupancyGrid> grid = [] {
    auto g = std::make_unique<OccupancyGrid>(sequence().box);
    for (const Scan& s : sequence().scans) g->update(s);
    return g;
  }();
  std::mt19937_64 rng(1);
  std::uniform_int_distribution<std::int32_t> pick(0, grid->cell_count() - 1);
  std::vector<std::int32_t> indices(4096);
  for (auto& i : indices) i = pick(rng);
  int known = 0;
  for (auto _ : state) {
    for (const std::int32_t i : indices)
      known += grid->state(i) != tabv::algorithms::CellState::kUnknown;
  }
  benchmark::DoNotOptimize(known);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * indices.size()));
  state.counters["known_fraction"] =
      static_cast<double>(grid->known_count()) / static_cast<double>(grid->cell_count());
}
BENCHMARK(BM_StateQuery)->Unit(benchmark::kMicrosecond);

void BM_WriteOctomapBt(benchmark::State& state) {
  auto grid = std::make_unique<OccupancyGrid>(sequence().box);
  for (const Scan& s : sequence().scans) grid->update(s);
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("bench_map_" + std::to_string(::getpid()) + ".bt");
  for (auto _ : state) {
    std::ofstream out(path, std::ios::binary);
    tabv::algorithms::write_octomap_bt(*grid, out);
  }
  state.counters["file_kb"] = static_cast<double>(std::filesystem::file_size(path)) / 1024.0;
  state.counters["known_cells"] = grid->known_count();
  std::filesystem::remove(path);
}
BENCHMARK(BM_WriteOctomapBt)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
