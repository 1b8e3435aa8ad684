#include "algorithms/viewpoint/viewpoint_cache.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace tabv::algorithms {

std::vector<int> ViewpointCache::update(std::span<const FrontierCluster> clusters,
                                        const ViewpointGenerator& generator) {
  std::vector<const FrontierCluster*> current;
  current.reserve(clusters.size());
  for (const FrontierCluster& c : clusters) {
    if (c.id < 0)
      throw std::invalid_argument("viewpoint cache: cluster id " + std::to_string(c.id) +
                                  " is negative");
    current.push_back(&c);
  }
  std::sort(current.begin(), current.end(),
            [](const FrontierCluster* a, const FrontierCluster* b) { return a->id < b->id; });
  for (std::size_t i = 1; i < current.size(); ++i)
    if (current[i]->id == current[i - 1]->id)
      throw std::invalid_argument("viewpoint cache: cluster id " + std::to_string(current[i]->id) +
                                  " listed twice");

  // Merge the two ascending lists: keep cached groups of listed ids, generate the others.
  std::vector<ViewpointGroup> next;
  next.reserve(current.size());
  std::vector<int> generated;
  auto cached = groups_.begin();
  for (const FrontierCluster* c : current) {
    while (cached != groups_.end() && cached->cluster_id < c->id) ++cached;  // gone: dropped
    if (cached != groups_.end() && cached->cluster_id == c->id) {
      next.push_back(std::move(*cached));
      ++cached;
    } else {
      next.push_back(generator.generate(*c));
      ++generated_count_;
      generated.push_back(c->id);
    }
    next.back().cluster_track = c->track;  // fixed once the cluster is formed
  }
  groups_ = std::move(next);
  return generated;
}

const ViewpointGroup* ViewpointCache::find(int cluster_id) const {
  const auto it =
      std::lower_bound(groups_.begin(), groups_.end(), cluster_id,
                       [](const ViewpointGroup& g, int id) { return g.cluster_id < id; });
  return it != groups_.end() && it->cluster_id == cluster_id ? &*it : nullptr;
}

}  // namespace tabv::algorithms
