#include "scenarios/scene_loader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <string>

#include "scenarios/building.hpp"
#include "scenarios/input_error.hpp"
#include "scenarios/input_file.hpp"
#include "scenarios/layout.hpp"
#include "scenarios/mesh_io.hpp"
#include "scenarios/spec.hpp"
#include "scenarios/truth.hpp"

#ifndef TABV_SPEC_DIR
#error "TABV_SPEC_DIR must be defined (scenarios/CMakeLists.txt)"
#endif

namespace tabv::scenarios {
namespace {

constexpr double kPresetSampleStep_m = 0.05;  // spacing of the preset-path collision samples
constexpr double kHomeOnSurfaceTolM = 0.01;    // home this close above a mesh surface stands on it

std::filesystem::path resolve_spec_path(const std::string& scene) {
  const auto names = builtin_scene_names();
  if (std::find(names.begin(), names.end(), scene) != names.end()) {
    const auto path = builtin_spec_dir() / (scene + ".toml");
    if (!std::filesystem::is_regular_file(path))
      throw InputError(path.string(), "scene", "built-in spec file is missing (TABV_SPEC_DIR?)");
    return path;
  }
  const std::filesystem::path path(scene);
  if (path.extension() == ".toml") {
    (void)check_input_file(path, "scene", kMaxSpecBytes);  // exists, a file, not too large
    return path;
  }
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  throw InputError(scene, "scene", "not a built-in scene (" + list + ") nor a .toml spec file");
}

/// The highest surface of `mesh` under p (a vertical ray down from just above p), if any.
std::optional<double> surface_below(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  std::optional<double> best;
  const auto& v = mesh.vertices;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d &a = v[t[0]], &b = v[t[1]], &c = v[t[2]];
    // Barycentric coordinates of p's xy in the triangle's xy projection.
    const double det = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    if (std::abs(det) < 1e-12) continue;  // a vertical face
    const double u = ((p.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (p.y() - a.y())) / det;
    const double w = ((b.x() - a.x()) * (p.y() - a.y()) - (p.x() - a.x()) * (b.y() - a.y())) / det;
    if (u < -1e-9 || w < -1e-9 || u + w > 1 + 1e-9) continue;
    const double z = a.z() + u * (b.z() - a.z()) + w * (c.z() - a.z());
    if (z <= p.z() + kHomeOnSurfaceTolM && (!best || z > *best)) best = z;
  }
  return best;
}

/// An imported mesh: home must stand on the surface under it (the arrival test compares the
/// robot's resting height with home's: a home in the air is never reached). Rejected, not
/// snapped, so that the spec says where home really is.
void check_home_on_surface(const TriangleMesh& mesh, const SceneSpec& spec) {
  const std::optional<double> floor = surface_below(mesh, spec.home);
  std::ostringstream at;
  at << "[" << spec.home.x() << ", " << spec.home.y() << ", " << spec.home.z() << "]";
  if (!floor) throw InputError(spec.file, "home", "home " + at.str() + " has no surface under it");
  if (spec.home.z() - *floor > kHomeOnSurfaceTolM) {
    std::ostringstream s;
    s << "home " << at.str() << " is " << spec.home.z() - *floor
      << " m above the surface under it (z = " << *floor << "): put home on it";
    throw InputError(spec.file, "home", s.str());
  }
}

/// A generated building: home and the preset path must be in free space.
void check_free(const SceneSpec& spec, const std::vector<Box>& boxes) {
  const Eigen::Vector3d lifted = spec.home + Eigen::Vector3d(0, 0, kHomeSeedLift_m);
  if (inside_any(boxes, lifted))
    throw InputError(spec.file, "home", "home is inside geometry (a solid covers it)");
  for (std::size_t i = 0; i < spec.preset_path.size(); ++i) {
    const Eigen::Vector3d a = i == 0 ? lifted : spec.preset_path[i - 1];
    const Eigen::Vector3d b = spec.preset_path[i];
    const int samples = 1 + static_cast<int>((b - a).norm() / kPresetSampleStep_m);
    for (int s = 0; s <= samples; ++s) {
      if (inside_any(boxes, a + (b - a) * (static_cast<double>(s) / samples), 0.0))
        throw InputError(spec.file, "preset_path[" + std::to_string(i) + "]",
                         i == 0 ? "the path from home to this waypoint passes through geometry"
                                : "the path to this waypoint passes through geometry");
    }
  }
}

}  // namespace

std::vector<std::string> builtin_scene_names() {
  return {"two_story_house", "office_partition",     "one_way",
          "large_two_story", "single_path_elevated", "parking_garage"};
}

std::filesystem::path builtin_spec_dir() {
  if (const char* env = std::getenv("TABV_SPEC_DIR"); env != nullptr && *env != '\0') return env;
  return TABV_SPEC_DIR;
}

Scene load_scene(const std::string& scene, std::uint64_t seed) {
  const std::filesystem::path path = resolve_spec_path(scene);
  const SceneSpec spec = read_scene_spec(path, seed);
  Scene out;
  out.name = spec.name;
  out.spec_path = path.string();
  out.seed = seed;
  out.home = spec.home;
  out.default_sensor = spec.sensor;
  out.floors = spec.floor_count();
  out.preset_path = spec.preset_path;
  out.preset_aerial = spec.preset_aerial;
  for (const ElevatedSpec& e : spec.elevated) {
    const FloorSpec& storey = spec.floors[e.floor];
    out.elevated_regions.emplace_back(
        Eigen::Vector3d(e.area.min.x(), e.area.min.y(), storey.z_m + e.height_m),
        Eigen::Vector3d(e.area.max.x(), e.area.max.y(), storey.ceiling_z()));
  }
  if (spec.mesh) {
    out.mesh = read_obj(*spec.mesh);
    // Zero-area faces carry no geometry; dropping them keeps "no degenerate faces" true.
    auto& tris = out.mesh.triangles;
    const auto& v = out.mesh.vertices;
    tris.erase(std::remove_if(tris.begin(), tris.end(),
                              [&](const Eigen::Vector3i& t) {
                                return (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).norm() <= 2e-12;
                              }),
               tris.end());
    if (tris.empty()) throw InputError(spec.mesh->string(), "mesh", "only zero-area faces");
    check_home_on_surface(out.mesh, spec);
  } else {
    const std::vector<Box> boxes = building_boxes(spec);
    check_free(spec, boxes);
    out.mesh = mesh_from_boxes(boxes);
  }
  return out;
}

}  // namespace tabv::scenarios
