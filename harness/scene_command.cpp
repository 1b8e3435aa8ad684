#include "harness/scene_command.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <sstream>

#include "harness/atomic_file.hpp"
#include "harness/render.hpp"
#include "harness/input_limits.hpp"
#include "scenarios/input_error.hpp"
#include "scenarios/mesh_io.hpp"
#include "scenarios/scene_loader.hpp"

namespace tabv::harness {
namespace {

nlohmann::json vec3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

nlohmann::json scene_summary_json(const scenarios::Scene& scene,
                                  const scenarios::GroundTruth& truth) {
  const auto box = scene.bounds();
  nlohmann::json j;
  j["name"] = scene.name;
  j["spec"] = scene.spec_path;
  j["seed"] = scene.seed;
  j["bbox"] = {{"min", vec3(box.min())}, {"max", vec3(box.max())}, {"size", vec3(box.sizes())}};
  j["explorable_volume_m3"] = truth.explorable_volume_m3();
  j["explorable_voxels"] = truth.explorable_count;
  j["resolution_m"] = truth.resolution_m;
  j["triangle_count"] = scene.mesh.triangles.size();
  j["vertex_count"] = scene.mesh.vertices.size();
  j["floors"] = scene.floors;
  j["home"] = vec3(scene.home);
  j["default_sensor"] = scene.default_sensor;
  j["preset_path_waypoints"] = scene.preset_path.size();
  return j;
}

int run_scene_command(const SceneCommandOptions& options) {
  if (!(options.resolution_m > 0.0) || !(options.resolution_m <= 10.0))
    throw scenarios::InputError("command line", "--resolution", "must be in (0, 10] m");
  require_output_folder(options.out, "--out");
  // Everything that can reject the input happens before the output folder is touched.
  const auto t0 = std::chrono::steady_clock::now();
  const scenarios::Scene scene = scenarios::load_scene(options.scene, options.seed);
  const double build_s = seconds_since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  const scenarios::GroundTruth truth =
      scenarios::compute_ground_truth(scene, {.resolution_m = options.resolution_m});
  const double truth_s = seconds_since(t1);

  std::filesystem::create_directories(options.out);
  write_file_atomically(options.out / "scene.obj",
                        [&](std::ostream& out) { scenarios::write_obj(scene.mesh, out); });
  auto summary = scene_summary_json(scene, truth);
  write_file_atomically(options.out / "scene.json", summary.dump(2) + "\n");
  if (options.render) render_scene_png(scene, options.out / "scene.png");
  spdlog::info(
      "scene {} seed {}: {} triangles, explorable {:.1f} m^3 (build {:.3f} s, truth {:.3f} s)",
      scene.name, scene.seed, scene.mesh.triangles.size(), truth.explorable_volume_m3(), build_s,
      truth_s);
  return 0;
}

}  // namespace tabv::harness
