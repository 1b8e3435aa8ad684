#include "algorithms/exploration/exploration_stack.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace tabv::algorithms {
namespace {

using Clock = std::chrono::steady_clock;

/// Adds the seconds since `t0` to `total` and restarts `t0`.
void lap(Clock::time_point& t0, double& total) {
  const auto now = Clock::now();
  total += std::chrono::duration<double>(now - t0).count();
  t0 = now;
}

PathEstimateOptions with_home(PathEstimateOptions o, const Eigen::Vector3d& home) {
  o.home = home;
  return o;
}

}  // namespace

ExplorationStack::ExplorationStack(const Eigen::AlignedBox3d& box,
                                   const vehicle::SensorModel& sensor, const Eigen::Vector3d& home,
                                   const ExplorationStackOptions& options,
                                   double ground_edge_margin_m)
    : options_(options),
      map_(box, options.map),
      frontiers_(map_, options.frontier),
      ground_(map_, options.ground),
      views_(map_, ground_, options.inflation),
      viewpoint_world_(ground_, views_, ground_edge_margin_m),
      generator_(map_, viewpoint_world_, sensor, options.viewpoints),
      topo_(map_, options.topo),
      paths_(views_, topo_, with_home(options.paths, home)) {}

vehicle::Scan pushed_beyond_surface(vehicle::Scan scan, double push_m) {
  // Each hit a hair beyond the surface, along its ray: a floor or wall lying exactly on a
  // voxel boundary (every built-in scene's floors do) is then always discretized into the
  // solid's voxel, instead of into whichever side float rounding picks, ray by ray. Too deep a
  // push lets grazing rays carve the floor's voxels (see GroundSegments::bridged).
  if (push_m <= 0.0) return scan;
  const Eigen::Vector3f origin = scan.sensor_pose.translation().cast<float>();
  const auto push = static_cast<float>(push_m);
  for (std::size_t i = 0; i < scan.size(); ++i)
    if (scan.hit[i]) {
      const Eigen::Vector3f d = scan.endpoints[i] - origin;
      const float n = d.norm();
      if (n > 0.0f) scan.endpoints[i] += d * (push / n);
    }
  return scan;
}

ScanIntegration ExplorationStack::integrate(const vehicle::Scan& scan) {
  ScanIntegration out;
  auto t0 = Clock::now();
  if (options_.hit_push_m > 0.0) {
    pushed_ = pushed_beyond_surface(scan, options_.hit_push_m);
    out.map = map_.update(pushed_);
  } else {
    out.map = map_.update(scan);
  }
  lap(t0, times_.map_s);
  propagate(out);
  restore_pad(out);
  return out;
}

void ExplorationStack::restore_pad(ScanIntegration& out) {
  if (pad_floor_.empty()) return;
  std::vector<std::int32_t> lost;
  for (const std::int32_t c : out.map.changed)
    if (pad_floor_[c] && map_.state(c) != CellState::kOccupied) lost.push_back(c);
  // A cleared cell's log-odds may sit at the clamp: a few hits bring it back (bounded).
  for (int round = 0; round < 8 && !lost.empty(); ++round) {
    ScanIntegration fix;
    fix.map = map_.update_cells({}, lost);
    propagate(fix);
    out.removed_clusters.insert(out.removed_clusters.end(), fix.removed_clusters.begin(),
                                fix.removed_clusters.end());
    std::erase_if(lost, [&](std::int32_t c) { return map_.state(c) == CellState::kOccupied; });
  }
}

ScanIntegration ExplorationStack::assume_known_pad(const Eigen::Vector3d& floor_point,
                                                   double radius_m, double clearance_m) {
  ScanIntegration out;
  const double r = map_.resolution();
  // Walk whole cells from the cell just above the floor: scene homes often lie on cell
  // boundaries (x = 9.0 at 0.1 m), where stepping coordinates by r would skip or repeat
  // columns and leave a striped pad no ground segment can grow on.
  const auto centre = map_.coord_to_index(floor_point + Eigen::Vector3d(0, 0, 0.5 * r));
  if (!centre) return out;
  const Eigen::Vector3i c0 = map_.index_to_cell(*centre);
  std::vector<std::int32_t> free, occupied;
  pad_floor_.resize(static_cast<std::size_t>(map_.cell_count()), 0);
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
      const Eigen::Vector3i floor = column - Eigen::Vector3i(0, 0, 1);  // just below the surface
      add(floor, occupied);
      if (map_.contains_cell(floor)) pad_floor_[map_.cell_to_index(floor)] = 1;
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
  auto t0 = Clock::now();
  const FrontierUpdate frontier = frontiers_.update(out.map);
  lap(t0, times_.frontiers_s);
  const GroundUpdate ground = ground_.update(out.map);
  lap(t0, times_.ground_s);
  views_.update(out.map, ground);
  lap(t0, times_.inflation_s);
  paths_.note_changed_cells(out.map.changed);
  for (const auto& c : frontier.removed) {
    out.removed_clusters.push_back(c.id);
    paths_.invalidate_cluster(c.id);
  }
  clusters_changed_ = true;
}

const std::vector<ViewpointGroup>& ExplorationStack::groups() {
  if (clusters_changed_) {
    auto t0 = Clock::now();
    (void)cache_.update(frontiers_.clusters(), generator_);
    lap(t0, times_.viewpoints_s);
    clusters_changed_ = false;
  }
  return cache_.groups();
}

void ExplorationStack::record_pose(const Eigen::Vector3d& position, vehicle::Modality modality) {
  topo_.add_pose(position, modality);
}

}  // namespace tabv::algorithms
