#pragma once
// A frontier cluster C (Sec. IV-A, Fig. 2 (1)): a group of frontier voxels, with the data
// viewpoint generation needs (mean, box, downsampled cells, PCA normal toward known space).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

namespace tabv::algorithms {

/// Frontier clustering and splitting; defaults from ../shared/notes/paper-gaps.md
/// "Viewpoints" (FUEL's values: cluster_min 100, cluster_size_xy 2.0, down_sample 3).
struct FrontierOptions {
  /// Regions with fewer cells are not clusters (noise); FUEL's cluster_min at 0.1 m.
  int min_cluster_cells = 100;
  /// A cluster is split along its first principal axis (xy) while any downsampled cell lies
  /// farther than this from its mean in xy (FUEL's cluster_size_xy), metres.
  double max_cluster_radius_xy_m = 2.0;
  /// Downsampling block edge in cells (FUEL's down_sample: 3 -> 0.3 m blocks at 0.1 m); one
  /// representative cell per block.
  int down_sample = 3;

  template <class Visitor>
  void visit(Visitor&& v) {
    v("min_cluster_cells", min_cluster_cells, "paper-gaps (FUEL's cluster_min 100)");
    v("max_cluster_radius_xy_m", max_cluster_radius_xy_m, "paper-gaps (FUEL's cluster_size_xy 2.0 m)");
    v("down_sample", down_sample, "FUEL's down_sample (3)");
  }
};

struct FrontierCluster {
  int id = -1;  ///< stable: assigned once, never reused; a regrown cluster gets a new id
  /// The frontier it continues across regrowing (issue 12 item 3): the track of the dissolved
  /// cluster it shares most cells with (each track to one successor: the one sharing most,
  /// ties to the smaller id), else its own id. A cluster shrinking or growing as the map grows
  /// keeps its track while its id changes (FrontierFinder::update).
  int track = -1;
  /// Its frontier cells when it was formed (grid indices, ascending). They stay the cluster's
  /// "original cells" for FrontierFinder::covered_count (Supp. 4's > 50% trigger): the cluster
  /// itself is dropped (and regrown under new ids) as soon as any of them stops being a frontier.
  std::vector<std::int32_t> cells;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();  ///< centroid of the cell centres, metres
  Eigen::AlignedBox3d bbox;                        ///< box of the cell centres, metres
  /// One cell per down_sample^3 block (the cell nearest the block's centroid, ties by index),
  /// ascending: the cheap stand-in for `cells` in IG counts and split tests.
  std::vector<std::int32_t> downsampled;
  /// Unit PCA normal (least-variance axis of the cells) oriented toward known space: the side
  /// where the cells' 6-neighbours are free rather than unknown (Fig. 2 (1)).
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  [[nodiscard]] std::int32_t size() const { return static_cast<std::int32_t>(cells.size()); }
};

}  // namespace tabv::algorithms
