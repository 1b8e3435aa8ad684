#include "algorithms/graph/topo_graph.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>

namespace tabv::algorithms {
namespace {

[[noreturn]] void bad(const std::string& field, double value, const std::string& need) {
  throw std::invalid_argument("TopoGraphOptions." + field + " = " + std::to_string(value) +
                              ": must be " + need);
}

}  // namespace

void TopoGraphOptions::validate() const {
  if (!(node_spacing_m > 0.0)) bad("node_spacing_m", node_spacing_m, "> 0");
  if (!(connect_radius_m > 0.0)) bad("connect_radius_m", connect_radius_m, "> 0");
  if (!(graph_distance_thres_m >= 0.0))
    bad("graph_distance_thres_m", graph_distance_thres_m, ">= 0");
  if (!(attach_radius_m > 0.0)) bad("attach_radius_m", attach_radius_m, "> 0");
  if (attach_candidates < 1) bad("attach_candidates", attach_candidates, ">= 1");
}

TopoGraph::TopoGraph(const OccupancyGrid& grid, const TopoGraphOptions& options)
    : grid_(grid), options_(options) {
  options_.validate();
  bucket_m_ = std::max(options_.connect_radius_m, options_.attach_radius_m);
}

Eigen::Vector3i TopoGraph::bucket_of(const Eigen::Vector3d& p) const {
  return (p / bucket_m_).array().floor().cast<int>();
}

std::int64_t TopoGraph::bucket_key(const Eigen::Vector3i& b) const {
  // 21 bits per axis (offset to non-negative): ample for any scene at >= 1 m buckets.
  constexpr std::int64_t kOffset = 1 << 20;
  return ((b.x() + kOffset) << 42) | ((b.y() + kOffset) << 21) | (b.z() + kOffset);
}

std::optional<int> TopoGraph::add_pose(const Eigen::Vector3d& position,
                                       vehicle::Modality modality) {
  if (!nodes_.empty() && (position - nodes_.back().position).norm() < options_.node_spacing_m)
    return std::nullopt;
  return add_node(position, modality);
}

void TopoGraph::connect(int a, int b) {
  if (a == b || has_edge(a, b)) return;
  const double length = (nodes_[a].position - nodes_[b].position).norm();
  nodes_[a].edges.push_back({b, length});
  nodes_[b].edges.push_back({a, length});
}

int TopoGraph::add_node(const Eigen::Vector3d& position, vehicle::Modality modality) {
  const int id = size();
  nodes_.push_back({position, modality, {}});
  buckets_[bucket_key(bucket_of(position))].push_back(id);
  if (id == 0) return id;
  connect(id, id - 1);  // always: continuity along the travelled path

  // Nearby nodes nearest first; after an edge to c, c's neighbours are tested next (the
  // recursion of Supp. 3.1), nearest first among them.
  const double radius = options_.connect_radius_m;
  std::deque<int> queue;
  for (const int c : nearby(position, radius))
    if (c != id && c != id - 1) queue.push_back(c);
  std::vector<char> tested(nodes_.size(), 0);
  tested[id] = tested[id - 1] = 1;
  while (!queue.empty()) {
    const int c = queue.front();
    queue.pop_front();
    if (tested[c]) continue;
    tested[c] = 1;
    if (!visible(position, nodes_[c].position)) continue;
    if (graph_distance(id, c, options_.graph_distance_thres_m) <= options_.graph_distance_thres_m)
      continue;
    connect(id, c);
    std::vector<std::pair<double, int>> next;
    for (const TopoEdge& e : nodes_[c].edges) {
      const double d = (nodes_[e.to].position - position).norm();
      if (!tested[e.to] && d <= radius) next.emplace_back(d, e.to);
    }
    std::sort(next.begin(), next.end(), std::greater<>());
    for (const auto& [d, n] : next) queue.push_front(n);
  }
  return id;
}

std::size_t TopoGraph::edge_count() const {
  std::size_t n = 0;
  for (const auto& node : nodes_) n += node.edges.size();
  return n / 2;
}

bool TopoGraph::has_edge(int a, int b) const {
  for (const TopoEdge& e : nodes_.at(static_cast<std::size_t>(a)).edges)
    if (e.to == b) return true;
  return false;
}

vehicle::Modality TopoGraph::edge_modality(int a, int b) const {
  return node(a).modality == vehicle::Modality::kTerrestrial &&
                 node(b).modality == vehicle::Modality::kTerrestrial
             ? vehicle::Modality::kTerrestrial
             : vehicle::Modality::kAerial;
}

bool TopoGraph::visible(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  const auto end = grid_.coord_to_index(b);
  if (!end || !grid_.coord_to_index(a) || grid_.state(*end) != CellState::kFree) return false;
  bool free = true;
  const bool ok =
      grid_.tracer().trace(a.cast<float>(), b.cast<float>(), [&](const octomap::OcTreeKey& k) {
        free = grid_.state(k) == CellState::kFree;
        return free;
      });
  return ok && free;
}

std::vector<int> TopoGraph::nearby(const Eigen::Vector3d& p, double radius_m) const {
  std::vector<std::pair<double, int>> found;
  const Eigen::Vector3i lo = bucket_of(p - Eigen::Vector3d::Constant(radius_m));
  const Eigen::Vector3i hi = bucket_of(p + Eigen::Vector3d::Constant(radius_m));
  for (int z = lo.z(); z <= hi.z(); ++z)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const auto it = buckets_.find(bucket_key({x, y, z}));
        if (it == buckets_.end()) continue;
        for (const int id : it->second) {
          const double d = (nodes_[id].position - p).norm();
          if (d <= radius_m) found.emplace_back(d, id);
        }
      }
  std::sort(found.begin(), found.end());
  std::vector<int> ids;
  ids.reserve(found.size());
  for (const auto& [d, id] : found) ids.push_back(id);
  return ids;
}

std::vector<int> TopoGraph::nearest(const Eigen::Vector3d& p, int count) const {
  std::vector<std::pair<double, int>> all;
  all.reserve(nodes_.size());
  for (int id = 0; id < static_cast<int>(nodes_.size()); ++id)
    all.emplace_back((nodes_[id].position - p).norm(), id);
  const auto n = std::min(all.size(), static_cast<std::size_t>(std::max(0, count)));
  std::partial_sort(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(n), all.end());
  std::vector<int> ids;
  for (std::size_t i = 0; i < n; ++i) ids.push_back(all[i].second);
  return ids;
}

std::vector<int> TopoGraph::attach_nodes(const Eigen::Vector3d& p) const {
  std::vector<int> out;
  for (const int id : nearby(p, options_.attach_radius_m)) {
    if (static_cast<int>(out.size()) >= options_.attach_candidates) break;
    if (visible(p, nodes_[id].position)) out.push_back(id);
  }
  return out;
}

double TopoGraph::graph_distance(int from, int to, double limit_m) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (from == to) return 0.0;
  // Bounded Dijkstra; the touched nodes are few (limit_m is a few metres of graph).
  std::unordered_map<int, double> dist{{from, 0.0}};
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  open.emplace(0.0, from);
  while (!open.empty()) {
    const auto [d, n] = open.top();
    open.pop();
    if (d > dist[n]) continue;
    if (n == to) return d;
    for (const TopoEdge& e : nodes_[n].edges) {
      const double nd = d + e.length_m;
      if (nd > limit_m) continue;
      const auto it = dist.find(e.to);
      if (it == dist.end() || nd < it->second) {
        dist[e.to] = nd;
        open.emplace(nd, e.to);
      }
    }
  }
  return kInf;
}

}  // namespace tabv::algorithms
