// TOML -> SceneSpec: the schema of scenarios/specs/README.md, read field by field so that every
// unknown key, wrong type and non-positive size is reported with its key path.

#include "scenarios/spec.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "scenarios/input_error.hpp"
#include "scenarios/input_file.hpp"
#include "scenarios/spec_reader.hpp"

namespace tabv::scenarios {
namespace {

Rect read_rect(TableView& t) {
  Rect r{t.vec2("min"), t.vec2("max")};
  if (!(r.min.x() < r.max.x() && r.min.y() < r.max.y()))
    t.reader().fail(t.path(), "min must be below max in x and in y (a zero or negative size)");
  return r;
}

int read_floor_index(TableView& t, int floor_count) {
  const int k = t.integer("floor", 0);
  if (k < 0 || k >= floor_count)
    t.reader().fail(t.key("floor"), "no floor " + std::to_string(k) + " (the spec has " +
                                        std::to_string(floor_count) + ")");
  return k;
}

Eigen::Vector2d read_direction(TableView& t) {
  const std::string d = t.string("direction");
  if (d == "+x") return {1, 0};
  if (d == "-x") return {-1, 0};
  if (d == "+y") return {0, 1};
  if (d == "-y") return {0, -1};
  t.reader().fail(t.key("direction"),
                  "must be \"+x\", \"-x\", \"+y\" or \"-y\", got \"" + d + "\"");
}

void read_floors(TableView& root, SceneSpec& spec) {
  auto floors = root.tables("floors");
  if (floors.empty()) root.reader().fail("floors", "missing: at least one [[floors]] table");
  double z = spec.base_z_m;
  for (std::size_t k = 0; k < floors.size(); ++k) {
    TableView& f = floors[k];
    FloorSpec floor;
    floor.height_m = f.positive("height");
    if (k > 0) {
      floor.slab_m = f.positive("slab", 0.2);
      z += floor.slab_m;
    } else if (f.has("slab")) {
      f.reader().fail(f.key("slab"),
                      "floor 0 stands on the ground slab (footprint.wall_thickness)");
    }
    floor.z_m = z;
    z += floor.height_m;
    for (auto& v : f.tables("voids")) {
      if (k == 0) f.reader().fail(v.path(), "floor 0 has no slab to open (it is the ground)");
      floor.voids.push_back(read_rect(v));
    }
    if (auto e = f.table("extent")) floor.extent = read_rect(*e);
    spec.floors.push_back(std::move(floor));
  }
}

WallSpec read_wall(TableView& t, const SceneSpec& spec, bool partition) {
  WallSpec w;
  w.key = t.path();
  w.partition = partition;
  w.from = t.vec2("from");
  w.to = t.vec2("to");
  w.floor = read_floor_index(t, static_cast<int>(spec.floors.size()));
  w.thickness_m = t.positive("thickness", 0.1);
  const double storey = spec.floors[w.floor].height_m;
  w.height_m = t.positive("height", partition ? 1.0 : storey);
  for (auto& d : t.tables("doors")) {
    DoorSpec door;
    door.at_m = d.number("at");
    door.width_m = d.positive("width", 0.9);
    door.height_m = d.positive("height", std::min(2.0, w.height_m));
    w.doors.push_back(door);
  }
  return w;
}

StaircaseSpec read_staircase(TableView& t, const SceneSpec& spec) {
  StaircaseSpec s;
  s.start = t.vec2("start");
  s.direction = read_direction(t);
  s.width_m = t.positive("width", 1.0);
  s.run_m = t.positive("run", 0.3);
  s.floor = read_floor_index(t, static_cast<int>(spec.floors.size()));
  if (s.floor + 1 >= static_cast<int>(spec.floors.size()))
    t.reader().fail(t.key("floor"), "staircase on the top floor leads nowhere (no floor " +
                                        std::to_string(s.floor + 1) + ")");
  const int steps = t.integer("steps");
  if (steps < 1 || steps > 1000)
    t.reader().fail(t.key("steps"), "must be between 1 and 1000, got " + std::to_string(steps));
  const double climb = spec.floors[s.floor + 1].z_m - spec.floors[s.floor].z_m;
  if (auto rise = t.optional_number("rise")) {
    if (std::abs(*rise * steps - climb) > 1e-3) {
      std::ostringstream msg;
      msg << steps << " steps x " << *rise << " m rise = " << *rise * steps << " m, but floor "
          << s.floor + 1 << " is " << climb << " m above floor " << s.floor;
      t.reader().fail(t.key("rise"), msg.str());
    }
  }
  // Uneven stairs (the garage, Sec. VII-C): each rise varies by up to +-uneven of the mean,
  // then all are scaled so they still sum to the climb (the stairs keep connecting the floors).
  const double uneven = t.number("uneven", 0.0);
  if (uneven < 0.0 || uneven >= 0.9)
    t.reader().fail(t.key("uneven"), "must be in [0, 0.9), got " + std::to_string(uneven));
  double sum = 0.0;
  for (int i = 0; i < steps; ++i) {
    const double u = t.reader().unit_draw(t.path() + ".rises[" + std::to_string(i) + "]");
    s.rises_m.push_back(1.0 + uneven * (2.0 * u - 1.0));
    sum += s.rises_m.back();
  }
  for (double& r : s.rises_m) r *= climb / sum;
  return s;
}

void read_building(TableView& root, SceneSpec& spec) {
  if (auto fp = root.table("footprint")) {
    spec.footprint = fp->vec2("size");
    if (!(spec.footprint.x() > 0.0 && spec.footprint.y() > 0.0))
      root.reader().fail("footprint.size", "must be positive in x and y");
    spec.base_z_m = fp->number("base_z", 0.0);
    spec.exterior_thickness_m = fp->positive("wall_thickness", 0.2);
  } else {
    root.reader().fail("footprint", "missing: [footprint] with size = [x, y]");
  }
  read_floors(root, spec);
  const int n = static_cast<int>(spec.floors.size());
  for (auto& w : root.tables("walls")) spec.walls.push_back(read_wall(w, spec, false));
  for (auto& w : root.tables("partitions")) spec.walls.push_back(read_wall(w, spec, true));
  for (auto& s : root.tables("staircases")) spec.staircases.push_back(read_staircase(s, spec));
  for (auto& p : root.tables("platforms")) {
    PlatformSpec platform{read_rect(p), p.number("top"), p.positive("thickness", 0.2)};
    spec.platforms.push_back(platform);
  }
  for (auto& e : root.tables("elevated")) {
    ElevatedSpec region{read_rect(e), read_floor_index(e, n), e.positive("height", 1.0)};
    spec.elevated.push_back(region);
  }
  for (auto& o : root.tables("obstacles")) {
    ObstacleSpec box;
    box.at = o.vec2("at");
    box.size = o.vec3("size");
    if (!(box.size.minCoeff() > 0.0)) o.reader().fail(o.key("size"), "must be positive");
    box.floor = read_floor_index(o, n);
    spec.obstacles.push_back(box);
  }
  for (auto& f : root.tables("furniture")) {
    FurnitureSpec group;
    group.key = f.path();
    group.region = read_rect(f);
    group.floor = read_floor_index(f, n);
    group.count = f.integer("count");
    if (group.count < 0 || group.count > 500)
      f.reader().fail(f.key("count"), "must be between 0 and 500");
    if (f.has("size")) group.size = f.vec3("size");
    if (!(group.size.minCoeff() > 0.0)) f.reader().fail(f.key("size"), "must be positive");
    group.clearance_m = f.positive("clearance", 0.6);
    spec.furniture.push_back(group);
  }
}

}  // namespace

Rect StaircaseSpec::flight() const {
  const Eigen::Vector2d end = start + direction * length();
  const Eigen::Vector2d side(std::abs(direction.y()) * width_m / 2,
                             std::abs(direction.x()) * width_m / 2);
  return Rect{start.cwiseMin(end) - side, start.cwiseMax(end) + side};
}

double SceneSpec::roof_z() const { return floors.empty() ? base_z_m : floors.back().ceiling_z(); }

const std::vector<std::string>& known_sensor_names() {
  static const std::vector<std::string> names{"depth", "lidar", "livox"};
  return names;
}

SceneSpec parse_scene_spec(std::string_view toml_text, const std::string& file, std::uint64_t seed,
                           const std::filesystem::path& base_dir) {
  check_toml_nesting(toml_text, file);
  toml::table doc;
  try {
    doc = toml::parse(toml_text, file);
  } catch (const toml::parse_error& e) {
    throw InputError(
        file, "toml",
        std::string(e.description()) + " (line " + std::to_string(e.source().begin.line) + ")");
  }
  SpecReader reader(file, seed);
  reader.read_params(doc);
  TableView root(reader, doc, "");

  SceneSpec spec;
  spec.file = file;
  spec.seed = seed;
  spec.name = root.string("name", std::filesystem::path(file).stem().string());
  spec.description = root.string("description", "");
  spec.sensor = root.string("sensor", "depth");
  const auto& sensors = known_sensor_names();
  if (std::find(sensors.begin(), sensors.end(), spec.sensor) == sensors.end())
    reader.fail("sensor", "unknown sensor \"" + spec.sensor + "\" (depth, lidar or livox)");

  if (root.has("mesh")) {
    spec.mesh = base_dir / root.string("mesh");
    spec.mesh_floors = root.integer("floors", 1);
    if (spec.mesh_floors < 1) reader.fail("floors", "must be at least 1");
  } else {
    read_building(root, spec);
  }
  spec.home = root.vec3("home");
  spec.preset_path = root.points3("preset_path");
  spec.preset_aerial = root.boolean("preset_aerial", true);

  reader.reject_unread(doc);
  if (!spec.mesh) validate_scene_spec(spec);
  return spec;
}

SceneSpec read_scene_spec(const std::filesystem::path& file, std::uint64_t seed) {
  const std::string text = read_input_file(file, "scene", kMaxSpecBytes);
  return parse_scene_spec(text, file.string(), seed, file.parent_path());
}

}  // namespace tabv::scenarios
