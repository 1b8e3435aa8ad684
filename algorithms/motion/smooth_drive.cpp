#include "algorithms/motion/smooth_drive.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "algorithms/motion/piecewise_trajectory.hpp"

namespace tabv::algorithms {
namespace {

constexpr double kMinMoveM = 0.02;      ///< moves shorter than this are dropped
constexpr double kSampleM = 0.02;       ///< arc samples checked against the map
constexpr double kCollinearRad = 1e-3;  ///< corners turning less are no corner

double angle_of(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); }

DriveElement line(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  DriveElement e;
  e.p0 = a;
  e.p1 = b;
  return e;
}

/// The fillet of radius r at vertex v between unit directions u_in and u_out turning by the
/// signed angle theta: tangent to the incoming line at v - d u_in and to the outgoing one at
/// v + d u_out, d = r tan(|theta| / 2). z_in / z_out: heights at those points.
DriveElement fillet(const Eigen::Vector3d& v, const Eigen::Vector2d& u_in,
                    const Eigen::Vector2d& u_out, double theta, double r, double z_in,
                    double z_out) {
  const double d = r * std::tan(0.5 * std::abs(theta));
  const double side = theta > 0 ? 1.0 : -1.0;
  const Eigen::Vector2d t1 = v.head<2>() - d * u_in, t2 = v.head<2>() + d * u_out;
  const Eigen::Vector2d left(-u_in.y(), u_in.x());
  DriveElement e;
  e.radius = r;
  e.center = t1 + side * r * left;
  e.angle0 = angle_of(t1 - e.center);
  e.sweep = theta;
  e.p0 = {t1.x(), t1.y(), z_in};
  e.p1 = {t2.x(), t2.y(), z_out};
  return e;
}

/// The arc of radius r leaving `s` along heading `yaw` and turning toward `target` until the
/// straight line to it is tangent; nullopt where the target is inside the circle or the arc
/// would turn more than max_turn.
std::optional<DriveElement> start_arc(const Eigen::Vector3d& s, double yaw,
                                      const Eigen::Vector3d& target, double r, double max_turn) {
  const Eigen::Vector2d h(std::cos(yaw), std::sin(yaw));
  const Eigen::Vector2d to = (target - s).head<2>();
  const double side = h.x() * to.y() - h.y() * to.x() > 0 ? 1.0 : -1.0;
  const Eigen::Vector2d c = s.head<2>() + side * r * Eigen::Vector2d(-h.y(), h.x());
  const Eigen::Vector2d pc = target.head<2>() - c;
  const double dist = pc.norm();
  if (dist <= r * 1.05) return std::nullopt;
  // The tangent point: its radius is perpendicular to the line to the target.
  const double a = angle_of(pc) - side * std::acos(r / dist);
  const double a0 = angle_of(s.head<2>() - c);
  double sweep = side > 0 ? std::fmod(a - a0 + 4 * std::numbers::pi, 2 * std::numbers::pi)
                          : -std::fmod(a0 - a + 4 * std::numbers::pi, 2 * std::numbers::pi);
  if (std::abs(sweep) > max_turn) return std::nullopt;
  DriveElement e;
  e.radius = r;
  e.center = c;
  e.angle0 = a0;
  e.sweep = sweep;
  const double line_len = std::sqrt(dist * dist - r * r);
  const double f = std::abs(sweep) * r / (std::abs(sweep) * r + line_len);  // share of the way
  e.p0 = s;
  e.p1 = {c.x() + r * std::cos(a), c.y() + r * std::sin(a), s.z() + f * (target.z() - s.z())};
  return e;
}

/// The radii tried, largest first: halving from the options' radius down to its minimum.
std::vector<double> radii(const SmoothDriveOptions& o) {
  std::vector<double> out;
  for (double r = o.corner_radius_m; r >= o.min_corner_radius_m - 1e-12; r *= 0.5) out.push_back(r);
  return out;
}

}  // namespace

std::vector<Eigen::Vector3d> sample_element(const DriveElement& e, double spacing_m) {
  const double L = e.length();
  const int n = std::max(1, static_cast<int>(std::ceil(L / spacing_m)));
  std::vector<Eigen::Vector3d> out;
  out.reserve(n + 1);
  for (int i = 0; i <= n; ++i) out.push_back(e.at(L * i / n));
  return out;
}

