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
    : map_(box, options.map),
      frontiers_(map_, options.frontier),
      ground_(map_, options.ground),
      views_(map_, ground_, options.inflation),
      viewpoint_world_(ground_, views_),
      generator_(map_, viewpoint_world_, sensor, options.viewpoints),
      topo_(map_, options.topo),
      paths_(views_, topo_, with_home(options.paths, home)) {}

ScanIntegration ExplorationStack::integrate(const vehicle::Scan& scan) {
  ScanIntegration out;
  out.map = map_.update(scan);
  propagate(out);
  return out;
}

ScanIntegration ExplorationStack::assume_known_pad(const Eigen::Vector3d& floor_point, double radius_m,
                                                   double clearance_m) {
  const double r = map_.resolution();
  std::vector<std::int32_t> free, occupied;
  const int n = static_cast<int>(std::ceil(radius_m / r));
  const int up = std::max(1, static_cast<int>(std::ceil(clearance_m / r)));
  for (int dx = -n; dx <= n; ++dx)
    for (int dy = -n; dy <= n; ++dy) {
      if (dx * dx + dy * dy > n * n) continue;
      const Eigen::Vector3d p = floor_point + Eigen::Vector3d(dx * r, dy * r, 0.0);
      // The floor cell lies just below the surface; the free cells start just above it.
      if (const auto below = map_.coord_to_index(p - Eigen::Vector3d(0, 0, 0.5 * r)))
        if (!map_.is_known(*below)) occupied.push_back(*below);
      for (int k = 0; k < up; ++k)
        if (const auto c = map_.coord_to_index(p + Eigen::Vector3d(0, 0, (k + 0.5) * r)))
          if (!map_.is_known(*c)) free.push_back(*c);
    }
  ScanIntegration out;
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
