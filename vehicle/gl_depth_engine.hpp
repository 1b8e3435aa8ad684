#pragma once
// The second range-sensor engine: an OSMesa depth render of the scene mesh, read back and
// converted to ray distances (issue 2, "World and sensors"). For pinhole sensors (the depth
// camera) it returns the same Scan as vehicle/bullet_ray_engine, ~25x faster
// (../shared/notes/dependencies.md, "One depth frame": 53 us against 1450 us at 56 x 38).

#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "scenarios/mesh.hpp"
#include "vehicle/model.hpp"
#include "vehicle/range_sensor.hpp"

namespace tabv::scenarios {
class GlContext;
class GlScene;
}  // namespace tabv::scenarios

namespace tabv::vehicle {

struct GlDepthEngineOptions {
  /// Near clip plane, metres along the optical axis. Geometry closer than this is not
  /// seen (Bullet's rays would hit it). 24-bit depth then resolves z to about
  /// z^2 / near_m * 2^-24: 0.07 mm at 3.5 m for 1 cm, far inside the 1 cm agreement
  /// the cross-engine test requires.
  double near_m = 0.01;
};

/// Renders a depth image through exactly the pinhole of vehicle::ray_directions (pixel
/// centres of a columns x rows image on the plane x = 1 of the sensor frame), reads back
/// GL_DEPTH_COMPONENT, linearises it to z-depth and divides by the cosine of each pixel's
/// ray to get the ray distance.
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
  /// bad mesh (GlScene) or near_m <= 0, std::runtime_error if OSMesa fails.
  explicit GlDepthEngine(const scenarios::TriangleMesh& mesh, GlDepthEngineOptions options = {});
  ~GlDepthEngine() override;
  GlDepthEngine(const GlDepthEngine&) = delete;
  GlDepthEngine& operator=(const GlDepthEngine&) = delete;

  [[nodiscard]] std::string_view name() const override { return "gl"; }

  /// Pinhole models with both FoVs in (0, 180) deg, at least one column and row, and a
  /// finite max range above near_m.
  [[nodiscard]] bool supports(const SensorModel& model) const override;

  /// Throws std::invalid_argument (naming the value) for a model supports() refuses.
  [[nodiscard]] Scan scan(const Eigen::Isometry3d& sensor_pose, const SensorModel& model) override;

  [[nodiscard]] const GlDepthEngineOptions& options() const { return options_; }

 private:
  /// Per-model constants, recomputed when the model changes (e.g. a modality switch).
  struct Frame {
    SensorModel model;
    std::vector<Eigen::Vector3f> directions;  ///< ray_directions(model), sensor frame
    Eigen::Matrix4f projection;               ///< GL frustum of the pinhole
    double far_m = 0.0;                       ///< far clip plane, metres
  };

  const Frame& frame_for(const SensorModel& model);

  GlDepthEngineOptions options_;
  std::unique_ptr<scenarios::GlContext> context_;  // declared before scene_: outlives it
  std::unique_ptr<scenarios::GlScene> scene_;
  std::optional<Frame> frame_;
  std::vector<float> depth_;  // read-back buffer, GL order (row 0 at the bottom)
};

}  // namespace tabv::vehicle
