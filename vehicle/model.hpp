#pragma once
// The vehicle's parameters and what its sensors return: plain data, no Bullet, no GL.
// This is the only vehicle header algorithms/ may include (ARCHITECTURE.md).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace tabv::vehicle {

/// The vehicle's real locomotion state: on its wheels or airborne.
enum class Modality : std::uint8_t { kTerrestrial, kAerial };

[[nodiscard]] const char* to_string(Modality m);  // "ground" / "air" (trajectory.csv)

/// How a sensor's rays are laid out.
enum class Projection : std::uint8_t {
  kPinhole,    ///< rays through the pixel centres of a columns x rows image (a depth camera)
  kSpherical,  ///< rays on an even azimuth x elevation grid (LiDAR, Livox)
};

/// A range sensor's geometry. Sensor frame: x forward, y left, z up.
/// Defaults come from Supp. 10 / PARAMETERS.md "Sensors".
struct SensorModel {
  std::string name = "depth";
  Projection projection = Projection::kPinhole;
  double h_fov_deg = 90.0;      ///< horizontal field of view, centred on +x
  double v_fov_deg = 60.0;      ///< vertical field of view, centred on elevation v_center_deg
  /// Elevation of the vertical FoV's centre, deg (0: symmetric about the horizon). The sensors
  /// are mounted level; planning_fov() uses it for the upper half a low sensor sees rooms with.
  double v_center_deg = 0.0;
  double max_range_m = 3.5;
  int columns = 56;             ///< rays across the horizontal FoV
  int rows = 38;                ///< rays across the vertical FoV

  [[nodiscard]] int ray_count() const { return columns * rows; }
  bool operator==(const SensorModel&) const = default;
};

/// The paper's sensors at an angular resolution matched to `voxel_m` at max range
/// (../shared/notes/dependencies.md: finer rays cost time for little map gain).
/// depth: 90 x 60 deg, 3.5 m (Sec. VII-A); lidar: 360 x [-30, 30] deg, 4.5 m (Supp. 7);
/// livox: 180 x 60 deg, 5 m (Supp. 10). Throws std::invalid_argument for another name.
[[nodiscard]] SensorModel sensor_by_name(const std::string& name, double voxel_m = 0.1);

/// Rays per axis so that neighbouring rays are at most `voxel_m` apart at max range.
[[nodiscard]] int rays_matched_to_voxel(double fov_deg, double max_range_m, double voxel_m,
                                        bool wraps_around);

/// A sensor that sees all around (the 360 deg LiDAR): what it sees does not depend on yaw, so no
/// turn is planned, charged or rescanned for.
[[nodiscard]] inline bool sees_every_yaw(const SensorModel& model) {
  return model.projection == Projection::kSpherical && model.h_fov_deg >= 360.0;
}

/// The FoV the planner's model of a viewpoint uses in a modality (Supp. 10; the sensor itself
/// is the same in both modalities, ../shared/notes/paper-gaps.md). Aerial: the model as it is.
/// Terrestrial: the upper half, elevations [0, +v/2] (v_center_deg = +v/4, rows halved): rolling,
/// the low, level sensor's lower half looks at the nearby floor, which the ground planner needs,
/// and only the upper half sees the rooms (the paper's "about half").
[[nodiscard]] SensorModel planning_fov(const SensorModel& model, Modality modality);

/// Unit ray directions in the sensor frame, row-major (row 0 = top, column 0 = left).
/// Pinhole: through pixel centres of a columns x rows image spanning the FoVs (the same
/// rays an OpenGL perspective render samples). Spherical: an even angular grid; a 360 deg
/// FoV does not repeat its first column.
[[nodiscard]] std::vector<Eigen::Vector3f> ray_directions(const SensorModel& model);

/// One scan. Endpoints are in the world frame; a ray that hit nothing within range has its
/// endpoint at max range and hit = 0 (kept for free-space carving).
struct Scan {
  Eigen::Isometry3d sensor_pose = Eigen::Isometry3d::Identity();  ///< sensor frame -> world
  float max_range_m = 0.0f;
  std::vector<Eigen::Vector3f> endpoints;
  std::vector<std::uint8_t> hit;

  [[nodiscard]] std::size_t size() const { return endpoints.size(); }
};

