#include "scenarios/building.hpp"

#include <gtest/gtest.h>

#include <map>

#include "scenarios/layout.hpp"
#include "scenarios/scene_loader.hpp"
#include "scenarios/spec.hpp"
#include "spec_fixtures.hpp"

namespace tabv::scenarios {
namespace {

double signed_volume(const TriangleMesh& m) {
  double v = 0.0;
  for (const auto& t : m.triangles)
    v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6.0;
  return v;
}

double area(const TriangleMesh& m, const Eigen::Vector3i& t) {
  return 0.5 *
         (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).norm();
}

TEST(BuildingTest, EachBoxBecomesTwelveOutwardTriangles) {
  const Box box(Eigen::Vector3d(1.0, 2.0, 3.0), Eigen::Vector3d(1.5, 4.0, 3.25));
  const TriangleMesh m = mesh_from_boxes({box});
  ASSERT_EQ(m.vertices.size(), 8u);
  ASSERT_EQ(m.triangles.size(), 12u);
  EXPECT_NEAR(signed_volume(m), box.volume(), 1e-12);
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d a = m.vertices[t[0]];
    const Eigen::Vector3d n = (m.vertices[t[1]] - a).cross(m.vertices[t[2]] - a);
    EXPECT_GT(n.dot(a - box.center()), 0.0) << "normal points out of the box";
  }
}

TEST(BuildingTest, EveryEdgeIsSharedByTwoOppositelyWoundTriangles) {
  const std::vector<Box> boxes{Box(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1)),
                               Box(Eigen::Vector3d(0.5, 0.5, 0.5), Eigen::Vector3d(2, 3, 4))};
  const TriangleMesh m = mesh_from_boxes(boxes);
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : m.triangles)
    for (int e = 0; e < 3; ++e) ++directed[{t[e], t[(e + 1) % 3]}];
  for (const auto& [edge, count] : directed) {
    EXPECT_EQ(count, 1);
    EXPECT_EQ(directed.count({edge.second, edge.first}), 1u) << "closed and consistently wound";
  }
  EXPECT_NEAR(signed_volume(m), boxes[0].volume() + boxes[1].volume(), 1e-9);
}

TEST(BuildingTest, SubtractRectsCoversExactlyTheRest) {
  const Rect outer{{0, 0}, {10, 6}};
  const std::vector<Rect> holes{{{2, 1}, {4, 3}}, {{3, 2}, {6, 6}}, {{9, -1}, {11, 1}}};
  const auto parts = subtract_rects(outer, holes);
  double total = 0.0;
  for (const Rect& r : parts) total += (r.max - r.min).prod();
  // Holes: 2x2 + 3x4 - overlap 1x1 + 1x1 inside the outer rectangle.
  EXPECT_NEAR(total, 60.0 - (4.0 + 12.0 - 1.0 + 1.0), 1e-12);
  for (double x = 0.05; x < 10; x += 0.1)
    for (double y = 0.05; y < 6; y += 0.1) {
      int inside = 0;
      for (const Rect& r : parts) inside += r.contains(Eigen::Vector2d(x, y), 0.0) ? 1 : 0;
      bool in_hole = false;
      for (const Rect& h : holes) in_hole = in_hole || h.contains(Eigen::Vector2d(x, y), 0.0);
      EXPECT_EQ(inside, in_hole ? 0 : 1) << x << ", " << y;
    }
}

TEST(BuildingTest, WallsGetDoorOpeningsWithLintels) {
  const SceneSpec spec =
      parse_scene_spec(test::room_spec("[[walls]]\nfrom = [4.5, 0.0]\nto = [4.5, 4.0]\n"
                                       "doors = [{ at = 1.0, width = 0.8, height = 2.0 }]\n"),
                       "t.toml", 1);
  const auto boxes = building_boxes(spec);
  EXPECT_FALSE(inside_any(boxes, {4.5, 1.0, 1.0}));  // in the doorway
  EXPECT_TRUE(inside_any(boxes, {4.5, 1.0, 2.2}));   // lintel above it
  EXPECT_TRUE(inside_any(boxes, {4.5, 3.0, 1.0}));   // the wall beside it
  EXPECT_TRUE(inside_any(boxes, {4.5, 0.5, 1.0}));
  EXPECT_FALSE(inside_any(boxes, {1.0, 1.0, 1.0}));  // the room
  EXPECT_TRUE(inside_any(boxes, {1.0, 1.0, -0.1}));  // ground slab
  EXPECT_TRUE(inside_any(boxes, {1.0, 1.0, 2.6}));   // roof
  EXPECT_TRUE(inside_any(boxes, {-0.1, 1.0, 1.0}));  // exterior wall
}

