#pragma once
// A built scene: what a spec (TOML, or an imported OBJ) becomes for one seed.
// The world (Bullet, OSMesa) and the ground truth are derived from `mesh`.

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "scenarios/mesh.hpp"

namespace tabv::scenarios {

struct Scene {
  std::string name;            ///< spec name (built-in name or file stem)
  std::string spec_path;       ///< the spec file it was built from
  std::uint64_t seed = 0;      ///< the seed that perturbed the spec's variable parts
  TriangleMesh mesh;           ///< closed enough to flood-fill from home; z up, metres
  Eigen::Vector3d home{0, 0, 0};  ///< home station: a point on the floor surface (departure and return)
  std::string default_sensor = "depth";  ///< "depth", "lidar" or "livox" (CONTRACTS.md)
  int floors = 1;              ///< number of storeys reported in scene.json
  /// Optional preset path (Fig. 8(c), Supp. 8.3): waypoints the vehicle follows first with
  /// the planner off; budgets start when it ends. Empty for most scenes.
  std::vector<Eigen::Vector3d> preset_path;
  bool preset_aerial = true;   ///< modality of the preset path
  /// The air above each [[elevated]] region of the spec (Supp. 8.3's elevated region): its
  /// footprint from the raised floor up to its storey's ceiling. metrics.csv reports how much
  /// of it a run observed (elevated_coverage).
  std::vector<Eigen::AlignedBox3d> elevated_regions;

  [[nodiscard]] Eigen::AlignedBox3d bounds() const { return mesh.bounds(); }
};

}  // namespace tabv::scenarios
