#pragma once
// The reference range-sensor engine: one Bullet closest-hit ray cast per ray against the
// building's triangle-mesh BVH (issue 2, "World and sensors"). Serves every sensor model;
// the LiDAR's engine. Rays are cast through btBvhTriangleMeshShape::performRaycast, which
// is safe to call concurrently, never btCollisionWorld::rayTest, which is not in Debian's
// build (../shared/notes/dependencies.md, "Bullet ray casts").

#include <memory>
#include <string_view>
#include <utility>
#include <vector>

#include "scenarios/world.hpp"
#include "vehicle/model.hpp"
#include "vehicle/range_sensor.hpp"

namespace tabv::vehicle {

struct BulletRayEngineOptions {
  /// Threads casting one scan's rays. 1 casts in the calling thread; more use one persistent
  /// TBB arena of that size (created with the engine: spawning threads per frame costs
  /// 100-200 us, more than a small frame). Scans are byte-identical for any count.
  int threads = 1;
  /// Rays per parallel task (the smallest block a thread takes).
  int rays_per_task = 64;
};

/// Casts a sensor model's rays (vehicle::ray_directions, cached per model) from a pose
/// against a scenarios::World. A hit's endpoint is the first crossing of a mesh triangle,
/// seen from either side; a ray without a hit within max range ends at max range, hit = 0.
///
/// One scan() at a time per engine (it owns the direction cache and the arena); several
/// engines may share one World.
class BulletRayEngine final : public RangeSensorEngine {
 public:
  /// `world` must outlive the engine. Throws std::invalid_argument for threads < 1 or
  /// rays_per_task < 1 (the bad value named).
  explicit BulletRayEngine(const scenarios::World& world, BulletRayEngineOptions options = {});
  ~BulletRayEngine() override;
  BulletRayEngine(const BulletRayEngine&) = delete;
  BulletRayEngine& operator=(const BulletRayEngine&) = delete;

  [[nodiscard]] std::string_view name() const override { return "bullet"; }

  /// Every projection; false only for a model whose geometry is invalid (see scan()).
  [[nodiscard]] bool supports(const SensorModel& model) const override;

  /// Throws std::invalid_argument (naming the value) for fewer than one column or row, a
  /// non-positive or non-finite max range or FoV, a pinhole FoV of 180 deg or more, or a
  /// spherical horizontal FoV above 360 deg or vertical FoV above 180 deg.
  [[nodiscard]] Scan scan(const Eigen::Isometry3d& sensor_pose, const SensorModel& model) override;

  [[nodiscard]] const BulletRayEngineOptions& options() const { return options_; }

 private:
  struct Pool;  // the TBB arena (TBB is a private dependency of tabv_vehicle)

  /// The model's sensor-frame unit rays, computed once per distinct model.
  const std::vector<Eigen::Vector3f>& directions_for(const SensorModel& model);

  /// Casts rays [begin, end) of `scan` (already sized) from its pose, `range_m` long.
  void cast_rays(const std::vector<Eigen::Vector3f>& directions, double range_m, std::size_t begin,
                 std::size_t end, Scan& scan) const;

  const scenarios::World& world_;
  BulletRayEngineOptions options_;
  std::unique_ptr<Pool> pool_;  // null when threads == 1
  std::vector<std::pair<SensorModel, std::vector<Eigen::Vector3f>>> direction_cache_;
};

}  // namespace tabv::vehicle
