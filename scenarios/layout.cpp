// SceneSpec -> solid boxes. Every element of the schema becomes one or more axis-aligned boxes;
// the building stays closed because the envelope (ground slab, four exterior walls, roof) is
// always present and overlaps at its edges.

#include "scenarios/layout.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace tabv::scenarios {
namespace {

constexpr double kMinExtent_m = 1e-6;  // thinner boxes are not created (no degenerate faces)

void add_box(std::vector<Box>& out, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  if ((hi - lo).minCoeff() < kMinExtent_m) return;
  out.emplace_back(lo, hi);
}

void add_prism(std::vector<Box>& out, const Rect& r, double z0, double z1) {
  add_box(out, {r.min.x(), r.min.y(), z0}, {r.max.x(), r.max.y(), z1});
}

void add_envelope(const SceneSpec& spec, std::vector<Box>& out) {
  const double t = spec.exterior_thickness_m;
  const double sx = spec.footprint.x();
  const double sy = spec.footprint.y();
  const double z0 = spec.base_z_m;
  const double zr = spec.roof_z();
  add_box(out, {-t, -t, z0 - t}, {sx + t, sy + t, z0});  // ground slab
  add_box(out, {-t, -t, zr}, {sx + t, sy + t, zr + t});  // roof
  add_box(out, {-t, -t, z0}, {0, sy + t, zr});           // wall at x = 0
  add_box(out, {sx, -t, z0}, {sx + t, sy + t, zr});      // wall at x = size.x
  add_box(out, {0, -t, z0}, {sx, 0, zr});                // wall at y = 0
  add_box(out, {0, sy, z0}, {sx, sy + t, zr});           // wall at y = size.y
}

void add_floors(const SceneSpec& spec, std::vector<Box>& out) {
  const Rect footprint{{0, 0}, spec.footprint};
  for (std::size_t k = 0; k < spec.floors.size(); ++k) {
    const FloorSpec& f = spec.floors[k];
    const double bottom = k == 0 ? f.z_m : f.z_m - f.slab_m;
    if (k > 0)
      for (const Rect& r : subtract_rects(f.extent.value_or(footprint), f.voids))
        add_prism(out, r, f.z_m - f.slab_m, f.z_m);
    // Outside its extent the storey is solid (e.g. the garage's ceiling beside the entrance).
    if (f.extent)
      for (const Rect& r : subtract_rects(footprint, {*f.extent}))
        add_prism(out, r, bottom, f.ceiling_z());
  }
}

void add_wall(const SceneSpec& spec, const WallSpec& w, std::vector<Box>& out) {
  const double z0 = spec.floors[w.floor].z_m;
  const double z1 = z0 + w.height_m;
  const Eigen::Vector2d dir = (w.to - w.from) / w.length();
  const Eigen::Vector2d across(std::abs(dir.y()) * w.thickness_m / 2,
                               std::abs(dir.x()) * w.thickness_m / 2);
  auto segment = [&](double s0, double s1, double za, double zb) {
    const Eigen::Vector2d a = w.from + dir * s0;
    const Eigen::Vector2d b = w.from + dir * s1;
    add_prism(out, Rect{a.cwiseMin(b) - across, a.cwiseMax(b) + across}, za, zb);
  };
  std::vector<DoorSpec> doors = w.doors;
  std::sort(doors.begin(), doors.end(),
            [](const DoorSpec& a, const DoorSpec& b) { return a.at_m < b.at_m; });
  double s = 0.0;
  for (const DoorSpec& d : doors) {
    const double lo = d.at_m - d.width_m / 2;
    const double hi = d.at_m + d.width_m / 2;
    segment(s, lo, z0, z1);                // wall up to the door
    segment(lo, hi, z0 + d.height_m, z1);  // lintel (none for a full-height door)
    s = hi;
  }
  segment(s, w.length(), z0, z1);
}

void add_staircase(const SceneSpec& spec, const StaircaseSpec& s, std::vector<Box>& out) {
  const double z0 = spec.floors[s.floor].z_m;
  const Eigen::Vector2d across(std::abs(s.direction.y()) * s.width_m / 2,
                               std::abs(s.direction.x()) * s.width_m / 2);
  double top = z0;
  for (int i = 0; i < s.steps(); ++i) {
    top += s.rises_m[i];
    if (i + 1 == s.steps()) top = spec.floors[s.floor + 1].z_m;  // flush with the landing
    const Eigen::Vector2d a = s.start + s.direction * (s.run_m * i);
    const Eigen::Vector2d b = s.start + s.direction * (s.run_m * (i + 1));
    add_prism(out, Rect{a.cwiseMin(b) - across, a.cwiseMax(b) + across}, z0, top);
  }
}

void add_obstacle(const SceneSpec& spec, const ObstacleSpec& o, std::vector<Box>& out) {
  const double z0 = spec.floors[o.floor].z_m;
  const Eigen::Vector2d half = o.size.head<2>() / 2;
  add_prism(out, Rect{o.at - half, o.at + half}, z0, z0 + o.size.z());
}

}  // namespace

