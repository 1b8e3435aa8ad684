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
  lattice.validate();
}

MapPathEstimator::MapPathEstimator(const InflatedViews& views, const TopoGraph& graph,
                                   const PathEstimateOptions& options)
    : views_(views), graph_(graph), options_(options) {
  options_.validate();
  if (&graph.grid() != &views.grid())
    throw std::invalid_argument("MapPathEstimator: the topo-graph belongs to another grid");
  voxel_ = std::make_unique<VoxelAstar>(views_, options_.voxel);
  lattice_ = std::make_unique<LatticeAstar>(views_, options_.lattice);
  blocks_ = (views_.grid().dims().array() + kBlockCells - 1) / kBlockCells;
  block_changed_.assign(static_cast<std::size_t>(blocks_.prod()), 0);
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

  // i) Nearby: the voxel map, under the expansion budget (aerial outcomes remembered).
  if ((a - b).norm() < options_.dis_thres_m) {
    const PathEstimate near = terrestrial ? stage_i(a, b, true) : aerial_stage_i(a, b);
    if (near.stage != EstimateStage::kInfeasible) return near;
    out.voxel_tried = near.voxel_tried;
    out.voxel_status = near.voxel_status;
    out.expansions = near.expansions;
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

double MapPathEstimator::lattice_length(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  return lattice_->search(a, b).length_m;
}

PathEstimate MapPathEstimator::stage_i(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                       bool terrestrial) const {
  PathEstimate out;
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
  }
  return out;
}

std::size_t MapPathEstimator::point_pair_hash(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  std::size_t h = 0;
  for (const double v : {a.x(), a.y(), a.z(), b.x(), b.y(), b.z()})
    h = h * 1000003u ^ std::hash<double>{}(v);
  return h;
}

PathEstimate MapPathEstimator::aerial_stage_i(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  const std::size_t key = point_pair_hash(a, b);
  const auto [lo, hi] = stage_i_.equal_range(key);
  for (auto it = lo; it != hi; ++it)
    if (it->second.a == a && it->second.b == b) {
      if (unchanged_since(it->second)) {
        ++stage_i_hits_;
        return it->second.outcome;
      }
      stage_i_.erase(it);
      break;
    }
  const PathEstimate out = stage_i(a, b, false);
  // What the outcome read: the voxel search box (the points' box grown by the margin, whole
  // cells) and, through the aerial view, occupied cells up to the inflation radius beyond it.
  const double grow = options_.voxel.box_margin_m + views_.options().aerial_radius_m +
                      2.0 * views_.grid().resolution();
  StageI e{a, b, block_of(a.cwiseMin(b) - Eigen::Vector3d::Constant(grow)),
            block_of(a.cwiseMax(b) + Eigen::Vector3d::Constant(grow)), update_count_, out};
  // Bounded memory: a long episode's worth of decisions fits; beyond it, start afresh.
  if (stage_i_.size() >= 50000) stage_i_.clear();
  stage_i_.emplace(key, e);
  return out;
}

Eigen::Vector3i MapPathEstimator::block_of(const Eigen::Vector3d& p) const {
  const OccupancyGrid& grid = views_.grid();
  const Eigen::Vector3d origin = grid.index_to_coord(0);
  Eigen::Vector3i b;
  for (int i = 0; i < 3; ++i) {
    const int cell = static_cast<int>(std::floor((p[i] - origin[i]) / grid.resolution() + 0.5));
    b[i] = std::clamp(cell < 0 ? 0 : cell / kBlockCells, 0, blocks_[i] - 1);
  }
  return b;
}

bool MapPathEstimator::unchanged_since(const StageI& e) const {
  for (int z = e.block_lo.z(); z <= e.block_hi.z(); ++z)
    for (int y = e.block_lo.y(); y <= e.block_hi.y(); ++y)
      for (int x = e.block_lo.x(); x <= e.block_hi.x(); ++x)
        if (block_changed_[x + blocks_.x() * (y + blocks_.y() * z)] > e.made) return false;
  return true;
}

void MapPathEstimator::note_changed_cells(const std::vector<std::int32_t>& cells) {
  if (cells.empty()) return;
  const OccupancyGrid& grid = views_.grid();
  ++update_count_;
  for (const std::int32_t c : cells) {
    const Eigen::Vector3i b = grid.index_to_cell(c) / kBlockCells;
    block_changed_[b.x() + blocks_.x() * (b.y() + blocks_.y() * b.z())] = update_count_;
  }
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
  // Recorded: each stretch in the modality the robot used there. Rolled: each maximal flown
  // run whose two ends stand on one ground segment (connected, rollable floor: segments are
  // the components of ground-connected cells) at its terrestrial estimate instead.
  const auto& st = route.stretches;
  for (std::size_t i = 0; i < st.size();) {
    if (st[i].modality == vehicle::Modality::kTerrestrial) {
      legs.terrestrial_m += st[i].length_m();
      legs.rolled_terrestrial_m += st[i].length_m();
      ++i;
      continue;
    }
    std::size_t j = i;
    double flown = 0.0;
    for (; j < st.size() && st[j].modality == vehicle::Modality::kAerial; ++j) flown += st[j].length_m();
    legs.aerial_m += flown;
    ++legs.flights;
    const double rolled = same_ground_segment(st[i].from, st[j - 1].to)
                              ? estimate(st[i].from, st[j - 1].to, CostModality::kTerrestrial).length_m
                              : kInfeasibleLength;
    if (is_feasible_length(rolled)) {
      legs.rolled_terrestrial_m += rolled;
    } else {
      legs.rolled_aerial_m += flown;
      ++legs.rolled_flights;
    }
    i = j;
  }
  return legs;
}

}  // namespace tabv::algorithms
