#include "scenarios/mesh_io.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "spec_fixtures.hpp"
#include "support/box_room.hpp"
#include "support/temp_dir.hpp"

namespace tabv::scenarios {
namespace {

std::filesystem::path write_text(const test::TempDir& dir, const std::string& name,
                                 const std::string& text) {
  const auto path = dir.path() / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(MeshIoTest, WritesFixedSixDecimalsOneBasedFaces) {
  TriangleMesh m;
  m.vertices = {{1.0, -2.5, 0.0}, {0.1234567, 3.0, -1e-9}, {10.0, 0.0, 2.0}};
  m.triangles = {{0, 1, 2}};
  std::ostringstream out;
  write_obj(m, out);
  const std::string text = out.str();
  EXPECT_NE(text.find("\nv 1.000000 -2.500000 0.000000\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nv 0.123457 3.000000 0.000000\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nf 1 2 3\n"), std::string::npos) << text;
  std::ostringstream again;
  write_obj(m, again);
  EXPECT_EQ(again.str(), text);
}

TEST(MeshIoTest, RoundTripKeepsTheMesh) {
  const TriangleMesh room = test::box_room({-1.25, 0.5, 0.0}, {3.75, 4.125, 2.5});
  test::TempDir dir;
  const auto path = dir.path() / "room.obj";
  {
    std::ofstream out(path, std::ios::binary);
    write_obj(room, out);
  }
  const TriangleMesh back = read_obj(path);
  ASSERT_EQ(back.vertices.size(), room.vertices.size());
  ASSERT_EQ(back.triangles.size(), room.triangles.size());
  for (std::size_t i = 0; i < room.vertices.size(); ++i)
    EXPECT_LT((back.vertices[i] - room.vertices[i]).norm(), 1e-6);
  for (std::size_t i = 0; i < room.triangles.size(); ++i)
    EXPECT_EQ(back.triangles[i], room.triangles[i]);
}

TEST(MeshIoTest, ReadsPolygonsNegativeIndicesAndIgnoresAttributes) {
  test::TempDir dir;
  const auto path = write_text(dir, "quad.obj",
                               "# a comment\nmtllib x.mtl\no thing\n"
                               "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0 1.0\n"
                               "vt 0 0\nvn 0 0 1\nusemtl red\ns off\ng group\n"
                               "f 1/1/1 2/1/1 3/1/1 4/1/1\n"
                               "v 0 0 1\n"
                               "f -1//1 -5//1 -4//1\n"
                               "l 1 2\n");
  const TriangleMesh m = read_obj(path);
  ASSERT_EQ(m.vertices.size(), 5u);
  ASSERT_EQ(m.triangles.size(), 3u);
  EXPECT_EQ(m.triangles[0], Eigen::Vector3i(0, 1, 2));
  EXPECT_EQ(m.triangles[1], Eigen::Vector3i(0, 2, 3));  // fan
  EXPECT_EQ(m.triangles[2], Eigen::Vector3i(4, 0, 1));  // negative = relative
}

TEST(MeshIoTest, RejectsBrokenFilesNamingTheLine) {
  test::TempDir dir;
  auto rejected = [&](const std::string& text, const std::string& problem) {
    const auto path = write_text(dir, "bad.obj", text);
    test::expect_input_error([&] { (void)read_obj(path); }, "mesh", problem);
  };
  rejected("v 0 0 0\nv 1 0 0\nf 1 2 3\n", "line 3: vertex index 3 out of range");
  rejected("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n", "out of range");
  rejected("v 0 0 zero\n", "line 1: not a number");
  rejected("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", "at least 3");
  rejected("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 0 2\n", "bad vertex index");
  rejected("v 0 0 0\n", "no triangles");
  test::expect_input_error([&] { (void)read_obj(dir.path() / "missing.obj"); }, "mesh",
                           "no such file");
}

}  // namespace
}  // namespace tabv::scenarios
