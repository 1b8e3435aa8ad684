#include "algorithms/viewpoint/viewpoint.hpp"

#include <cmath>

namespace tabv::algorithms {

const char* to_string(Strategy s) { return s == Strategy::kAerial ? "AS" : "HS"; }

ViewPose mean_pose(std::span<const Viewpoint> viewpoints) {
  ViewPose mean;
  if (viewpoints.empty()) return mean;
  double s = 0.0;
  double c = 0.0;
  for (const Viewpoint& v : viewpoints) {
    mean.position += v.position;
    s += std::sin(v.yaw_rad);
    c += std::cos(v.yaw_rad);
  }
  mean.position /= static_cast<double>(viewpoints.size());
  // Circular mean: the plain mean of +179 deg and -179 deg would point backwards.
  mean.yaw_rad = (s == 0.0 && c == 0.0) ? viewpoints.front().yaw_rad : std::atan2(s, c);
  return mean;
}

void update_means(ViewpointGroup& group) {
  group.mean_as = mean_pose(group.as);
  group.mean_hs = mean_pose(group.hs);
  std::vector<Viewpoint> all(group.as);
  all.insert(all.end(), group.hs.begin(), group.hs.end());
  group.mean = mean_pose(all);
}

}  // namespace tabv::algorithms
