#include "scenarios/scene_loader.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "scenarios/mesh_io.hpp"
#include "scenarios/spec.hpp"
#include "scenarios/truth.hpp"
#include "spec_fixtures.hpp"
#include "support/box_room.hpp"
#include "support/temp_dir.hpp"

namespace tabv::scenarios {
namespace {

std::string obj_bytes(const Scene& s) {
  std::ostringstream out;
  write_obj(s.mesh, out);
  return out.str();
}

std::filesystem::path write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(SceneLoaderTest, KnowsTheSixBuiltInScenes) {
  const auto names = builtin_scene_names();
  EXPECT_EQ(names, (std::vector<std::string>{"two_story_house", "office_partition", "one_way",
                                             "large_two_story", "single_path_elevated",
                                             "parking_garage"}));
  for (const auto& n : names)
    EXPECT_TRUE(std::filesystem::is_regular_file(builtin_spec_dir() / (n + ".toml"))) << n;
}

TEST(SceneLoaderTest, BuiltInScenesAreClosedWithHomeOnAFloor) {
  // name, default sensor, floors, interior bbox volume bound for the explorable volume
  struct Expect {
    std::string name, sensor;
    int floors;
    double min_m3, max_m3;
  };
  const std::vector<Expect> expected{{"two_story_house", "depth", 2, 700, 15 * 15 * 6},
                                     {"office_partition", "depth", 1, 900, 40 * 16 * 2},
                                     {"one_way", "depth", 1, 300, 30 * 6 * 2.5},
                                     {"large_two_story", "lidar", 2, 1000, 18 * 24 * 4},
                                     {"single_path_elevated", "depth", 1, 350, 30 * 6 * 3},
                                     {"parking_garage", "livox", 2, 700, 20 * 22 * 5.2}};
  for (const Expect& e : expected) {
    const Scene s = load_scene(e.name, 1);
    EXPECT_EQ(s.name, e.name);
    EXPECT_EQ(s.default_sensor, e.sensor) << e.name;
    EXPECT_EQ(s.floors, e.floors) << e.name;
    const GroundTruth t = compute_ground_truth(s);
    EXPECT_GT(t.explorable_volume_m3(), e.min_m3) << e.name;
    EXPECT_LT(t.explorable_volume_m3(), e.max_m3) << e.name;
    EXPECT_TRUE(t.is_explorable(s.home + Eigen::Vector3d(0, 0, 0.15))) << e.name;
    EXPECT_FALSE(t.is_explorable(s.home - Eigen::Vector3d(0, 0, 0.05))) << e.name << ": on a floor";
    for (const auto& p : s.preset_path) EXPECT_TRUE(t.is_explorable(p)) << e.name;
  }
}

TEST(SceneLoaderTest, SameSeedSameBytesOtherSeedOtherBuildingSameTopology) {
  for (const auto& name : builtin_scene_names()) {
    const std::string first = obj_bytes(load_scene(name, 1));
    EXPECT_EQ(obj_bytes(load_scene(name, 1)), first) << name;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const Scene s = load_scene(name, seed);
      if (seed > 1) EXPECT_NE(obj_bytes(s), first) << name << " seed " << seed;
      // The stairs still connect the floors: both ends of every flight are explorable.
      const SceneSpec spec = read_scene_spec(s.spec_path, seed);
      const GroundTruth t = compute_ground_truth(s, {.resolution_m = 0.1});
      for (const StaircaseSpec& st : spec.staircases) {
        const Eigen::Vector2d bottom = st.start - st.direction * 0.3;
        const Eigen::Vector2d top = st.start + st.direction * (st.length() + 0.3);
        const double z0 = spec.floors[st.floor].z_m + 0.3;
        const double z1 = spec.floors[st.floor + 1].z_m + 0.3;
        EXPECT_TRUE(t.is_explorable({bottom.x(), bottom.y(), z0})) << name << " seed " << seed;
        EXPECT_TRUE(t.is_explorable({top.x(), top.y(), z1})) << name << " seed " << seed;
      }
      // Every floor is reached somewhere.
      for (const FloorSpec& f : spec.floors) {
        bool reached = false;
        for (double x = 0.25; x < spec.footprint.x() && !reached; x += 0.5)
          for (double y = 0.25; y < spec.footprint.y() && !reached; y += 0.5)
            reached = t.is_explorable({x, y, f.z_m + 0.25});
        EXPECT_TRUE(reached) << name << " seed " << seed << " floor at " << f.z_m;
      }
    }
  }
}

TEST(SceneLoaderTest, RejectsUnknownScenes) {
  test::expect_input_error([] { (void)load_scene("castle", 1); }, "scene", "not a built-in");
  test::expect_input_error([] { (void)load_scene("/nonexistent/x.toml", 1); }, "scene",
                           "no such file");
}

TEST(SceneLoaderTest, ReadsBuiltInsFromTheSpecDirEnvironmentVariable) {
  test::TempDir dir;
  write_text(dir.path() / "one_way.toml", test::room_spec("", "name = \"tiny\"\n"));
  ::setenv("TABV_SPEC_DIR", dir.path().c_str(), 1);
  const Scene s = load_scene("one_way", 1);
  ::unsetenv("TABV_SPEC_DIR");
  EXPECT_EQ(s.name, "tiny");
  EXPECT_EQ(s.mesh.triangles.size(), 6u * 12u);
}

TEST(SceneLoaderTest, RefusesHomeInsideABoxAndPresetPathsThroughWalls) {
  test::TempDir dir;
  const auto boxed =
      write_text(dir.path() / "boxed.toml",
                 test::room_spec("[[obstacles]]\nat = [3.0, 2.0]\nsize = [1.0, 1.0, 0.5]\n"));
  test::expect_input_error([&] { (void)load_scene(boxed.string(), 1); }, "home", "inside geometry");
  const auto walled =
      write_text(dir.path() / "walled.toml",
                 test::room_spec("[[walls]]\nfrom = [4.0, 0.0]\nto = [4.0, 4.0]\n",
                                 "preset_path = [[3.0, 2.0, 1.0], [5.0, 2.0, 1.0]]\n"));
  test::expect_input_error([&] { (void)load_scene(walled.string(), 1); }, "preset_path[1]",
                           "through geometry");
}

TEST(SceneLoaderTest, ImportsClosedMeshesAndRefusesOpenOnes) {
  test::TempDir dir;
  TriangleMesh room = test::box_room({0, 0, 0}, {5.0, 4.0, 2.5});
  {
    std::ofstream out(dir.path() / "room.obj", std::ios::binary);
    write_obj(room, out);
  }
  const auto spec = write_text(dir.path() / "imported.toml",
                               "mesh = \"room.obj\"\nhome = [2.5, 2.0, 0.0]\nsensor = \"livox\"\n"
                               "floors = 1\nname = \"imported\"\n");
  const Scene s = load_scene(spec.string(), 7);
  EXPECT_EQ(s.name, "imported");
  EXPECT_EQ(s.default_sensor, "livox");
  EXPECT_EQ(s.mesh.triangles.size(), 12u);
  EXPECT_NEAR(compute_ground_truth(s).explorable_volume_m3(), 50.0, 1e-6);

  room.triangles.resize(10);  // a wall missing
  {
    std::ofstream out(dir.path() / "room.obj", std::ios::binary);
    write_obj(room, out);
  }
  const Scene open = load_scene(spec.string(), 7);
  test::expect_input_error([&] { (void)compute_ground_truth(open); }, "mesh", "not closed");

  const auto missing =
      write_text(dir.path() / "missing.toml", "mesh = \"nope.obj\"\nhome = [2.5, 2.0, 0.0]\n");
  test::expect_input_error([&] { (void)load_scene(missing.string(), 1); }, "mesh", "no such file");
}

}  // namespace
}  // namespace tabv::scenarios
