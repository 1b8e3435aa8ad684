#pragma once
// The robot's picture of the world, kept up to date scan by scan (Sec. IV, Supp. 1-3): the
// map, its frontier clusters, ground segments and inflated views, the viewpoint groups, the
// topo-graph and the path-estimate service. One object so the explorer feeds it scans and asks
// it for the viewpoint groups, paths and maps, without knowing the update order of the pieces
// (the explorer, algorithms/exploration/explorer.hpp, builds the planner's ExplorationState).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "algorithms/frontier/frontier_finder.hpp"
#include "algorithms/graph/topo_graph.hpp"
#include "algorithms/ground/ground_segments.hpp"
#include "algorithms/inflation/inflated_views.hpp"
#include "algorithms/map/occupancy_grid.hpp"
#include "algorithms/paths/map_path_estimator.hpp"
#include "algorithms/viewpoint/ground_viewpoint_world.hpp"
#include "algorithms/viewpoint/viewpoint_cache.hpp"
#include "algorithms/viewpoint/viewpoint_generator.hpp"
#include "vehicle/model.hpp"

namespace tabv::algorithms {

struct ExplorationStackOptions {
  OccupancyGridOptions map{.trace_to_hit_point = true};  ///< see OccupancyGridOptions
  FrontierOptions frontier;
  /// Step heights from the hit points (GroundOptions::measured_step_heights; README "Chosen
  /// parameters"): a 0.15 m stair tread below a slab is no one-cell step.
  GroundOptions ground{.measured_step_heights = true};
  InflationOptions inflation;
  ViewpointOptions viewpoints;
  TopoGraphOptions topo;
  PathEstimateOptions paths;
  /// Hits are moved this far beyond the surface along their ray before they enter the map, m
  /// (0: the scan as sensed). 0.1 mm: far above float rounding of the endpoints (~2 um at
  /// 20 m), far below a voxel; see integrate().
  double hit_push_m = 1e-4;

  template <class Visitor>
  void visit(Visitor&& v) {
    v("map", map, "the occupancy map (OctoMap semantics)");
    v("frontier", frontier, "frontier clusters (Sec. IV-A, Supp. 1)");
    v("ground", ground, "ground segments (Supp. 3)");
    v("inflation", inflation, "inflated views (Sec. VI)");
    v("viewpoints", viewpoints, "viewpoint generation (Sec. IV-A, Alg. 1)");
    v("topo", topo, "the topological graph (Supp. 3.1)");
    v("paths", paths, "the path-estimate service (Supp. 3.2)");
    v("hit_push_m", hit_push_m, "chosen: hits moved this far beyond the surface, m");
  }
};

/// Wall time spent in each stage since construction, s: for the README's per-stage breakdown
/// (measurement only: nothing decides by it).
struct StackStageTimes {
  double map_s = 0, frontiers_s = 0, ground_s = 0, inflation_s = 0, viewpoints_s = 0;
};

/// What one scan changed, for the episode's bookkeeping and logs.
/// The scan with each hit moved `push_m` beyond the surface along its ray (the stack's
/// integrate() does this with ExplorationStackOptions::hit_push_m; harness/ceiling too).
[[nodiscard]] vehicle::Scan pushed_beyond_surface(vehicle::Scan scan, double push_m);

struct ScanIntegration {
  MapUpdate map;  ///< cells whose state changed (coverage counts from these)
  std::vector<int> removed_clusters;
};

class ExplorationStack {
 public:
  /// `box`: the exploration box (metres); `sensor`: the sensor as mounted in flight; `home`:
  /// the home station p_H (a point on the floor); `ground_edge_margin_m`: rolling viewpoints
  /// stand this far inside their ground segment (GroundViewpointWorld; the explorer passes
  /// its motion planner's edge margin, one source).
  ExplorationStack(const Eigen::AlignedBox3d& box, const vehicle::SensorModel& sensor,
                   const Eigen::Vector3d& home, const ExplorationStackOptions& options = {},
                   double ground_edge_margin_m = 0.0);
  ExplorationStack(const ExplorationStack&) = delete;
  ExplorationStack& operator=(const ExplorationStack&) = delete;

  /// Integrates one scan: map, frontiers, ground, inflation. Viewpoints of the clusters that
  /// changed (Sec. IV-A: regenerated only for changed clusters) are generated when groups() is
  /// next asked for: a decision every few seconds, not every scan at 10 Hz.
  ScanIntegration integrate(const vehicle::Scan& scan);

  /// The home station is a known pad: marks the floor disk of `radius_m` around `floor_point`
  /// (a point on the floor surface) occupied and the `clearance_m` above it free, where those
  /// cells are still unknown. Without it a rolling robot at home stands on ground its sensor
  /// cannot see (the terrestrial FoV meets the floor about 1 m ahead), and could not move.
  /// The pad's floor stays known: a later scan that clears one of its cells (grazing rays
  /// carve floors, most with the GL depth engine's depth rounding) is followed by hits that
  /// restore it, so the way home never loses its landing spot.
  ScanIntegration assume_known_pad(const Eigen::Vector3d& floor_point, double radius_m,
                                   double clearance_m);

  /// Records the robot's position on the topo-graph (Supp. 3.1), with the modality it is in.
  void record_pose(const Eigen::Vector3d& position, vehicle::Modality modality);

  [[nodiscard]] const OccupancyGrid& map() const { return map_; }
  [[nodiscard]] const FrontierFinder& frontiers() const { return frontiers_; }
  [[nodiscard]] const GroundSegments& ground() const { return ground_; }
  [[nodiscard]] const InflatedViews& views() const { return views_; }
  [[nodiscard]] const TopoGraph& topo() const { return topo_; }
  [[nodiscard]] const MapPathEstimator& paths() const { return paths_; }
  /// One group per live frontier cluster, ascending id; a group may be empty (no viewpoint
  /// sees the cluster: kept so it is not regenerated). Callers skip ViewpointGroup::empty().
  /// Regenerates the groups of clusters that changed since the last call, on the current map.
  [[nodiscard]] const std::vector<ViewpointGroup>& groups();
  [[nodiscard]] std::int64_t viewpoint_generations() const { return cache_.generated_count(); }
  [[nodiscard]] const StackStageTimes& stage_times() const { return times_; }

 private:
  /// Propagates a map update to frontiers, ground, inflation and viewpoints.
  void propagate(ScanIntegration& out);
  /// Re-marks the home pad's floor cells that `out` cleared (assume_known_pad).
  void restore_pad(ScanIntegration& out);

  ExplorationStackOptions options_;
  OccupancyGrid map_;
  FrontierFinder frontiers_;
  GroundSegments ground_;
  InflatedViews views_;
  GroundViewpointWorld viewpoint_world_;
  ViewpointGenerator generator_;
  ViewpointCache cache_;
  TopoGraph topo_;
  MapPathEstimator paths_;
  vehicle::Scan pushed_;  ///< integrate()'s copy of the scan, reused
  StackStageTimes times_;
  bool clusters_changed_ = false;        ///< groups() has clusters to (re)generate
  std::vector<std::uint8_t> pad_floor_;  ///< per cell: 1 for the home pad's floor cells
};

}  // namespace tabv::algorithms
