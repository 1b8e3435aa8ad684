// The cube-face layout of the spherical sensors and the per-face triangle culling of the GL
// engine (vehicle/gl_cube_rays.hpp, vehicle/gl_face_culling.hpp).

#include <gtest/gtest.h>

#include "vehicle/gl_cube_rays.hpp"
#include "vehicle/gl_face_culling.hpp"

#include "vehicle/gl_test_support.hpp"

namespace tabv::vehicle {
namespace {

using namespace gltest;  // NOLINT: the shared test helpers
using scenarios::TriangleMesh;

TEST(GlCubeRaysTest, LaysTheSensorsOnTheCubeFacesTheyNeed) {
  // The LiDAR's elevation band fits the four side faces (atan(tan 30 / cos 45) = 39.2 deg
  // at the face corners); the Livox needs the front face and a half face on either side;
  // every ray's 4 x 4 pixel block lies in its own face.
  struct Expect {
    const char* sensor;
    std::size_t faces;
    double half_height;  // of the image-plane box the rays cover (margin excluded)
  };
  const double band = std::tan(30.0 * kPi / 180) / std::cos(45.0 * kPi / 180);
  for (const Expect& e : {Expect{"lidar", 4, band}, Expect{"livox", 3, band}}) {
    const SensorModel m = sensor_by_name(e.sensor);
    const auto dirs = ray_directions(m);
    const double pitch = 0.02;
    const CubeRayLayout layout = layout_cube_rays(dirs, pitch);
    ASSERT_EQ(layout.faces.size(), e.faces) << e.sensor;
    ASSERT_EQ(layout.cell.size(), dirs.size());
    int width = 0;
    for (const CubeFaceView& f : layout.faces) {
      EXPECT_EQ(f.x_offset, width);
      width += f.width;
      // The band plus kCubeFaceMargin pixels (and at most two of rounding); the rays nearest
      // the corners lie up to a ray step (~0.02 rad) inside it.
      const double lowest = -e.half_height - kCubeFaceMargin * pitch;
      EXPECT_GE(f.bottom, lowest - 1e-9) << e.sensor;
      EXPECT_LT(f.bottom, lowest + 0.02) << e.sensor;
      EXPECT_LE(f.height * pitch, 2 * e.half_height + (2 * kCubeFaceMargin + 2) * pitch);
    }
    EXPECT_EQ(layout.atlas_width, width);
    std::cout << e.sensor << ": " << layout.faces.size() << " faces, atlas " << layout.atlas_width
              << " x " << layout.atlas_height << " at pitch " << pitch << "\n";
  }
  SensorModel dome = sensor_by_name("lidar");
  dome.v_fov_deg = 180.0;
  EXPECT_EQ(layout_cube_rays(ray_directions(dome), 0.02).faces.size(), 6u);
  EXPECT_THROW((void)layout_cube_rays(ray_directions(dome), 0.0), std::invalid_argument);
}

TEST(GlCubeRaysTest, CullingKeepsEveryTriangleThatShows) {
  // Conservative: with the culled lists the scan is identical to one drawing every triangle
  // is checked by the cross-engine tests; here the lists themselves: a triangle straight
  // ahead is kept by the front face only, one beyond range by none.
  TriangleMesh mesh;
  mesh.vertices = {{2, -0.1, -0.1},  {2, 0.1, -0.1},  {2, 0, 0.1},    // 2 m ahead (+x)
                   {9, -0.1, -0.1},  {9, 0.1, -0.1},  {9, 0, 0.1},    // 9 m ahead
                   {-2, -0.1, -0.1}, {-2, 0.1, -0.1}, {-2, 0, 0.1}};  // 2 m behind
  mesh.triangles = {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}};
  const SensorModel m = sensor_by_name("lidar");
  const CubeRayLayout layout = layout_cube_rays(ray_directions(m), 0.02);
  std::vector<std::array<Eigen::Vector3d, 4>> planes;
  for (const CubeFaceView& f : layout.faces) planes.push_back(cube_face_side_planes(f, 0.02));
  FaceCuller culler(mesh);
  std::vector<std::vector<std::uint32_t>> lists;
  culler.cull(Eigen::Isometry3d::Identity(), m.max_range_m, planes, lists);
  ASSERT_EQ(lists.size(), layout.faces.size());
  std::vector<std::uint32_t> all;
  for (std::size_t f = 0; f < lists.size(); ++f) {
    const Eigen::Vector3d axis = layout.faces[f].sensor_to_face.row(0).transpose();
    if (axis.x() > 0.5) {
      EXPECT_EQ(lists[f], (std::vector<std::uint32_t>{0, 1, 2})) << "front face";
    } else if (axis.x() < -0.5) {
      EXPECT_EQ(lists[f], (std::vector<std::uint32_t>{6, 7, 8})) << "back face";
    } else {
      EXPECT_TRUE(lists[f].empty()) << "side face " << f;
    }
  }
}

}  // namespace
}  // namespace tabv::vehicle
