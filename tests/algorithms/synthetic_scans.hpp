#pragma once
// Analytic scans for map and frontier tests and the map benchmark: a closed box room with
// solid axis-aligned boxes inside (interior walls, furniture), ray-cast exactly by slabs.
// No Bullet: algorithms/ tests stay independent of the world engines.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "vehicle/model.hpp"

namespace tabv::test {

struct BoxWorld {
  Eigen::AlignedBox3d room;                 ///< rays start inside and hit its inner faces
  std::vector<Eigen::AlignedBox3d> solids;  ///< opaque boxes inside the room

  /// Distance along unit `dir` from `origin` to the first surface; +inf if none.
  [[nodiscard]] double cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir) const {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    double best = kInf;
    // Leaving the room: the nearest exit plane.
    for (int i = 0; i < 3; ++i) {
      if (dir[i] > 0) best = std::min(best, (room.max()[i] - origin[i]) / dir[i]);
      if (dir[i] < 0) best = std::min(best, (room.min()[i] - origin[i]) / dir[i]);
    }
    for (const auto& s : solids) {
      double t0 = 0.0, t1 = kInf;
      bool miss = false;
      for (int i = 0; i < 3 && !miss; ++i) {
        if (dir[i] == 0.0) {
          miss = origin[i] < s.min()[i] || origin[i] > s.max()[i];
          continue;
        }
        double a = (s.min()[i] - origin[i]) / dir[i];
        double b = (s.max()[i] - origin[i]) / dir[i];
        if (a > b) std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
        miss = t0 > t1;
      }
      if (!miss) best = std::min(best, t0);
    }
    return best;
  }

  /// `model`'s rays from `sensor_pose`: hits within max range, otherwise misses ending at max
  /// range (hit = 0), as a RangeSensorEngine returns them.
  [[nodiscard]] vehicle::Scan scan(const Eigen::Isometry3d& sensor_pose,
                                   const vehicle::SensorModel& model) const {
    vehicle::Scan s;
    s.sensor_pose = sensor_pose;
    s.max_range_m = static_cast<float>(model.max_range_m);
    const Eigen::Vector3d origin = sensor_pose.translation();
    for (const Eigen::Vector3f& d : vehicle::ray_directions(model)) {
      const Eigen::Vector3d dir = (sensor_pose.linear() * d.cast<double>()).normalized();
      const double t = cast(origin, dir);
      const bool hit = t <= model.max_range_m;
      s.endpoints.push_back((origin + dir * (hit ? t : model.max_range_m)).cast<float>());
      s.hit.push_back(hit ? 1 : 0);
    }
    return s;
  }
};

/// A sensor pose at `position` looking along yaw (about z) and pitch (positive = down).
inline Eigen::Isometry3d sensor_pose(const Eigen::Vector3d& position, double yaw_rad,
                                     double pitch_rad = 0.0) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = position;
  pose.linear() = (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()))
                      .toRotationMatrix();
  return pose;
}

/// An office-like test room: 6 x 5 x 2.5 m with an interior wall (door gap) and a table.
inline BoxWorld small_office() {
  BoxWorld w;
  w.room = Eigen::AlignedBox3d(Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(6.03, 5.01, 2.47));
  w.solids.emplace_back(Eigen::Vector3d(2.96, 0.0, 0.0), Eigen::Vector3d(3.12, 3.4, 2.47));
  w.solids.emplace_back(Eigen::Vector3d(4.2, 3.6, 0.0), Eigen::Vector3d(5.3, 4.4, 0.74));
  return w;
}

}  // namespace tabv::test
