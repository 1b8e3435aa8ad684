// place_furniture: the seeded furniture of a spec (issue 2: "furniture count/positions").
// Each piece keeps `clearance_m` from walls, door approaches, stairs, other solids, home and the
// other pieces; disjoint obstacles that touch neither each other nor the walls cannot split a
// room, so the building's topology (and the ground truth's connectivity) is kept.

#include <cmath>
#include <random>

#include "scenarios/layout.hpp"

namespace tabv::scenarios {
namespace {

constexpr int kAttemptsPerPiece = 200;
constexpr double kDoorApproach_m = 1.0;   // kept free on both sides of a door
constexpr double kStairApproach_m = 1.0;  // kept free before the first and after the last step
constexpr double kHomeKeepout_m = 1.0;    // half-size of the square kept free around home

bool overlaps(const Rect& a, const Rect& b) {
  return a.min.x() < b.max.x() && b.min.x() < a.max.x() && a.min.y() < b.max.y() &&
         b.min.y() < a.max.y();
}

Rect grown(const Rect& r, double d) {
  return Rect{(r.min.array() - d).matrix(), (r.max.array() + d).matrix()};
}

Rect around(const Eigen::Vector2d& c, const Eigen::Vector2d& half) {
  return Rect{c - half, c + half};
}

/// Everything a piece of furniture on floor `k` must stay clear of (before the clearance).
std::vector<Rect> keepouts(const SceneSpec& spec, int k) {
  std::vector<Rect> out;
  const Rect footprint{{0, 0}, spec.footprint};
  const FloorSpec& f = spec.floors[k];
  for (const Rect& v : f.voids) out.push_back(v);
  if (f.extent)
    for (const Rect& r : subtract_rects(footprint, {*f.extent})) out.push_back(r);
  for (const WallSpec& w : spec.walls) {
    if (w.floor != k) continue;
    const Eigen::Vector2d dir = (w.to - w.from) / w.length();
    const Eigen::Vector2d normal(std::abs(dir.y()), std::abs(dir.x()));
    out.push_back(Rect{w.from.cwiseMin(w.to) - normal * w.thickness_m / 2,
                       w.from.cwiseMax(w.to) + normal * w.thickness_m / 2});
    for (const DoorSpec& d : w.doors) {
      const Eigen::Vector2d c = w.from + dir * d.at_m;
      const Eigen::Vector2d half =
          dir.cwiseAbs() * d.width_m / 2 + normal * (w.thickness_m / 2 + kDoorApproach_m);
      out.push_back(around(c, half));
    }
  }
  for (const StaircaseSpec& s : spec.staircases) {
    if (s.floor != k && s.floor + 1 != k) continue;
    const Rect flight = s.flight();
    const Eigen::Vector2d along = s.direction.cwiseAbs() * kStairApproach_m;
    out.push_back(Rect{flight.min - along, flight.max + along});
  }
  for (const ElevatedSpec& e : spec.elevated)
    if (e.floor == k) out.push_back(e.area);
  for (const ObstacleSpec& o : spec.obstacles)
    if (o.floor == k) out.push_back(around(o.at, o.size.head<2>() / 2));
  if (std::abs(spec.home.z() - f.z_m) < 0.5)
    out.push_back(around(spec.home.head<2>(), Eigen::Vector2d::Constant(kHomeKeepout_m)));
  return out;
}

}  // namespace

std::vector<ObstacleSpec> place_furniture(const SceneSpec& spec) {
  std::vector<ObstacleSpec> placed;
  for (const FurnitureSpec& group : spec.furniture) {
    std::vector<Rect> blocked = keepouts(spec, group.floor);
    for (const ObstacleSpec& o : placed)
      if (o.floor == group.floor) blocked.push_back(around(o.at, o.size.head<2>() / 2));
    const Rect inner{Eigen::Vector2d::Constant(group.clearance_m),
                     (spec.footprint.array() - group.clearance_m).matrix()};
    std::mt19937_64 gen(variable_seed(spec.seed, group.key));
    auto unit = [&gen] { return static_cast<double>(gen() >> 11) * 0x1.0p-53; };
    for (int piece = 0; piece < group.count; ++piece) {
      for (int attempt = 0; attempt < kAttemptsPerPiece; ++attempt) {
        Eigen::Vector2d size = group.size.head<2>();
        if (unit() < 0.5) size = size.reverse().eval();  // turned by 90 degrees
        const Eigen::Vector2d room = group.region.max - group.region.min - size;
        if (room.minCoeff() < 0.0) continue;
        const Eigen::Vector2d lo = group.region.min + size / 2;
        const Eigen::Vector2d at(lo.x() + unit() * room.x(), lo.y() + unit() * room.y());
        const Rect box = around(at, size / 2);
        const Rect padded = grown(box, group.clearance_m);
        if (!inner.contains(box, 0.0)) continue;
        bool free = true;
        for (const Rect& b : blocked) free = free && !overlaps(padded, b);
        if (!free) continue;
        placed.push_back(ObstacleSpec{at, {size.x(), size.y(), group.size.z()}, group.floor});
        blocked.push_back(box);
        break;
      }
    }
  }
  return placed;
}

}  // namespace tabv::scenarios
