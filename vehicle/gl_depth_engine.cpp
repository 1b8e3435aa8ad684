#include "vehicle/gl_depth_engine.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "scenarios/gl_context.hpp"
#include "scenarios/gl_scene.hpp"
#include "vehicle/gl_face_culling.hpp"
#include "vehicle/gl_triangle_ids.hpp"
#include "vehicle/triangle_planes.hpp"

namespace tabv::vehicle {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
/// Far plane = max range x this. Any margin >= the depth quantisation near the far plane
/// (~0.1 mm, see GlDepthEngineOptions) keeps a surface exactly at max range in the frustum.
constexpr double kFarMargin = 1.01;
/// Per-model constants kept, per model a run uses.
constexpr std::size_t kMaxCachedModels = 4;
/// Spherical sensors: the coarsest cube-face pixel pitch (radians; >= 40 pixels per face even
/// for a model with few rays) and the finest (2048-pixel faces: six fit a GL viewport row).
constexpr double kMaxPitch = 0.05;
constexpr double kMinPitch = 2.0 / 2048.0;
/// A crossing up to this far (metres) outside a triangle's edges still counts as inside, so a
/// ray through an edge shared by two triangles hits one of them (Bullet's float test is no
/// tighter than ~1e-5 m at the scenes' 30 m coordinates either).
constexpr double kInsideTolerance = 1e-5;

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
/// [tan(c - v/2), tan(c + v/2)] (c: v_center_deg): GL samples pixel centres, so pixel (c, row)
/// sees exactly the ray of ray_directions' column c and row (rows - 1 - row).
Eigen::Matrix4f pinhole_frustum(const SensorModel& model, double near_m, double far_m) {
  const double tan_h = std::tan(model.h_fov_deg * kDegToRad / 2.0);
  const double centre = model.v_center_deg * kDegToRad, half_v = model.v_fov_deg * kDegToRad / 2.0;
  const double top = std::tan(centre + half_v), bottom = std::tan(centre - half_v);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = 1.0 / tan_h;
  p(1, 1) = 2.0 / (top - bottom);
  p(1, 2) = (top + bottom) / (top - bottom);
  p(2, 2) = -(far_m + near_m) / (far_m - near_m);
  p(2, 3) = -2.0 * far_m * near_m / (far_m - near_m);
  p(3, 2) = -1.0;
  return p.cast<float>();
}

/// Smallest angular spacing between neighbouring rays of a spherical model (radians), as
/// vehicle::ray_directions lays them out; +inf for a single ray.
double spherical_ray_step(const SensorModel& m) {
  const bool wraps = m.h_fov_deg >= 360.0;
  double step = std::numeric_limits<double>::infinity();
  if (m.columns > 1)
    step = std::min(step, m.h_fov_deg * kDegToRad / (wraps ? m.columns : m.columns - 1));
  if (m.rows > 1) step = std::min(step, m.v_fov_deg * kDegToRad / (m.rows - 1));
  return step;
}

/// The cube faces' pixel pitch for a spherical model (before the kMinPitch check).
double cube_pitch(const SensorModel& m, double oversampling) {
  return std::min(spherical_ray_step(m), kMaxPitch) / oversampling;
}

std::string why_unsupported_fov(const SensorModel& m, double oversampling) {
  if (m.projection == Projection::kPinhole) {
    if (!(m.h_fov_deg > 0.0 && m.h_fov_deg < 180.0))
      return "sensor '" + m.name + "' h_fov_deg " + std::to_string(m.h_fov_deg) +
             " outside (0, 180)";
    if (!(m.v_fov_deg > 0.0 && std::abs(m.v_center_deg) + m.v_fov_deg / 2.0 < 90.0))
      return "sensor '" + m.name + "' v_fov_deg " + std::to_string(m.v_fov_deg) + " about " +
             std::to_string(m.v_center_deg) + " deg reaches beyond +-90 deg";
    return {};
  }
  if (!(m.h_fov_deg > 0.0 && m.h_fov_deg <= 360.0))
    return "spherical sensor '" + m.name + "' h_fov_deg " + std::to_string(m.h_fov_deg) +
           " outside (0, 360]";
  if (!(m.v_fov_deg > 0.0 && m.v_fov_deg <= 180.0))
    return "spherical sensor '" + m.name + "' v_fov_deg " + std::to_string(m.v_fov_deg) +
           " outside (0, 180]";
  if (!(cube_pitch(m, oversampling) >= kMinPitch))
    return "spherical sensor '" + m.name + "' ray step " +
           std::to_string(spherical_ray_step(m) / kDegToRad) +
           " deg is finer than 2048-pixel cube faces resolve at oversampling " +
           std::to_string(oversampling);
  return {};
}

std::string why_unsupported(const SensorModel& m, const GlDepthEngineOptions& options) {
  if (m.columns < 1 || m.rows < 1)
    return "sensor '" + m.name + "' has " + std::to_string(m.columns) + " x " +
           std::to_string(m.rows) + " rays";
  if (std::string why = why_unsupported_fov(m, options.spherical_oversampling); !why.empty())
    return why;
  if (!std::isfinite(m.max_range_m) || !(m.max_range_m > options.near_m))
    return "sensor '" + m.name + "' max_range_m " + std::to_string(m.max_range_m) +
           " not finite and above the near plane " + std::to_string(options.near_m);
  return {};
}

/// Sensor frame -> a face's GL camera frame.
Eigen::Matrix4d face_camera(const CubeFaceView& face) {
  Eigen::Matrix4d to_face = Eigen::Matrix4d::Identity();
  to_face.topLeftCorner<3, 3>() = face.sensor_to_face;
  return sensor_to_gl_camera() * to_face;
}

/// The nearest crossing of one ray with candidate triangles, with what a miss of them all
/// needs to decide (see GlDepthEngine: spherical models).
class RayCandidates {
 public:
  RayCandidates(const TrianglePlanes& planes, const Eigen::Vector3d& origin,
                const Eigen::Vector3d& dir)
      : planes_(planes), origin_(origin), dir_(dir) {}

