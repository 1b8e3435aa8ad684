// validate_scene_spec: the geometric checks that keep a spec buildable and its topology intact
// (issue 2: "a staircase leading outside the footprint, a platform above the roof" ...), run on
// the numbers a seed fixed, so a perturbed spec is checked as strictly as a fixed one.

#include <algorithm>
#include <cmath>
#include <sstream>

#include "scenarios/input_error.hpp"
#include "scenarios/spec.hpp"

namespace tabv::scenarios {
namespace {

constexpr double kTol = 1e-6;  // metres; coordinates closer than this count as equal

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string fmt(const Eigen::Vector2d& v) {
  std::ostringstream s;
  s << '[' << v.x() << ", " << v.y() << ']';
  return s.str();
}

class Checker {
 public:
  explicit Checker(const SceneSpec& spec) : spec_(spec), footprint_{{0, 0}, spec.footprint} {}

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw InputError(spec_.file, key, problem);
  }

  void inside_footprint(const Rect& r, const std::string& key, const std::string& what) const {
    if (!footprint_.contains(r, kTol))
      fail(key, what + " " + fmt(r.min) + "-" + fmt(r.max) +
                    " leads outside the footprint [0, 0]-" + fmt(spec_.footprint));
  }

  /// Whether floor k has a slab (or ground) under point p: inside its extent, not in a void.
  [[nodiscard]] bool has_floor_at(int k, const Eigen::Vector2d& p) const {
    const FloorSpec& f = spec_.floors[k];
    if (!footprint_.contains(p, -kTol)) return false;
    if (f.extent && !f.extent->contains(p, -kTol)) return false;
    return std::none_of(f.voids.begin(), f.voids.end(),
                        [&](const Rect& v) { return v.contains(p, -kTol); });
  }

  void floors() const {
    for (std::size_t k = 0; k < spec_.floors.size(); ++k) {
      const FloorSpec& f = spec_.floors[k];
      const std::string key = "floors[" + std::to_string(k) + "]";
      for (std::size_t i = 0; i < f.voids.size(); ++i)
        inside_footprint(f.voids[i], key + ".voids[" + std::to_string(i) + "]", "void");
      if (f.extent) inside_footprint(*f.extent, key + ".extent", "extent");
    }
  }

  void walls() const {
    for (const WallSpec& w : spec_.walls) {
      const Eigen::Vector2d d = w.to - w.from;
      if (std::abs(d.x()) > kTol && std::abs(d.y()) > kTol)
        fail(w.key, "wall from " + fmt(w.from) + " to " + fmt(w.to) +
                        " is not axis-aligned (same x or same y)");
      if (w.length() < kTol) fail(w.key + ".to", "wall has zero length");
      inside_footprint(Rect{w.from.cwiseMin(w.to), w.from.cwiseMax(w.to)}, w.key, "wall");
      const double storey = spec_.floors[w.floor].height_m;
      if (w.height_m > storey + kTol)
        fail(w.key + ".height", "wall height " + fmt(w.height_m) + " m exceeds floor " +
                                    std::to_string(w.floor) + "'s clear height " + fmt(storey) +
                                    " m");
      std::vector<std::pair<double, double>> spans;
      for (std::size_t i = 0; i < w.doors.size(); ++i) {
        const DoorSpec& door = w.doors[i];
        const std::string key = w.key + ".doors[" + std::to_string(i) + "]";
        if (door.width_m > w.length() + kTol)
          fail(key + ".width", "door " + fmt(door.width_m) + " m wide is wider than its wall (" +
                                   fmt(w.length()) + " m)");
        const double lo = door.at_m - door.width_m / 2;
        const double hi = door.at_m + door.width_m / 2;
        if (lo < -kTol || hi > w.length() + kTol)
          fail(key + ".at", "door spans " + fmt(lo) + ".." + fmt(hi) +
                                " m along a wall of length " + fmt(w.length()) + " m");
        if (door.height_m > w.height_m + kTol)
          fail(key + ".height", "door height " + fmt(door.height_m) + " m exceeds the wall's " +
                                    fmt(w.height_m) + " m");
        spans.emplace_back(lo, hi);
      }
      std::sort(spans.begin(), spans.end());
      for (std::size_t i = 1; i < spans.size(); ++i)
        if (spans[i].first < spans[i - 1].second - kTol)
          fail(w.key + ".doors", "two doors overlap");
    }
    overlapping_walls();
  }

