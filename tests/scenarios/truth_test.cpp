#include "scenarios/truth.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/building.hpp"
#include "spec_fixtures.hpp"
#include "support/box_room.hpp"

namespace tabv::scenarios {
namespace {

Scene scene_of(TriangleMesh mesh, const Eigen::Vector3d& home) {
  Scene s;
  s.name = "test";
  s.spec_path = "test.toml";
  s.mesh = std::move(mesh);
  s.home = home;
  return s;
}

/// Appends `b` to `a` (indices shifted).
void append(TriangleMesh& a, const TriangleMesh& b) {
  const int offset = static_cast<int>(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (const auto& t : b.triangles) a.triangles.push_back(t.array() + offset);
}

/// A closed cube of edge `e` centred at c, turned by `yaw` about z, faces outward.
TriangleMesh turned_cube(const Eigen::Vector3d& c, double e, double yaw) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  TriangleMesh m =
      test::box_room(Eigen::Vector3d::Constant(-e / 2), Eigen::Vector3d::Constant(e / 2));
  for (auto& v : m.vertices) v = c + r * v;
  for (auto& t : m.triangles) std::swap(t[1], t[2]);  // box_room faces inward; a solid faces out
  return m;
}

TEST(GroundTruthTest, EmptyBoxRoomOnTheGridHasItsExactVolume) {
  const Scene s = scene_of(test::box_room({0, 0, 0}, {4.0, 3.0, 2.5}), {2.0, 1.5, 0.0});
  const GroundTruth t = compute_ground_truth(s);
  EXPECT_NEAR(t.explorable_volume_m3(), 4.0 * 3.0 * 2.5, 1e-6);
  EXPECT_TRUE(t.is_explorable({0.05, 0.05, 0.05}));
  EXPECT_FALSE(t.is_explorable({-0.05, 1.0, 1.0}));
  EXPECT_FALSE(t.is_explorable({100.0, 1.0, 1.0}));  // outside the grid
}

TEST(GroundTruthTest, EmptyBoxRoomOffTheGridIsWithinOneVoxelLayer) {
  const Eigen::Vector3d lo(0.037, -0.613, 0.011);
  const Eigen::Vector3d hi(4.171, 2.449, 2.263);
  const Eigen::Vector3d size = hi - lo;
  const double r = 0.1;
  const double exact = size.prod();
  const double layer = r * (size.x() * size.y() + size.y() * size.z() + size.x() * size.z());
  const Scene s = scene_of(test::box_room(lo, hi), {2.0, 1.0, lo.z()});
  const GroundTruth t = compute_ground_truth(s, {.resolution_m = r});
  EXPECT_LE(t.explorable_volume_m3(), exact + 1e-9);
  EXPECT_GE(t.explorable_volume_m3(), exact - layer);
  // Voxels wholly inside the room are all there: the bound from below is a voxel count.
  const Eigen::Vector3i inner = ((size.array() - 0.0) / r).floor().cast<int>();
  EXPECT_GE(t.explorable_count, static_cast<std::size_t>(inner.prod()));
}

TEST(GroundTruthTest, FootprintOnlySpecHasItsInteriorVolume) {
  const SceneSpec spec = parse_scene_spec(test::room_spec(), "t.toml", 1);
  Scene s = scene_of(build_building(spec), spec.home);
  const GroundTruth t = compute_ground_truth(s);
  const double exact = 6.0 * 4.0 * 2.5;
  const double layer = 0.1 * 2 * (6.0 * 4.0 + 6.0 * 2.5 + 4.0 * 2.5);
  EXPECT_NEAR(t.explorable_volume_m3(), exact, layer);
  EXPECT_NEAR(t.explorable_volume_m3(), exact, 1e-6) << "walls on voxel faces lose nothing";
}

TEST(GroundTruthTest, TurnedSolidIsSubtractedWithinItsSurfaceLayer) {
  // A 1.2 m cube turned by 30 deg inside a room: exercises the general (non axis-aligned)
  // triangle/box test. Every voxel meeting the cube's surface is lost, none beyond it.
  const double e = 1.2;
  TriangleMesh m = test::box_room({0, 0, 0}, {4.0, 4.0, 2.0});
  append(m, turned_cube({2.0, 2.0, 1.0}, e, M_PI / 6));
  const GroundTruth t = compute_ground_truth(scene_of(m, {0.5, 0.5, 0.0}));
  const double room = 4.0 * 4.0 * 2.0;
  const double surface = 6 * e * e;
  const double diag = 0.1 * std::sqrt(3.0);
  EXPECT_LT(t.explorable_volume_m3(), room - e * e * e);
  EXPECT_GT(t.explorable_volume_m3(), room - e * e * e - surface * diag);
  // Brute force on voxel centres: a voxel whose centre is farther than a voxel diagonal from
  // the cube is explorable, one whose centre is inside the cube is not.
  const Eigen::Matrix3d r_inv =
      Eigen::AngleAxisd(-M_PI / 6, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (double x = 0.05; x < 4.0; x += 0.1)
    for (double y = 0.05; y < 4.0; y += 0.1)
      for (double z = 0.05; z < 2.0; z += 0.1) {
        const Eigen::Vector3d local = r_inv * (Eigen::Vector3d(x, y, z) - Eigen::Vector3d(2, 2, 1));
        const double outside = (local.cwiseAbs().array() - e / 2).maxCoeff();
        if (outside > diag) ASSERT_TRUE(t.is_explorable({x, y, z})) << x << " " << y << " " << z;
        if (outside < 0.0) ASSERT_FALSE(t.is_explorable({x, y, z})) << x << " " << y << " " << z;
      }
}

TEST(GroundTruthTest, SolidOnTheGridIsSubtractedExactly) {
  TriangleMesh m = test::box_room({0, 0, 0}, {6.0, 4.0, 2.5});
  // A solid box whose faces lie on voxel faces: its voxels go, its neighbours stay.
  append(m, turned_cube({4.5, 2.0, 1.0}, 1.6, 0.0));
  const GroundTruth t = compute_ground_truth(scene_of(m, {1.0, 2.0, 0.0}));
  EXPECT_NEAR(t.explorable_volume_m3(), 6.0 * 4.0 * 2.5 - 1.6 * 1.6 * 1.6, 1e-6);
  EXPECT_FALSE(t.is_explorable({4.5, 2.0, 1.0}));
}

TEST(GroundTruthTest, HomeInsideGeometryIsRefused) {
  TriangleMesh m = test::box_room({0, 0, 0}, {6.0, 4.0, 2.5});
  append(m, turned_cube({3.0, 2.0, 1.0}, 2.0, 0.0));  // a big solid around home
  test::expect_input_error(
      [&] {
        (void)compute_ground_truth(scene_of(m, {3.0, 2.0, 0.0}));
      },
      "home", "inside geometry");
  test::expect_input_error(
      [&] {
        (void)compute_ground_truth(scene_of(m, {30.0, 2.0, 0.0}));
      },
      "home", "outside the mesh");
}

TEST(GroundTruthTest, OpenMeshIsRefused) {
  TriangleMesh m = test::box_room({0, 0, 0}, {6.0, 4.0, 2.5});
  m.triangles.erase(m.triangles.begin() + 6, m.triangles.begin() + 8);  // one wall missing
  test::expect_input_error(
      [&] {
        (void)compute_ground_truth(scene_of(m, {3.0, 2.0, 0.0}));
      },
      "mesh", "not closed");
}

TEST(GroundTruthTest, ResolutionChangesTheGridNotTheVolume) {
  const Scene s = scene_of(test::box_room({0, 0, 0}, {4.0, 3.0, 2.0}), {2.0, 1.5, 0.0});
  const GroundTruth fine = compute_ground_truth(s, {.resolution_m = 0.05});
  const GroundTruth coarse = compute_ground_truth(s, {.resolution_m = 0.25});
  EXPECT_NEAR(fine.explorable_volume_m3(), 24.0, 1e-6);
  EXPECT_NEAR(coarse.explorable_volume_m3(), 24.0, 1e-6);
  EXPECT_EQ(fine.dims, Eigen::Vector3i(82, 62, 42));
  test::expect_input_error([&] { (void)compute_ground_truth(s, {.resolution_m = 0.0}); },
                           "resolution");
}

}  // namespace
}  // namespace tabv::scenarios
