#pragma once
// Where a spherical sensor's rays (LiDAR, Livox) fall in pinhole renders of cube faces, for
// the GL depth engine (vehicle/gl_depth_engine). Plain geometry: no GL here.
//
// A ray belongs to the cube face of its dominant axis (|x|, |y| or |z| largest, with sign), so
// no ray is more than 54.7 deg off its face's axis. Each face renders only the rectangle of its
// image plane that its rays cover, plus a margin, so a 360 x 60 deg LiDAR draws four side faces
// of 90 x 78 deg (the elevation band at the face corners is atan(tan 30 / cos 45) = 39.2 deg)
// and a 180 x 60 deg Livox one whole face and two halves. All faces sit side by side in one
// atlas (one viewport each), read back once.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

namespace tabv::vehicle {

/// One face's pinhole: its frame, the rectangle it renders and where that sits in the atlas.
struct CubeFaceView {
  /// Sensor frame -> face frame; the face frame is a pinhole sensor frame (x forward along the
  /// face's axis, y left, z up), so the GL depth engine's sensor-to-GL camera map applies.
  Eigen::Matrix3d sensor_to_face = Eigen::Matrix3d::Identity();
  /// Lower-left corner of the rendered rectangle on the image plane x = 1, in GL camera
  /// directions (right = -y / x, up = z / x).
  double left = 0.0;
  double bottom = 0.0;
  int x_offset = 0;  ///< the viewport's first atlas column (every viewport starts at row 0)
  int width = 0;     ///< pixels
  int height = 0;    ///< pixels
};

struct CubeRayLayout {
  double pitch = 0.0;  ///< pixel size on the image plane x = 1 (= max angular pitch, radians)
  std::vector<CubeFaceView> faces;  ///< only faces that some ray falls in
  int atlas_width = 0;
  int atlas_height = 0;
  /// Per ray, in ray order: atlas index (row * atlas_width + column, row 0 at the bottom, as
  /// glReadPixels returns it) of the lower-left pixel of the 2 x 2 pixel centres around the
  /// ray's projection. The 4 x 4 block one pixel further out also lies inside the ray's face.
  std::vector<std::int32_t> cell;
};

/// Pixels of margin around a face's rays: the 4 x 4 block around any ray stays in its face.
inline constexpr int kCubeFaceMargin = 2;

/// Lays out unit `directions` (sensor frame) on cube faces with pixels of `pitch` on the image
/// plane x = 1. Throws std::invalid_argument for pitch <= 0 or a non-unit direction.
[[nodiscard]] CubeRayLayout layout_cube_rays(const std::vector<Eigen::Vector3f>& directions,
                                             double pitch);

/// The OpenGL projection (glFrustum) of `face`'s rectangle: pixel (i, j) of its viewport
/// samples the image-plane point (left + (i + 0.5) pitch, bottom + (j + 0.5) pitch).
[[nodiscard]] Eigen::Matrix4d cube_face_frustum(const CubeFaceView& face, double pitch,
                                                double near_m, double far_m);

}  // namespace tabv::vehicle
