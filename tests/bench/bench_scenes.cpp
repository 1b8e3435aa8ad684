// Scene generation and ground truth (issue 2, "Speed": large_two_story under 2 s).
// Run: build/bench_scenes --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <string>

#include "scenarios/scene_loader.hpp"
#include "scenarios/truth.hpp"

namespace {

using tabv::scenarios::compute_ground_truth;
using tabv::scenarios::load_scene;

/// load_scene (TOML, seeded layout, CGAL mesh) plus compute_ground_truth at 0.1 m.
void BM_SceneAndTruth(benchmark::State& state, const std::string& name) {
  std::size_t triangles = 0;
  double volume = 0.0;
  for (auto _ : state) {
    const auto scene = load_scene(name, 1);
    const auto truth = compute_ground_truth(scene);
    triangles = scene.mesh.triangles.size();
    volume = truth.explorable_volume_m3();
    benchmark::DoNotOptimize(truth.explorable.data());
  }
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["explorable_m3"] = volume;
}

/// The two halves separately, for the scene the target is set on.
void BM_LoadScene(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(load_scene("large_two_story", 1).mesh.triangles.data());
}

void BM_GroundTruth(benchmark::State& state) {
  const auto scene = load_scene("large_two_story", 1);
  for (auto _ : state) benchmark::DoNotOptimize(compute_ground_truth(scene).explorable_count);
}

}  // namespace

BENCHMARK_CAPTURE(BM_SceneAndTruth, large_two_story, std::string("large_two_story"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SceneAndTruth, two_story_house, std::string("two_story_house"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SceneAndTruth, office_partition, std::string("office_partition"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SceneAndTruth, one_way, std::string("one_way"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SceneAndTruth, single_path_elevated, std::string("single_path_elevated"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SceneAndTruth, parking_garage, std::string("parking_garage"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadScene)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GroundTruth)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
