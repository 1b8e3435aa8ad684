#pragma once
// The scene's preset path (Fig. 8(c), Supp. 8.3): followed before the budgets start, with the
// explorer off and sensing on.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "vehicle/command.hpp"

namespace tabv::harness {

// Follows the scene's preset path (Fig. 8(c), Supp. 8.3) at a constant speed: a carrot moving
// along the polyline; the explorer is off meanwhile.
class PresetFollower {
 public:
  PresetFollower(std::vector<Eigen::Vector3d> points, vehicle::Modality mode, double speed)
      : points_(std::move(points)), mode_(mode), speed_(speed) {
    for (std::size_t i = 1; i < points_.size(); ++i)
      length_ += (points_[i] - points_[i - 1]).norm();
  }
  [[nodiscard]] bool done(double t) const { return t * speed_ >= length_ + 1.0; }
  [[nodiscard]] vehicle::Command command(double t) const {
    double s = std::min(t * speed_, length_);
    for (std::size_t i = 1; i < points_.size(); ++i) {
      const Eigen::Vector3d d = points_[i] - points_[i - 1];
      const double len = d.norm();
      if (s <= len || i + 1 == points_.size()) {
        vehicle::Command c;
        c.mode = mode_;
        c.position = points_[i - 1] + d * (len > 0 ? std::min(1.0, s / len) : 0.0);
        c.velocity = (t * speed_ < length_ && len > 0) ? Eigen::Vector3d(d / len * speed_)
                                                       : Eigen::Vector3d::Zero();
        c.yaw = std::atan2(d.y(), d.x());
        return c;
      }
      s -= len;
    }
    return vehicle::Command::hold(mode_, points_.back(), 0.0);
  }

 private:
  std::vector<Eigen::Vector3d> points_;
  vehicle::Modality mode_;
  double speed_;
  double length_ = 0;
};

}  // namespace tabv::harness