TEST(BuildingTest, StairsClimbToTheUpperFloorUnderTheirOpening) {
  const SceneSpec spec = parse_scene_spec(test::two_floor_spec(), "t.toml", 1);
  const auto boxes = building_boxes(spec);
  // Step i covers x in [1 + 0.3 i, 1.3 + 0.3 i] up to 0.2 (i + 1).
  for (int i = 0; i < 11; ++i) {
    const double x = 1.15 + 0.3 * i;
    EXPECT_TRUE(inside_any(boxes, {x, 1.0, 0.2 * (i + 1) - 0.01})) << i;
    EXPECT_FALSE(inside_any(boxes, {x, 1.0, 0.2 * (i + 1) + 0.01})) << i;
  }
  EXPECT_TRUE(inside_any(boxes, {4.4, 1.0, 2.1}));   // the landing's slab
  EXPECT_FALSE(inside_any(boxes, {4.4, 1.0, 2.3}));  // above the landing
  EXPECT_TRUE(inside_any(boxes, {5.0, 5.0, 2.1}));   // floor 1 slab elsewhere
}

TEST(BuildingTest, PlatformsElevatedRegionsAndExtentsAreSolidWhereTheySayTheyAre) {
  const SceneSpec spec = parse_scene_spec(
      test::room_spec("[[platforms]]\nmin = [0.0, 0.0]\nmax = [2.0, 1.0]\ntop = 1.5\n"
                      "[[elevated]]\nmin = [4.0, 0.0]\nmax = [6.0, 1.0]\nheight = 0.8\n"
                      "[[obstacles]]\nat = [5.0, 3.0]\nsize = [0.4, 0.6, 1.0]\n"),
      "t.toml", 1);
  const auto boxes = building_boxes(spec);
  EXPECT_TRUE(inside_any(boxes, {1.0, 0.5, 1.4}));   // platform slab (0.2 m thick)
  EXPECT_FALSE(inside_any(boxes, {1.0, 0.5, 1.6}));  // on it
  EXPECT_FALSE(inside_any(boxes, {1.0, 0.5, 1.2}));  // under it
  EXPECT_TRUE(inside_any(boxes, {5.0, 0.5, 0.7}));   // elevated block
  EXPECT_FALSE(inside_any(boxes, {5.0, 0.5, 0.9}));
  EXPECT_TRUE(inside_any(boxes, {5.1, 3.25, 0.95}));  // obstacle
  EXPECT_FALSE(inside_any(boxes, {5.1, 3.35, 0.95}));

  const SceneSpec partial = parse_scene_spec(
      "home = [1.0, 5.0, 2.2]\n[footprint]\nsize = [6.0, 6.0]\n[[floors]]\nheight = 2.0\n"
      "[[floors]]\nheight = 2.0\nextent = { min = [0.0, 3.0], max = [6.0, 6.0] }\n",
      "t.toml", 1);
  const auto solid = building_boxes(partial);
  EXPECT_TRUE(inside_any(solid, {3.0, 1.0, 3.0}));  // outside floor 1's extent: solid
  EXPECT_TRUE(inside_any(solid, {3.0, 1.0, 2.1}));
  EXPECT_FALSE(inside_any(solid, {3.0, 1.0, 1.9}));  // floor 0 below it is a room
  EXPECT_FALSE(inside_any(solid, {3.0, 4.0, 3.0}));  // inside the extent
  EXPECT_TRUE(inside_any(solid, {3.0, 4.0, 2.1}));   // its slab
}

