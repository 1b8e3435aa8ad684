#include "algorithms/graph/topo_astar.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>

namespace tabv::algorithms {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Multi-source A* over the graph plus one virtual goal node (id n): `sources` start with the
/// given costs, `exits` reach the goal with the given costs. h(node) = |node - target|, a
/// lower bound on every way to the target (edges and exits are straight lines), consistent.
struct Search {
  const TopoGraph& graph;
  Eigen::Vector3d target;

  TopoRoute run(const std::vector<std::pair<int, double>>& sources,
                const std::vector<std::pair<int, double>>& exits) const {
    const int n = graph.size();
    const int goal = n;
    std::vector<double> g(static_cast<std::size_t>(n) + 1, kInf);
    std::vector<int> parent(static_cast<std::size_t>(n) + 1, -1);
    std::vector<double> exit_cost(static_cast<std::size_t>(n), kInf);
    std::vector<char> closed(static_cast<std::size_t>(n) + 1, 0);
    for (const auto& [id, c] : exits) exit_cost[id] = std::min(exit_cost[id], c);
    auto h = [&](int id) { return id == goal ? 0.0 : (graph.node(id).position - target).norm(); };
    using Item = std::pair<double, int>;  // f, node
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    for (const auto& [id, c] : sources)
      if (c < g[id]) {
        g[id] = c;
        open.emplace(c + h(id), id);
      }
    TopoRoute route;
    while (!open.empty()) {
      const int u = open.top().second;
      open.pop();
      if (closed[u]) continue;
      closed[u] = 1;
      if (u == goal) break;
      ++route.expansions;
      auto relax = [&](int v, double cost) {
        const double nd = g[u] + cost;
        if (nd < g[v]) {
          g[v] = nd;
          parent[v] = u;
          open.emplace(nd + h(v), v);
        }
      };
      for (const TopoEdge& e : graph.node(u).edges)
        if (!closed[e.to]) relax(e.to, e.length_m);
      if (exit_cost[u] < kInf) relax(goal, exit_cost[u]);
    }
    if (!closed[goal]) return route;
    route.found = true;
    route.length_m = g[goal];
    for (int v = parent[goal]; v >= 0; v = parent[v]) route.nodes.push_back(v);
    std::reverse(route.nodes.begin(), route.nodes.end());
    for (std::size_t k = 0; k + 1 < route.nodes.size(); ++k) {
      const int a = route.nodes[k], b = route.nodes[k + 1];
      route.stretches.push_back(
          {graph.node(a).position, graph.node(b).position, graph.edge_modality(a, b)});
    }
    return route;
  }
};

}  // namespace

TopoRoute topo_astar(const TopoGraph& graph, int start, int goal) {
  if (start < 0 || start >= graph.size() || goal < 0 || goal >= graph.size())
    throw std::out_of_range("topo_astar: node id out of range: start " + std::to_string(start) +
                            ", goal " + std::to_string(goal) + ", size " +
                            std::to_string(graph.size()));
  const Search search{graph, graph.node(goal).position};
  return search.run({{start, 0.0}}, {{goal, 0.0}});
}

namespace {

// Where a query point joins the graph: the visible nodes near it (attach_nodes) or, for a
// point of the map that sees none (a frontier group beyond the travelled path, across a wall),
// its nearest nodes at any distance, joined by a straight stretch that is flown (`blind`). Without
// that fallback every frontier group more than attach_radius_m from the travelled path has an
// infeasible cost home, is pruned (Sec. V-E), and a large building is never explored beyond
// the rooms already visited. A point outside the map joins nothing.
std::vector<int> join_nodes(const TopoGraph& graph, const Eigen::Vector3d& p, bool& blind) {
  blind = false;
  std::vector<int> ids = graph.attach_nodes(p);
  if (!ids.empty() || !graph.grid().coord_to_index(p)) return ids;
  blind = true;
  return graph.nearest(p, graph.options().attach_candidates);
}

}  // namespace

TopoRoute topo_route(const TopoGraph& graph, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  bool a_blind = false, b_blind = false;
  const std::vector<int> from = join_nodes(graph, a, a_blind);
  if (from.empty()) return {};
  const std::vector<int> to = join_nodes(graph, b, b_blind);
  if (to.empty()) return {};
  std::vector<std::pair<int, double>> sources, exits;
  for (const int id : from) sources.emplace_back(id, (graph.node(id).position - a).norm());
  for (const int id : to) exits.emplace_back(id, (graph.node(id).position - b).norm());
  const Search search{graph, b};
  TopoRoute route = search.run(sources, exits);
  if (!route.found) return route;
  const TopoNode& first = graph.node(route.nodes.front());
  const TopoNode& last = graph.node(route.nodes.back());
  route.stretches.insert(route.stretches.begin(),
                         {a, first.position, a_blind ? vehicle::Modality::kAerial : first.modality});
  route.stretches.push_back({last.position, b, b_blind ? vehicle::Modality::kAerial : last.modality});
  return route;
}

}  // namespace tabv::algorithms
