#include "algorithms/graph/topo_graph.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "algorithms/graph/topo_astar.hpp"
#include "algorithms/voxel_world.hpp"

namespace tabv::algorithms {
namespace {

using vehicle::Modality;

// A free room of 10 x 4 x 1 m (100 x 40 x 10 cells); optionally a wall along y = 1.5 m from
// x = 0 to 8 m (cells y = 15, x = 0..79) between the two legs of a U-shaped path.
struct Room {
  OccupancyGrid grid = test::make_grid(100, 40, 10);
  explicit Room(bool wall) {
    test::VoxelPainter p(grid);
    p.free({{0, 0, 0}, {99, 39, 9}});
    if (wall) p.occupied({{0, 15, 0}, {79, 15, 9}});
    p.apply(grid);
  }
};

/// The U: (0.5, 0.5) -> (8.5, 0.5) -> (8.5, 2.5) -> (0.5, 2.5), a node every metre, at z 0.5.
/// Legs rolled, the turn flown (the node at (8.5, 1.5) is aerial).
std::vector<int> add_u(TopoGraph& g) {
  std::vector<int> ids;
  for (int i = 0; i <= 8; ++i)
    ids.push_back(g.add_node({0.5 + i, 0.5, 0.5}, Modality::kTerrestrial));
  ids.push_back(g.add_node({8.5, 1.5, 0.5}, Modality::kAerial));
  for (int i = 8; i >= 0; --i)
    ids.push_back(g.add_node({0.5 + i, 2.5, 0.5}, Modality::kTerrestrial));
  return ids;
}

/// All-pairs shortest graph distances by Floyd-Warshall: the independent reference for A*.
std::vector<std::vector<double>> floyd(const TopoGraph& g) {
  const int n = g.size();
  std::vector<std::vector<double>> d(
      n, std::vector<double>(n, std::numeric_limits<double>::infinity()));
  for (int i = 0; i < n; ++i) {
    d[i][i] = 0.0;
    for (const TopoEdge& e : g.node(i).edges) d[i][e.to] = e.length_m;
  }
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) d[i][j] = std::min(d[i][j], d[i][k] + d[k][j]);
  return d;
}

TEST(TopoGraphTest, AddPoseAddsANodeEveryNodeSpacing) {
  Room room(false);
  TopoGraph g(room.grid);  // node_spacing 1 m
  for (int i = 0; i <= 80; ++i) g.add_pose({0.5 + 0.1 * i, 0.5, 0.5}, Modality::kTerrestrial);
  // Nodes at the first pose and then each time the robot is >= 1 m from the last node.
  ASSERT_GE(g.size(), 7);
  ASSERT_LE(g.size(), 9);
  for (int i = 1; i < g.size(); ++i) {
    EXPECT_GE((g.node(i).position - g.node(i - 1).position).norm(), 1.0 - 1e-9);
    EXPECT_LT((g.node(i).position - g.node(i - 1).position).norm(), 1.1 + 1e-9);
  }
  // A straight stretch stays a chain: every node within 3 m is closer than 5 m on the graph.
  EXPECT_EQ(g.edge_count(), static_cast<std::size_t>(g.size() - 1));
  for (int i = 1; i < g.size(); ++i) EXPECT_TRUE(g.has_edge(i, i - 1));
}

TEST(TopoGraphTest, LoopClosesWithSparseEdgesToVisibleNodesOnly) {
  Room open(false);
  TopoGraph g(open.grid);
  const std::vector<int> ids = add_u(g);
  // Extra edges beyond the chain cross between the legs (2 m apart, visible, far on the graph).
  const std::size_t chain = ids.size() - 1;
  EXPECT_GT(g.edge_count(), chain);
  // Sparse: far fewer than one cross edge per pair of facing nodes.
  EXPECT_LT(g.edge_count(), chain + 9);
  // The start of the first leg and the end of the return leg are linked by a short route now.
  const auto d = floyd(g);
  EXPECT_LT(d[ids.front()][ids.back()], 6.0);
  for (std::size_t i = 0; i < ids.size(); ++i)
    for (const TopoEdge& e : g.node(ids[i]).edges)
      EXPECT_LE(e.length_m, g.options().connect_radius_m + 1e-9);

  // With the wall between the legs nothing across it is visible: only the chain remains.
  Room walled(true);
  TopoGraph h(walled.grid);
  add_u(h);
  EXPECT_EQ(h.edge_count(), chain);
}

TEST(TopoGraphTest, AstarLengthsEqualFloydWarshallOnEveryPair) {
  for (const bool wall : {false, true}) {
    Room room(wall);
    TopoGraph g(room.grid);
    add_u(g);
    const auto d = floyd(g);
    for (int a = 0; a < g.size(); ++a)
      for (int b = 0; b < g.size(); ++b) {
        const TopoRoute r = topo_astar(g, a, b);
        ASSERT_TRUE(r.found);
        EXPECT_NEAR(r.length_m, d[a][b], 1e-9) << a << " -> " << b << " wall " << wall;
        ASSERT_FALSE(r.nodes.empty());
        EXPECT_EQ(r.nodes.front(), a);
        EXPECT_EQ(r.nodes.back(), b);
      }
  }
}

TEST(TopoGraphTest, WalledUHasTheHandComputedLengthAndModalities) {
  Room room(true);
  TopoGraph g(room.grid);
  const std::vector<int> ids = add_u(g);
  const TopoRoute r = topo_astar(g, ids.front(), ids.back());
  ASSERT_TRUE(r.found);
  EXPECT_NEAR(r.length_m, 8.0 + 2.0 + 8.0, 1e-9);
  EXPECT_EQ(r.nodes.size(), ids.size());
  double rolled = 0.0, flown = 0.0;
  for (const TopoStretch& s : r.stretches)
    (s.modality == Modality::kTerrestrial ? rolled : flown) += s.length_m();
  EXPECT_NEAR(rolled, 16.0, 1e-9);
  EXPECT_NEAR(flown, 2.0, 1e-9);  // both edges touching the aerial node
}

TEST(TopoGraphTest, RouteBetweenPointsJoinsThroughVisibleNodes) {
  Room room(true);
  TopoGraph g(room.grid);
  add_u(g);
  const Eigen::Vector3d a(0.5, 1.0, 0.5);  // 0.5 m from node 0, below the wall
  const Eigen::Vector3d b(1.2, 2.5, 0.5);  // between the last two nodes, above the wall
  const TopoRoute r = topo_route(g, a, b);
  ASSERT_TRUE(r.found);
  // Best join: straight to the farthest visible node within 5 m, (4.5, 0.5); then 4 m to the
  // turn, 2 m across it, and 7.3 m back along the return leg to b (collinear with it).
  EXPECT_NEAR(r.length_m, std::sqrt(16.25) + 4.0 + 2.0 + 7.3, 1e-9);
  // The same as the brute-force minimum over the joins and Floyd-Warshall distances.
  const auto d = floyd(g);
  double best = std::numeric_limits<double>::infinity();
  for (const int i : g.attach_nodes(a))
    for (const int j : g.attach_nodes(b))
      best = std::min(best,
                      (g.node(i).position - a).norm() + d[i][j] + (g.node(j).position - b).norm());
  EXPECT_NEAR(r.length_m, best, 1e-9);
  double sum = 0.0;
  for (const TopoStretch& s : r.stretches) sum += s.length_m();
  EXPECT_NEAR(sum, r.length_m, 1e-9);
  // A point that sees no node within attach_radius_m: no route.
  EXPECT_FALSE(topo_route(g, {-5.0, 0.5, 0.5}, a).found);  // outside the map
}

TEST(TopoGraphTest, RejectsBadOptionsAndBadIds) {
  Room room(false);
  EXPECT_THROW(TopoGraph(room.grid, {.node_spacing_m = 0.0}), std::invalid_argument);
  TopoGraph g(room.grid);
  g.add_node({0.5, 0.5, 0.5}, Modality::kAerial);
  EXPECT_THROW((void)topo_astar(g, 0, 3), std::out_of_range);
}

}  // namespace
}  // namespace tabv::algorithms