  /// Tests the triangle a pixel saw (once per triangle), or notes that it saw nothing.
  void add_pixel(TriangleIdPixel pixel) {
    const std::int64_t triangle = triangle_of(pixel);
    if (triangle < 0)
      saw_nothing_ = true;
    else
      add_triangle(static_cast<std::uint32_t>(triangle));
  }

  /// Tests a triangle once; beyond kMaxCandidates further triangles are not tried.
  void add_triangle(std::uint32_t t) {
    if (count_ == kMaxCandidates) return;
    for (int k = 0; k < count_; ++k)
      if (tested_[k] == t) return;
    const PlaneCrossing c = planes_.crossing(t, origin_, dir_);
    const bool inside = c.distance > 0.0 && c.outside_m <= kInsideTolerance;  // > 0: not behind
    tested_[count_] = t;
    missed_[count_] = !inside;
    missed_distance_[count_] =
        c.distance > 0.0 ? c.distance : std::numeric_limits<double>::infinity();
    ++count_;
    if (inside) {
      nearest_inside_ = std::min(nearest_inside_, c.distance);
    } else if (c.distance > 0.0 && std::isfinite(c.distance) && c.outside_m < least_outside_m_) {
      least_outside_m_ = c.outside_m;
      least_outside_distance_ = c.distance;
    }
  }

  /// A crossing inside a triangle was found, and no triangle tried so far was missed in
  /// front of it: nothing a wider search could add would be nearer, short of an occluder
  /// that no pixel around the ray saw at all.
  [[nodiscard]] bool settled() const {
    if (!std::isfinite(nearest_inside_)) return false;
    for (int k = 0; k < count_; ++k)
      if (missed_in_front(k)) return false;
    return true;
  }

  /// Tries the neighbours of every triangle tried so far that the ray missed in front of
  /// the nearest hit found (or with none found): where the ray passes the edge of a nearer
  /// surface it may meet one of them, even one too thin to cover a pixel centre (a wall's
  /// end face seen edge-on, a step's riser seen from afar). A triangle missed behind the hit
  /// cannot hide anything in front of it.
  void add_neighbours_of_missed() {
    const int tried = count_;
    for (int k = 0; k < tried; ++k)
      if (missed_in_front(k))
        for (const std::uint32_t n : planes_.neighbours(tested_[k])) add_triangle(n);
  }

