#include "vehicle/bullet_ray_engine.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

namespace tabv::vehicle {
namespace {

/// Direction caches stay small: a run uses few sensor models.
constexpr std::size_t kMaxCachedModels = 8;

/// Why `model` cannot be cast, or std::nullopt when it can.
std::optional<std::string> invalid_reason(const SensorModel& model) {
  const std::string who = "sensor '" + model.name + "': ";
  if (model.columns < 1) return who + "columns = " + std::to_string(model.columns) + " < 1";
  if (model.rows < 1) return who + "rows = " + std::to_string(model.rows) + " < 1";
  if (!(model.max_range_m > 0.0) || !std::isfinite(model.max_range_m))
    return who + "max_range_m = " + std::to_string(model.max_range_m) + " must be positive";
  if (!(model.h_fov_deg > 0.0) || !std::isfinite(model.h_fov_deg))
    return who + "h_fov_deg = " + std::to_string(model.h_fov_deg) + " must be positive";
  if (!(model.v_fov_deg > 0.0) || !std::isfinite(model.v_fov_deg))
    return who + "v_fov_deg = " + std::to_string(model.v_fov_deg) + " must be positive";
  if (model.projection == Projection::kPinhole) {
    if (model.h_fov_deg >= 180.0)
      return who + "pinhole h_fov_deg = " + std::to_string(model.h_fov_deg) + " must be < 180";
    if (std::abs(model.v_center_deg) + model.v_fov_deg / 2.0 >= 90.0)
      return who + "pinhole v_fov_deg = " + std::to_string(model.v_fov_deg) + " about " +
             std::to_string(model.v_center_deg) + " deg reaches beyond +-90 deg";
  } else {
    if (model.h_fov_deg > 360.0)
      return who + "h_fov_deg = " + std::to_string(model.h_fov_deg) + " must be <= 360";
    if (model.v_fov_deg > 180.0)
      return who + "v_fov_deg = " + std::to_string(model.v_fov_deg) + " must be <= 180";
  }
  return std::nullopt;
}

}  // namespace

struct BulletRayEngine::Pool {
  explicit Pool(int threads) : arena(threads) { arena.initialize(); }
  tbb::task_arena arena;
};

BulletRayEngine::BulletRayEngine(const scenarios::World& world, BulletRayEngineOptions options)
    : world_(world), options_(options) {
  if (options_.threads < 1)
    throw std::invalid_argument("BulletRayEngine: threads = " + std::to_string(options_.threads) +
                                " < 1");
  if (options_.rays_per_task < 1)
    throw std::invalid_argument(
        "BulletRayEngine: rays_per_task = " + std::to_string(options_.rays_per_task) + " < 1");
  if (options_.threads > 1) pool_ = std::make_unique<Pool>(options_.threads);
}

BulletRayEngine::~BulletRayEngine() = default;

bool BulletRayEngine::supports(const SensorModel& model) const {
  return !invalid_reason(model).has_value();
}

const std::vector<Eigen::Vector3f>& BulletRayEngine::directions_for(const SensorModel& model) {
  for (const auto& [cached_model, directions] : direction_cache_)
    if (cached_model == model) return directions;
  if (direction_cache_.size() >= kMaxCachedModels) direction_cache_.erase(direction_cache_.begin());
  direction_cache_.emplace_back(model, ray_directions(model));
  return direction_cache_.back().second;
}

void BulletRayEngine::cast_rays(const std::vector<Eigen::Vector3f>& directions, double range_m,
                                std::size_t begin, std::size_t end, Scan& scan) const {
  const Eigen::Matrix3d rotation = scan.sensor_pose.linear();
  const Eigen::Vector3d origin = scan.sensor_pose.translation();
  const Eigen::Vector3f origin_f = origin.cast<float>();
  for (std::size_t i = begin; i < end; ++i) {
    // The ray's far end in double, rounded once to Bullet's float.
    const Eigen::Vector3f to_f =
        (origin + rotation * (directions[i].cast<double>() * range_m)).cast<float>();
    const std::optional<float> fraction = world_.closest_hit_fraction(origin_f, to_f);
    if (fraction) {
      // The crossing on the float segment Bullet cast.
      scan.endpoints[i] = origin_f + *fraction * (to_f - origin_f);
      scan.hit[i] = 1;
    } else {
      scan.endpoints[i] = to_f;
      scan.hit[i] = 0;
    }
  }
}

Scan BulletRayEngine::scan(const Eigen::Isometry3d& sensor_pose, const SensorModel& model) {
  if (const auto reason = invalid_reason(model))
    throw std::invalid_argument("BulletRayEngine: " + *reason);
  if (!sensor_pose.matrix().allFinite())
    throw std::invalid_argument("BulletRayEngine: sensor pose is not finite");
  const std::vector<Eigen::Vector3f>& directions = directions_for(model);

  Scan scan;
  scan.sensor_pose = sensor_pose;
  scan.max_range_m = static_cast<float>(model.max_range_m);
  scan.endpoints.resize(directions.size());
  scan.hit.resize(directions.size());
  const std::size_t n = directions.size();
  const auto block = static_cast<std::size_t>(options_.rays_per_task);

  if (!pool_ || n <= block) {
    cast_rays(directions, model.max_range_m, 0, n, scan);
    return scan;
  }
  // Each ray is cast independently and written to its own slot, so the partition (and the
  // thread count) cannot change a single byte of the result.
  pool_->arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, n, block),
        [&](const tbb::blocked_range<std::size_t>& r) {
          cast_rays(directions, model.max_range_m, r.begin(), r.end(), scan);
        },
        tbb::auto_partitioner());
  });
  return scan;
}

}  // namespace tabv::vehicle
