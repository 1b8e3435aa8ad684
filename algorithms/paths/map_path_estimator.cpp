#include "algorithms/paths/map_path_estimator.hpp"

#include <stdexcept>
#include <string>
#include <utility>

namespace tabv::algorithms {

const char* to_string(EstimateStage s) {
  switch (s) {
    case EstimateStage::kStraightLine:
      return "straight_line";
    case EstimateStage::kVoxel:
      return "voxel";
    case EstimateStage::kTopoGraph:
      return "topo_graph";
    case EstimateStage::kInfeasible:
      return "infeasible";
  }
  return "?";
}

void PathEstimateOptions::validate() const {
  if (!(dis_thres_m >= 0.0))
    throw std::invalid_argument("PathEstimateOptions.dis_thres_m = " + std::to_string(dis_thres_m) +
                                ": must be >= 0");
  voxel.validate();
}

MapPathEstimator::MapPathEstimator(const InflatedViews& views, const TopoGraph& graph,
                                   const PathEstimateOptions& options)
    : views_(views), graph_(graph), options_(options) {
  options_.validate();
  if (&graph.grid() != &views.grid())
    throw std::invalid_argument("MapPathEstimator: the topo-graph belongs to another grid");
  voxel_ = std::make_unique<VoxelAstar>(views_, options_.voxel);
}

MapPathEstimator::~MapPathEstimator() = default;

bool MapPathEstimator::same_ground_segment(const Eigen::Vector3d& a,
                                           const Eigen::Vector3d& b) const {
  const GroundSegments& ground = views_.ground();
  const double drop = options_.voxel.terrestrial_max_drop_m;
  const auto ca = ground.ground_cell_below(a, drop);
  const auto cb = ground.ground_cell_below(b, drop);
  return ca && cb && ground.segment_id(*ca) == ground.segment_id(*cb);
}

PathEstimate MapPathEstimator::estimate(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                        CostModality m) const {
  PathEstimate out;
  const bool terrestrial = m == CostModality::kTerrestrial;  // kAverage: the aerial estimate
  // Different ground segments (or no ground) prove there is no rolling path at all.
  if (terrestrial && !same_ground_segment(a, b)) return out;

  // i) Nearby: the voxel map, under the expansion budget.
  if ((a - b).norm() < options_.dis_thres_m) {
    if (!terrestrial && views_.aerial_line_free(a, b)) {
      out.length_m = (a - b).norm();
      out.stage = EstimateStage::kStraightLine;
      return out;
    }
    const VoxelPath path = terrestrial ? voxel_->terrestrial(a, b) : voxel_->aerial(a, b);
    out.voxel_tried = true;
    out.voxel_status = path.status;
    out.expansions = path.expansions;
    if (path.status == SearchStatus::kFound) {
      out.length_m = path.length_m;
      out.stage = EstimateStage::kVoxel;
      return out;
    }
  }
  // ii) Far, or stage i) found nothing: the topo-graph.
  const TopoRoute route = topo_route(graph_, a, b);
  out.expansions += route.expansions;
  if (route.found) {
    out.length_m = route.length_m;
    out.stage = EstimateStage::kTopoGraph;
    return out;
  }
  // iii) Both failed.
  out.length_m = kInfeasibleLength;
  out.stage = EstimateStage::kInfeasible;
  return out;
}

double MapPathEstimator::length(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                CostModality m) const {
  return estimate(a, b, m).length_m;
}

double MapPathEstimator::group_length(int cluster_a, const Eigen::Vector3d& a, int cluster_b,
                                      const Eigen::Vector3d& b, CostModality m) const {
  const bool swap = cluster_b < cluster_a;
  const CacheKey key{swap ? cluster_b : cluster_a, swap ? cluster_a : cluster_b, m};
  const Eigen::Vector3d& pa = swap ? b : a;  // the point of cluster key.lo
  const Eigen::Vector3d& pb = swap ? a : b;
  const auto it = cache_.find(key);
  if (it != cache_.end()) {
    const CacheEntry& e = it->second;
    // Same points (either order when both ends belong to one cluster): the cached length.
    if ((e.a == pa && e.b == pb) || (key.lo == key.hi && e.a == pb && e.b == pa)) {
      ++cache_hits_;
      return e.length_m;
    }
  }
  const double l = length(pa, pb, m);
  cache_.insert_or_assign(key, CacheEntry{pa, pb, l});
  return l;
}

void MapPathEstimator::invalidate_cluster(int id) {
  std::erase_if(cache_, [id](const auto& kv) { return kv.first.lo == id || kv.first.hi == id; });
}

void MapPathEstimator::clear_cache() { cache_.clear(); }

TopoRoute MapPathEstimator::route_home(const Eigen::Vector3d& from) const {
  // The home station joins the graph at the node nearest to it, without a visibility test:
  // p_H is a point on the floor (inside the floor's surface cell or the slab below it), and
  // the robot departed from there, so that stretch is known.
  const std::vector<int> near = graph_.nearby(options_.home, graph_.options().attach_radius_m);
  if (near.empty()) return {};
  const TopoNode& last = graph_.node(near.front());
  TopoRoute route = topo_route(graph_, from, last.position);
  if (!route.found) return route;
  route.stretches.push_back({last.position, options_.home, last.modality});
  route.length_m += route.stretches.back().length_m();
  return route;
}

ReturnLegs MapPathEstimator::return_home(const Eigen::Vector3d& from) const {
  const TopoRoute route = route_home(from);
  ReturnLegs legs;
  if (!route.found) {
    legs.feasible = false;
    return legs;
  }
  for (const TopoStretch& s : route.stretches)
    (s.modality == vehicle::Modality::kTerrestrial ? legs.terrestrial_m : legs.aerial_m) +=
        s.length_m();
  return legs;
}

}  // namespace tabv::algorithms