std::vector<DriveStep> plan_smooth_drive(const Eigen::Vector3d& start, double start_yaw,
                                         const std::vector<Eigen::Vector3d>& vertices,
                                         const SmoothDriveOptions& o,
                                         const DriveCurveCheck& curve_ok,
                                         const DriveStartMotion& motion) {
  std::vector<Eigen::Vector3d> pts{start};
  for (const Eigen::Vector3d& v : vertices)
    if ((v - pts.back()).head<2>().norm() >= kMinMoveM) pts.push_back(v);
  std::vector<DriveStep> steps;
  if (pts.size() < 2) return steps;
  const std::vector<double> tried = radii(o);
  const auto arc_ok = [&](const DriveElement& e) { return curve_ok(sample_element(e, kSampleM)); };

  DriveStep drive;
  const auto close_drive = [&] {
    if (!drive.elements.empty()) steps.push_back(std::move(drive));
    drive = DriveStep{};
  };
  const auto turn_to = [&](double yaw) {
    close_drive();
    DriveStep t;
    t.turn_in_place = true;
    t.yaw = yaw;
    steps.push_back(t);
  };

  // The start: drive out a small heading error, arc into the first line, drive backward
  // where the line is behind, or turn in place.
  Eigen::Vector3d cursor = start;  // where the current straight line begins
  const double first_heading = angle_of((pts[1] - start).head<2>());
  double heading = start_yaw;  // of motion
  if (o.reverse_start && std::abs(wrap_pi(first_heading - start_yaw)) > o.max_corner_turn_rad) {
    drive.reverse = true;
    heading = start_yaw + std::numbers::pi;
  }
  const double start_error = std::abs(wrap_pi(first_heading - heading));
  // The tracker takes a small error out over the first half metre or so, off the line by a
  // few cm: only where the line has a cell of margin (not through a door's two cells).
  const bool drive_out =
      start_error <= o.straight_start_rad &&
      (start_error < 1e-3 || curve_ok(sample_element(line(start, pts[1]), kSampleM)));
  if (!drive_out) {
    std::optional<DriveElement> arc, lead;
    const Eigen::Vector3d h(std::cos(heading), std::sin(heading), 0.0);
    const double v = motion.speed_mps, a = motion.max_accel_mps2;
    for (const double r : tried) {
      const double v_arc =
          std::min(motion.max_yaw_rate_radps * r, std::sqrt(a / std::numbers::sqrt2 * r));
      const double lead_m = v > v_arc ? (v * v - v_arc * v_arc) / (2 * a) : 0.0;
      lead.reset();
      if (lead_m > 1e-6) {
        lead = line(start, start + lead_m * h);
        if (!curve_ok(sample_element(*lead, kSampleM))) continue;
      }
      arc = start_arc(lead ? lead->p1 : start, heading, pts[1], r, o.max_corner_turn_rad);
      // The line from the arc's end to the first vertex is new too (not on the checked path).
      if (arc && arc_ok(*arc) && curve_ok(sample_element(line(arc->p1, pts[1]), kSampleM))) break;
      arc.reset();
    }
    if (arc) {
      if (lead) drive.elements.push_back(*lead);
      drive.elements.push_back(*arc);
      cursor = arc->p1;
    } else if (start_error > 1e-9) {  // face along the line (backward when reversing), drive it
      const bool reverse = drive.reverse;
      turn_to(reverse ? first_heading + std::numbers::pi : first_heading);
      drive.reverse = reverse;
    }
  }

  // The corners: a fillet where one fits, else stop and turn in place at the vertex.
  const std::size_t last = pts.size() - 1;
  for (std::size_t i = 1; i < last; ++i) {
    const Eigen::Vector3d& v = pts[i];
    const Eigen::Vector2d in = (v - cursor).head<2>(), out = (pts[i + 1] - v).head<2>();
    const double len_in = in.norm(), len_out = out.norm();
    if (len_in < 1e-9) continue;
    const Eigen::Vector2d u_in = in / len_in, u_out = out / len_out;
    const double theta = wrap_pi(angle_of(u_out) - angle_of(u_in));
    if (std::abs(theta) < kCollinearRad) continue;  // the line goes on
    // Tangent lengths: all of what is left of the incoming line, half of the outgoing one
    // (the next corner gets the other half), all of it if it is the last.
    const double d_max = std::min(len_in, i + 1 == last ? len_out : 0.5 * len_out);
    std::optional<DriveElement> arc;
    if (std::abs(theta) <= o.max_corner_turn_rad) {
      const double tan_half = std::tan(0.5 * std::abs(theta));
      double tried_r = -1.0;
      for (const double r_try : tried) {
        const double r = std::min(r_try, d_max / tan_half);  // the largest that fits the lines
        if (r < o.min_corner_radius_m - 1e-12) break;
        if (std::abs(r - tried_r) < 1e-9) continue;
        tried_r = r;
        const double d = r * tan_half;
        const double z_in = v.z() + (cursor.z() - v.z()) * d / len_in;
        const double z_out = v.z() + (pts[i + 1].z() - v.z()) * d / len_out;
        const DriveElement e = fillet(v, u_in, u_out, theta, r, z_in, z_out);
        if (arc_ok(e)) {
          arc = e;
          break;
        }
      }
    }
    if (arc) {
      if ((arc->p0 - cursor).head<2>().norm() > 1e-6)
        drive.elements.push_back(line(cursor, arc->p0));
      drive.elements.push_back(*arc);
      cursor = arc->p1;
    } else {
      drive.elements.push_back(line(cursor, v));
      turn_to(angle_of(u_out));
      cursor = v;
    }
  }
  if ((pts[last] - cursor).head<2>().norm() > 1e-6)
    drive.elements.push_back(line(cursor, pts[last]));
  close_drive();
  return steps;
}