  /// Two parallel walls of one floor whose solids share more than a joint (their centre lines
  /// closer than their half thicknesses, their spans overlapping by more than the thicker one):
  /// one hides the other's doors. Walls meeting end to end, or at a corner, overlap by a
  /// thickness at most.
  void overlapping_walls() const {
    const auto& walls = spec_.walls;
    for (std::size_t i = 0; i < walls.size(); ++i)
      for (std::size_t j = i + 1; j < walls.size(); ++j) {
        const WallSpec &a = walls[i], &b = walls[j];
        if (a.floor != b.floor) continue;
        const int axis_a = std::abs(a.to.x() - a.from.x()) > kTol ? 0 : 1;  // the one it runs along
        const int axis_b = std::abs(b.to.x() - b.from.x()) > kTol ? 0 : 1;
        if (axis_a != axis_b) continue;
        const int across = 1 - axis_a;
        if (std::abs(a.from[across] - b.from[across]) >= (a.thickness_m + b.thickness_m) / 2 - kTol)
          continue;
        const double lo = std::max(std::min(a.from[axis_a], a.to[axis_a]),
                                   std::min(b.from[axis_a], b.to[axis_a]));
        const double hi = std::min(std::max(a.from[axis_a], a.to[axis_a]),
                                   std::max(b.from[axis_a], b.to[axis_a]));
        if (hi - lo > std::max(a.thickness_m, b.thickness_m) + kTol)
          fail(b.key, "overlaps " + a.key + " over " + fmt(hi - lo) +
                          " m (parallel and " + fmt(std::abs(a.from[across] - b.from[across])) +
                          " m apart): one would hide the other's doors");
      }
  }

  void staircases() const {
    for (std::size_t i = 0; i < spec_.staircases.size(); ++i) {
      const StaircaseSpec& s = spec_.staircases[i];
      const std::string key = "staircases[" + std::to_string(i) + "]";
      inside_footprint(s.flight(), key, "staircase");
      const Eigen::Vector2d before = s.start - s.direction * 0.05;
      if (!footprint_.contains(before, -kTol))
        fail(key + ".start", "staircase starts at the footprint's edge: no floor to step from");
      // The flight must rise through an opening of the upper floor's slab...
      const FloorSpec& upper = spec_.floors[s.floor + 1];
      const Rect flight = s.flight();
      const bool open_above = std::any_of(upper.voids.begin(), upper.voids.end(),
                                          [&](const Rect& v) { return v.contains(flight, kTol); });
      if (!open_above)
        fail(key, "staircase flight " + fmt(flight.min) + "-" + fmt(flight.max) +
                      " is not inside an opening (voids) of floor " + std::to_string(s.floor + 1) +
                      "'s slab: no headroom");
      // ...and land on that floor, so it keeps connecting the floors.
      const Eigen::Vector2d landing = s.start + s.direction * (s.length() + 0.05);
      if (!has_floor_at(s.floor + 1, landing))
        fail(key, "staircase top " + fmt(landing) + " does not land on floor " +
                      std::to_string(s.floor + 1) + " (outside it or in an opening)");
      if (!has_floor_at(s.floor, before))
        fail(key + ".start", "staircase does not start on floor " + std::to_string(s.floor));
    }
  }

