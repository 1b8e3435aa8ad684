#pragma once
// The path-estimate service of Supp. 3.2 over the robot's map: implements PathEstimator
// (algorithms/cost/path_estimator.hpp) for the decision layer.
//
// length(a, b, M), the three stages of Supp. 3.2:
//   i)   |a - b| < dis_thres_m: A* on the voxel map (voxel_astar.hpp) under a node-expansion
//        budget (the paper's "time threshold"; never wall time);
//   ii)  otherwise, or when stage i) did not find a path: A* on the topo-graph (topo_astar.hpp);
//   iii) both fail: kInfeasibleLength.
// Per modality M:
//   - kAerial: stage i) is the 3-D search in the aerial inflated view; a straight segment free
//     in that view is taken as is (its length is the optimum; FUEL's shortcut).
//   - kTerrestrial: first, both ends must stand on ground (within terrestrial_max_drop_m) of
//     the SAME ground segment: segments are the connected components of all known ground, so
//     different segments (or no ground) prove that no terrestrial path exists and the answer is
//     kInfeasibleLength at once. Then stage i) searches along the segment.
//   - kAverage (the guidance path's modality-agnostic estimate, Sec. V-C): our choice is the
//     aerial estimate. Every rolled path is also a flight path, so the aerial length is the
//     shortest way between the points; the guidance path only needs a length, and its
//     time/energy come from the average speed and power (eq. 3-4).
// The topo-graph stage ignores modality (Supp. 3.2 makes no distinction): it is the length of
// the travelled route.
//
// group_length() caches per unordered cluster pair and modality, with the two points it was
// computed for (a query with other points recomputes). invalidate_cluster(id) drops every entry
// of a cluster whose frontier (hence viewpoint group) changed (Supp. 5: paths between groups
// are recomputed only for new clusters).
//
// return_home(from): the topo-graph route from `from` to the home station, each stretch in the
// modality recorded there (Supp. 4 ii), split into rolled and flown lengths. The home station
// joins the graph at its nearest node (within attach_radius_m), with no visibility test: it is
// a point on the floor, where the robot departed.
//
// Const queries mutate only caches and search scratch: not thread-safe.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <unordered_map>

#include "algorithms/cost/path_estimator.hpp"
#include "algorithms/graph/topo_astar.hpp"
#include "algorithms/graph/topo_graph.hpp"
#include "algorithms/inflation/inflated_views.hpp"
#include "algorithms/paths/lattice_astar.hpp"
#include "algorithms/paths/voxel_astar.hpp"

namespace tabv::algorithms {

struct PathEstimateOptions {
  /// Supp. 3.2 dis_thres: straight lines shorter than this try the voxel map first, m
  /// (not given; 5 m: a few sensor ranges' worth of local detail).
  double dis_thres_m = 5.0;
  VoxelSearchOptions voxel;                        ///< stage i) budget and box
  LatticeSearchOptions lattice;                    ///< FUEL's pairwise search (fuel only)
  Eigen::Vector3d home = Eigen::Vector3d::Zero();  ///< the home station p_H, m

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;

  /// `home` is not an option: the explorer sets p_H.
  template <class Visitor>
  void visit(Visitor&& v) {
    v("dis_thres_m", dis_thres_m, "Supp. 3.2 dis_thres (not given; chosen 5 m)");
    v("voxel", voxel, "Supp. 3.2 stage i): the voxel search");
    v("lattice", lattice, "FUEL's pairwise search for the fuel baseline's cost matrix");
  }
};

/// Which stage produced an estimate (for tests, logs and the benchmark).
enum class EstimateStage : std::uint8_t {
  kStraightLine,  ///< stage i) aerial shortcut: the straight segment is free
  kVoxel,         ///< stage i) voxel A*
  kTopoGraph,     ///< stage ii)
  kInfeasible,    ///< stage iii) (or terrestrial ends on different segments / off ground)
};

[[nodiscard]] const char* to_string(EstimateStage s);

struct PathEstimate {
  double length_m = kInfeasibleLength;
  EstimateStage stage = EstimateStage::kInfeasible;
  SearchStatus voxel_status = SearchStatus::kNoPath;  ///< stage i)'s outcome, when it ran
  bool voxel_tried = false;
  int expansions = 0;  ///< voxel plus topo-graph expansions
};

class MapPathEstimator final : public PathEstimator {
 public:
  /// `views` (with its grid and ground) and `graph` must outlive the estimator; they are read
  /// at every query, so the estimator follows the map as it grows. Throws on bad options.
  MapPathEstimator(const InflatedViews& views, const TopoGraph& graph,
                   const PathEstimateOptions& options = {});
  ~MapPathEstimator() override;

