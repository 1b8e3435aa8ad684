// final.png of a run (issue 6, "Harness overhead per run under 20 ms": the picture is most of
// what a run writes). One short episode of the two-room test scene and one of large_two_story
// are run once; the benchmarks then draw their final pictures again and again.
// Run: build/bench_picture --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <string>

#include "harness/episode.hpp"
#include "harness/final_picture.hpp"
#include "harness/render.hpp"

#ifndef TABV_SOURCE_DIR
#error "TABV_SOURCE_DIR must name the source tree (tests/CMakeLists.txt)"
#endif

namespace {

using tabv::harness::EpisodeResult;

const EpisodeResult& episode(const std::string& scene) {
  static std::map<std::string, EpisodeResult> cache;
  auto it = cache.find(scene);
  if (it != cache.end()) return it->second;
  tabv::harness::EpisodeOptions o;
  o.params.scene = scene;
  o.params.energy = 120;
  o.params.time = 60;
  return cache.emplace(scene, tabv::harness::run_episode(o)).first->second;
}

std::string scene_path(const std::string& name) {
  if (name != "two_rooms") return name;
  return (std::filesystem::path(TABV_SOURCE_DIR) / "harness/experiments/scenes/two_rooms.toml").string();
}

/// The whole of write_final_picture: layers, draw, read-back, PNG, rename.
void BM_FinalPicture(benchmark::State& state, const std::string& name) {
  const EpisodeResult& result = episode(scene_path(name));
  const auto png = std::filesystem::temp_directory_path() / ("bench_picture_" + name + ".png");
  for (auto _ : state) tabv::harness::write_final_picture(result, png);
  std::filesystem::remove(png);
}

/// The PNG encode alone (1024 x 768, RGB).
void BM_PngEncode(benchmark::State& state) {
  std::vector<std::uint8_t> rgba(1024 * 768 * 4);
  for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = static_cast<std::uint8_t>((i / 4096) * 37);
  const auto png = std::filesystem::temp_directory_path() / "bench_picture_encode.png";
  for (auto _ : state) tabv::harness::write_rgb_png(png, 1024, 768, rgba);
  std::filesystem::remove(png);
}

}  // namespace

BENCHMARK_CAPTURE(BM_FinalPicture, two_rooms, std::string("two_rooms"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FinalPicture, large_two_story, std::string("large_two_story"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PngEncode)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
