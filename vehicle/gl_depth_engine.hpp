#pragma once
// The second range-sensor engine: an OSMesa render of the scene mesh, read back and
// converted to ray distances (issue 2, "World and sensors"). For pinhole sensors (the depth
// camera) it returns the same Scan as vehicle/bullet_ray_engine, ~25x faster
// (../shared/notes/dependencies.md, "One depth frame": 53 us against 1450 us at 56 x 38);
// for spherical sensors (LiDAR, Livox) it renders cube faces of triangle IDs and crosses
// each ray exactly with the triangles seen around it, ~10x faster than the ray casts
// (tests/bench/bench_gl_depth.cpp, BM_GlSphericalScan: a 283 x 49 LiDAR scan in
// large_two_story in 0.68 ms against 7.6 ms; about two thirds of it is llvmpipe drawing the
// four faces, one third the per-ray crossings).

#include <array>
#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "scenarios/mesh.hpp"
#include "vehicle/gl_cube_rays.hpp"
#include "vehicle/model.hpp"
#include "vehicle/range_sensor.hpp"

namespace tabv::scenarios {
class GlContext;
class GlScene;
}  // namespace tabv::scenarios

namespace tabv::vehicle {

class FaceCuller;
class GlTriangleIds;
class TrianglePlanes;

struct GlDepthEngineOptions {
  /// Near clip plane, metres along the optical axis. Geometry closer than this is not
  /// seen (Bullet's rays would hit it). 24-bit depth then resolves z to about
  /// z^2 / near_m * 2^-24: 0.07 mm at 3.5 m for 1 cm, far inside the 1 cm agreement
  /// the cross-engine test requires. Spherical sensors use depth only to decide which
  /// triangle a pixel sees (0.15 mm at 5 m), never for distances.
  double near_m = 0.01;
  /// Spherical sensors: cube-face pixels per ray step (>= 1). The faces' pixel pitch is the
  /// model's smallest angular ray spacing divided by this, so no pixel is wider than a ray
  /// step; more pixels make sub-step features (chair legs, wall ends seen edge-on) visible
  /// to more rays at the cost of render time.
  double spherical_oversampling = 1.0;
};

/// Pinhole models: renders a depth image through exactly the pinhole of
/// vehicle::ray_directions (pixel centres of a columns x rows image on the plane x = 1 of
/// the sensor frame), reads back GL_DEPTH_COMPONENT, linearises it to z-depth and divides by
/// the cosine of each pixel's ray to get the ray distance.
///
/// Spherical models: no image grid holds an azimuth x elevation grid of rays, so the rays
/// are laid out once per model on the faces of a cube (vehicle/gl_cube_rays: only the faces
/// and the parts of them that rays fall in, side by side in one framebuffer, one viewport
/// each, pixels no wider than a ray step). Each scan renders every triangle's index as its
/// colour into those faces, reads them back once, and for each ray crosses, in double, the
/// planes of candidate triangles: those seen at the 2 x 2 pixel centres around the ray, and,
/// unless the ray crosses the one triangle they all saw, those of the surrounding 4 x 4
/// block and the corner-sharing neighbours of every candidate it misses (which finds
/// triangles too thin to cover a pixel centre). The nearest crossing inside its triangle is
/// the hit. Distances are therefore exact, not interpolated from quantised depth (a floor
/// seen at a grazing angle ends where the Bullet ray ends, to float rounding; interpolating
/// linearised z between pixel centres would not be: on a plane 1/z is linear in the image,
/// z is not, and 1 m below a sensor with 1.25 deg pixels the floor at 4.7 m comes out
/// ~1 cm off; nor would either tell a silhouette from a grazing floor). A ray that
/// meets none of its candidates is a miss if some pixel around it saw nothing (it passes an
/// edge into empty space), else it takes the candidate plane it misses by least. What can
/// still differ from a ray cast: an occluder thinner than a pixel in front of a triangle
/// that covers the 4 pixel centres around the ray (a silhouette, see the cross-engine test).
/// Each face draws only the triangles that reach into it within range (vehicle/
/// gl_face_culling).
///
/// Range is a sphere, not a plane: the far plane sits just beyond max range (a point within
/// max range along any ray has z = r cos(angle) <= max range, so it is inside the frustum),
/// and every pixel whose ray distance exceeds max range, or that saw nothing, becomes a
/// miss ending at max range with hit = 0, as in the Bullet engine. Both faces of every
/// triangle are seen, as Bullet's rays see them.
///
/// Owns its own GL context (rendering in the calling thread) and the uploaded mesh. One
/// scan() at a time per engine; an engine may be used from another thread than the one
/// that built it, but not from two at once. Different engines may scan concurrently from
/// different threads (tested).
class GlDepthEngine final : public RangeSensorEngine {
 public:
  /// Uploads `mesh` (the mesh may go away afterwards). Throws std::invalid_argument for a
  /// bad mesh (GlScene), more than 2^24 - 1 triangles (the IDs' 24 colour bits), near_m <= 0
  /// or spherical_oversampling < 1, std::runtime_error if OSMesa fails.
  explicit GlDepthEngine(const scenarios::TriangleMesh& mesh, GlDepthEngineOptions options = {});
  ~GlDepthEngine() override;
  GlDepthEngine(const GlDepthEngine&) = delete;
  GlDepthEngine& operator=(const GlDepthEngine&) = delete;

