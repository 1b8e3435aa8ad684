#pragma once
// A scene mesh drawn with each triangle's index as its colour (24 bits in RGB, 0 = nothing),
// so a GL render tells which triangle each pixel saw (vehicle/gl_depth_engine's spherical
// sensors: the ray is then crossed with that triangle exactly). GL headers stay in the .cpp.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "scenarios/gl_context.hpp"
#include "scenarios/mesh.hpp"

namespace tabv::vehicle {

/// One pixel of an ID render as read back by read_ids(): the triangle index + 1 in its low
/// 24 bits, 0 where no triangle was drawn.
using TriangleIdPixel = std::uint32_t;

/// The triangle a pixel saw, or -1 for none.
[[nodiscard]] inline std::int64_t triangle_of(TriangleIdPixel pixel) {
  return static_cast<std::int64_t>(pixel & 0xFFFFFFu) - 1;
}

/// The mesh in one GlContext as flat-coloured, unshared triangles (three corners each, so
/// every triangle can carry its own colour). Both faces drawn, depth tested, no blending.
/// The context must outlive this. Not copyable or movable.
class GlTriangleIds {
 public:
  /// Throws std::invalid_argument for more than 2^24 - 1 triangles or a triangle index
  /// outside the vertex list (check the mesh with GlScene first for a detailed message).
  GlTriangleIds(scenarios::GlContext& context, const scenarios::TriangleMesh& mesh);
  ~GlTriangleIds();
  GlTriangleIds(const GlTriangleIds&) = delete;
  GlTriangleIds& operator=(const GlTriangleIds&) = delete;

  /// Clears colour (to "no triangle") and depth of the lower-left width x height pixels.
  void begin_frame(int width, int height) const;

  /// Draws the IDs of the listed corners (3 t, 3 t + 1, 3 t + 2 draws triangle t; e.g. from
  /// vehicle::FaceCuller) into the viewport (x, 0, width, height) only (viewport and
  /// scissor), with OpenGL's view and projection matrices (see scenarios::GlScene).
  void draw(const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection, int x, int width,
            int height, const std::vector<std::uint32_t>& corners) const;

  /// Reads the lower-left width x height pixels, GL order (row 0 at the bottom).
  void read_ids(int width, int height, std::vector<TriangleIdPixel>& out) const;

 private:
  scenarios::GlContext& context_;
  std::size_t vertex_count_ = 0;
  unsigned buffer_ = 0;  // GLuint: IdVertex (gl_triangle_ids.cpp) per triangle corner
};

}  // namespace tabv::vehicle
