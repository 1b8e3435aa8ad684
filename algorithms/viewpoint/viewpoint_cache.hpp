#pragma once
// Viewpoint groups regenerated only for clusters that changed (issue 3, "Viewpoints").
// Frontier clusters have stable ids and a regrown cluster gets a new id (frontier_cluster.hpp),
// so "changed" is "an id not seen before": the cache keeps one ViewpointGroup per live
// cluster id, generates groups for new ids and drops those whose cluster is gone.

#include <cstdint>
#include <span>
#include <vector>

#include "algorithms/frontier/frontier_cluster.hpp"
#include "algorithms/viewpoint/viewpoint.hpp"
#include "algorithms/viewpoint/viewpoint_generator.hpp"

namespace tabv::algorithms {

class ViewpointCache {
 public:
  /// Brings the groups in line with `clusters` (the current clusters, e.g.
  /// FrontierFinder::clusters(); any order, unique ids): drops the groups of ids not listed,
  /// generates (Alg. 1) the groups of listed ids not cached. Returns the generated ids,
  /// ascending. Throws std::invalid_argument for a repeated or negative cluster id.
  std::vector<int> update(std::span<const FrontierCluster> clusters,
                          const ViewpointGenerator& generator);

  /// The group of a cluster; nullptr if the cluster is not cached.
  [[nodiscard]] const ViewpointGroup* find(int cluster_id) const;

  /// Every cached group, ascending cluster id, including those of clusters no viewpoint
  /// covers (ViewpointGroup::empty(); kept so that they are not regenerated).
  [[nodiscard]] const std::vector<ViewpointGroup>& groups() const { return groups_; }

  /// Groups generated since construction (each Alg. 1 run), for tests and statistics.
  [[nodiscard]] std::int64_t generated_count() const { return generated_count_; }

  void clear() { groups_.clear(); }

 private:
  std::vector<ViewpointGroup> groups_;  ///< ascending cluster_id
  std::int64_t generated_count_ = 0;
};

}  // namespace tabv::algorithms
