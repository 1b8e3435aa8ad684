// The picture renderer: scene.png exists with the right size and content, each layer changes
// the pixels where it should, the 3/4 camera fits the scene, the cut height is found.

#include "harness/render.hpp"

#include <gtest/gtest.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <vector>

#include "scenarios/scene_loader.hpp"
#include "support/box_room.hpp"
#include "support/temp_dir.hpp"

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

/// A 10 x 8 m two-storey building from solid boxes: ground slab (top at z = 0), outer walls
/// to 5 m, a second-floor slab over the left half (top at 2.7 m), a roof (underside at 5 m).
TriangleMesh two_storey_building() {
  TriangleMesh m;
  append(m, solid({0, 0, -0.2}, {10, 8, 0}));
  append(m, solid({0, 0, 0}, {10, 0.2, 5}));
  append(m, solid({0, 7.8, 0}, {10, 8, 5}));
  append(m, solid({0, 0, 0}, {0.2, 8, 5}));
  append(m, solid({9.8, 0, 0}, {10, 8, 5}));
  append(m, solid({0.2, 0.2, 2.5}, {5, 7.8, 2.7}));
  append(m, solid({3, 3, 0}, {4, 4, 1}));
  append(m, solid({0, 0, 5}, {10, 8, 5.2}));
  return m;
}

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
};

Image read_png(const std::filesystem::path& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  EXPECT_TRUE(png_image_begin_read_from_file(&image, path.c_str())) << image.message;
  image.format = PNG_FORMAT_RGB;
  Image out{static_cast<int>(image.width), static_cast<int>(image.height), {}};
  out.rgb.resize(PNG_IMAGE_SIZE(image));
  EXPECT_TRUE(png_image_finish_read(&image, nullptr, out.rgb.data(), 0, nullptr)) << image.message;
  return out;
}

/// Pixels (RGBA8) whose colour is near `want` in every channel.
int count_near(const std::vector<std::uint8_t>& rgba, Rgba want, int tolerance = 40) {
  int n = 0;
  for (std::size_t i = 0; i + 3 < rgba.size(); i += 4)
    if (std::abs(rgba[i] - want.r * 255) < tolerance &&
        std::abs(rgba[i + 1] - want.g * 255) < tolerance &&
        std::abs(rgba[i + 2] - want.b * 255) < tolerance)
      ++n;
  return n;
}

constexpr Rgba kRed{1.0f, 0.0f, 0.0f, 1.0f};
constexpr Rgba kMagenta{1.0f, 0.0f, 1.0f, 1.0f};

TEST(RenderTest, ScenePngHasTheRightSizeAndIsNotOneColour) {
  test::TempDir dir;
  scenarios::Scene scene;
  scene.name = "two storeys";
  scene.mesh = two_storey_building();
  scene.home = {7, 4, 0};
  const auto path = dir.path() / "scene.png";
  render_scene_png(scene, path);
  ASSERT_TRUE(std::filesystem::exists(path));
  const Image img = read_png(path);
  EXPECT_EQ(img.width, 1024);
  EXPECT_EQ(img.height, 768);
  std::set<std::uint32_t> colours;
  for (std::size_t i = 0; i + 2 < img.rgb.size(); i += 3)
    colours.insert(img.rgb[i] << 16 | img.rgb[i + 1] << 8 | img.rgb[i + 2]);
  EXPECT_GT(colours.size(), 20u);
  // Nothing but the picture in the folder (the temp file was renamed).
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1);
}

TEST(RenderTest, BuiltInScenePngIsWritten) {
  test::TempDir dir;
  const scenarios::Scene scene = scenarios::load_scene("two_story_house", 1);
  render_scene_png(scene, dir.path() / "scene.png");
  const Image img = read_png(dir.path() / "scene.png");
  EXPECT_EQ(img.width, 1024);
  EXPECT_EQ(img.height, 768);
}

TEST(RenderTest, PolylineLayerShowsItsColourWhereItIs) {
  Picture picture({.width = 320, .height = 240});
  picture.add_scene(solid({0, 0, -0.1}, {6, 6, 0}));  // a floor to draw over
  const auto before = picture.render();
  EXPECT_EQ(count_near(before, kRed), 0);
  picture.add_polyline({{1, 1, 0.05}, {5, 1, 0.05}, {5, 5, 0.05}}, {kRed}, 4.0f);
  const auto after = picture.render();
  EXPECT_GT(count_near(after, kRed), 200);
  // The line's middle vertex is where the camera projects it.
  const Camera cam = picture.camera();
  const Eigen::Vector4f clip =
      cam.projection(320.0 / 240.0) * cam.view() * Eigen::Vector4f(5, 1, 0.05f, 1);
  const int px = static_cast<int>((clip.x() / clip.w() + 1) / 2 * 320);
  const int py = static_cast<int>((1 - clip.y() / clip.w()) / 2 * 240);  // top row first
  const std::size_t i = (static_cast<std::size_t>(py) * 320 + px) * 4;
  EXPECT_GT(after[i], 200);
  EXPECT_LT(after[i + 1], 60);
}

TEST(RenderTest, VoxelLayerDrawsColouredCubes) {
  Picture picture({.width = 320, .height = 240});
  picture.add_scene(solid({0, 0, -0.1}, {4, 4, 0}));
  EXPECT_EQ(count_near(picture.render(), kMagenta, 60), 0);
  std::vector<Eigen::Vector3d> centres;
  for (int x = 0; x < 10; ++x)
    for (int y = 0; y < 10; ++y) centres.emplace_back(1.05 + 0.1 * x, 1.05 + 0.1 * y, 0.05);
  picture.add_voxels(centres, 0.1, {kMagenta});
  const auto pixels = picture.render();
  EXPECT_GT(count_near(pixels, kMagenta, 60), 300);  // the tops, the brightest faces
  EXPECT_THROW(picture.add_voxels(centres, 0.1, {kRed, kRed}), std::invalid_argument);
  EXPECT_THROW(picture.add_voxels(centres, 0.0, {kRed}), std::invalid_argument);
}

