#include "vehicle/gl_triangle_ids.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>

#include <bit>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace tabv::vehicle {
namespace {

// read_ids() reads RGBA bytes straight into 32-bit words: R must be the low byte.
static_assert(std::endian::native == std::endian::little,
              "TriangleIdPixel decoding assumes a little-endian host");

constexpr std::size_t kMaxTriangles = (std::size_t{1} << 24) - 1;  // 0 is "no triangle"

/// One triangle corner, interleaved for glVertexPointer / glColorPointer.
struct IdVertex {
  float xyz[3];
  std::uint8_t rgba[4];
};

std::vector<IdVertex> id_vertices(const scenarios::TriangleMesh& mesh) {
  if (mesh.triangles.size() > kMaxTriangles)
    throw std::invalid_argument("GlTriangleIds: " + std::to_string(mesh.triangles.size()) +
                                " triangles exceed the 24-bit colour IDs");
  const auto n = static_cast<int>(mesh.vertices.size());
  std::vector<IdVertex> out;
  out.reserve(mesh.triangles.size() * 3);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const std::size_t id = t + 1;
    const std::uint8_t rgba[4] = {static_cast<std::uint8_t>(id & 0xFF),
                                  static_cast<std::uint8_t>((id >> 8) & 0xFF),
                                  static_cast<std::uint8_t>((id >> 16) & 0xFF), 255};
    for (int k = 0; k < 3; ++k) {
      const int vi = mesh.triangles[t][k];
      if (vi < 0 || vi >= n)
        throw std::invalid_argument("GlTriangleIds: triangle " + std::to_string(t) +
                                    " has vertex index " + std::to_string(vi) + " outside [0, " +
                                    std::to_string(n) + ")");
      const Eigen::Vector3d& v = mesh.vertices[static_cast<std::size_t>(vi)];
      out.push_back(
          {{static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())},
           {rgba[0], rgba[1], rgba[2], rgba[3]}});
    }
  }
  return out;
}

}  // namespace

GlTriangleIds::GlTriangleIds(scenarios::GlContext& context, const scenarios::TriangleMesh& mesh)
    : context_(context) {
  const std::vector<IdVertex> vertices = id_vertices(mesh);
  vertex_count_ = vertices.size();
  context_.make_current();
  GLuint buffer = 0;
  glGenBuffers(1, &buffer);
  buffer_ = buffer;
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(IdVertex)),
               vertices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

GlTriangleIds::~GlTriangleIds() {
  context_.make_current();
  const GLuint buffer = buffer_;
  glDeleteBuffers(1, &buffer);
}

void GlTriangleIds::begin_frame(int width, int height) const {
  const float no_triangle[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  context_.begin_frame(width, height, no_triangle);
}

void GlTriangleIds::draw(const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection, int x,
                         int width, int height, const std::vector<std::uint32_t>& corners) const {
  if (corners.empty()) return;
  for (const std::uint32_t c : corners)
    if (c >= vertex_count_)
      throw std::invalid_argument("GlTriangleIds: corner " + std::to_string(c) + " of " +
                                  std::to_string(vertex_count_));
  context_.make_current();
  // The scissor too: the rasteriser may clip with a guard band and rely on it to keep a
  // face's triangles out of its neighbours' viewports.
  glViewport(x, 0, width, height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(x, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(projection.data());  // Eigen is column-major, as GL expects
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixf(view.data());
  // Colours must arrive unchanged: no lighting, blending, fog or interpolation.
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDisable(GL_LIGHTING);
  glDisable(GL_BLEND);
  glDisable(GL_FOG);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_ALPHA_TEST);
  glDisable(GL_CULL_FACE);            // a wall's back face is seen too, as Bullet's rays see it
  glDisable(GL_POLYGON_OFFSET_FILL);  // exact depths for the visibility test
  glDisable(GL_CLIP_PLANE0);
  glDisable(GL_CLIP_PLANE1);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glShadeModel(GL_FLAT);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, sizeof(IdVertex), nullptr);
  glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(IdVertex),
                 reinterpret_cast<const void*>(offsetof(IdVertex, rgba)));
  // Indices from client memory (no element buffer bound): the list changes every scan.
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(corners.size()), GL_UNSIGNED_INT,
                 corners.data());
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glShadeModel(GL_SMOOTH);  // the context's default, which the pictures expect
}

void GlTriangleIds::read_ids(int width, int height, std::vector<TriangleIdPixel>& out) const {
  if (width <= 0 || height <= 0 || width > context_.width() || height > context_.height())
    throw std::invalid_argument("GlTriangleIds: read of " + std::to_string(width) + " x " +
                                std::to_string(height) + " outside the buffer");
  context_.make_current();
  out.resize(static_cast<std::size_t>(width) * height);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
}

}  // namespace tabv::vehicle