  /// The ray's distance to what it hits (+inf: nothing): the nearest crossing inside a
  /// triangle; failing that, nothing if a pixel around saw nothing, else the plane missed
  /// by least (geometry all around, but no candidate on the ray).
  [[nodiscard]] double distance() const {
    if (std::isfinite(nearest_inside_)) return nearest_inside_;
    if (saw_nothing_) return std::numeric_limits<double>::infinity();
    return least_outside_distance_;
  }

 private:
  /// Candidate k was missed, nearer than the nearest hit (by more than rounding: a
  /// coplanar neighbour across a shared edge is not in front).
  [[nodiscard]] bool missed_in_front(int k) const {
    return missed_[k] && missed_distance_[k] < nearest_inside_ - kCoplanar;
  }

  static constexpr int kMaxCandidates = 96;  // 16 pixels and their neighbourhoods
  static constexpr double kCoplanar = 1e-6;  // metres
  const TrianglePlanes& planes_;
  const Eigen::Vector3d& origin_;
  const Eigen::Vector3d& dir_;
  // Left uninitialised: only [0, count_) is read, and clearing 1.2 kB per ray would cost
  // more than the crossings.
  std::array<std::uint32_t, kMaxCandidates> tested_;
  std::array<bool, kMaxCandidates> missed_;
  std::array<double, kMaxCandidates> missed_distance_;  // plane crossing of a missed one
  int count_ = 0;
  bool saw_nothing_ = false;
  double nearest_inside_ = std::numeric_limits<double>::infinity();
  double least_outside_m_ = std::numeric_limits<double>::infinity();
  double least_outside_distance_ = std::numeric_limits<double>::infinity();
};

/// Distance along a world ray to its hit (+inf: none), from the ID pixels around its cell.
/// Usually the 2 x 2 pixel centres around the ray saw one triangle that the ray crosses, or
/// a few of which it crosses the nearest: done. Otherwise (nothing crossed, or a triangle
/// missed in front of the hit: the ray passes a nearer edge) the rest of the 4 x 4 block and
/// the neighbours of the triangles missed in front are tried too.
double ray_distance(const TriangleIdPixel* ids, int stride, std::int32_t cell,
                    const TrianglePlanes& planes, const Eigen::Vector3d& origin,
                    const Eigen::Vector3d& dir) {
  const TriangleIdPixel* at = ids + cell;
  // Most rays: one triangle seen at all four pixel centres, and the ray crosses it.
  const std::int64_t seen = triangle_of(at[0]);
  if (seen >= 0 && triangle_of(at[1]) == seen && triangle_of(at[stride]) == seen &&
      triangle_of(at[stride + 1]) == seen) {
    const PlaneCrossing c = planes.crossing(static_cast<std::size_t>(seen), origin, dir);
    if (c.distance > 0.0 && c.outside_m <= kInsideTolerance) return c.distance;
  }
  RayCandidates candidates(planes, origin, dir);
  candidates.add_pixel(at[0]);
  candidates.add_pixel(at[1]);
  candidates.add_pixel(at[stride]);
  candidates.add_pixel(at[stride + 1]);
  if (candidates.settled()) return candidates.distance();
  for (int dr = -1; dr <= 2; ++dr)
    for (int dc = -1; dc <= 2; ++dc)
      if (dr < 0 || dr > 1 || dc < 0 || dc > 1) candidates.add_pixel(at[dr * stride + dc]);
  candidates.add_neighbours_of_missed();
  return candidates.distance();
}

}  // namespace

GlDepthEngine::GlDepthEngine(const scenarios::TriangleMesh& mesh, GlDepthEngineOptions options)
    : options_(options) {
  if (!(options_.near_m > 0.0) || !std::isfinite(options_.near_m))
    throw std::invalid_argument("GlDepthEngine: near_m must be positive, got " +
                                std::to_string(options_.near_m));
  if (!(options_.spherical_oversampling >= 1.0) || !std::isfinite(options_.spherical_oversampling))
    throw std::invalid_argument("GlDepthEngine: spherical_oversampling must be >= 1, got " +
                                std::to_string(options_.spherical_oversampling));
  // Sized for the default depth camera; grown on demand by scan().
  context_ = std::make_unique<scenarios::GlContext>(64, 48);
  scene_ = std::make_unique<scenarios::GlScene>(*context_, mesh);  // validates the mesh
  triangle_ids_ = std::make_unique<GlTriangleIds>(*context_, mesh);
  planes_ = std::make_unique<TrianglePlanes>(mesh);
  culler_ = std::make_unique<FaceCuller>(mesh);
}

