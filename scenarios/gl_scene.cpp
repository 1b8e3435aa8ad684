#include "scenarios/gl_scene.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace tabv::scenarios {
namespace {

/// One corner of a face in the shaded vertex set (interleaved for glVertexPointer/glColorPointer).
struct ShadedVertex {
  float xyz[3];
  std::uint8_t rgba[4];
};

// Picture shading constants (pictures only; the depth sensor ignores colour).
/// Fixed world light, pointing from the scene towards the light: from above, slightly
/// from -x/-y so walls of the two orientations get different brightness.
const Eigen::Vector3f kLightDir = Eigen::Vector3f(-0.35f, -0.55f, 0.76f).normalized();
constexpr float kAmbient = 0.42f;      ///< brightness of a face edge-on to the light
constexpr float kDiffuse = 0.58f;      ///< added brightness of a face facing the light
constexpr float kFloorNormalZ = 0.7f;  ///< |normal.z| above this: a floor or a ceiling
/// Height ramp for floors, t = 0 at the lowest vertex, 1 at the highest.
constexpr float kRamp[4][4] = {{0.00f, 0.32f, 0.52f, 0.80f},   // blue
                               {0.35f, 0.36f, 0.70f, 0.58f},   // teal
                               {0.65f, 0.94f, 0.77f, 0.40f},   // sand
                               {1.00f, 0.88f, 0.43f, 0.36f}};  // terracotta
const Eigen::Vector3f kWallRgb(0.91f, 0.90f, 0.87f);
const Eigen::Vector3f kCeilingRgb(0.78f, 0.78f, 0.80f);
constexpr float kWallTint = 0.18f;  ///< share of the height ramp mixed into walls and ceilings

Eigen::Vector3f ramp(float t) {
  t = std::clamp(t, 0.0f, 1.0f);
  for (int i = 1; i < 4; ++i) {
    if (t <= kRamp[i][0]) {
      const float u = (t - kRamp[i - 1][0]) / (kRamp[i][0] - kRamp[i - 1][0]);
      return (1 - u) * Eigen::Vector3f(kRamp[i - 1][1], kRamp[i - 1][2], kRamp[i - 1][3]) +
             u * Eigen::Vector3f(kRamp[i][1], kRamp[i][2], kRamp[i][3]);
    }
  }
  return {kRamp[3][1], kRamp[3][2], kRamp[3][3]};
}

std::uint8_t to_byte(float v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

void validate(const TriangleMesh& mesh) {
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    if (!mesh.vertices[i].allFinite())
      throw std::invalid_argument("GlScene: vertex " + std::to_string(i) + " is not finite");
  const int n = static_cast<int>(mesh.vertices.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      if (mesh.triangles[t][k] < 0 || mesh.triangles[t][k] >= n)
        throw std::invalid_argument("GlScene: triangle " + std::to_string(t) +
                                    " has vertex index " + std::to_string(mesh.triangles[t][k]) +
                                    " outside [0, " + std::to_string(n) + ")");
}

/// Per-face-corner vertices with the picture colours described in the header.
std::vector<ShadedVertex> shade(const TriangleMesh& mesh, double z_lo, double z_hi) {
  std::vector<ShadedVertex> out;
  out.reserve(mesh.triangles.size() * 3);
  const float z_span = static_cast<float>(std::max(z_hi - z_lo, 1e-6));
  for (const auto& tri : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[tri[0]];
    const Eigen::Vector3d& b = mesh.vertices[tri[1]];
    const Eigen::Vector3d& c = mesh.vertices[tri[2]];
    Eigen::Vector3f normal = (b - a).cross(c - a).cast<float>();
    const float len = normal.norm();
    normal = len > 0 ? Eigen::Vector3f(normal / len) : Eigen::Vector3f::UnitZ();
    const float light = kAmbient + kDiffuse * std::abs(normal.dot(kLightDir));
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& v = mesh.vertices[tri[k]];
      const float t = static_cast<float>(v.z() - z_lo) / z_span;
      Eigen::Vector3f rgb;
      if (normal.z() > kFloorNormalZ)
        rgb = ramp(t);
      else if (normal.z() < -kFloorNormalZ)
        rgb = (1 - kWallTint) * kCeilingRgb + kWallTint * ramp(t);
      else
        rgb = (1 - kWallTint) * kWallRgb + kWallTint * ramp(t);
      rgb *= light;
      out.push_back(
          {{static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())},
           {to_byte(rgb.x()), to_byte(rgb.y()), to_byte(rgb.z()), 255}});
    }
  }
  return out;
}

void load_matrices(const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection) {
  // Eigen's default storage is column-major, as glLoadMatrixf expects.
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(projection.data());
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixf(view.data());
}

}  // namespace

GlScene::GlScene(GlContext& context, const TriangleMesh& mesh) : context_(context) {
  validate(mesh);
  bounds_ = mesh.bounds();
  triangle_count_ = mesh.triangles.size();
  std::vector<float> positions;
  positions.reserve(mesh.vertices.size() * 3);
  for (const auto& v : mesh.vertices)
    for (int k = 0; k < 3; ++k) positions.push_back(static_cast<float>(v[k]));
  std::vector<GLuint> indices;
  indices.reserve(triangle_count_ * 3);
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) indices.push_back(static_cast<GLuint>(t[k]));
  const std::vector<ShadedVertex> shaded = shade(mesh, bounds_.isEmpty() ? 0.0 : bounds_.min().z(),
                                                 bounds_.isEmpty() ? 1.0 : bounds_.max().z());
  shaded_vertex_count_ = shaded.size();

  context_.make_current();
  GLuint buffers[3];
  glGenBuffers(3, buffers);
  position_buffer_ = buffers[0];
  index_buffer_ = buffers[1];
  shaded_buffer_ = buffers[2];
  glBindBuffer(GL_ARRAY_BUFFER, position_buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(positions.size() * sizeof(float)),
               positions.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, shaded_buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(shaded.size() * sizeof(ShadedVertex)),
               shaded.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(GLuint)),
               indices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
}

