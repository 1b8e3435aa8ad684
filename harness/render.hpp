#pragma once
// Offscreen pictures of a scene and of what the robot did in it (issue 2, "Pictures"): a
// layered renderer on OSMesa (no display, no GPU). Layers are drawn in the order added: the
// building (scenarios::GlScene, cut away or translucent above a height, floors shaded by
// height), voxel boxes (the explored map), polylines with per-vertex colour (trajectories
// coloured by modality) and markers (viewpoints, frontiers, home). `tabvbench scene` writes
// scene.png through render_scene_png(); `run` writes final.png with the same Picture.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "scenarios/gl_scene.hpp"
#include "scenarios/mesh.hpp"
#include "scenarios/scene.hpp"
#include "vehicle/model.hpp"

namespace tabv::harness {

/// A colour, each channel 0..1.
struct Rgba {
  float r = 0.0f, g = 0.0f, b = 0.0f, a = 1.0f;
};

/// Trajectory colours by modality: terrestrial green, aerial blue.
[[nodiscard]] Rgba modality_colour(vehicle::Modality modality);

/// A perspective camera. Matrices are OpenGL's (view: world -> camera looking along -z).
struct Camera {
  Eigen::Vector3d eye{-10.0, -10.0, 10.0};  ///< metres, world frame
  Eigen::Vector3d target{0.0, 0.0, 0.0};    ///< the point at the picture's centre
  Eigen::Vector3d up{0.0, 0.0, 1.0};
  double fov_y_deg = 30.0;  ///< vertical field of view
  double near_m = 0.1;
  double far_m = 1000.0;

  [[nodiscard]] Eigen::Matrix4f view() const;
  [[nodiscard]] Eigen::Matrix4f projection(double aspect) const;  ///< aspect = width / height
};

/// The 3/4 view: from above at an angle, one bounding-box corner towards the viewer.
struct ThreeQuarterView {
  double azimuth_deg = -120.0;  ///< direction from the target to the eye, from +x towards +y
  double elevation_deg = 52.0;  ///< above the horizon
  double fov_y_deg = 30.0;
  double margin = 1.04;  ///< >= 1: room left around the box
};

/// The camera of `view` looking at the centre of `box`, as close as it can be with all eight
/// corners in the picture (aspect = width / height). Throws std::invalid_argument for an
/// empty box or a margin below 1.
[[nodiscard]] Camera fit_three_quarter(const Eigen::AlignedBox3d& box, double aspect,
                                       const ThreeQuarterView& view = {});

struct PictureOptions {
  int width = 1024;  ///< pixels
  int height = 768;  ///< pixels
  Rgba background{0.97f, 0.97f, 0.96f, 1.0f};
  ThreeQuarterView view;  ///< used when no camera is set
};

/// A picture built from layers, rendered offscreen, written as PNG. Owns its GL context.
/// Not copyable; one thread at a time.
class Picture {
 public:
  /// Throws std::invalid_argument for a non-positive size (the value named).
  explicit Picture(PictureOptions options = {});
  ~Picture();
  Picture(const Picture&) = delete;
  Picture& operator=(const Picture&) = delete;

  /// The building mesh (uploaded now; the mesh may go away). Its translucent part is
  /// drawn after every opaque layer, so what lies inside shows through.
  void add_scene(const scenarios::TriangleMesh& mesh, const scenarios::SceneDrawOptions& draw = {});

  /// Axis-aligned cubes of edge `edge_m` centred on `centres` (a voxel map). `colours` holds
  /// one colour for all, or one per centre. Faces shared by two cubes are not drawn.
  /// Throws std::invalid_argument for a non-positive edge or a colour count mismatch.
  void add_voxels(const std::vector<Eigen::Vector3d>& centres, double edge_m,
                  const std::vector<Rgba>& colours);

  /// A line strip through `points`, coloured per vertex (one colour for all, or one per
  /// point), `width_px` wide. Throws std::invalid_argument for a colour count mismatch.
  void add_polyline(const std::vector<Eigen::Vector3d>& points, const std::vector<Rgba>& colours,
                    float width_px = 3.0f);

  /// Round markers of `size_px` with a dark outline. `on_top`: drawn over everything
  /// (not hidden by walls), e.g. the home station.
  void add_markers(const std::vector<Eigen::Vector3d>& points, Rgba colour, float size_px = 10.0f,
                   bool on_top = false);

  /// Fixes the camera; without one, render() fits the 3/4 view to the scene layers (cut at
  /// their cut height), or to all layers when there is no scene.
  void set_camera(const Camera& camera);
  /// The camera render() uses.
  [[nodiscard]] Camera camera() const;

  [[nodiscard]] int width() const { return options_.width; }
  [[nodiscard]] int height() const { return options_.height; }

  /// Draws every layer and returns RGBA8, top row first, width * height * 4 bytes.
  [[nodiscard]] std::vector<std::uint8_t> render();
  /// The same into `rgba` (resized), so a caller drawing many pictures reuses one buffer.
  void render_into(std::vector<std::uint8_t>& rgba);

  /// Renders and writes an RGB PNG atomically (temp file beside it, then rename).
  /// Throws std::runtime_error on I/O failure.
  void write_png(const std::filesystem::path& path);

 private:
  struct Layers;  // GL-side layer data (render.cpp)

  PictureOptions options_;
  std::unique_ptr<Layers> layers_;
};

/// Writes the picture of `tabvbench scene` (CONTRACTS.md): 1024 x 768, the 3/4 view, cut away
/// above the top floor so its rooms are visible and translucent above the main storey when
/// that lies lower (harness/cutaway.hpp), the home station marked (and the preset path, if
/// the scene has one). Throws std::runtime_error on I/O failure.
void render_scene_png(const scenarios::Scene& scene, const std::filesystem::path& path);

/// Writes RGBA8 pixels (top row first) as an 8-bit RGB PNG, atomically. Throws on failure.
void write_rgb_png(const std::filesystem::path& path, int width, int height,
                   const std::vector<std::uint8_t>& rgba);

}  // namespace tabv::harness