GlDepthEngine::~GlDepthEngine() = default;

bool GlDepthEngine::supports(const SensorModel& model) const {
  return why_unsupported(model, options_).empty();
}

const GlDepthEngine::Frame& GlDepthEngine::frame_for(const SensorModel& model) {
  for (const auto& f : frames_)
    if (f->model == model) return *f;
  if (frames_.size() >= kMaxCachedModels) frames_.erase(frames_.begin());
  auto f = std::make_unique<Frame>();
  f->model = model;
  f->directions = ray_directions(model);
  f->far_m = model.max_range_m * kFarMargin;
  if (model.projection == Projection::kPinhole) {
    f->projection = pinhole_frustum(model, options_.near_m, f->far_m);
  } else {
    // A point within max range lies within max range along any face's axis too.
    f->cube = layout_cube_rays(f->directions, cube_pitch(model, options_.spherical_oversampling));
    for (const CubeFaceView& face : f->cube.faces) {
      f->face_cameras.push_back(face_camera(face));
      f->face_projections.push_back(
          cube_face_frustum(face, f->cube.pitch, options_.near_m, f->far_m).cast<float>());
      f->face_planes.push_back(cube_face_side_planes(face, f->cube.pitch));
    }
  }
  frames_.push_back(std::move(f));
  return *frames_.back();
}

Scan GlDepthEngine::scan(const Eigen::Isometry3d& sensor_pose, const SensorModel& model) {
  if (const std::string why = why_unsupported(model, options_); !why.empty())
    throw std::invalid_argument("GlDepthEngine: " + why);
  if (!sensor_pose.matrix().allFinite())
    throw std::invalid_argument("GlDepthEngine: sensor pose is not finite");
  const Frame& frame = frame_for(model);
  return model.projection == Projection::kPinhole ? scan_pinhole(sensor_pose, frame)
                                                  : scan_spherical(sensor_pose, frame);
}

Scan GlDepthEngine::scan_pinhole(const Eigen::Isometry3d& sensor_pose, const Frame& frame) {
  const SensorModel& model = frame.model;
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

Scan GlDepthEngine::scan_spherical(const Eigen::Isometry3d& sensor_pose, const Frame& frame) {
  const CubeRayLayout& cube = frame.cube;
  context_->ensure_size(cube.atlas_width, cube.atlas_height);
  triangle_ids_->begin_frame(cube.atlas_width, cube.atlas_height);
  culler_->cull(sensor_pose, frame.far_m, frame.face_planes, face_corners_);
  const Eigen::Matrix4d world_to_sensor = sensor_pose.inverse(Eigen::Isometry).matrix();
  for (std::size_t f = 0; f < cube.faces.size(); ++f) {
    const CubeFaceView& face = cube.faces[f];
    triangle_ids_->draw((frame.face_cameras[f] * world_to_sensor).cast<float>(),
                        frame.face_projections[f], face.x_offset, face.width, face.height,
                        face_corners_[f]);
  }
  triangle_ids_->read_ids(cube.atlas_width, cube.atlas_height, id_pixels_);

  Scan scan;
  scan.sensor_pose = sensor_pose;
  scan.max_range_m = static_cast<float>(frame.model.max_range_m);
  const std::size_t n = frame.directions.size();
  scan.endpoints.resize(n);
  scan.hit.resize(n);
  const Eigen::Vector3d origin = sensor_pose.translation();
  const Eigen::Matrix3d rotation = sensor_pose.linear();
  const double max_range = frame.model.max_range_m;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d dir = rotation * frame.directions[i].cast<double>();
    const double distance =
        ray_distance(id_pixels_.data(), cube.atlas_width, cube.cell[i], *planes_, origin, dir);
    const bool hit = distance <= max_range;
    // In double, rounded once to float, as the Bullet engine forms its endpoints.
    scan.endpoints[i] = (origin + dir * (hit ? distance : max_range)).cast<float>();
    scan.hit[i] = hit ? 1 : 0;
  }
  return scan;
}

}  // namespace tabv::vehicle