GlScene::~GlScene() {
  context_.make_current();
  const GLuint buffers[3] = {position_buffer_, index_buffer_, shaded_buffer_};
  glDeleteBuffers(3, buffers);
}

void GlScene::draw_depth(const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection) const {
  context_.make_current();
  load_matrices(view, projection);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glDisable(GL_CULL_FACE);  // a sensor sees a wall's back face too (as the Bullet rays do)
  glDisable(GL_BLEND);
  glDisable(GL_POLYGON_OFFSET_FILL);  // exact depths
  glDisable(GL_CLIP_PLANE0);
  glDisable(GL_CLIP_PLANE1);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glBindBuffer(GL_ARRAY_BUFFER, position_buffer_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer_);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, nullptr);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(triangle_count_ * 3), GL_UNSIGNED_INT, nullptr);
  glDisableClientState(GL_VERTEX_ARRAY);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

void GlScene::draw_shaded_band(const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection,
                               const SceneDrawOptions& options, double lo_z, double hi_z) const {
  context_.make_current();
  load_matrices(view, projection);
  // glClipPlane takes world-frame planes and transforms them by the current modelview.
  if (std::isfinite(hi_z)) {
    const GLdouble below[4] = {0.0, 0.0, -1.0, hi_z};  // keeps z <= hi_z
    glClipPlane(GL_CLIP_PLANE0, below);
    glEnable(GL_CLIP_PLANE0);
  }
  if (std::isfinite(lo_z)) {
    const GLdouble above[4] = {0.0, 0.0, 1.0, -lo_z};  // keeps z >= lo_z
    glClipPlane(GL_CLIP_PLANE1, above);
    glEnable(GL_CLIP_PLANE1);
  }
  glDisable(GL_LIGHTING);  // lighting is baked into the vertex colours
  glEnable(GL_DEPTH_TEST);
  glBindBuffer(GL_ARRAY_BUFFER, shaded_buffer_);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, sizeof(ShadedVertex), nullptr);
  const auto count = static_cast<GLsizei>(shaded_vertex_count_);
  const bool cut_faces = options.dark_cut_faces && !std::isfinite(lo_z);
  if (cut_faces) {
    glEnable(GL_CULL_FACE);
    glFrontFace(GL_CCW);
    glCullFace(GL_FRONT);  // back faces: the solids' insides, opened by the cut
    glColor3f(options.cut_rgb[0], options.cut_rgb[1], options.cut_rgb[2]);
    // Behind the front faces: where two solids touch, one's back face and the other's
    // front face share a plane, and the front face must win (no dark stripes).
    GLfloat factor = 0, units = 0;
    glGetFloatv(GL_POLYGON_OFFSET_FACTOR, &factor);
    glGetFloatv(GL_POLYGON_OFFSET_UNITS, &units);
    glPolygonOffset(factor + 2.0f, units + 16.0f);
    glDrawArrays(GL_TRIANGLES, 0, count);
    glPolygonOffset(factor, units);
    glCullFace(GL_BACK);
  } else if (std::isfinite(lo_z)) {
    glEnable(GL_CULL_FACE);  // translucent band: only the faces seen from free space
    glFrontFace(GL_CCW);
    glCullFace(GL_BACK);
  } else {
    glDisable(GL_CULL_FACE);
  }
  glEnableClientState(GL_COLOR_ARRAY);
  glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(ShadedVertex),
                 reinterpret_cast<const void*>(offsetof(ShadedVertex, rgba)));
  glDrawArrays(GL_TRIANGLES, 0, count);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glDisable(GL_CULL_FACE);
  glDisable(GL_CLIP_PLANE0);
  glDisable(GL_CLIP_PLANE1);
}

void GlScene::draw_opaque(const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection,
                          const SceneDrawOptions& options) const {
  context_.make_current();
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  // Push the building back a little so lines and markers lying on a floor stay in front.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);
  const double hi = std::min(options.cut_above_m, options.translucent_above_m);
  draw_shaded_band(view, projection, options, -std::numeric_limits<double>::infinity(), hi);
  glDisable(GL_POLYGON_OFFSET_FILL);
}

void GlScene::draw_translucent(const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection,
                               const SceneDrawOptions& options) const {
  if (!std::isfinite(options.translucent_above_m) ||
      !(options.translucent_above_m < options.cut_above_m))
    return;
  context_.make_current();
  glEnable(GL_BLEND);
  glBlendColor(0.0f, 0.0f, 0.0f, std::clamp(options.translucent_alpha, 0.0f, 1.0f));
  glBlendFunc(GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA);
  glDepthMask(GL_FALSE);  // what lies behind a translucent face still draws
  draw_shaded_band(view, projection, options, options.translucent_above_m, options.cut_above_m);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

}  // namespace tabv::scenarios
