#pragma once
// The terrestrial back end (Sec. VI, Supp. 2): one smooth nonholonomic drive through a
// stretch's shortcut vertices instead of stop, turn in place, drive. Every corner is rounded by
// a circular arc (a fillet) tangent to both lines, and a start whose heading is off the first
// line begins with an arc tangent to the vehicle's heading, wherever the arc stays on drivable
// ground; a corner too sharp for an arc, or one whose arc would leave the drivable cells (a
// wall's corner at a door), falls back to a stop and a turn in place there. The authors'
// planner optimises a kinodynamic B-spline with a curvature penalty and no turn in place
// (ZJU-FAST-Lab/Terrestrial-Aerial-Navigation); lines and arcs are its simplest exact
// counterpart: the heading is continuous, the curvature bounded by 1 / radius.

#include <functional>
#include <optional>
#include <vector>

#include "algorithms/motion/drive_element.hpp"

namespace tabv::algorithms {

/// Choices of the smooth drive (chosen; the paper gives no numbers).
struct SmoothDriveOptions {
  /// The largest corner radius tried, m. 0.5 = v_T,max / omega_T,max: a corner of this radius
  /// is driven at full speed; smaller ones (halved down to min_corner_radius_m) are tried where
  /// the larger would leave the drivable cells, at speed omega_T,max x radius.
  double corner_radius_m = 0.5;
  double min_corner_radius_m = 0.1;
  /// Corners turning more than this (rad) are a stop and a turn in place (a near reversal
  /// would need an arc longer than the turn in place takes). 120 deg.
  double max_corner_turn_rad = 2.0943951023931953;
  /// A start heading off the first line by less than this (rad) is driven out by the tracker
  /// (no arc, no turn) where the line has a cell of margin. 10 deg.
  double straight_start_rad = 0.17453292519943295;
  /// A first line more than max_corner_turn_rad behind the vehicle's heading is driven in
  /// reverse (a differential drive rolls both ways; a 360 deg LiDAR sees the same) until the
  /// first turn in place, instead of starting with a turn of up to 180 deg in place.
  bool reverse_start = true;
  /// The last stretch to a viewpoint ends with the body at the viewpoint's yaw (Sec. VI: the
  /// back end's terminal heading; for a limited-FoV sensor the yaw is the view) by a last
  /// line along that yaw, entered through an arc, where the map allows and that turns less in
  /// place than arriving, then turning: plan_smooth_drive_to_heading. Off (chosen): on the
  /// 90 deg camera's scenes it halves the share of ground time spent turning in place (0.24 ->
  /// 0.09-0.13, 5 seeds, ugv-only and ugv-cross, office_partition and two_story_house at
  /// E2000/T100) but covers 8-13% less in each of those four cells: a turn in place at
  /// omega_T,max sweeps the camera over the room (sensing), and a 90 deg turn (1.6 s) is
  /// quicker than the approach arc that avoids it (README, chosen parameters).
  bool end_heading = false;
};

/// One step of a terrestrial stretch: a turn in place to `yaw`, or a drive through `elements`
/// (their headings join without a kink; the drive ends at rest), backward if `reverse` (the
/// body faces away from the direction of motion).
struct DriveStep {
  bool turn_in_place = false;
  double yaw = 0.0;
  std::vector<DriveElement> elements;
  bool reverse = false;
};

/// Whether the body can roll through these densely sampled body-centre points, in order.
using DriveCurveCheck = std::function<bool(const std::vector<Eigen::Vector3d>&)>;

/// The drive from `start` (heading `start_yaw`) through `vertices` (body centres, each straight
/// line between them already known to be drivable). Arcs are sampled every 2 cm and accepted
/// only where `curve_ok` holds. Moves shorter than 2 cm are dropped. A vehicle already rolling
/// cannot slow into a tight start arc at once: where the arc's speed (omega r, sqrt(a r /
/// sqrt 2)) is below its speed, the arc begins after a straight braking lead-in along its
/// heading, (v^2 - v_arc^2) / 2a long, where that is drivable too.
struct DriveStartMotion {
  double speed_mps = 0.0;
  double max_yaw_rate_radps = 1.0;
  double max_accel_mps2 = 1.0;
};
[[nodiscard]] std::vector<DriveStep> plan_smooth_drive(const Eigen::Vector3d& start,
                                                       double start_yaw,
                                                       const std::vector<Eigen::Vector3d>& vertices,
                                                       const SmoothDriveOptions& options,
                                                       const DriveCurveCheck& curve_ok,
                                                       const DriveStartMotion& motion = {});

/// The drive of plan_smooth_drive that leaves the body at heading `end_yaw` at the last vertex.
/// Without it the vehicle arrives along its last line and turns in place to face the
/// viewpoint (on a 90 deg camera's scene most of its ground time). Tries an approach vertex
/// behind the goal, against `end_yaw` (0.5, 1 and 0.25 m back, so that the corner there is
/// an arc of the options' radius for turns up to 90 deg), and keeps the drive that turns the
/// least in place, the final turn to `end_yaw` counted (ties: the drive without it).
/// `line_ok` checks the two new straight lines (as the search's own lines are checked).
[[nodiscard]] std::vector<DriveStep> plan_smooth_drive_to_heading(
    const Eigen::Vector3d& start, double start_yaw, const std::vector<Eigen::Vector3d>& vertices,
    double end_yaw, const SmoothDriveOptions& options, const DriveCurveCheck& curve_ok,
    const DriveCurveCheck& line_ok, const DriveStartMotion& motion = {});

/// Turning in place a drive needs, rad: its turns, and at the end the turn from the body's
/// heading to `end_yaw` (nullopt: none).
[[nodiscard]] double turn_in_place_rad(const std::vector<DriveStep>& steps, double start_yaw,
                                       std::optional<double> end_yaw);

/// Points every `spacing_m` along an element, both ends included.
[[nodiscard]] std::vector<Eigen::Vector3d> sample_element(const DriveElement& e, double spacing_m);

}  // namespace tabv::algorithms
