#pragma once
// Which triangles can show in each cube face of a spherical sensor's render
// (vehicle/gl_depth_engine): llvmpipe spends about as long transforming, clipping and setting
// up a draw's triangles as rasterising a face, so each face draws only the triangles that
// reach into its frustum within range (a triangle typically lies in one or two faces, and most
// of a building lies beyond a LiDAR's 4.5 m). Plain geometry: no GL here.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

#include "scenarios/mesh.hpp"
#include "vehicle/gl_cube_rays.hpp"

namespace tabv::vehicle {

/// The four side planes of a face's rendered rectangle in the sensor frame, through the
/// sensor origin: a point p lies inside the frustum when n . p <= 0 for all four.
[[nodiscard]] std::array<Eigen::Vector3d, 4> cube_face_side_planes(const CubeFaceView& face,
                                                                   double pitch);

/// Conservative culling: may keep a triangle that shows nowhere, never drops one that shows.
class FaceCuller {
 public:
  explicit FaceCuller(const scenarios::TriangleMesh& mesh);

  /// Fills out[f] with the vertex indices (3 t, 3 t + 1, 3 t + 2: the GlTriangleIds layout)
  /// of the triangles that may show in face f from `sensor_pose`: within `range_m` of the
  /// sensor and not wholly outside one of the face's side planes (sensor frame, from
  /// cube_face_side_planes). At most 8 faces.
  void cull(const Eigen::Isometry3d& sensor_pose, double range_m,
            const std::vector<std::array<Eigen::Vector3d, 4>>& face_planes,
            std::vector<std::vector<std::uint32_t>>& out);

 private:
  /// Bit 4 f + k set: the vertex lies outside side plane k of face f. Computed once per scan
  /// per vertex that a triangle within range uses.
  std::uint32_t outcode(int vertex);

  std::vector<Eigen::Vector3d> vertices_;
  std::vector<std::array<int, 3>> triangles_;
  std::vector<Eigen::Vector4d> spheres_;  ///< per triangle: bounding-sphere centre, radius
  // Per-scan state.
  std::vector<std::uint32_t> codes_;
  std::vector<std::uint32_t> stamp_;  ///< scan number whose code codes_[v] holds
  std::uint32_t scan_ = 0;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> world_planes_;  ///< 4 per face, world frame
};

}  // namespace tabv::vehicle
