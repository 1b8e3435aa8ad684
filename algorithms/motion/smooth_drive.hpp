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

/// Points every `spacing_m` along an element, both ends included.
[[nodiscard]] std::vector<Eigen::Vector3d> sample_element(const DriveElement& e, double spacing_m);

}  // namespace tabv::algorithms
