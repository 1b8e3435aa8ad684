#pragma once
// A scene mesh uploaded once into a GL context and drawn from any camera: depth only for
// the GL depth sensor (vehicle/gl_depth_engine), shaded for the pictures (harness/render).
// The one OSMesa scene-drawing wrapper of ARCHITECTURE.md. GL headers stay in the .cpp.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <limits>

#include "scenarios/gl_context.hpp"
#include "scenarios/mesh.hpp"

namespace tabv::scenarios {

/// How draw_opaque() / draw_translucent() show the building in a picture.
struct SceneDrawOptions {
  /// Cutaway: everything above this height (world z, metres) is clipped away, so rooms
  /// are seen from above. +inf keeps the whole mesh.
  double cut_above_m = std::numeric_limits<double>::infinity();
  /// Everything above this height (and below the cut) is drawn translucent by
  /// draw_translucent() instead of opaque by draw_opaque(). +inf: nothing translucent.
  double translucent_above_m = std::numeric_limits<double>::infinity();
  /// Opacity of the translucent part, 0..1.
  float translucent_alpha = 0.25f;
  /// Back faces (the inside of a solid, only visible where the cut opens it) drawn in
  /// cut_rgb, so cut walls and slabs read as dark sections like an architectural plan.
  /// Needs the mesh's winding (counter-clockwise seen from free space, mesh.hpp).
  bool dark_cut_faces = true;
  std::array<float, 3> cut_rgb = {0.22f, 0.22f, 0.25f};
};

/// A TriangleMesh in GPU buffers of one GlContext. Two vertex sets are uploaded at
/// construction: indexed float positions for the depth pass, and per-face vertices with
/// colours for the shaded pass. Shading: floors (faces whose normal points up) take a
/// colour ramp by height over the mesh's z range, so storeys read apart; walls and
/// ceilings are light grey tinted by the same ramp; each face is lit by a fixed world
/// light (Lambert, two-sided, plus ambient), computed once on upload.
///
/// Matrices are OpenGL's: `view` maps world to GL camera coordinates (x right, y up,
/// looking along -z), `projection` maps camera to clip coordinates. Every draw binds the
/// context first; the caller starts the frame (GlContext::begin_frame / begin_depth_frame).
/// The context must outlive the scene. Not copyable or movable.
class GlScene {
 public:
  /// Uploads `mesh` into `context`. Throws std::invalid_argument for a triangle index
  /// outside the vertex list or a non-finite vertex (the bad value named).
  GlScene(GlContext& context, const TriangleMesh& mesh);
  ~GlScene();
  GlScene(const GlScene&) = delete;
  GlScene& operator=(const GlScene&) = delete;
  GlScene(GlScene&&) = delete;
  GlScene& operator=(GlScene&&) = delete;

  /// Writes only depth (colour writes off, no clipping, both faces): the depth sensor's pass.
  void draw_depth(const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection) const;

  /// The opaque part of the shaded building: below min(cut_above_m, translucent_above_m).
  void draw_opaque(const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection,
                   const SceneDrawOptions& options) const;

  /// The translucent part (between translucent_above_m and cut_above_m), blended with
  /// constant alpha and without depth writes. Call after every opaque layer of the frame.
  /// Draws nothing when translucent_above_m is +inf or not below cut_above_m.
  void draw_translucent(const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection,
                        const SceneDrawOptions& options) const;

  [[nodiscard]] std::size_t triangle_count() const { return triangle_count_; }
  /// Axis-aligned bounds of the uploaded vertices, metres.
  [[nodiscard]] const Eigen::AlignedBox3d& bounds() const { return bounds_; }

 private:
  /// Draws the shaded vertex set with clip planes keeping lo_z <= z <= hi_z (world).
  void draw_shaded_band(const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection,
                        const SceneDrawOptions& options, double lo_z, double hi_z) const;

  GlContext& context_;
  std::size_t triangle_count_ = 0;
  std::size_t shaded_vertex_count_ = 0;
  Eigen::AlignedBox3d bounds_;
  unsigned position_buffer_ = 0;  // GLuint: float x, y, z per mesh vertex
  unsigned index_buffer_ = 0;     // GLuint: three GLuint per triangle
  unsigned shaded_buffer_ = 0;    // GLuint: ShadedVertex (gl_scene.cpp) per face corner
};

}  // namespace tabv::scenarios
