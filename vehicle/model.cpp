#include "vehicle/model.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace tabv::vehicle {
namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;
}

const char* to_string(Modality m) { return m == Modality::kAerial ? "air" : "ground"; }

int rays_matched_to_voxel(double fov_deg, double max_range_m, double voxel_m, bool wraps_around) {
  // Arc length at max range divided by the voxel edge; one more ray closes the fence
  // unless the FoV wraps around (a 360 deg LiDAR's last column would repeat the first).
  const double arc_m = fov_deg * kDegToRad * max_range_m;
  const int intervals = static_cast<int>(std::ceil(arc_m / voxel_m - 1e-9));
  return std::max(2, wraps_around ? intervals : intervals + 1);
}

SensorModel sensor_by_name(const std::string& name, double voxel_m) {
  SensorModel m;
  m.name = name;
  if (name == "depth") {
    m.projection = Projection::kPinhole;
    m.h_fov_deg = 90.0;
    m.v_fov_deg = 60.0;
    m.max_range_m = 3.5;
  } else if (name == "lidar") {
    m.projection = Projection::kSpherical;
    m.h_fov_deg = 360.0;
    m.v_fov_deg = 60.0;
    m.max_range_m = 4.5;
  } else if (name == "livox") {
    m.projection = Projection::kSpherical;
    m.h_fov_deg = 180.0;
    m.v_fov_deg = 60.0;
    m.max_range_m = 5.0;
  } else {
    throw std::invalid_argument("unknown sensor '" + name + "' (expected depth, lidar or livox)");
  }
  if (!(voxel_m > 0.0)) throw std::invalid_argument("voxel size must be positive");
  m.columns = rays_matched_to_voxel(m.h_fov_deg, m.max_range_m, voxel_m, m.h_fov_deg >= 360.0);
  m.rows = rays_matched_to_voxel(m.v_fov_deg, m.max_range_m, voxel_m, false);
  return m;
}

SensorModel planning_fov(const SensorModel& model, Modality modality) {
  if (modality == Modality::kAerial) return model;
  SensorModel t = model;
  t.v_fov_deg = model.v_fov_deg / 2.0;
  t.v_center_deg = model.v_center_deg + model.v_fov_deg / 4.0;
  t.rows = std::max(2, (model.rows + 1) / 2);
  return t;
}

std::vector<Eigen::Vector3f> ray_directions(const SensorModel& model) {
  if (model.columns < 1 || model.rows < 1) throw std::invalid_argument("sensor needs >= 1 ray");
  std::vector<Eigen::Vector3f> dirs;
  dirs.reserve(static_cast<std::size_t>(model.ray_count()));
  const double h = model.h_fov_deg * kDegToRad;
  const double v = model.v_fov_deg * kDegToRad;
  const double centre = model.v_center_deg * kDegToRad;
  if (model.projection == Projection::kPinhole) {
    // Image plane at x = 1; pixel (c, r) centre at ((c + 0.5) / columns) across the plane; rows
    // from tan(centre + v/2) at the top to tan(centre - v/2) at the bottom.
    const double half_w = std::tan(h / 2.0);
    const double top = std::tan(centre + v / 2.0), bottom = std::tan(centre - v / 2.0);
    for (int r = 0; r < model.rows; ++r) {
      const double z = top + (bottom - top) * (r + 0.5) / model.rows;
      for (int c = 0; c < model.columns; ++c) {
        const double y = half_w * (1.0 - 2.0 * (c + 0.5) / model.columns);
        dirs.emplace_back(Eigen::Vector3d(1.0, y, z).normalized().cast<float>());
      }
    }
  } else {
    const bool wraps = model.h_fov_deg >= 360.0;
    const int h_div = wraps ? model.columns : std::max(1, model.columns - 1);
    const int v_div = std::max(1, model.rows - 1);
    for (int r = 0; r < model.rows; ++r) {
      const double el = centre + (model.rows == 1 ? 0.0 : v / 2.0 - v * r / v_div);
      for (int c = 0; c < model.columns; ++c) {
        const double az = model.columns == 1 ? 0.0 : h / 2.0 - h * c / h_div;
        dirs.emplace_back(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
      }
    }
  }
  return dirs;
}

}  // namespace tabv::vehicle
