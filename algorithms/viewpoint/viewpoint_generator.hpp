#pragma once
// Bimodal viewpoint generation for one frontier cluster: Alg. 1 of Supp. 1 (Sec. IV-A).
//   lines 1-2   raw terrestrial and aerial viewpoints (raw_viewpoints.hpp), each with the yaw
//               maximising its IG (visibility.hpp, yaw_optimizer.hpp); those that see fewer
//               than min_visible_cells of the cluster are dropped (FUEL's min_visib_num)
//   lines 4-12  AS: the greedy over aerial viewpoints (coverage_greedy.hpp)
//   lines 13-28 HS: the greedy over terrestrial viewpoints, then aerial ones continuing from
//               the terrestrial coverage
// The result is the cluster's ViewpointGroup G = {P_AS, P_HS} with its mean poses.
// generate() runs the greedy lazily (lazy_greedy.hpp): identical picks, but only the rays of
// the candidates that could still win are cast. raw_viewpoints() + select() score every
// candidate first (the reference the tests compare generate() with, and for inspection).

#include <vector>

#include "algorithms/frontier/frontier_cluster.hpp"
#include "algorithms/map/occupancy_grid.hpp"
#include "algorithms/viewpoint/viewpoint.hpp"
#include "algorithms/viewpoint/viewpoint_options.hpp"
#include "algorithms/viewpoint/viewpoint_world.hpp"
#include "algorithms/viewpoint/visibility.hpp"
#include "vehicle/model.hpp"

namespace tabv::algorithms {

/// Lines 1-2 of Alg. 1 for one cluster: the candidates that see at least min_visible_cells.
struct RawViewpoints {
  CoverageTargets targets;                ///< the cells IG counts, with weights
  std::vector<ViewpointCoverage> ground;  ///< P_ground, in sampling order
  std::vector<ViewpointCoverage> air;     ///< P_air, in sampling order
};

/// What one generate() call cost (statistics for benchmarks and logs).
struct GenerationStats {
  std::size_t candidates = 0;  ///< raw viewpoints sampled (both modalities, after rejection)
  std::size_t evaluated = 0;   ///< of them, those whose rays the lazy greedy cast
};

class ViewpointGenerator {
 public:
  /// `sensor` is the vehicle's sensor as mounted in flight (the terrestrial FoV is derived by
  /// vehicle::planning_fov). `grid` and `world` must outlive the generator. Throws
  /// std::invalid_argument for bad options (ViewpointOptions::validate) or a bad sensor.
  ViewpointGenerator(const OccupancyGrid& grid, const ViewpointWorld& world,
                     const vehicle::SensorModel& sensor, const ViewpointOptions& options = {});

  /// Lines 1-2: sampled, validated and scored candidates of both modalities.
  [[nodiscard]] RawViewpoints raw_viewpoints(const FrontierCluster& cluster) const;

  /// Lines 4-28 on given candidates: AS and HS (viewpoints in selection order, each with its
  /// IG and its greedy gain), cluster_id set, means updated.
  [[nodiscard]] ViewpointGroup select(int cluster_id, const RawViewpoints& raw) const;

  /// Alg. 1: the same group as select(cluster.id, raw_viewpoints(cluster)), computed with the
  /// lazy greedy (lazy_greedy.hpp), which casts the rays of far fewer candidates.
  /// `stats`, if given, receives the call's counts.
  [[nodiscard]] ViewpointGroup generate(const FrontierCluster& cluster,
                                        GenerationStats* stats = nullptr) const;

  [[nodiscard]] const ViewpointOptions& options() const { return options_; }
  [[nodiscard]] const VisibilityEvaluator& visibility() const { return visibility_; }

 private:
  /// How far above or below a rolling sensor can see within range: range x tan(v/2), m.
  [[nodiscard]] double terrestrial_view_dz_m() const;

  const OccupancyGrid& grid_;
  const ViewpointWorld& world_;
  ViewpointOptions options_;
  VisibilityEvaluator visibility_;
};

}  // namespace tabv::algorithms
