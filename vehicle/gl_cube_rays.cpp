#include "vehicle/gl_cube_rays.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace tabv::vehicle {
namespace {

/// The six faces, numbered 2 * axis + (negative ? 1 : 0).
constexpr int kFaces = 6;

int face_of(const Eigen::Vector3d& d) {
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(d[k]) > std::abs(d[axis])) axis = k;
  return 2 * axis + (d[axis] < 0.0 ? 1 : 0);
}

/// Rows: the face's forward, left and up (forward x left) axes in the sensor frame. Side faces
/// keep the sensor's up, so their images are upright; the top and bottom faces keep its left.
Eigen::Matrix3d sensor_to_face(int face) {
  Eigen::Vector3d forward = Eigen::Vector3d::Zero();
  forward[face / 2] = (face % 2) ? -1.0 : 1.0;
  const Eigen::Vector3d left =
      face / 2 == 2 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ().cross(forward);
  Eigen::Matrix3d r;
  r.row(0) = forward;
  r.row(1) = left;
  r.row(2) = forward.cross(left);
  return r;
}

/// GL camera image-plane coordinates (right, up) of a face-frame direction with x > 0.
Eigen::Vector2d image_point(const Eigen::Vector3d& in_face) {
  return {-in_face.y() / in_face.x(), in_face.z() / in_face.x()};
}

}  // namespace

CubeRayLayout layout_cube_rays(const std::vector<Eigen::Vector3f>& directions, double pitch) {
  if (!(pitch > 0.0) || !std::isfinite(pitch))
    throw std::invalid_argument("layout_cube_rays: pitch must be positive, got " +
                                std::to_string(pitch));
  std::array<Eigen::Matrix3d, kFaces> rotation;
  for (int f = 0; f < kFaces; ++f) rotation[f] = sensor_to_face(f);

  // Pass 1: each ray's face and the image-plane box its face must cover.
  std::vector<int> face(directions.size());
  std::array<Eigen::AlignedBox2d, kFaces> box;
  for (std::size_t i = 0; i < directions.size(); ++i) {
    const Eigen::Vector3d d = directions[i].cast<double>();
    if (!d.allFinite() || std::abs(d.norm() - 1.0) > 1e-4)
      throw std::invalid_argument("layout_cube_rays: direction " + std::to_string(i) +
                                  " is not a unit vector");
    face[i] = face_of(d);
    box[face[i]].extend(image_point(rotation[face[i]] * d));
  }

  // Pass 2: the used faces' rectangles, margin included, side by side in the atlas.
  CubeRayLayout layout;
  layout.pitch = pitch;
  std::array<int, kFaces> slot{};
  slot.fill(-1);
  for (int f = 0; f < kFaces; ++f) {
    if (box[f].isEmpty()) continue;
    CubeFaceView v;
    v.sensor_to_face = rotation[f];
    v.left = box[f].min().x() - kCubeFaceMargin * pitch;
    v.bottom = box[f].min().y() - kCubeFaceMargin * pitch;
    // One pixel beyond the margin absorbs the rounding of the pixel coordinates below.
    const Eigen::Vector2d span = box[f].sizes() / pitch;
    v.width = static_cast<int>(std::ceil(span.x())) + 2 * kCubeFaceMargin + 1;
    v.height = static_cast<int>(std::ceil(span.y())) + 2 * kCubeFaceMargin + 1;
    v.x_offset = layout.atlas_width;
    layout.atlas_width += v.width;
    layout.atlas_height = std::max(layout.atlas_height, v.height);
    slot[f] = static_cast<int>(layout.faces.size());
    layout.faces.push_back(v);
  }

  // Pass 3: each ray's 2 x 2 cell of pixel centres (centre of pixel i at left + (i + 0.5) pitch).
  layout.cell.resize(directions.size());
  for (std::size_t i = 0; i < directions.size(); ++i) {
    const CubeFaceView& v = layout.faces[static_cast<std::size_t>(slot[face[i]])];
    const Eigen::Vector2d p = image_point(v.sensor_to_face * directions[i].cast<double>());
    const int col = static_cast<int>(std::floor((p.x() - v.left) / pitch - 0.5));
    const int row = static_cast<int>(std::floor((p.y() - v.bottom) / pitch - 0.5));
    // The margin keeps the 4 x 4 block [col - 1, col + 2] x [row - 1, row + 2] in the face.
    if (col < 1 || col + 2 >= v.width || row < 1 || row + 2 >= v.height)
      throw std::logic_error("layout_cube_rays: ray " + std::to_string(i) +
                             " falls outside its face's margin");
    layout.cell[i] = row * layout.atlas_width + v.x_offset + col;
  }
  return layout;
}

Eigen::Matrix4d cube_face_frustum(const CubeFaceView& face, double pitch, double near_m,
                                  double far_m) {
  const double l = face.left;
  const double r = face.left + face.width * pitch;
  const double b = face.bottom;
  const double t = face.bottom + face.height * pitch;
  // glFrustum(l n, r n, b n, t n, n, f): the image-plane rectangle scaled to the near plane.
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = 2.0 / (r - l);
  p(0, 2) = (r + l) / (r - l);
  p(1, 1) = 2.0 / (t - b);
  p(1, 2) = (t + b) / (t - b);
  p(2, 2) = -(far_m + near_m) / (far_m - near_m);
  p(2, 3) = -2.0 * far_m * near_m / (far_m - near_m);
  p(3, 2) = -1.0;
  return p;
}

}  // namespace tabv::vehicle