std::vector<Rect> subtract_rects(const Rect& outer, const std::vector<Rect>& holes) {
  // Coordinate compression: cut the rectangle along every hole edge, keep the cells no hole
  // covers, merge runs of kept cells along x within each band.
  std::set<double> xs{outer.min.x(), outer.max.x()};
  std::set<double> ys{outer.min.y(), outer.max.y()};
  for (const Rect& h : holes) {
    for (double x : {h.min.x(), h.max.x()})
      if (x > outer.min.x() && x < outer.max.x()) xs.insert(x);
    for (double y : {h.min.y(), h.max.y()})
      if (y > outer.min.y() && y < outer.max.y()) ys.insert(y);
  }
  const std::vector<double> vx(xs.begin(), xs.end());
  const std::vector<double> vy(ys.begin(), ys.end());
  std::vector<Rect> out;
  for (std::size_t j = 0; j + 1 < vy.size(); ++j) {
    std::size_t i = 0;
    while (i + 1 < vx.size()) {
      auto covered = [&](std::size_t c) {
        const Eigen::Vector2d centre((vx[c] + vx[c + 1]) / 2, (vy[j] + vy[j + 1]) / 2);
        return std::any_of(holes.begin(), holes.end(),
                           [&](const Rect& h) { return h.contains(centre, 0.0); });
      };
      if (covered(i)) {
        ++i;
        continue;
      }
      std::size_t end = i + 1;
      while (end + 1 < vx.size() && !covered(end)) ++end;
      out.push_back(Rect{{vx[i], vy[j]}, {vx[end], vy[j + 1]}});
      i = end;
    }
  }
  return out;
}

bool inside_any(const std::vector<Box>& boxes, const Eigen::Vector3d& p, double margin) {
  return std::any_of(boxes.begin(), boxes.end(), [&](const Box& b) {
    return ((p - b.min()).array() > margin).all() && ((b.max() - p).array() > margin).all();
  });
}

std::vector<Box> building_boxes(const SceneSpec& spec) {
  std::vector<Box> out;
  add_envelope(spec, out);
  add_floors(spec, out);
  for (const WallSpec& w : spec.walls) add_wall(spec, w, out);
  for (const StaircaseSpec& s : spec.staircases) add_staircase(spec, s, out);
  for (const PlatformSpec& p : spec.platforms)
    add_prism(out, p.area, p.top_m - p.thickness_m, p.top_m);
  for (const ElevatedSpec& e : spec.elevated) {
    const double z0 = spec.floors[e.floor].z_m;
    add_prism(out, e.area, z0, z0 + e.height_m);
  }
  for (const ObstacleSpec& o : spec.obstacles) add_obstacle(spec, o, out);
  for (const ObstacleSpec& o : place_furniture(spec)) add_obstacle(spec, o, out);
  return out;
}

}  // namespace tabv::scenarios
