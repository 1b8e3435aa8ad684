#include "algorithms/ground/ground_esdf.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>

#include "algorithms/ground/ground_segments.hpp"
#include "algorithms/voxel_world.hpp"

namespace tabv::algorithms {
namespace {

using Cell = std::pair<int, int>;

/// Brute force: edge cells are footprint cells with an 8-neighbour outside the footprint;
/// each cell's value is the distance to the nearest edge cell.
double brute_force(const std::set<Cell>& footprint, const Cell& c, double res) {
  double best = std::numeric_limits<double>::infinity();
  for (const Cell& e : footprint) {
    bool edge = false;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if ((dx || dy) && !footprint.count({e.first + dx, e.second + dy})) edge = true;
    if (edge) best = std::min(best, std::hypot(e.first - c.first, e.second - c.second) * res);
  }
  return best;
}

TEST(GroundEsdfTest, RectangleIsZeroOnItsBorderAndGrowsInwardByAxisDistance) {
  std::vector<Eigen::Vector2i> cells;
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 13; ++x) cells.emplace_back(x + 100, y - 50);
  const GroundEsdf esdf(cells, 0.1);
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 13; ++x) {
      const double expected = 0.1 * std::min({x, 12 - x, y, 8 - y});
      EXPECT_NEAR(esdf.distance({x + 100, y - 50}), expected, 1e-6) << x << "," << y;
    }
  EXPECT_NEAR(esdf.max_distance(), 0.4, 1e-6);
  EXPECT_DOUBLE_EQ(esdf.distance({99, 0}), -1.0);
  EXPECT_FALSE(esdf.contains({0, 0}));
}

TEST(GroundEsdfTest, RandomShapesMatchBruteForce) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    // A union of random rectangles with holes punched in.
    std::set<Cell> footprint;
    std::uniform_int_distribution<int> pos(0, 24), len(2, 12);
    for (int r = 0; r < 4; ++r) {
      const int x0 = pos(rng), y0 = pos(rng), w = len(rng), h = len(rng);
      for (int y = y0; y < y0 + h; ++y)
        for (int x = x0; x < x0 + w; ++x) footprint.insert({x, y});
    }
    for (int k = 0; k < 5; ++k) footprint.erase({pos(rng), pos(rng)});
    std::vector<Eigen::Vector2i> cells;
    for (const auto& [x, y] : footprint) cells.emplace_back(x, y);
    const GroundEsdf esdf(cells, 0.05);
    for (const Cell& c : footprint)
      ASSERT_NEAR(esdf.distance({c.first, c.second}), brute_force(footprint, c, 0.05), 1e-5)
          << "trial " << trial << " cell " << c.first << "," << c.second;
  }
}

TEST(GroundEsdfTest, PlatformSegmentFieldIsZeroOnEdgesAndGrowsInward) {
  // A floor and a 16 x 20 cell platform (x 20..35, y 5..24) on legs of free space.
  OccupancyGrid grid = test::make_grid(40, 30, 12);
  test::VoxelPainter p(grid);
  p.free({{0, 0, 1}, {39, 29, 11}}).occupied({{0, 0, 0}, {39, 29, 0}});
  p.occupied({{20, 5, 6}, {35, 24, 6}});
  p.apply(grid);
  const GroundSegments ground(grid);
  const std::int32_t centre_cell = grid.cell_to_index({27, 14, 7});
  const int id = ground.segment_id(centre_cell);
  ASSERT_GE(id, 0);
  // Row y = 14 across the platform: distance to the nearest of the x = 20 / x = 35 edges.
  for (int x = 20; x <= 35; ++x) {
    const double expected = 0.1 * std::min(x - 20, 35 - x);
    EXPECT_NEAR(ground.edge_distance(grid.cell_to_index({x, 14, 7})), expected, 1e-6) << x;
  }
  // Edges are 0 and the value never falls moving inward from an edge.
  for (int y = 6; y <= 23; ++y) {
    EXPECT_NEAR(ground.edge_distance(grid.cell_to_index({20, y, 7})), 0.0, 1e-9);
    double last = -1.0;
    for (int x = 20; x <= 27; ++x) {
      const double d = ground.edge_distance(grid.cell_to_index({x, y, 7}));
      EXPECT_GE(d, last);
      last = d;
    }
  }
  EXPECT_DOUBLE_EQ(ground.edge_distance(grid.cell_to_index({27, 14, 8})), -1.0);  // not ground
}

TEST(GroundEsdfTest, HolesNarrowerThanTheBridgeAreNoEdge) {
  // A 24 x 20 floor with four gaps: a single cell, a 2 x 2 block, a 3 x 1 run (enclosed) and a
  // 1-cell notch open to the outside. Bridging 2 cells fills the first two only: the field is
  // then the brute-force distance over the footprint with exactly those two filled, read at the
  // footprint's own cells; the gaps stay outside (-1).
  std::set<Cell> floor;
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 24; ++x) floor.insert({x, y});
  const std::set<Cell> single{{5, 5}}, block{{14, 4}, {15, 4}, {14, 5}, {15, 5}},
      run{{5, 14}, {6, 14}, {7, 14}}, notch{{18, 0}, {18, 1}};
  std::set<Cell> footprint = floor;
  for (const auto* gap : {&single, &block, &run, &notch})
    for (const Cell& c : *gap) footprint.erase(c);
  std::set<Cell> filled = footprint;
  for (const auto* gap : {&single, &block})
    for (const Cell& c : *gap) filled.insert(c);
  std::vector<Eigen::Vector2i> cells;
  for (const auto& [x, y] : footprint) cells.emplace_back(x, y);
  const GroundEsdf bridged(cells, 0.1, 2);
  const GroundEsdf plain(cells, 0.1);
  for (const Cell& c : footprint) {
    ASSERT_NEAR(bridged.distance({c.first, c.second}), brute_force(filled, c, 0.1), 1e-5)
        << c.first << "," << c.second;
    ASSERT_NEAR(plain.distance({c.first, c.second}), brute_force(footprint, c, 0.1), 1e-5);
  }
  for (const auto* gap : {&single, &block, &run, &notch})
    for (const Cell& c : *gap) EXPECT_DOUBLE_EQ(bridged.distance({c.first, c.second}), -1.0);
  // Next to the single hole: 0 without the bridge, well inside with it.
  EXPECT_NEAR(plain.distance({6, 5}), 0.0, 1e-9);
  EXPECT_GT(bridged.distance({6, 5}), 0.3);
  // The 3-cell run is wider than the bridge: still an edge.
  EXPECT_NEAR(bridged.distance({6, 15}), 0.0, 1e-9);
  // Bridging 3 cells fills the run too, never the notch (open to the outside).
  const GroundEsdf wider(cells, 0.1, 3);
  EXPECT_GT(wider.distance({6, 15}), 0.3);
  EXPECT_NEAR(wider.distance({17, 0}), 0.0, 1e-9);
  EXPECT_NEAR(wider.distance({19, 2}), 0.0, 1e-9);  // diagonal to the notch's inner end
}

TEST(GroundEsdfTest, RejectsANegativeBridge) {
  const std::vector<Eigen::Vector2i> cells{{0, 0}};
  EXPECT_THROW(GroundEsdf(cells, 0.1, -1), std::invalid_argument);
}

TEST(GroundEsdfTest, RejectsNonPositiveResolution) {
  const std::vector<Eigen::Vector2i> cells{{0, 0}};
  EXPECT_THROW(GroundEsdf(cells, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace tabv::algorithms