TEST(BuildingTest, FurnitureKeepsItsClearance) {
  const std::string text = test::room_spec(
      "[[walls]]\nfrom = [4.5, 0.0]\nto = [4.5, 4.0]\ndoors = [{ at = 2.0, width = 0.9 }]\n"
      "[[furniture]]\nmin = [0.0, 0.0]\nmax = [6.0, 4.0]\ncount = 6\nsize = [0.6, 0.4, 0.7]\n"
      "clearance = 0.5\n");
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const SceneSpec spec = parse_scene_spec(text, "t.toml", seed);
    const auto pieces = place_furniture(spec);
    EXPECT_GE(pieces.size(), 1u);
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      const Eigen::Vector2d half = pieces[i].size.head<2>() / 2;
      const Eigen::Vector2d lo = pieces[i].at - half;
      const Eigen::Vector2d hi = pieces[i].at + half;
      EXPECT_GE(lo.minCoeff(), 0.5 - 1e-9);  // exterior walls
      EXPECT_LE(hi.x(), 5.5 + 1e-9);
      EXPECT_LE(hi.y(), 3.5 + 1e-9);
      EXPECT_TRUE(hi.x() <= 4.5 - 0.05 - 0.5 + 1e-9 || lo.x() >= 4.5 + 0.05 + 0.5 - 1e-9);
      EXPECT_GT((pieces[i].at - spec.home.head<2>()).cwiseAbs().maxCoeff(), 1.0);
      for (std::size_t j = 0; j < i; ++j) {
        const Eigen::Vector2d gap = (pieces[i].at - pieces[j].at).cwiseAbs() -
                                    (pieces[i].size + pieces[j].size).head<2>() / 2;
        EXPECT_GE(gap.maxCoeff(), 0.5 - 1e-9) << "pieces " << i << " and " << j;
      }
    }
  }
}

TEST(BuildingTest, BuiltInScenesHaveNoDegenerateFacesAndFaceOutward) {
  for (const auto& name : builtin_scene_names()) {
    const Scene scene = load_scene(name, 1);
    ASSERT_GT(scene.mesh.triangles.size(), 100u) << name;
    for (const auto& t : scene.mesh.triangles) {
      ASSERT_GT(area(scene.mesh, t), 1e-12) << name;
      for (int i = 0; i < 3; ++i)
        ASSERT_TRUE(t[i] >= 0 && t[i] < static_cast<int>(scene.mesh.vertices.size())) << name;
    }
    EXPECT_GT(signed_volume(scene.mesh), 0.0) << name;
  }
}

// Every door of every built-in scene is a real opening of its whole width: no other wall,
// step or tall piece stands in it or right behind it (a wall that ends inside a door splits it
// into gaps the vehicle cannot pass; issue 12). Checked at half the door's height (above an
// elevated room's raised floor, whose doors open above it by design) on lines across the door
// at 5 cm steps, from 0.2 m before the wall to 0.2 m after it, over several seeds (door
// positions vary with the seed).
TEST(BuildingTest, BuiltInScenesHaveNoDoorBlockedOrSplitByAnotherWall) {
  for (const auto& name : builtin_scene_names())
    for (const std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
      const SceneSpec spec = read_scene_spec(builtin_spec_dir() / (name + ".toml"), seed);
      const std::vector<Box> boxes = building_boxes(spec);
      for (const WallSpec& w : spec.walls)
        for (std::size_t d = 0; d < w.doors.size(); ++d) {
          const DoorSpec& door = w.doors[d];
          const Eigen::Vector2d dir = (w.to - w.from).normalized(), across(-dir.y(), dir.x());
          const double z = spec.floors[w.floor].z_m + 0.5 * door.height_m;
          const double reach = 0.5 * w.thickness_m + 0.2;
          int blocked = 0;
          for (double u = -0.5 * door.width_m + 0.05; u <= 0.5 * door.width_m - 0.05 + 1e-9;
               u += 0.05)
            for (double v = -reach; v <= reach + 1e-9; v += 0.05) {
              const Eigen::Vector2d xy = w.from + (door.at_m + u) * dir + v * across;
              blocked += inside_any(boxes, Eigen::Vector3d(xy.x(), xy.y(), z)) ? 1 : 0;
            }
          EXPECT_EQ(blocked, 0) << name << " seed " << seed << ": " << w.key << ".doors[" << d
                                << "] at " << (w.from + door.at_m * dir).transpose()
                                << " has solid points in its opening";
        }
    }
}

}  // namespace
}  // namespace tabv::scenarios
