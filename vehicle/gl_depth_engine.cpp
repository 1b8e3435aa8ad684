#include "vehicle/gl_depth_engine.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "scenarios/gl_context.hpp"
#include "scenarios/gl_scene.hpp"

namespace tabv::vehicle {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
/// Far plane = max range x this. Any margin >= the depth quantisation near the far plane
/// (~0.1 mm, see GlDepthEngineOptions) keeps a surface exactly at max range in the frustum.
constexpr double kFarMargin = 1.01;

/// Sensor frame (x forward, y left, z up) -> OpenGL camera frame (x right, y up, looking
/// along -z): x_gl = -y_s, y_gl = z_s, z_gl = -x_s.
Eigen::Matrix4d sensor_to_gl_camera() {
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 1) = -1.0;
  m(1, 2) = 1.0;
  m(2, 0) = -1.0;
  m(3, 3) = 1.0;
  return m;
}

/// glFrustum of the pinhole whose image plane x = 1 spans [-tan(h/2), tan(h/2)] x
/// [-tan(v/2), tan(v/2)]: GL samples pixel centres, so pixel (c, row) sees exactly the ray
/// of ray_directions' column c and row (rows - 1 - row).
Eigen::Matrix4f pinhole_frustum(const SensorModel& model, double near_m, double far_m) {
  const double tan_h = std::tan(model.h_fov_deg * kDegToRad / 2.0);
  const double tan_v = std::tan(model.v_fov_deg * kDegToRad / 2.0);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = 1.0 / tan_h;
  p(1, 1) = 1.0 / tan_v;
  p(2, 2) = -(far_m + near_m) / (far_m - near_m);
  p(2, 3) = -2.0 * far_m * near_m / (far_m - near_m);
  p(3, 2) = -1.0;
  return p.cast<float>();
}

std::string why_unsupported(const SensorModel& m, double near_m) {
  if (m.projection != Projection::kPinhole)
    return "sensor '" + m.name + "' is not a pinhole model (the GL engine renders images only)";
  if (m.columns < 1 || m.rows < 1)
    return "sensor '" + m.name + "' has " + std::to_string(m.columns) + " x " +
           std::to_string(m.rows) + " rays";
  if (!(m.h_fov_deg > 0.0 && m.h_fov_deg < 180.0))
    return "sensor '" + m.name + "' h_fov_deg " + std::to_string(m.h_fov_deg) + " outside (0, 180)";
  if (!(m.v_fov_deg > 0.0 && m.v_fov_deg < 180.0))
    return "sensor '" + m.name + "' v_fov_deg " + std::to_string(m.v_fov_deg) + " outside (0, 180)";
  if (!std::isfinite(m.max_range_m) || !(m.max_range_m > near_m))
    return "sensor '" + m.name + "' max_range_m " + std::to_string(m.max_range_m) +
           " not finite and above the near plane " + std::to_string(near_m);
  return {};
}

}  // namespace

GlDepthEngine::GlDepthEngine(const scenarios::TriangleMesh& mesh, GlDepthEngineOptions options)
    : options_(options) {
  if (!(options_.near_m > 0.0) || !std::isfinite(options_.near_m))
    throw std::invalid_argument("GlDepthEngine: near_m must be positive, got " +
                                std::to_string(options_.near_m));
  // Sized for the default depth camera; grown on demand by scan().
  context_ = std::make_unique<scenarios::GlContext>(64, 48);
  scene_ = std::make_unique<scenarios::GlScene>(*context_, mesh);
}

GlDepthEngine::~GlDepthEngine() = default;

bool GlDepthEngine::supports(const SensorModel& model) const {
  return why_unsupported(model, options_.near_m).empty();
}

const GlDepthEngine::Frame& GlDepthEngine::frame_for(const SensorModel& model) {
  if (frame_ && frame_->model == model) return *frame_;
  Frame f;
  f.model = model;
  f.directions = ray_directions(model);
  f.far_m = model.max_range_m * kFarMargin;
  f.projection = pinhole_frustum(model, options_.near_m, f.far_m);
  frame_ = std::move(f);
  return *frame_;
}

Scan GlDepthEngine::scan(const Eigen::Isometry3d& sensor_pose, const SensorModel& model) {
  if (const std::string why = why_unsupported(model, options_.near_m); !why.empty())
    throw std::invalid_argument("GlDepthEngine: " + why);
  if (!sensor_pose.matrix().allFinite())
    throw std::invalid_argument("GlDepthEngine: sensor pose is not finite");
  const Frame& frame = frame_for(model);
  const int cols = model.columns;
  const int rows = model.rows;

  context_->ensure_size(cols, rows);
  context_->begin_depth_frame(cols, rows);
  const Eigen::Matrix4f view =
      (sensor_to_gl_camera() * sensor_pose.inverse(Eigen::Isometry).matrix()).cast<float>();
  scene_->draw_depth(view, frame.projection);
  context_->read_depth(cols, rows, depth_);

  Scan scan;
  scan.sensor_pose = sensor_pose;
  scan.max_range_m = static_cast<float>(model.max_range_m);
  const std::size_t n = frame.directions.size();
  scan.endpoints.resize(n);
  scan.hit.resize(n);
  const Eigen::Vector3d origin = sensor_pose.translation();
  const Eigen::Matrix3d rotation = sensor_pose.linear();
  const double near_m = options_.near_m;
  const double far_m = frame.far_m;
  const double max_range = model.max_range_m;
  for (int r = 0; r < rows; ++r) {
    const float* gl_row = depth_.data() + static_cast<std::size_t>(rows - 1 - r) * cols;  // flip
    for (int c = 0; c < cols; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * cols + c;
      const Eigen::Vector3f& dir = frame.directions[i];  // unit; dir.x() = cos(ray, axis)
      const float d = gl_row[c];
      double range = max_range;
      bool hit = false;
      if (d < 1.0f) {
        // Window depth -> NDC -> z-depth along the optical axis -> distance along the ray.
        const double z_ndc = 2.0 * d - 1.0;
        const double z = 2.0 * far_m * near_m / ((far_m + near_m) - z_ndc * (far_m - near_m));
        const double along_ray = z / dir.x();
        if (along_ray <= max_range) {
          range = along_ray;
          hit = true;
        }
      }
      // In double, rounded once to float, as the Bullet engine forms its endpoints.
      scan.endpoints[i] = (origin + rotation * (dir.cast<double>() * range)).cast<float>();
      scan.hit[i] = hit ? 1 : 0;
    }
  }
  return scan;
}

}  // namespace tabv::vehicle
