// Rays per second of the Bullet ray-cast sensors (issue 2, "Speed"), in large_two_story when
// the scene loader is built, else in a stand-in box building (the label says which).
//
//   BM_BareBulletLoop/rays:0|1  the reference: a bare loop of closest-hit
//                               btBvhTriangleMeshShape::performRaycast over precomputed
//                               segments (0 = the depth frames' rays, 1 = the LiDAR scans')
//   BM_WorldRayTest/rays:0|1    the same segments through btCollisionWorld::rayTest +
//                               ClosestRayResultCallback (single thread only: not thread-safe)
//   BM_DepthFrame/threads:1|2   BulletRayEngine depth frames (56 x 38) from fixed poses
//   BM_LidarScan/threads:1|2    BulletRayEngine LiDAR scans (283 x 49) from the same poses
// Targets: engine >= 80% of the bare loop's rays/s; LiDAR 2 threads >= 1.7x 1 thread.
// All in real (wall) time, so 1 and 2 threads compare; run on a quiet machine (the two
// cores are often hyperthreads, so another process slows even CPU time).
// Run: build/bench_sensors --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>
#include <benchmark/benchmark.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "scenarios/world.hpp"
#include "support/box_room.hpp"
#include "vehicle/bullet_ray_engine.hpp"

// -DTABV_BENCH_STAND_IN forces the stand-in building (e.g. a build without the scene loader).
#if __has_include("scenarios/scene_loader.hpp") && !defined(TABV_BENCH_STAND_IN)
#include "scenarios/scene_loader.hpp"
#define TABV_BENCH_HAS_SCENE_LOADER 1
#endif

namespace {

using tabv::scenarios::TriangleMesh;
using tabv::scenarios::World;
using tabv::vehicle::BulletRayEngine;
using tabv::vehicle::Scan;
using tabv::vehicle::SensorModel;

/// The minimal closest-hit callback: keep the smallest fraction (see scenarios/world.cpp).
struct BareClosestHit final : btTriangleRaycastCallback {
  BareClosestHit(const btVector3& from, const btVector3& to)
      : btTriangleRaycastCallback(from, to, kF_None) {}
  btScalar reportHit(const btVector3&, btScalar fraction, int, int triangle) override {
    triangle_ = triangle;
    return fraction;
  }
  int triangle_ = -1;
};

/// Stand-in building: an 18 x 24 x 4 m box with a mid floor slab and some solid blocks.
TriangleMesh stand_in_building() {
  TriangleMesh mesh = tabv::test::box_room({0, 0, 0}, {18, 24, 4});
  const auto add_box = [&](Eigen::Vector3d lo, Eigen::Vector3d hi) {
    const TriangleMesh b = tabv::test::box_room(lo, hi);
    const int base = static_cast<int>(mesh.vertices.size());
    mesh.vertices.insert(mesh.vertices.end(), b.vertices.begin(), b.vertices.end());
    for (const auto& t : b.triangles)
      mesh.triangles.emplace_back(base + t[0], base + t[2], base + t[1]);
  };
  add_box({0, 12, 1.9}, {18, 24, 2.1});  // upper floor over half the plan
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 4; ++j)
      add_box({1.0 + 3.0 * i, 1.0 + 6.0 * j, 0.0}, {1.6 + 3.0 * i, 1.5 + 6.0 * j, 0.9 + 0.1 * j});
  return mesh;
}

struct Bench {
  std::string scene_label;
  TriangleMesh mesh;
  std::unique_ptr<World> world;
  std::vector<Eigen::Isometry3d> poses;
  SensorModel depth = tabv::vehicle::sensor_by_name("depth");
  SensorModel lidar = tabv::vehicle::sensor_by_name("lidar");
  std::vector<btVector3> segments[2];  // from, to pairs: depth rays, LiDAR rays

  /// Whether `p` lies in free space: rays along +-x, +-y, +-z all hit the front face of a
  /// triangle (the mesh is wound counter-clockwise seen from the free side) at > 0.3 m.
  bool in_free_space(const Eigen::Vector3d& p) {
    for (int k = 0; k < 6; ++k) {
      Eigen::Vector3d d = Eigen::Vector3d::Zero();
      d[k / 2] = (k % 2) ? -1.0 : 1.0;
      const btVector3 from(p.x(), p.y(), p.z());
      const Eigen::Vector3d far = p + 100.0 * d;
      const btVector3 to(far.x(), far.y(), far.z());
      BareClosestHit cb(from, to);
      world->mesh_shape().performRaycast(&cb, from, to);
      if (cb.triangle_ < 0 || cb.m_hitFraction * 100.0 < 0.3) return false;
      const Eigen::Vector3i t = mesh.triangles[static_cast<std::size_t>(cb.triangle_)];
      const Eigen::Vector3d n = (mesh.vertices[t[1]] - mesh.vertices[t[0]])
                                    .cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
      if (n.dot(d) >= 0.0) return false;
    }
    return true;
  }

  Bench() {
#ifdef TABV_BENCH_HAS_SCENE_LOADER
    try {
      mesh = tabv::scenarios::load_scene("large_two_story", 0).mesh;
      scene_label = "large_two_story";
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_sensors: large_two_story failed (%s); using a stand-in\n",
                   e.what());
    }
#endif
    if (scene_label.empty()) {
      mesh = stand_in_building();
      scene_label = "stand-in box building";
    }
    world = std::make_unique<World>(mesh);
    scene_label += " (" + std::to_string(world->triangle_count()) + " triangles)";

