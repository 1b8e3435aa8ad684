#pragma once
// The topological graph of Supp. 3.1 (Fig. 6; main paper Fig. 3(c)): the spatial connectivity
// the robot has travelled, for fast conservative path-length estimates between distant points
// (topo_astar.hpp) and for the conservative return home in the recorded modality (Supp. 4 ii).
//
// Construction, as Supp. 3.1 states it:
// - a node every node_spacing_m along the travelled path (add_pose), recording the modality the
//   robot used there;
// - each new node is always connected to the most recent node;
// - nearby nodes (within connect_radius_m, nearest first) are connected when visible (the
//   straight segment passes known-free cells only) and their distance on the existing graph
//   exceeds graph_distance_thres_m; after each such edge the same test is applied recursively
//   to the graph neighbours of the node just connected (those within connect_radius_m are
//   tested next). The threshold keeps the graph sparse: a straight corridor stays a chain,
//   a loop closes with one edge.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "algorithms/map/occupancy_grid.hpp"
#include "vehicle/model.hpp"

namespace tabv::algorithms {

/// Topo-graph parameters; the paper gives none of these values (Supp. 3.1 names the rule).
struct TopoGraphOptions {
  double node_spacing_m = 1.0;    ///< distance along the path between nodes, m
  double connect_radius_m = 3.0;  ///< "predefined Euclidean distance threshold", m
  /// "the topological distance between them on the existing graph exceeds a threshold", m.
  /// Above connect_radius_m, so that nodes of one straight stretch are never cross-linked.
  double graph_distance_thres_m = 5.0;
  /// Attaching a query point to the graph: the nodes within this radius (nearest first, at most
  /// attach_candidates of them) that are visible from it, m.
  double attach_radius_m = 5.0;
  int attach_candidates = 8;

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;

  template <class Visitor>
  void visit(Visitor&& v) {
    v("node_spacing_m", node_spacing_m, "distance along the path between nodes, m");
    v("connect_radius_m", connect_radius_m, "'predefined Euclidean distance threshold', m");
    v("graph_distance_thres_m", graph_distance_thres_m, "'the topological distance between them on the existing graph exceeds a threshold', m.");
    v("attach_radius_m", attach_radius_m, "attach a query point to graph nodes within this distance, m (chosen)");
    v("attach_candidates", attach_candidates, "attach a query point to at most this many nodes (chosen)");
  }
};

struct TopoEdge {
  int to = -1;
  double length_m = 0.0;  ///< Euclidean length of the straight edge
};

struct TopoNode {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();            ///< where the robot was, m
  vehicle::Modality modality = vehicle::Modality::kTerrestrial;  ///< modality used there
  std::vector<TopoEdge> edges;
};

class TopoGraph {
 public:
  /// Visibility is tested in `grid`, which must outlive the graph. Throws on bad options.
  explicit TopoGraph(const OccupancyGrid& grid, const TopoGraphOptions& options = {});

  /// Records one pose of the travelled path. Adds a node (and returns its id) at the first
  /// call and whenever `position` is at least node_spacing_m from the most recent node;
  /// otherwise returns nullopt.
  std::optional<int> add_pose(const Eigen::Vector3d& position, vehicle::Modality modality);
  /// Adds a node at `position` unconditionally, connecting it as Supp. 3.1 says. Returns its id.
  int add_node(const Eigen::Vector3d& position, vehicle::Modality modality);

  [[nodiscard]] const std::vector<TopoNode>& nodes() const { return nodes_; }
  [[nodiscard]] const TopoNode& node(int id) const {
    return nodes_.at(static_cast<std::size_t>(id));
  }
  [[nodiscard]] int size() const { return static_cast<int>(nodes_.size()); }
  [[nodiscard]] bool empty() const { return nodes_.empty(); }
  [[nodiscard]] std::size_t edge_count() const;  ///< undirected edges
  [[nodiscard]] bool has_edge(int a, int b) const;

  /// The modality of a stretch along an edge: terrestrial when both ends were rolled,
  /// otherwise aerial (a stretch that touched flight is flown on the conservative return).
  [[nodiscard]] vehicle::Modality edge_modality(int a, int b) const;

  /// Whether every cell the segment a-b crosses (OctoMap ray keys, plus b's cell) is known
  /// free in the grid. False when an end is outside the grid.
  [[nodiscard]] bool visible(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;

  /// Node ids within `radius_m` of `p`, nearest first (ties by id).
  [[nodiscard]] std::vector<int> nearby(const Eigen::Vector3d& p, double radius_m) const;

  /// The `count` nodes nearest to `p` at any distance, nearest first (ties by id).
  [[nodiscard]] std::vector<int> nearest(const Eigen::Vector3d& p, int count) const;

  /// Up to attach_candidates nodes within attach_radius_m visible from `p`, nearest first:
  /// where a query point joins the graph (topo_astar.hpp).
  [[nodiscard]] std::vector<int> attach_nodes(const Eigen::Vector3d& p) const;

  /// Shortest graph distance between two nodes, m, searched no further than `limit_m`;
  /// +infinity when not reached within the limit.
  [[nodiscard]] double graph_distance(int from, int to, double limit_m) const;

  [[nodiscard]] const TopoGraphOptions& options() const { return options_; }
  [[nodiscard]] const OccupancyGrid& grid() const { return grid_; }

 private:
  void connect(int a, int b);
  [[nodiscard]] std::int64_t bucket_key(const Eigen::Vector3i& b) const;
  [[nodiscard]] Eigen::Vector3i bucket_of(const Eigen::Vector3d& p) const;

  const OccupancyGrid& grid_;
  TopoGraphOptions options_;
  std::vector<TopoNode> nodes_;
  double bucket_m_ = 1.0;  ///< spatial hash cell edge
  std::unordered_map<std::int64_t, std::vector<int>> buckets_;
};

}  // namespace tabv::algorithms