TEST(RenderTest, MarkersOnTopShowThroughWallsOthersDoNot) {
  const TriangleMesh closed = solid({0, 0, 0}, {4, 4, 3});
  Picture hidden({.width = 200, .height = 150});
  hidden.add_scene(closed);
  hidden.add_markers({{2, 2, 1}}, kRed, 12.0f, /*on_top=*/false);
  EXPECT_EQ(count_near(hidden.render(), kRed), 0);
  Picture on_top({.width = 200, .height = 150});
  on_top.add_scene(closed);
  on_top.add_markers({{2, 2, 1}}, kRed, 12.0f, /*on_top=*/true);
  EXPECT_GT(count_near(on_top.render(), kRed), 50);
}

TEST(RenderTest, CutawayAndTranslucencyRevealWhatIsInside) {
  TriangleMesh house = solid({0, 0, 0}, {4, 4, 3});  // closed: a box seen from outside
  append(house, solid({1.5, 1.5, 0}, {2.5, 2.5, 1}));
  // A red marker inside, drawn with depth test: only visible when the roof is out of the way.
  const auto red_pixels = [&](const scenarios::SceneDrawOptions& draw) {
    Picture p({.width = 240, .height = 180});
    p.add_scene(house, draw);
    p.add_markers({{1, 1, 0.5}}, kRed, 12.0f);
    p.set_camera(fit_three_quarter(
        Eigen::AlignedBox3d(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(4, 4, 3)), 240.0 / 180.0));
    return count_near(p.render(), kRed);
  };
  EXPECT_EQ(red_pixels({}), 0);
  EXPECT_GT(red_pixels({.cut_above_m = 2.0}), 50);
  // Translucent walls and roof let it through, blended: some red, not full strength.
  const int translucent = red_pixels({.translucent_above_m = 0.2, .translucent_alpha = 0.1f});
  EXPECT_GT(translucent, 20);
}

// Pictures draw into pooled GL contexts (render.cpp): whatever a context drew before, at
// whatever size, a picture comes out byte for byte the same, alone or with others alive.
TEST(RenderTest, PooledContextsDrawThePictureTheSameWhateverCameBefore) {
  const TriangleMesh building = two_storey_building();
  const auto setup = [&](Picture& p) {
    p.add_scene(building, {.cut_above_m = 4.0, .translucent_above_m = 2.6});
    p.add_voxels({{2, 2, 0.05}, {2.1, 2, 0.05}}, 0.1, {kMagenta});
    p.add_polyline({{1, 1, 0.1}, {6, 5, 0.1}}, {kRed}, 3.0f);
    p.add_markers({{5, 4, 0.1}}, kRed, 10.0f, /*on_top=*/true);
  };
  const auto draw = [&] {
    Picture p({.width = 320, .height = 240});
    setup(p);
    return p.render();
  };
  const auto first = draw();
  {
    // Something else, larger, in other states: no cut, markers under walls, another background.
    Picture other({.width = 640, .height = 480, .background = {0.1f, 0.2f, 0.3f, 1.0f}});
    other.add_scene(building);
    other.add_markers({{5, 4, 1}}, kMagenta, 20.0f, /*on_top=*/false);
    (void)other.render();
  }
  EXPECT_EQ(draw(), first);
  // Three at once: more than the pool keeps, so at least one context is new.
  Picture a({.width = 320, .height = 240}), b({.width = 320, .height = 240}),
      c({.width = 320, .height = 240});
  for (Picture* p : {&a, &b, &c}) setup(*p);
  EXPECT_EQ(a.render(), first);
  EXPECT_EQ(b.render(), first);
  EXPECT_EQ(c.render(), first);
}

TEST(RenderTest, ThreeQuarterCameraFitsEveryCornerTightly) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-3, 2, 0), Eigen::Vector3d(15, 26, 4));
  for (const double aspect : {4.0 / 3.0, 1.0, 0.5}) {
    const Camera cam = fit_three_quarter(box, aspect);
    const Eigen::Matrix4f m = cam.projection(aspect) * cam.view();
    double extent = 0;
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3f c =
          box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)).cast<float>();
      const Eigen::Vector4f clip = m * c.homogeneous();
      ASSERT_GT(clip.w(), 0);
      const double x = clip.x() / clip.w(), y = clip.y() / clip.w(), z = clip.z() / clip.w();
      EXPECT_LE(std::abs(x), 1.0);
      EXPECT_LE(std::abs(y), 1.0);
      EXPECT_LT(std::abs(z), 1.0);  // between the near and far planes
      extent = std::max({extent, std::abs(x), std::abs(y)});
    }
    EXPECT_GT(extent, 0.9);  // as close as it can be, with the margin
  }
  EXPECT_THROW((void)fit_three_quarter(Eigen::AlignedBox3d(), 1.0), std::invalid_argument);
}

TEST(RenderTest, ModalityColoursDiffer) {
  const Rgba g = modality_colour(vehicle::Modality::kTerrestrial);
  const Rgba a = modality_colour(vehicle::Modality::kAerial);
  EXPECT_GT(g.g, g.b);
  EXPECT_GT(a.b, a.g);
}

}  // namespace
}  // namespace tabv::harness
