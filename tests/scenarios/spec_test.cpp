#include "scenarios/spec.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "spec_fixtures.hpp"

namespace tabv::scenarios {
namespace {

using test::expect_input_error;
using test::room_spec;
using test::two_floor_spec;

SceneSpec parse(const std::string& text, std::uint64_t seed = 1) {
  return parse_scene_spec(text, "test.toml", seed);
}

/// `text` with the first occurrence of `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

void expect_rejected(const std::string& text, const std::string& key,
                     const std::string& problem = "") {
  expect_input_error([&] { (void)parse(text); }, key, problem);
}

TEST(SceneSpecTest, MinimalSpecGetsDefaults) {
  const SceneSpec s = parse(room_spec());
  EXPECT_EQ(s.name, "test");
  EXPECT_EQ(s.sensor, "depth");
  EXPECT_EQ(s.file, "test.toml");
  ASSERT_EQ(s.floors.size(), 1u);
  EXPECT_DOUBLE_EQ(s.floors[0].z_m, 0.0);
  EXPECT_DOUBLE_EQ(s.roof_z(), 2.5);
  EXPECT_DOUBLE_EQ(s.exterior_thickness_m, 0.2);
  EXPECT_EQ(s.floor_count(), 1);
}

TEST(SceneSpecTest, FloorsStackWithTheirSlabs) {
  const SceneSpec s = parse(two_floor_spec());
  ASSERT_EQ(s.floors.size(), 2u);
  EXPECT_DOUBLE_EQ(s.floors[1].z_m, 2.2);
  EXPECT_DOUBLE_EQ(s.roof_z(), 4.2);
  ASSERT_EQ(s.staircases.size(), 1u);
  double climb = 0.0;
  for (double r : s.staircases[0].rises_m) climb += r;
  EXPECT_NEAR(climb, 2.2, 1e-12);
}

TEST(SceneSpecTest, RejectsUnknownKeysAnywhere) {
  expect_rejected(room_spec("", "colour = \"red\"\n"), "colour", "unknown key");
  expect_rejected(room_spec("[[walls]]\nfrom = [1.0, 0.0]\nto = [1.0, 4.0]\ncolor = 1\n"),
                  "walls[0].color", "unknown key");
  expect_rejected(room_spec("[[walls]]\nfrom = [1.0, 0.0]\nto = [1.0, 4.0]\n"
                            "doors = [{ at = 2.0, wide = 1.0 }]\n"),
                  "walls[0].doors[0].wide", "unknown key");
  expect_rejected(room_spec("", "[lighting]\n"), "lighting", "unknown key");
}

TEST(SceneSpecTest, RejectsWrongTypes) {
  expect_rejected(replaced(two_floor_spec(), "steps = 11", "steps = \"ten\""),
                  "staircases[0].steps", "expected an integer");
  expect_rejected(replaced(room_spec(), "home = [3.0, 2.0, 0.0]", "home = \"kitchen\""), "home",
                  "expected an array");
  expect_rejected(replaced(room_spec(), "home = [3.0, 2.0, 0.0]", "home = [3.0, 2.0]"), "home",
                  "expected [x, y, z]");
  expect_rejected(room_spec("[[walls]]\nfrom = [1.0, 0.0]\nto = 3\n"), "walls[0].to",
                  "expected an array");
  expect_rejected(room_spec("", "preset_aerial = 1\n"), "preset_aerial", "true or false");
}

TEST(SceneSpecTest, RejectsZeroAndNegativeSizes) {
  expect_rejected(
      "home = [1.0, 1.0, 0.0]\n[footprint]\nsize = [-6.0, 4.0]\n[[floors]]\nheight = 2\n",
      "footprint.size", "positive");
  expect_rejected(
      "home = [1.0, 1.0, 0.0]\n[footprint]\nsize = [6.0, 4.0]\n[[floors]]\nheight = 0\n",
      "floors[0].height", "positive");
  expect_rejected(room_spec("[[walls]]\nfrom = [1.0, 0.0]\nto = [1.0, 4.0]\nthickness = -0.1\n"),
                  "walls[0].thickness", "positive");
  expect_rejected(room_spec("[[obstacles]]\nat = [1.0, 1.0]\nsize = [1.0, 0.0, 1.0]\n"),
                  "obstacles[0].size", "positive");
  expect_rejected(room_spec("[[platforms]]\nmin = [1.0, 1.0]\nmax = [1.0, 2.0]\ntop = 1.0\n"),
                  "platforms[0]", "min must be below max");
}

TEST(SceneSpecTest, RejectsStaircaseLeadingOutsideTheFootprint) {
  expect_rejected(replaced(two_floor_spec(), "direction = \"+x\"", "direction = \"-x\""),
                  "staircases[0]", "outside the footprint");
}

TEST(SceneSpecTest, RejectsStaircaseWhoseRiseMissesTheUpperFloor) {
  expect_rejected(two_floor_spec("rise = 0.15\n"), "staircases[0].rise", "above floor 0");
}

TEST(SceneSpecTest, RejectsStaircaseWithoutHeadroomOrLanding) {
  // Void too short: the flight (x in [1, 4.3]) is not under the opening.
  expect_rejected(replaced(two_floor_spec(), "max = [4.3, 1.5]", "max = [3.0, 1.5]"),
                  "staircases[0]", "not inside an opening");
  // Void longer than the flight: the top step lands in the opening.
  expect_rejected(replaced(two_floor_spec(), "max = [4.3, 1.5]", "max = [5.0, 1.5]"),
                  "staircases[0]", "does not land on floor 1");
}

TEST(SceneSpecTest, RejectsStaircaseOnTheTopFloor) {
  expect_rejected(two_floor_spec("floor = 1\n"), "staircases[0].floor", "leads nowhere");
}

TEST(SceneSpecTest, RejectsPlatformAboveTheRoof) {
  expect_rejected(room_spec("[[platforms]]\nmin = [1.0, 1.0]\nmax = [2.0, 2.0]\ntop = 3.0\n"),
                  "platforms[0].top", "above the roof");
}

TEST(SceneSpecTest, RejectsHomeOutsideTheFootprintOrOffTheFloor) {
  expect_rejected(replaced(room_spec(), "home = [3.0, 2.0, 0.0]", "home = [7.0, 2.0, 0.0]"), "home",
                  "outside the footprint");
  expect_rejected(replaced(room_spec(), "home = [3.0, 2.0, 0.0]", "home = [3.0, 2.0, 0.7]"), "home",
                  "not on a floor surface");
}

TEST(SceneSpecTest, RejectsDoorWiderThanItsWall) {
  expect_rejected(room_spec("[[walls]]\nfrom = [0.0, 2.0]\nto = [1.0, 2.0]\n"
                            "doors = [{ at = 0.5, width = 1.5 }]\n"),
                  "walls[0].doors[0].width", "wider than its wall");
  expect_rejected(room_spec("[[walls]]\nfrom = [0.0, 2.0]\nto = [3.0, 2.0]\n"
                            "doors = [{ at = 2.8, width = 1.0 }]\n"),
                  "walls[0].doors[0].at", "along a wall");
  expect_rejected(room_spec("[[walls]]\nfrom = [0.0, 2.0]\nto = [3.0, 2.0]\n"
                            "doors = [{ at = 1.0, width = 1.0, height = 3.0 }]\n"),
                  "walls[0].doors[0].height", "exceeds");
}

TEST(SceneSpecTest, RejectsDiagonalWallsAndUnknownSensors) {
  expect_rejected(room_spec("[[walls]]\nfrom = [0.0, 0.0]\nto = [3.0, 2.0]\n"), "walls[0]",
                  "not axis-aligned");
  expect_rejected(room_spec("", "sensor = \"sonar\"\n"), "sensor", "unknown sensor");
}

TEST(SceneSpecTest, RejectsMalformedTomlAndMissingKeys) {
  expect_rejected("home = [1.0, 2.0\n", "toml");
  expect_rejected("[footprint]\nsize = [6.0, 4.0]\n[[floors]]\nheight = 2.5\n", "home", "missing");
  expect_rejected("home = [1.0, 1.0, 0.0]\n[footprint]\nsize = [6.0, 4.0]\n", "floors", "missing");
}

TEST(SceneSpecTest, RejectsBadVariables) {
  expect_rejected(room_spec("[[floors]]\nheight = { min = 3.0, max = 2.0 }\nslab = 0.2\n"),
                  "floors[1].height", "greater than max");
  expect_rejected(room_spec("[[walls]]\nfrom = [\"w\", 0.0]\nto = [\"w\", 4.0]\n"),
                  "walls[0].from[0]", "unknown parameter 'w'");
  expect_rejected(room_spec("[[walls]]\nfrom = [{ min = 1.0, max = 2.0, mode = 3 }, 0.0]\n"
                            "to = [1.0, 4.0]\n"),
                  "walls[0].from[0].mode", "unknown key");
  expect_rejected(room_spec("[[walls]]\nfrom = [{ min = 1.0, jitter = 2.0 }, 0.0]\n"
                            "to = [1.0, 4.0]\n"),
                  "walls[0].from[0]", "{min = a, max = b}");
  expect_rejected(room_spec("", "[params]\nw = \"x\"\n"), "params.w", "must be a number");
}

TEST(SceneSpecTest, VariablesStayInRangeAndFollowTheSeed) {
  const std::string text = room_spec(
      "[[walls]]\nfrom = [\"w\", 0.0]\nto = [\"w + 0.0\", 4.0]\n"
      "doors = [{ at = { value = 2.0, jitter = 0.5 } }]\n"
      "[[furniture]]\nmin = [0.0, 0.0]\nmax = [6.0, 4.0]\ncount = { min = 2, max = 4 }\n",
      "[params]\nw = { min = 2.0, max = 4.0 }\n");
  std::set<double> walls;
  std::set<int> counts;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const SceneSpec s = parse(text, seed);
    const WallSpec& w = s.walls.at(0);
    EXPECT_GE(w.from.x(), 2.0);
    EXPECT_LE(w.from.x(), 4.0);
    EXPECT_EQ(w.from.x(), w.to.x()) << "a shared parameter keeps the wall straight";
    EXPECT_GE(w.doors.at(0).at_m, 1.5);
    EXPECT_LE(w.doors.at(0).at_m, 2.5);
    EXPECT_GE(s.furniture.at(0).count, 2);
    EXPECT_LE(s.furniture.at(0).count, 4);
    walls.insert(w.from.x());
    counts.insert(s.furniture.at(0).count);
    EXPECT_EQ(parse(text, seed).walls.at(0).from.x(), w.from.x()) << "same seed, same value";
  }
  EXPECT_GT(walls.size(), 30u);
  EXPECT_EQ(counts.size(), 3u);
}

TEST(SceneSpecTest, AddingAFieldDoesNotShiftTheOthers) {
  // The draw of a key depends only on the seed and the key path.
  const std::string one = room_spec(
      "[[obstacles]]\nat = [{ min = 1.0, max = 5.0 }, 2.0]\n"
      "size = [0.5, 0.5, 0.5]\n");
  const std::string two = room_spec(
      "[[obstacles]]\nat = [{ min = 1.0, max = 5.0 }, 2.0]\nsize = [0.5, 0.5, 0.5]\n"
      "[[obstacles]]\nat = [{ min = 1.0, max = 5.0 }, 3.0]\nsize = [0.5, 0.5, 0.5]\n",
      "[params]\nextra = { min = 0.0, max = 1.0 }\n");
  for (std::uint64_t seed = 1; seed <= 5; ++seed)
    EXPECT_EQ(parse(one, seed).obstacles.at(0).at.x(), parse(two, seed).obstacles.at(0).at.x());
}

TEST(SceneSpecTest, UnevenStairsVaryButKeepTheirClimb) {
  const SceneSpec s = parse(two_floor_spec("uneven = 0.4\n"), 3);
  const auto& rises = s.staircases.at(0).rises_m;
  ASSERT_EQ(rises.size(), 11u);
  double sum = 0.0;
  for (double r : rises) sum += r;
  EXPECT_NEAR(sum, 2.2, 1e-12);
  EXPECT_GT(
      *std::max_element(rises.begin(), rises.end()) - *std::min_element(rises.begin(), rises.end()),
      0.02);
}

TEST(SceneSpecTest, MeshSpecResolvesItsPathRelativeToTheSpec) {
  const SceneSpec s =
      parse_scene_spec("mesh = \"b.obj\"\nhome = [1.0, 1.0, 0.0]\nfloors = 2\nsensor = \"lidar\"\n",
                       "dir/x.toml", 1, "dir");
  ASSERT_TRUE(s.mesh.has_value());
  EXPECT_EQ(*s.mesh, std::filesystem::path("dir") / "b.obj");
  EXPECT_EQ(s.floor_count(), 2);
  EXPECT_EQ(s.sensor, "lidar");
  expect_input_error(
      [] {
        (void)parse_scene_spec(
            "mesh = \"b.obj\"\nhome = [1.0, 1.0, 0.0]\n[footprint]\nsize = [1, 1]\n", "x.toml", 1);
      },
      "footprint", "unknown key");
}

}  // namespace
}  // namespace tabv::scenarios