  void solids() const {
    const double roof = spec_.roof_z();
    for (std::size_t i = 0; i < spec_.platforms.size(); ++i) {
      const PlatformSpec& p = spec_.platforms[i];
      const std::string key = "platforms[" + std::to_string(i) + "]";
      inside_footprint(p.area, key, "platform");
      if (p.top_m >= roof - kTol)
        fail(key + ".top",
             "platform top " + fmt(p.top_m) + " m is at or above the roof (" + fmt(roof) + " m)");
      if (p.top_m - p.thickness_m < spec_.base_z_m - kTol)
        fail(key + ".top",
             "platform reaches below the ground floor (" + fmt(spec_.base_z_m) + " m)");
    }
    for (std::size_t i = 0; i < spec_.elevated.size(); ++i) {
      const ElevatedSpec& e = spec_.elevated[i];
      const std::string key = "elevated[" + std::to_string(i) + "]";
      inside_footprint(e.area, key, "elevated region");
      if (e.height_m >= spec_.floors[e.floor].height_m - kTol)
        fail(key + ".height",
             "elevated region as high as floor " + std::to_string(e.floor) + "'s ceiling");
    }
    for (std::size_t i = 0; i < spec_.obstacles.size(); ++i) {
      const ObstacleSpec& o = spec_.obstacles[i];
      const std::string key = "obstacles[" + std::to_string(i) + "]";
      const Eigen::Vector2d half = o.size.head<2>() / 2;
      inside_footprint(Rect{o.at - half, o.at + half}, key, "obstacle");
      if (o.size.z() > spec_.floors[o.floor].height_m + kTol)
        fail(key + ".size", "obstacle taller than floor " + std::to_string(o.floor));
    }
    for (const FurnitureSpec& f : spec_.furniture) {
      inside_footprint(f.region, f.key, "furniture region");
      const Eigen::Vector2d room = f.region.max - f.region.min;
      if (f.size.head<2>().minCoeff() > room.minCoeff() ||
          f.size.head<2>().maxCoeff() > room.maxCoeff())
        fail(f.key + ".size", "furniture does not fit its region");
      if (f.size.z() > spec_.floors[f.floor].height_m + kTol)
        fail(f.key + ".size", "furniture taller than floor " + std::to_string(f.floor));
    }
  }

  /// Home must be inside the footprint, on a surface the vehicle can stand on.
  void home() const {
    const Eigen::Vector2d xy = spec_.home.head<2>();
    if (!footprint_.contains(xy, -kTol))
      fail("home", "home " + fmt(xy) + " is outside the footprint [0, 0]-" + fmt(spec_.footprint));
    const double z = spec_.home.z();
    std::vector<double> surfaces;
    for (std::size_t k = 0; k < spec_.floors.size(); ++k)
      if (has_floor_at(static_cast<int>(k), xy)) surfaces.push_back(spec_.floors[k].z_m);
    for (const auto& p : spec_.platforms)
      if (p.area.contains(xy)) surfaces.push_back(p.top_m);
    for (const auto& e : spec_.elevated)
      if (e.area.contains(xy)) surfaces.push_back(spec_.floors[e.floor].z_m + e.height_m);
    for (const auto& o : spec_.obstacles)
      if (((xy - o.at).cwiseAbs().array() <= o.size.head<2>().array() / 2).all())
        surfaces.push_back(spec_.floors[o.floor].z_m + o.size.z());
    const bool on_surface = std::any_of(surfaces.begin(), surfaces.end(),
                                        [&](double s) { return std::abs(s - z) < 1e-3; });
    if (!on_surface) {
      std::string floors;
      for (const auto& f : spec_.floors) floors += (floors.empty() ? "" : ", ") + fmt(f.z_m);
      fail("home",
           "home z = " + fmt(z) + " m is not on a floor surface (floors at " + floors + " m)");
    }
    for (std::size_t i = 0; i < spec_.preset_path.size(); ++i) {
      const Eigen::Vector3d& p = spec_.preset_path[i];
      if (!footprint_.contains(Eigen::Vector2d(p.head<2>()), -kTol) || p.z() <= spec_.base_z_m ||
          p.z() >= spec_.roof_z())
        fail("preset_path[" + std::to_string(i) + "]", "waypoint is outside the building");
    }
  }

 private:
  const SceneSpec& spec_;
  Rect footprint_;
};

}  // namespace

void validate_scene_spec(const SceneSpec& spec) {
  const Checker check(spec);
  check.floors();
  check.walls();
  check.staircases();
  check.solids();
  check.home();
}

}  // namespace tabv::scenarios
