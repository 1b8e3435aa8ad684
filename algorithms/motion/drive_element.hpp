#pragma once
// One element of a terrestrial drive: a straight line or a circular arc in the horizontal
// plane (height interpolated linearly along it). A drive is a chain of elements whose
// headings join without a kink, which a two-wheeled vehicle can follow at speed (Sec. VI:
// the back end's rolling trajectory is smooth and nonholonomic).

#include <Eigen/Core>
#include <cmath>

namespace tabv::algorithms {

struct DriveElement {
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero(), p1 = Eigen::Vector3d::Zero();
  /// 0 for a line; else the arc's radius, m, about `center`, starting at angle `angle0`
  /// (of p0 about the centre) and sweeping `sweep` rad (> 0 counter-clockwise: a left turn).
  double radius = 0.0;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double angle0 = 0.0, sweep = 0.0;

  [[nodiscard]] bool is_arc() const { return radius > 0.0; }
  [[nodiscard]] double length() const {
    return is_arc() ? radius * std::abs(sweep) : (p1 - p0).head<2>().norm();
  }
  /// The point at distance s along the element (0 <= s <= length()).
  [[nodiscard]] Eigen::Vector3d at(double s) const {
    const double L = length();
    const double f = L > 0 ? s / L : 1.0;
    const double z = p0.z() + f * (p1.z() - p0.z());
    if (!is_arc()) return {p0.x() + f * (p1.x() - p0.x()), p0.y() + f * (p1.y() - p0.y()), z};
    const double a = angle0 + f * sweep;
    return {center.x() + radius * std::cos(a), center.y() + radius * std::sin(a), z};
  }
  /// The heading (direction of motion, rad) at distance s.
  [[nodiscard]] double heading(double s) const {
    if (!is_arc()) return std::atan2(p1.y() - p0.y(), p1.x() - p0.x());
    const double L = length();
    const double a = angle0 + (L > 0 ? s / L : 1.0) * sweep;
    return a + (sweep > 0 ? 1.0 : -1.0) * 1.5707963267948966;
  }
  /// Signed curvature, 1/m (> 0 turning left).
  [[nodiscard]] double curvature() const {
    return is_arc() ? (sweep > 0 ? 1.0 : -1.0) / radius : 0.0;
  }
};

}  // namespace tabv::algorithms