  [[nodiscard]] std::string_view name() const override { return "gl"; }

  /// Pinhole models with both FoVs in (0, 180) deg; spherical models with a horizontal FoV
  /// in (0, 360] and a vertical one in (0, 180] deg and a ray step of at least 0.056 deg x
  /// spherical_oversampling (cube faces up to 2048 pixels wide); each with at least one
  /// column and row and a finite max range above near_m.
  [[nodiscard]] bool supports(const SensorModel& model) const override;

  /// Throws std::invalid_argument (naming the value) for a model supports() refuses.
  [[nodiscard]] Scan scan(const Eigen::Isometry3d& sensor_pose, const SensorModel& model) override;

  [[nodiscard]] const GlDepthEngineOptions& options() const { return options_; }

 private:
  /// Per-model constants, computed once per distinct model.
  struct Frame {
    SensorModel model;
    std::vector<Eigen::Vector3f> directions;  ///< ray_directions(model), sensor frame
    Eigen::Matrix4f projection;               ///< GL frustum of the pinhole
    double far_m = 0.0;                       ///< far clip plane, metres
    // Spherical models only:
    CubeRayLayout cube;                             ///< faces, atlas and each ray's pixel cell
    std::vector<Eigen::Matrix4d> face_cameras;      ///< sensor frame -> each face's GL camera
    std::vector<Eigen::Matrix4f> face_projections;  ///< GL frustum of each face's rectangle
    std::vector<std::array<Eigen::Vector3d, 4>> face_planes;  ///< their side planes, sensor frame
  };

  const Frame& frame_for(const SensorModel& model);
  Scan scan_pinhole(const Eigen::Isometry3d& sensor_pose, const Frame& frame);
  Scan scan_spherical(const Eigen::Isometry3d& sensor_pose, const Frame& frame);

  GlDepthEngineOptions options_;
  std::unique_ptr<scenarios::GlContext> context_;  // declared before scene_: outlives it
  std::unique_ptr<scenarios::GlScene> scene_;
  std::unique_ptr<GlTriangleIds> triangle_ids_;           // spherical sensors' render
  std::unique_ptr<TrianglePlanes> planes_;                // their exact ray crossings
  std::unique_ptr<FaceCuller> culler_;                    // which triangles each face draws
  std::vector<std::vector<std::uint32_t>> face_corners_;  // per face, from culler_
  std::vector<std::unique_ptr<Frame>> frames_;            // most recently built last
  std::vector<float> depth_;              // read-back buffer, GL order (row 0 at the bottom)
  std::vector<std::uint32_t> id_pixels_;  // spherical read-back buffer, GL order
};

}  // namespace tabv::vehicle
