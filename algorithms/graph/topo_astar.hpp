#pragma once
// A* on the topo-graph (Supp. 3.2 ii): the coarse, conservative path between two points. Each
// point joins the graph through the nodes visible from it (TopoGraph::attach_nodes); the route
// is the shortest over those joins, with Euclidean distance as the (consistent) heuristic.
// The route runs along edges of the travelled path, so its length is an upper bound on the
// real shortest path through the known map.

#include <Eigen/Core>
#include <vector>

#include "algorithms/graph/topo_graph.hpp"

namespace tabv::algorithms {

/// One straight stretch of a topo route and the modality recorded for it.
struct TopoStretch {
  Eigen::Vector3d from = Eigen::Vector3d::Zero();
  Eigen::Vector3d to = Eigen::Vector3d::Zero();
  vehicle::Modality modality = vehicle::Modality::kAerial;

  [[nodiscard]] double length_m() const { return (to - from).norm(); }
};

struct TopoRoute {
  bool found = false;
  double length_m = 0.0;               ///< sum of the stretches, m (0 when not found)
  std::vector<int> nodes;              ///< graph nodes visited, in order
  std::vector<TopoStretch> stretches;  ///< a -> first node, edges, last node -> b
  int expansions = 0;                  ///< nodes expanded by the search
};

/// Shortest path between two nodes (A*, Euclidean heuristic). Precondition: valid ids.
/// The route's stretches carry TopoGraph::edge_modality.
[[nodiscard]] TopoRoute topo_astar(const TopoGraph& graph, int start, int goal);

/// Shortest route from point `a` to point `b` over the graph: `a` joins at any of its attach
/// nodes, `b` leaves from any of its own (each join costs its straight length). The join
/// stretches take the modality recorded at the node they join. The route always runs through
/// the graph (at least one node), even when a sees b: it is the recorded way, which is what
/// the conservative return needs. Not found when either point has no attach node or the
/// attach nodes of a and b are not connected.
[[nodiscard]] TopoRoute topo_route(const TopoGraph& graph, const Eigen::Vector3d& a,
                                   const Eigen::Vector3d& b);

}  // namespace tabv::algorithms
