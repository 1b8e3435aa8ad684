// GL depth engine speed (issue 2, "Speed": a voxel-matched 56 x 38 frame under 100 us
// including read-back). One frame = depth render + glReadPixels(GL_DEPTH_COMPONENT) +
// conversion to a world-frame Scan, in the calling thread (LP_NUM_THREADS=0). The Bullet
// engine's frame of the same poses is measured beside it for scale.
// BM_GlSphericalScan / BM_BulletSphericalScan: the same for the voxel-matched LiDAR
// (sensor:0, 283 x 49 rays) and Livox (sensor:1, 159 x 54); GL = cube faces of triangle IDs,
// one read-back, exact plane crossings per ray.
//
//   build/bench_gl_depth --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//   build/bench_gl_depth --benchmark_filter=Spherical

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "scenarios/scene_loader.hpp"
#include "scenarios/world.hpp"
#include "support/box_room.hpp"
#include "vehicle/bullet_ray_engine.hpp"
#include "vehicle/gl_depth_engine.hpp"
#include "vehicle/model.hpp"

namespace {

using namespace tabv;

/// Built-in scenes measured: the two-story house and the large one (1200-ish triangles, near
/// the notes' 1550-triangle house); a 15 x 15 x 6 m box room if a scene cannot be built.
const char* const kScenes[] = {"two_story_house", "large_two_story"};

struct Fixture {
  scenarios::Scene scene;
  std::string label;
  std::vector<Eigen::Isometry3d> poses;

  explicit Fixture(const std::string& name) {
    try {
      scene = scenarios::load_scene(name, 1);
      label = name;
    } catch (const std::exception&) {
      scene.mesh = test::box_room({0, 0, 0}, {15, 15, 6});
      scene.home = {7.5, 7.5, 0};
      label = "box_room_fallback";
    }
    // Eight poses around home, 1 m up, looking in eight directions, slightly down.
    for (int k = 0; k < 8; ++k) {
      Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
      p.translation() = scene.home + Eigen::Vector3d(0, 0, 1.0);
      p.linear() = (Eigen::AngleAxisd(k * std::numbers::pi / 4, Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()))
                       .toRotationMatrix();
      poses.push_back(p);
    }
  }
};

/// Built once per scene (range(0) indexes kScenes).
Fixture& fixture(std::int64_t index) {
  static std::vector<std::unique_ptr<Fixture>> fixtures;
  if (fixtures.empty())
    for (const char* name : kScenes) fixtures.push_back(std::make_unique<Fixture>(name));
  return *fixtures.at(static_cast<std::size_t>(index));
}

vehicle::SensorModel depth_model(int columns, int rows) {
  vehicle::SensorModel m = vehicle::sensor_by_name("depth");
  m.columns = columns;
  m.rows = rows;
  return m;
}

void report(benchmark::State& state, const Fixture& f, const vehicle::SensorModel& m,
            std::size_t hits, std::size_t rays) {
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * m.ray_count());
  state.counters["hit_fraction"] = rays ? static_cast<double>(hits) / rays : 0.0;
  state.counters["triangles"] = static_cast<double>(f.scene.mesh.triangles.size());
  state.SetLabel(f.label);
}

/// The timed loop shared by the benchmarks: one scan per iteration over the poses.
void time_scans(benchmark::State& state, Fixture& f, vehicle::RangeSensorEngine& engine,
                const vehicle::SensorModel& m) {
  std::size_t k = 0, hits = 0, rays = 0;
  for (auto _ : state) {
    const vehicle::Scan scan = engine.scan(f.poses[k++ % f.poses.size()], m);
    benchmark::DoNotOptimize(scan.endpoints.data());
    for (auto h : scan.hit) hits += h;
    rays += scan.size();
  }
  report(state, f, m, hits, rays);
}

void BM_GlDepthFrame(benchmark::State& state) {
  Fixture& f = fixture(state.range(0));
  vehicle::GlDepthEngine engine(f.scene.mesh);
  const auto m = depth_model(static_cast<int>(state.range(1)), static_cast<int>(state.range(2)));
  (void)engine.scan(f.poses[0], m);  // context growth and frame constants outside the loop
  time_scans(state, f, engine, m);
}
BENCHMARK(BM_GlDepthFrame)
    ->ArgsProduct({{0, 1}, {56}, {38}})
    ->ArgsProduct({{0, 1}, {160}, {120}})
    ->ArgNames({"scene", "cols", "rows"})
    ->Unit(benchmark::kMicrosecond);

void BM_BulletDepthFrame(benchmark::State& state) {
  Fixture& f = fixture(state.range(0));
  scenarios::World world(f.scene.mesh);
  vehicle::BulletRayEngine engine(world);
  const auto m = depth_model(static_cast<int>(state.range(1)), static_cast<int>(state.range(2)));
  time_scans(state, f, engine, m);
}
BENCHMARK(BM_BulletDepthFrame)
    ->ArgsProduct({{0, 1}, {56}, {38}})
    ->ArgsProduct({{0, 1}, {160}, {120}})
    ->ArgNames({"scene", "cols", "rows"})
    ->Unit(benchmark::kMicrosecond);

/// range(1): 0 = the LiDAR, 1 = the Livox, both voxel-matched (sensor_by_name).
vehicle::SensorModel spherical_model(std::int64_t index) {
  return vehicle::sensor_by_name(index == 0 ? "lidar" : "livox");
}

void BM_GlSphericalScan(benchmark::State& state) {
  Fixture& f = fixture(state.range(0));
  vehicle::GlDepthEngine engine(f.scene.mesh);
  const auto m = spherical_model(state.range(1));
  (void)engine.scan(f.poses[0], m);  // context growth and cube layout outside the loop
  time_scans(state, f, engine, m);
}
BENCHMARK(BM_GlSphericalScan)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->ArgNames({"scene", "sensor"})
    ->Unit(benchmark::kMicrosecond);

void BM_BulletSphericalScan(benchmark::State& state) {
  Fixture& f = fixture(state.range(0));
  scenarios::World world(f.scene.mesh);
  vehicle::BulletRayEngine engine(world);
  time_scans(state, f, engine, spherical_model(state.range(1)));
}
BENCHMARK(BM_BulletSphericalScan)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->ArgNames({"scene", "sensor"})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
