// Where scene pictures cut buildings open: analytic buildings made of solid boxes.

#include "harness/cutaway.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/box_room.hpp"

namespace tabv::harness {
namespace {

using scenarios::TriangleMesh;

/// A closed solid box, faces outward (counter-clockwise seen from outside, mesh.hpp).
TriangleMesh solid(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  TriangleMesh m = test::box_room(lo, hi);
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  return m;
}

void append(TriangleMesh& to, const TriangleMesh& from) {
  const int offset = static_cast<int>(to.vertices.size());
  to.vertices.insert(to.vertices.end(), from.vertices.begin(), from.vertices.end());
  for (const auto& t : from.triangles) to.triangles.emplace_back(t.array() + offset);
}

/// Ground slab (top at 0), outer walls to 5 m, a roof (underside at 5 m), and an upper floor
/// slab (top at 2.7 m, underside 2.5 m) over x in [0.2, upper_x_max].
TriangleMesh two_storeys(double upper_x_max) {
  TriangleMesh m;
  append(m, solid({0, 0, -0.2}, {10, 8, 0}));
  append(m, solid({0, 0, 0}, {10, 0.2, 5}));
  append(m, solid({0, 7.8, 0}, {10, 8, 5}));
  append(m, solid({0, 0, 0}, {0.2, 8, 5}));
  append(m, solid({9.8, 0, 0}, {10, 8, 5}));
  append(m, solid({0.2, 0.2, 2.5}, {upper_x_max, 7.8, 2.7}));
  append(m, solid({3, 3, 0}, {4, 4, 1}));  // furniture: too small to be a floor
  append(m, solid({0, 0, 5}, {10, 8, 5.2}));
  return m;
}

TEST(CutawayTest, CutsASingleStoreyRoomAtSixtyPercentOfItsHeight) {
  const Cutaway c = choose_cutaway(test::box_room({0, 0, 0}, {5, 5, 3}));
  EXPECT_NEAR(c.cut_above_m, 1.8, 1e-9);
  EXPECT_TRUE(std::isinf(c.translucent_above_m));
}

TEST(CutawayTest, CutsTheTopStoreyWhenItsFloorIsLarge) {
  // Upper floor over 7.8 x 7.6 m of the 10 x 8 m ground floor: the top storey is the main one.
  const Cutaway c = choose_cutaway(two_storeys(8.0));
  EXPECT_NEAR(c.cut_above_m, 2.7 + 0.6 * (5.0 - 2.7), 1e-9);
  EXPECT_TRUE(std::isinf(c.translucent_above_m));
}

TEST(CutawayTest, APathThatStayedDownstairsCutsTheGroundStorey) {
  // The ground storey: floor 0, ceiling (the upper slab's underside) 2.5 m; a path up to 1.8 m
  // (below the upper floor at 2.7 m) is shown under a cut at 60% of it; one that reached the
  // upper floor keeps the usual cut.
  CutawayOptions o;
  o.interest_top_m = 1.8;
  EXPECT_NEAR(choose_cutaway(two_storeys(8.0), o).cut_above_m, 0.6 * 2.5, 1e-9);
  o.interest_top_m = 3.1;
  EXPECT_NEAR(choose_cutaway(two_storeys(8.0), o).cut_above_m, 2.7 + 0.6 * (5.0 - 2.7), 1e-9);
}

TEST(CutawayTest, MakesASmallTopStoreyTranslucentAboveTheMainOne) {
  // Upper floor over 4.8 x 7.6 m only (less than half the ground floor): cut the top storey,
  // and show the ground storey through everything above its own cut height.
  const Cutaway c = choose_cutaway(two_storeys(5.0));
  EXPECT_NEAR(c.cut_above_m, 2.7 + 0.6 * (5.0 - 2.7), 1e-9);
  EXPECT_NEAR(c.translucent_above_m, 0.0 + 0.6 * (2.5 - 0.0), 1e-9);
}

TEST(CutawayTest, CutsNothingWithoutACeilingOrOverAnOpenTopStorey) {
  EXPECT_TRUE(std::isinf(choose_cutaway(solid({0, 0, -0.1}, {5, 5, 0})).cut_above_m));
  EXPECT_TRUE(std::isinf(choose_cutaway(TriangleMesh{}).cut_above_m));
  // Two storeys without a roof: the upper storey's walls rise 2.3 m above the last ceiling.
  TriangleMesh open;
  append(open, solid({0, 0, -0.2}, {10, 8, 0}));
  append(open, solid({0, 0, 0}, {0.2, 8, 5}));
  append(open, solid({0.2, 0, 2.5}, {10, 8, 2.7}));
  EXPECT_TRUE(std::isinf(choose_cutaway(open).cut_above_m));
}

}  // namespace
}  // namespace tabv::harness