/// The TABV's physical and performance parameters: plain data shared by the simulated body
/// (vehicle/body, vehicle/controller, vehicle/meter) and by the planners' cost model.
/// Defaults: PARAMETERS.md "Vehicle and cost model" (Sec. VII-A/B) and
/// ../shared/notes/paper-gaps.md "Vehicle and sensing"; values marked "chosen" are not given
/// by the paper. Geometry: a capsule cage whose axis is the wheel axle (body y), so the cage's
/// rounded ends are the two wheels: 0.3 m wide, 0.2 m long and tall.
struct VehicleParams {
  double mass_kg = 1.85;            ///< Sec. VII-B (real platform)
  double wheel_radius_m = 0.1;      ///< chosen; also the cage's half-height (height 0.2 m)
  double body_half_width_m = 0.15;  ///< chosen; half the axle length (cage width 0.3 m)
  /// Sensor height above the ground surface while rolling (paper-gaps); the sensor is fixed to
  /// the body, sensor_mount_z_m() above its centre.
  double sensor_height_ground_m = 0.25;
  double max_speed_terrestrial_mps = 0.5;       ///< v_T,max (Sec. VII-A)
  double max_speed_aerial_mps = 1.0;            ///< v_A,max (Sec. VII-A)
  double max_yaw_rate_terrestrial_radps = 1.0;  ///< omega_T,max (not given; paper-gaps)
  double max_yaw_rate_aerial_radps = 1.0;       ///< omega_A,max (not given; paper-gaps)
  double max_accel_terrestrial_mps2 = 1.0;      ///< chosen: 0.5 s from rest to v_T,max
  double max_accel_aerial_mps2 = 2.0;           ///< chosen: 0.5 s to v_A,max, ~11 deg of tilt
  double max_yaw_accel_radps2 = 3.0;            ///< chosen, both modalities
  /// P_T, P_A in energy units per second (Sec. VII-A: 1 and 7). For the real platform's
  /// numbers set 90 and 648 (Watts, Sec. VII-B): the meter then reports Joules.
  double power_terrestrial = 1.0;
  double power_aerial = 7.0;
  /// Wheel-ground friction coefficient mu: traction and side grip per wheel contact are at most
  /// mu x its normal force (chosen: rubber on floor).
  double wheel_friction = 1.0;
  /// Take-off and landing (all chosen; the paper gives none), the one source the controller,
  /// the motion planner and the planners' costs read. The controller climbs its take-off climb
  /// at climb_speed_mps; the trajectory gives a take-off takeoff_time_s and a landing
  /// landing_time_s (a take-off is 0.3 s spin-up + 0.4 m at 0.5 m/s = 1.1 s before the
  /// controller tracks again, 1.2 s measured in Bullet; a landing from the take-off height
  /// descends at 0.4 then 0.15 m/s and spins down for 0.3 s: the wheels had settled 2.0 s after
  /// it started, measured). The planners charge transition_time_s() per change of modality.
  double climb_speed_mps = 0.5;
  double takeoff_time_s = 1.5;
  double landing_time_s = 2.5;

  /// What one take-off or landing costs the planners, s at P_A (eq. 3-4 price none): the mean of
  /// the two trajectory times (2 s; without it BM-MCTS on large_two_story spent a third of its
  /// energy on 18 transitions, 2026-12-12).
  [[nodiscard]] double transition_time_s() const { return 0.5 * (takeoff_time_s + landing_time_s); }

  /// Height of the sensor above the body centre (m): sensor_height_ground - wheel_radius.
  [[nodiscard]] double sensor_mount_z_m() const { return sensor_height_ground_m - wheel_radius_m; }
  /// Body-centre height above the ground surface when resting on the wheels (m).
  [[nodiscard]] double rest_height_m() const { return wheel_radius_m; }

  /// Calls v(name, field, source) for every field (options, validation, options.json).
  template <class Visitor>
  void visit(Visitor&& v) {
    visit_fields(*this, v);
  }
  template <class Visitor>
  void visit(Visitor&& v) const {
    visit_fields(*this, v);
  }
  template <class Self, class Visitor>
  static void visit_fields(Self& self, Visitor& v) {
    v("mass_kg", self.mass_kg, "Sec. VII-B (real platform)");
    v("wheel_radius_m", self.wheel_radius_m, "chosen");
    v("body_half_width_m", self.body_half_width_m, "chosen");
    v("sensor_height_ground_m", self.sensor_height_ground_m, "paper-gaps (0.25 m)");
    v("max_speed_terrestrial_mps", self.max_speed_terrestrial_mps, "v_T,max, Sec. VII-A");
    v("max_speed_aerial_mps", self.max_speed_aerial_mps, "v_A,max, Sec. VII-A");
    v("max_yaw_rate_terrestrial_radps", self.max_yaw_rate_terrestrial_radps, "omega_T,max, paper-gaps");
    v("max_yaw_rate_aerial_radps", self.max_yaw_rate_aerial_radps, "omega_A,max, paper-gaps");
    v("max_accel_terrestrial_mps2", self.max_accel_terrestrial_mps2, "chosen");
    v("max_accel_aerial_mps2", self.max_accel_aerial_mps2, "chosen");
    v("max_yaw_accel_radps2", self.max_yaw_accel_radps2, "chosen");
    v("power_terrestrial", self.power_terrestrial, "P_T, Sec. VII-A");
    v("power_aerial", self.power_aerial, "P_A, Sec. VII-A");
    v("wheel_friction", self.wheel_friction, "chosen");
    v("climb_speed_mps", self.climb_speed_mps, "chosen: take-off climb speed");
    v("takeoff_time_s", self.takeoff_time_s, "chosen: a take-off's time (1.2 s measured)");
    v("landing_time_s", self.landing_time_s, "chosen: a landing's time (2.0 s measured)");
  }

  /// Throws std::invalid_argument naming the first field that is not finite and positive,
  /// or a sensor height not above the wheel radius, or a half width below the wheel radius.
  /// (Inline: plain data, usable without linking any vehicle library.)
  void validate() const {
    visit([](const char* name, const double& field, const char*) {
      if (!std::isfinite(field) || field <= 0.0)
        throw std::invalid_argument(std::string("VehicleParams.") + name + " = " +
                                    std::to_string(field) + " must be finite and > 0");
    });
    if (sensor_height_ground_m <= wheel_radius_m)
      throw std::invalid_argument(
          "VehicleParams.sensor_height_ground_m = " + std::to_string(sensor_height_ground_m) +
          " must exceed wheel_radius_m = " + std::to_string(wheel_radius_m));
    if (body_half_width_m < wheel_radius_m)
      throw std::invalid_argument(
          "VehicleParams.body_half_width_m = " + std::to_string(body_half_width_m) +
          " must be >= wheel_radius_m = " + std::to_string(wheel_radius_m));
  }

  bool operator==(const VehicleParams&) const = default;
};

}  // namespace tabv::vehicle
