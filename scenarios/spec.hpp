#pragma once
// A scene spec (CONTRACTS.md "Scene spec") after one seed has fixed its variable numbers:
// plain data, every length in metres, building coordinates with the interior footprint at
// [0, size.x] x [0, size.y] and z up. Schema and examples: scenarios/specs/README.md.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tabv::scenarios {

/// An axis-aligned rectangle in the xy plane.
struct Rect {
  Eigen::Vector2d min{0, 0};
  Eigen::Vector2d max{0, 0};

  [[nodiscard]] bool contains(const Eigen::Vector2d& p, double tol = 1e-9) const {
    return p.x() >= min.x() - tol && p.x() <= max.x() + tol && p.y() >= min.y() - tol &&
           p.y() <= max.y() + tol;
  }
  [[nodiscard]] bool contains(const Rect& r, double tol = 1e-9) const {
    return contains(r.min, tol) && contains(r.max, tol);
  }
};

/// One storey. Floor 0's surface is at `footprint_base_z`; floor k+1's surface is
/// slab_m(k+1) above the ceiling of floor k (ceiling = surface + height_m).
struct FloorSpec {
  double height_m = 2.0;       ///< clear height: floor surface to the ceiling (next slab or roof)
  double slab_m = 0.2;         ///< thickness of the slab under this floor (floors above the first)
  std::vector<Rect> voids;     ///< openings in this floor's slab (halls, stairwells)
  std::optional<Rect> extent;  ///< where this storey exists; outside it the storey is solid
  double z_m = 0.0;            ///< derived: elevation of the floor surface
  [[nodiscard]] double ceiling_z() const { return z_m + height_m; }
};

struct DoorSpec {
  double at_m = 0.0;  ///< distance along the wall from `from` to the door's centre
  double width_m = 0.9;
  double height_m = 2.0;  ///< a door as tall as the wall is a full-height gap
};

/// A straight axis-aligned wall standing on a floor; walls are boxes with their doors cut out.
struct WallSpec {
  Eigen::Vector2d from{0, 0};  ///< centre line start
  Eigen::Vector2d to{0, 0};    ///< centre line end (same x or same y as `from`)
  int floor = 0;
  double thickness_m = 0.1;
  double height_m = 0.0;   ///< resolved: default the floor's clear height
  bool partition = false;  ///< from [[partitions]] (default height 1 m, Sec. VII-A)
  std::vector<DoorSpec> doors;
  std::string key;  ///< "walls[2]" / "partitions[0]", for messages
  [[nodiscard]] double length() const { return (to - from).norm(); }
};

/// Solid steps from floor `floor` up to floor `floor + 1`.
struct StaircaseSpec {
  Eigen::Vector2d start{0, 0};      ///< centre of the first step's bottom edge
  Eigen::Vector2d direction{1, 0};  ///< unit axis the stairs rise along ("+x", "-y", ...)
  double width_m = 1.0;
  double run_m = 0.3;  ///< horizontal depth of each step
  int floor = 0;
  std::vector<double> rises_m;  ///< per step; they sum to the height between the floors
  [[nodiscard]] int steps() const { return static_cast<int>(rises_m.size()); }
  [[nodiscard]] double length() const { return run_m * steps(); }
  [[nodiscard]] Rect flight() const;  ///< the xy rectangle the steps cover
};

/// A slab at an arbitrary height (a mezzanine or gallery), reached by air.
struct PlatformSpec {
  Rect area;
  double top_m = 0.0;  ///< elevation of its upper surface
  double thickness_m = 0.2;
};

/// A raised solid floor area on a floor: a ground robot cannot roll onto it (Supp. 8.3).
struct ElevatedSpec {
  Rect area;
  int floor = 0;
  double height_m = 1.0;  ///< above the floor surface
};

/// A solid box standing on a floor (furniture, an obstacle).
struct ObstacleSpec {
  Eigen::Vector2d at{0, 0};             ///< centre in xy
  Eigen::Vector3d size{1.0, 1.0, 1.0};  ///< extent x, y, z
  int floor = 0;
};

/// Randomly placed furniture: a seeded count of boxes inside a region, kept `clearance_m`
/// apart from each other, from walls, doors, stairs and home, so free space stays connected.
struct FurnitureSpec {
  Rect region;
  int floor = 0;
  int count = 0;                         ///< resolved for the seed
  Eigen::Vector3d size{0.8, 1.4, 0.75};  ///< a desk by default; rotated 90 deg by the seed
  double clearance_m = 0.6;
  std::string key;  ///< "furniture[1]"
};

struct SceneSpec {
  std::string file;  ///< the spec file, as given (messages name it)
  std::string name;  ///< `name`, default: the file stem
  std::string description;
  std::string sensor = "depth";  ///< default sensor: depth, lidar or livox (CONTRACTS.md)
  std::uint64_t seed = 0;

  /// Imported building (`mesh = "file.obj"`, relative to the spec); then only name,
  /// description, sensor, home, preset path and `floors` (a count) apply.
  std::optional<std::filesystem::path> mesh;
  int mesh_floors = 1;

  Eigen::Vector2d footprint{10.0, 10.0};  ///< interior size x, y
  double base_z_m = 0.0;                  ///< floor 0's surface elevation
  double exterior_thickness_m = 0.2;      ///< exterior walls, ground slab and roof
  std::vector<FloorSpec> floors;
  std::vector<WallSpec> walls;  ///< walls and partitions
  std::vector<StaircaseSpec> staircases;
  std::vector<PlatformSpec> platforms;
  std::vector<ElevatedSpec> elevated;
  std::vector<ObstacleSpec> obstacles;
  std::vector<FurnitureSpec> furniture;

  Eigen::Vector3d home{0, 0, 0};  ///< home station on a floor surface
  std::vector<Eigen::Vector3d> preset_path;
  bool preset_aerial = true;

  [[nodiscard]] double roof_z() const;  ///< underside of the roof (top floor's ceiling)
  [[nodiscard]] int floor_count() const {
    return mesh ? mesh_floors : static_cast<int>(floors.size());
  }
};

/// The generator seed of one variable: the scene seed mixed with a hash of its key path
/// (e.g. "walls[2].doors[0].at"), so adding a field does not shift the others' values.
[[nodiscard]] std::uint64_t variable_seed(std::uint64_t scene_seed, std::string_view key_path);

/// Sensors a spec may name (vehicle::sensor_by_name knows each; scenarios/ may not include it).
[[nodiscard]] const std::vector<std::string>& known_sensor_names();

/// Reads a spec file, fixes its variable numbers with `seed` and validates it.
/// Throws InputError(file, key path such as "staircases[0].steps", problem).
[[nodiscard]] SceneSpec read_scene_spec(const std::filesystem::path& file, std::uint64_t seed);

/// The same from TOML text; `file` names it in messages and relative mesh paths resolve
/// against `base_dir`.
[[nodiscard]] SceneSpec parse_scene_spec(std::string_view toml_text, const std::string& file,
                                         std::uint64_t seed,
                                         const std::filesystem::path& base_dir = {});

/// Geometric checks on a resolved spec (footprint, doors, stairs, platforms, home...).
/// Called by parse_scene_spec; throws InputError naming the key.
void validate_scene_spec(const SceneSpec& spec);

}  // namespace tabv::scenarios
