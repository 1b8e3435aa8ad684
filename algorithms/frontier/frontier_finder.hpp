#pragma once
// Frontier detection and clustering, incrementally as in FUEL's FrontierFinder (Sec. IV-A;
// issue 3 "Frontiers and clusters"). A frontier is a known-free cell with an unknown
// 6-neighbour (cells outside the map's box count as not unknown); no height filter, so the
// ground vehicle's frontiers near the floor are kept.
//
// Per map update only the changed cells and their 6-neighbours can change frontier status
// (a cell's status depends on itself and its 6-neighbours alone), and the neighbours only
// where the changed cell stopped being unknown, so only they are re-evaluated: a subset of
// FUEL's "changed box inflated by 1" with the same result. Every frontier cell belongs to
// exactly one region: a cluster (>= min_cluster_cells when grown, then split by
// split_cluster_xy) or a small region (dropped as noise, kept internally so that it can merge
// when new frontier cells join it). A region any of whose cells changed or stopped being
// frontier is dissolved and its remaining cells regrown, 26-connected, together with the new
// frontier cells and any small region they touch; kept clusters are never merged into.

#include <cstdint>
#include <vector>

#include "algorithms/frontier/frontier_cluster.hpp"
#include "algorithms/map/occupancy_grid.hpp"

namespace tabv::algorithms {

/// What one FrontierFinder::update did to the cluster list. A regrown cluster's `track` names
/// the frontier it continues (FrontierCluster::track).
struct FrontierUpdate {
  /// Clusters dropped by this update (ascending id).
  std::vector<FrontierCluster> removed;
  std::vector<int> added_ids;    ///< ids of the clusters this update formed, ascending
  std::int32_t grown_cells = 0;  ///< cells region growing visited (the update's main cost)
};

class FrontierFinder {
 public:
  /// Scans the whole of `grid` once. `grid` must outlive the finder; pass every MapUpdate the
  /// grid returns to update(), in order. Throws std::invalid_argument for options below 1
  /// (min_cluster_cells, down_sample) or a non-positive radius.
  explicit FrontierFinder(const OccupancyGrid& grid, const FrontierOptions& options = {});

  /// Brings frontiers and clusters up to date with one grid update.
  FrontierUpdate update(const MapUpdate& map_update);

  [[nodiscard]] bool is_frontier(std::int32_t index) const { return label_[index] != kNotFrontier; }
  [[nodiscard]] std::int32_t frontier_count() const { return frontier_count_; }

  /// The current clusters, ascending id.
  [[nodiscard]] const std::vector<FrontierCluster>& clusters() const { return clusters_; }
  /// nullptr if no current cluster has this id.
  [[nodiscard]] const FrontierCluster* find(int id) const;
  /// Id of the cluster holding the cell; -1 for a non-frontier cell or one in a small region.
  [[nodiscard]] int cluster_id_of(std::int32_t index) const;
  /// Whether the cell belongs to any region (cluster or small region).
  [[nodiscard]] bool is_grouped(std::int32_t index) const { return label_[index] >= 0; }
  /// The small regions (each ascending, fewer than min_cluster_cells cells), for inspection.
  [[nodiscard]] std::vector<std::vector<std::int32_t>> small_regions() const;

  /// How many of `cluster`'s original cells are no longer frontier in the current map: works
  /// for a copy the explorer keeps of its goal's cluster after the finder has dropped it
  /// (Supp. 4's > 50% trigger).
  [[nodiscard]] std::int32_t covered_count(const FrontierCluster& cluster) const;

  [[nodiscard]] const FrontierOptions& options() const { return options_; }
  [[nodiscard]] const OccupancyGrid& grid() const { return grid_; }

 private:
  struct Region {
    std::vector<std::int32_t> cells;  ///< a small region's cells, ascending (a cluster's: in it)
    int cluster_id = -1;              ///< -1: a small region (not a cluster)
    bool alive = false;
  };

  /// label_ values below 0; >= 0 is the slot of the region holding a frontier cell.
  static constexpr std::int32_t kNotFrontier = -2;
  static constexpr std::int32_t kUngrouped = -1;  ///< frontier, not yet in a region

  /// The definition, for the cell at `index` with local coordinates `cell`.
  [[nodiscard]] bool compute_frontier(std::int32_t index, const Eigen::Vector3i& cell) const;
  int allocate_region();
  /// Dissolves a region: its cells lose their owner; those still frontier become seeds; a
  /// cluster moves to `removed`.
  void dissolve(int slot, std::vector<std::int32_t>* seeds, FrontierUpdate* result);
  /// Region growing from one seed over ungrouped frontier cells (26-connected), absorbing
  /// small regions it touches; then keeps the result as small region or split clusters.
  void grow(std::int32_t seed, FrontierUpdate& result);
  void regrow(std::vector<std::int32_t>& seeds, FrontierUpdate& result);

  const OccupancyGrid& grid_;
  FrontierOptions options_;
  /// Per cell: kNotFrontier, kUngrouped or its region's slot. One array for both facts, as
  /// region growing reads both for 26 neighbours per cell.
  std::vector<std::int32_t> label_;
  std::vector<std::uint8_t> visited_mark_;  ///< per cell, 1 only inside update()
  std::vector<Region> regions_;
  std::vector<int> free_slots_;
  std::vector<FrontierCluster> clusters_;  ///< ascending id
  std::int32_t frontier_count_ = 0;
  int next_id_ = 0;
  std::int32_t neighbour_offsets_[26];  ///< index offsets of the 26 neighbours
  std::vector<std::int32_t> queue_;     ///< scratch for grow()
  std::vector<std::int32_t> visited_;   ///< scratch for update(): cells with visited_mark_ set
  /// Per cell, inside update() only: the track of the dissolved cluster the cell belonged to
  /// (-1 elsewhere); the cells set, to clear them afterwards.
  std::vector<int> previous_track_;
  std::vector<std::int32_t> tracked_cells_;
  /// The clusters update() formed, each with the previous track it shares most cells with and
  /// how many (track -1: none), resolved into FrontierCluster::track at the end of update().
  struct TrackClaim {
    int id, track;
    std::int32_t shared;
  };
  std::vector<TrackClaim> claims_;
  /// FrontierCluster::track for this update's new clusters from claims_.
  void assign_tracks();
};

}  // namespace tabv::algorithms