double turn_in_place_rad(const std::vector<DriveStep>& steps, double start_yaw,
                         std::optional<double> end_yaw) {
  double turned = 0.0, yaw = start_yaw;
  for (const DriveStep& s : steps) {
    if (s.turn_in_place) {
      turned += std::abs(wrap_pi(s.yaw - yaw));
      yaw = s.yaw;
    } else if (!s.elements.empty()) {
      const DriveElement& e = s.elements.back();
      yaw = e.heading(e.length()) + (s.reverse ? std::numbers::pi : 0.0);
    }
  }
  if (end_yaw) turned += std::abs(wrap_pi(*end_yaw - yaw));
  return turned;
}

std::vector<DriveStep> plan_smooth_drive_to_heading(const Eigen::Vector3d& start, double start_yaw,
                                                    const std::vector<Eigen::Vector3d>& vertices,
                                                    double end_yaw, const SmoothDriveOptions& o,
                                                    const DriveCurveCheck& curve_ok,
                                                    const DriveCurveCheck& line_ok,
                                                    const DriveStartMotion& motion) {
  std::vector<DriveStep> best = plan_smooth_drive(start, start_yaw, vertices, o, curve_ok, motion);
  if (!o.end_heading || vertices.empty()) return best;
  double best_turn = turn_in_place_rad(best, start_yaw, end_yaw);
  if (best_turn < 1e-3) return best;
  const Eigen::Vector3d goal = vertices.back();
  const Eigen::Vector3d back(std::cos(end_yaw), std::sin(end_yaw), 0.0);
  // The vertex the approach leaves from: the last one at least a move away from the goal
  // (the start if none is); the vertices after it are replaced by the approach and the goal.
  std::size_t kept = vertices.size() - 1;
  while (kept > 0 && (vertices[kept - 1] - goal).head<2>().norm() < kMinMoveM) --kept;
  const Eigen::Vector3d from = kept > 0 ? vertices[kept - 1] : start;
  for (const double length : {0.5, 1.0, 0.25}) {
    const Eigen::Vector3d approach = goal - length * back;
    // Both new lines must be drivable (the planner checked only the lines it found).
    if (!line_ok(sample_element(line(from, approach), kSampleM)) ||
        !line_ok(sample_element(line(approach, goal), kSampleM)))
      continue;
    std::vector<Eigen::Vector3d> with(vertices.begin(), vertices.begin() + kept);
    with.push_back(approach);
    with.push_back(goal);
    std::vector<DriveStep> steps = plan_smooth_drive(start, start_yaw, with, o, curve_ok, motion);
    const double turn = turn_in_place_rad(steps, start_yaw, end_yaw);
    if (turn < best_turn - 1e-3) {
      best = std::move(steps);
      best_turn = turn;
    }
  }
  return best;
}

}  // namespace tabv::algorithms
