#include "algorithms/exploration/exploration_stack.hpp"

#include <algorithm>
#include <cmath>

namespace tabv::algorithms {
namespace {

PathEstimateOptions with_home(PathEstimateOptions o, const Eigen::Vector3d& home) {
  o.home = home;
  return o;
}

}  // namespace

ExplorationStack::ExplorationStack(const Eigen::AlignedBox3d& box,
                                   const vehicle::SensorModel& sensor,
                                   const Eigen::Vector3d& home,
                                   const ExplorationStackOptions& options)
    : options_(options),
      map_(box, options.map),
      frontiers_(map_, options.frontier),
      ground_(map_, options.ground),
      views_(map_, ground_, options.inflation),
      viewpoint_world_(ground_, views_),
      generator_(map_, viewpoint_world_, sensor, options.viewpoints),
      topo_(map_, options.topo),
      paths_(views_, topo_, with_home(options.paths, home)) {}

ScanIntegration ExplorationStack::integrate(const vehicle::Scan& scan) {
  ScanIntegration out;
  if (options_.hit_push_m > 0.0) {
    // Each hit a hair beyond the surface, along its ray: a floor or wall lying exactly on a
    // voxel boundary (every built-in scene's floors do) is then always discretized into the
    // solid's voxel, instead of into whichever side float rounding picks, ray by ray. Too
    // deep a push lets grazing rays carve the floor's voxels (see GroundSegments::bridged).
    pushed_ = scan;
    const Eigen::Vector3f origin = scan.sensor_pose.translation().cast<float>();
    const auto push = static_cast<float>(options_.hit_push_m);
    for (std::size_t i = 0; i < pushed_.size(); ++i)
      if (pushed_.hit[i]) {
        const Eigen::Vector3f d = pushed_.endpoints[i] - origin;
        const float n = d.norm();
        if (n > 0.0f) pushed_.endpoints[i] += d * (push / n);
      }
    out.map = map_.update(pushed_);
  } else {
    out.map = map_.update(scan);
  }
  propagate(out);
  return out;
}

ScanIntegration ExplorationStack::assume_known_pad(const Eigen::Vector3d& floor_point, double radius_m,
                                                   double clearance_m) {
  ScanIntegration out;
  const double r = map_.resolution();
  // Walk whole cells from the cell just above the floor: scene homes often lie on cell
  // boundaries (x = 9.0 at 0.1 m), where stepping coordinates by r would skip or repeat
  // columns and leave a striped pad no ground segment can grow on.
  const auto centre = map_.coord_to_index(floor_point + Eigen::Vector3d(0, 0, 0.5 * r));
  if (!centre) return out;
  const Eigen::Vector3i c0 = map_.index_to_cell(*centre);
  std::vector<std::int32_t> free, occupied;
  const int n = static_cast<int>(std::ceil(radius_m / r - 1e-9));
  const int up = std::max(1, static_cast<int>(std::ceil(clearance_m / r - 1e-9)));
  auto add = [&](const Eigen::Vector3i& c, std::vector<std::int32_t>& to) {
    if (!map_.contains_cell(c)) return;
    const std::int32_t i = map_.cell_to_index(c);
    if (!map_.is_known(i)) to.push_back(i);
  };
  for (int dx = -n; dx <= n; ++dx)
    for (int dy = -n; dy <= n; ++dy) {
      if (dx * dx + dy * dy > n * n) continue;
      const Eigen::Vector3i column = c0 + Eigen::Vector3i(dx, dy, 0);
      add(column - Eigen::Vector3i(0, 0, 1), occupied);  // the floor cell, just below the surface
      for (int k = 0; k < up; ++k) add(column + Eigen::Vector3i(0, 0, k), free);
    }
  out.map = map_.update_cells(free, occupied);
  propagate(out);
  return out;
}

void ExplorationStack::propagate(ScanIntegration& out) {
  if (out.map.empty()) return;
  // Order matters: frontiers and ground read the map; the inflated views read both map and
  // ground; viewpoints read all of them (Supp. 1-2).
  const FrontierUpdate frontier = frontiers_.update(out.map);
  const GroundUpdate ground = ground_.update(out.map);
  views_.update(out.map, ground);
  for (const auto& c : frontier.removed) {
    out.removed_clusters.push_back(c.id);
    paths_.invalidate_cluster(c.id);
  }
  out.regenerated = cache_.update(frontiers_.clusters(), generator_);
}

void ExplorationStack::record_pose(const Eigen::Vector3d& position, vehicle::Modality modality) {
  topo_.add_pose(position, modality);
}

}  // namespace tabv::algorithms