    // Fixed poses: a grid over the plan at four heights, kept where the point is in free space.
    const Eigen::AlignedBox3d box = world->bounds();
    const Eigen::Vector3d size = box.sizes();
    for (const double fz : {0.15, 0.4, 0.65, 0.9}) {
      for (int i = 1; i <= 5; ++i) {
        for (int j = 1; j <= 5; ++j) {
          const Eigen::Vector3d p =
              box.min() + Eigen::Vector3d(size.x() * i / 6.0, size.y() * j / 6.0, size.z() * fz);
          if (!in_free_space(p)) continue;
          Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
          pose.translate(p);
          pose.rotate(
              Eigen::AngleAxisd(0.7 * static_cast<double>(poses.size()), Eigen::Vector3d::UnitZ()));
          poses.push_back(pose);
        }
      }
    }
    if (poses.empty()) {
      std::fprintf(stderr, "bench_sensors: no free-space pose found in %s\n", scene_label.c_str());
      std::abort();
    }
    scene_label += ", " + std::to_string(poses.size()) + " poses";

    const SensorModel* models[2] = {&depth, &lidar};
    for (int m = 0; m < 2; ++m) {
      const auto dirs = tabv::vehicle::ray_directions(*models[m]);
      for (const auto& pose : poses) {
        const Eigen::Vector3f o = pose.translation().cast<float>();
        for (const auto& d : dirs) {
          const Eigen::Vector3f to =
              (pose.translation() + pose.linear() * (d.cast<double>() * models[m]->max_range_m))
                  .cast<float>();
          segments[m].emplace_back(o.x(), o.y(), o.z());
          segments[m].emplace_back(to.x(), to.y(), to.z());
        }
      }
    }
  }
};

Bench& bench() {
  static Bench b;
  return b;
}

/// One iteration = one pose's worth of segments (a frame or a scan), as in the engine runs.
void BM_BareBulletLoop(benchmark::State& state) {
  Bench& b = bench();
  const auto& seg = b.segments[state.range(0)];
  const std::size_t per_frame = seg.size() / 2 / b.poses.size();
  btBvhTriangleMeshShape& shape = b.world->mesh_shape();
  std::size_t frame = 0;
  for (auto _ : state) {
    const std::size_t first = (frame++ % b.poses.size()) * per_frame;
    int hits = 0;
    for (std::size_t i = first; i < first + per_frame; ++i) {
      BareClosestHit cb(seg[2 * i], seg[2 * i + 1]);
      shape.performRaycast(&cb, seg[2 * i], seg[2 * i + 1]);
      hits += cb.triangle_ >= 0;
    }
    benchmark::DoNotOptimize(hits);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * per_frame));
  state.SetLabel(b.scene_label);
}
BENCHMARK(BM_BareBulletLoop)
    ->ArgName("rays")
    ->Arg(0)
    ->Arg(1)
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

void BM_WorldRayTest(benchmark::State& state) {
  Bench& b = bench();
  const auto& seg = b.segments[state.range(0)];
  const std::size_t per_frame = seg.size() / 2 / b.poses.size();
  btDiscreteDynamicsWorld& dyn = b.world->dynamics();
  std::size_t frame = 0;
  for (auto _ : state) {
    const std::size_t first = (frame++ % b.poses.size()) * per_frame;
    int hits = 0;
    for (std::size_t i = first; i < first + per_frame; ++i) {
      btCollisionWorld::ClosestRayResultCallback cb(seg[2 * i], seg[2 * i + 1]);
      dyn.rayTest(seg[2 * i], seg[2 * i + 1], cb);
      hits += cb.hasHit();
    }
    benchmark::DoNotOptimize(hits);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * per_frame));
  state.SetLabel(b.scene_label);
}
BENCHMARK(BM_WorldRayTest)
    ->ArgName("rays")
    ->Arg(0)
    ->Arg(1)
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

/// The engine with `threads` threads, built once per thread count (persistent arena).
BulletRayEngine& engine(int threads) {
  static std::unique_ptr<BulletRayEngine> engines[3];
  auto& e = engines[std::clamp(threads, 1, 2)];
  if (!e)
    e = std::make_unique<BulletRayEngine>(
        *bench().world, tabv::vehicle::BulletRayEngineOptions{.threads = threads});
  return *e;
}

void run_engine(benchmark::State& state, const SensorModel& model) {
  Bench& b = bench();
  BulletRayEngine& e = engine(static_cast<int>(state.range(0)));
  std::size_t frame = 0;
  for (auto _ : state) {
    Scan scan = e.scan(b.poses[frame++ % b.poses.size()], model);
    benchmark::DoNotOptimize(scan.endpoints.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * model.ray_count());
  state.SetLabel(b.scene_label);
}

void BM_DepthFrame(benchmark::State& state) { run_engine(state, bench().depth); }
BENCHMARK(BM_DepthFrame)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

void BM_LidarScan(benchmark::State& state) { run_engine(state, bench().lidar); }
BENCHMARK(BM_LidarScan)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