  [[nodiscard]] double length(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                              CostModality m) const override;
  [[nodiscard]] double group_length(int cluster_a, const Eigen::Vector3d& a, int cluster_b,
                                    const Eigen::Vector3d& b, CostModality m) const override;
  [[nodiscard]] ReturnLegs return_home(const Eigen::Vector3d& from) const override;
  /// FUEL's search (LatticeAstar) on the aerial view; uncached: FUEL keeps its costs per
  /// frontier pair, and so does its planner (fuel_planner.hpp).
  [[nodiscard]] double lattice_length(const Eigen::Vector3d& a,
                                      const Eigen::Vector3d& b) const override;

  /// length() with the stage that answered (uncached).
  [[nodiscard]] PathEstimate estimate(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                      CostModality m) const;
  /// The topo-graph route home (return_home's source), for inspection and drawing.
  [[nodiscard]] TopoRoute route_home(const Eigen::Vector3d& from) const;

  /// Drops the cached group lengths involving cluster `id`.
  void invalidate_cluster(int id);
  /// Records the cells a map update changed (call after every update: ExplorationStack
  /// does). Aerial stage-i outcomes (straight line or voxel A*) between two exact points are
  /// remembered and reused only while no cell they could have read (the search box grown by
  /// the aerial inflation radius, tracked in 1 m blocks) has changed since: the answer is the
  /// one a fresh search would give. BM-MCTS asks for the same viewpoint-to-viewpoint moves at
  /// every decision, and the aerial voxel A* was a third of an episode's CPU.
  void note_changed_cells(const std::vector<std::int32_t>& cells);
  [[nodiscard]] std::int64_t stage_i_hits() const { return stage_i_hits_; }
  void clear_cache();
  [[nodiscard]] std::size_t cache_size() const { return cache_.size(); }
  [[nodiscard]] std::int64_t cache_hits() const { return cache_hits_; }

  [[nodiscard]] const PathEstimateOptions& options() const { return options_; }
  void set_home(const Eigen::Vector3d& home) { options_.home = home; }

 private:
  /// An unordered cluster pair (lo <= hi) and a modality.
  struct CacheKey {
    int lo;
    int hi;
    CostModality modality;
    bool operator==(const CacheKey&) const = default;
  };
  struct CacheKeyHash {
    std::size_t operator()(const CacheKey& k) const {
      const auto a = static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.lo));
      const auto b = static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.hi));
      return std::hash<std::uint64_t>{}(((a << 32) | b) * 3 +
                                        static_cast<std::uint64_t>(k.modality));
    }
  };
  struct CacheEntry {
    Eigen::Vector3d a;  ///< the point of cluster lo
    Eigen::Vector3d b;  ///< the point of cluster hi
    double length_m;
  };
  /// Whether both ends stand on ground of one segment (the terrestrial precondition).
  [[nodiscard]] bool same_ground_segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;

  /// A remembered aerial stage-i outcome between two exact points.
  struct StageI {
    Eigen::Vector3d a, b;
    Eigen::Vector3i block_lo, block_hi;  ///< blocks of what the outcome read
    std::uint32_t made = 0;              ///< update_count_ when it was computed
    PathEstimate outcome;                ///< kStraightLine, kVoxel, or not found (voxel_status)
  };
  static constexpr int kBlockCells = 10;
  [[nodiscard]] Eigen::Vector3i block_of(const Eigen::Vector3d& p) const;
  [[nodiscard]] bool unchanged_since(const StageI& e) const;
  [[nodiscard]] static std::size_t point_pair_hash(const Eigen::Vector3d& a, const Eigen::Vector3d& b);
  /// Stage i): the aerial straight line, else voxel A* (kInfeasible stage when not found).
  [[nodiscard]] PathEstimate stage_i(const Eigen::Vector3d& a, const Eigen::Vector3d& b, bool terrestrial) const;
  /// Stage i) for an aerial query, remembered (see note_changed_cells).
  [[nodiscard]] PathEstimate aerial_stage_i(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;

  const InflatedViews& views_;
  const TopoGraph& graph_;
  PathEstimateOptions options_;
  std::unique_ptr<VoxelAstar> voxel_;  ///< mutable scratch (const queries)
  std::unique_ptr<LatticeAstar> lattice_;  ///< mutable scratch (const queries)
  mutable std::unordered_map<CacheKey, CacheEntry, CacheKeyHash> cache_;
  mutable std::int64_t cache_hits_ = 0;
  mutable std::unordered_multimap<std::size_t, StageI> stage_i_;
  std::vector<std::uint32_t> block_changed_;  ///< per 1 m block: update_count_ of its last change
  Eigen::Vector3i blocks_ = Eigen::Vector3i::Zero();
  std::uint32_t update_count_ = 0;
  mutable std::int64_t stage_i_hits_ = 0;
};

}  // namespace tabv::algorithms
