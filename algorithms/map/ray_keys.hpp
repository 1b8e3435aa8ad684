#pragma once
// OctoMap's voxel keys and ray traversal, re-implemented without the tree so the dense grid
// visits exactly the keys an octomap::OcTree of the same resolution would.
//
// Mirrors OctoMap 1.9 (OcTreeBaseImpl.h/.hxx): key = floor(coord / res) + 32768
// (coordToKeyChecked) and computeRayKeys (Amanatides & Woo 3-D DDA), with the same float /
// double mix of arithmetic, so that the keys agree bit for bit (tests/algorithms/
// ray_keys_test.cpp compares both on random rays). The grid's walk (trace_indices) keeps the
// DDA state in registers and steps a linear index: ~0.16 us per 3.5 m ray against ~0.35 us
// for computeRayKeys (tests/bench/bench_map.cpp, BM_RayKeys).

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "algorithms/map/key_box.hpp"

namespace tabv::algorithms {

/// Key arithmetic of an octomap::OcTree of one resolution (tree depth 16).
class RayKeyTracer {
 public:
  static constexpr int kTreeMaxVal = 32768;  ///< OcTreeBaseImpl::tree_max_val for depth 16

  /// `resolution_m` > 0 (checked by the owner, OccupancyGrid).
  explicit RayKeyTracer(double resolution_m)
      : resolution_(resolution_m), resolution_factor_(1.0 / resolution_m) {}

  [[nodiscard]] double resolution() const { return resolution_; }

  /// OcTreeBaseImpl::coordToKey(double): floor(coord / res) + 32768, unchecked.
  [[nodiscard]] int coord_to_key_unchecked(double coordinate) const {
    return static_cast<int>(std::floor(resolution_factor_ * coordinate)) + kTreeMaxVal;
  }

  /// OcTreeBaseImpl::coordToKeyChecked(point3d): nullopt outside the tree's key range.
  [[nodiscard]] std::optional<octomap::OcTreeKey> coord_to_key(const Eigen::Vector3f& p) const {
    octomap::OcTreeKey key;
    for (int i = 0; i < 3; ++i) {
      const int k = coord_to_key_unchecked(p[i]);
      if (k < 0 || k >= 2 * kTreeMaxVal) return std::nullopt;
      key[i] = static_cast<octomap::key_type>(k);
    }
    return key;
  }

  /// OcTreeBaseImpl::keyToCoord(key_type): the cell centre along one axis, metres.
  [[nodiscard]] double key_to_coord(int key) const {
    return (static_cast<double>(key - kTreeMaxVal) + 0.5) * resolution_;
  }

  /// OcTreeBaseImpl::keyToCoord(OcTreeKey): the cell centre as OctoMap's float point3d.
  [[nodiscard]] Eigen::Vector3f key_to_point(const octomap::OcTreeKey& key) const {
    return {static_cast<float>(key_to_coord(key[0])), static_cast<float>(key_to_coord(key[1])),
            static_cast<float>(key_to_coord(key[2]))};
  }

  /// The keys computeRayKeys(origin, end) returns, in the same order: the origin's cell first,
  /// then each cell the segment crosses, never the end's cell (empty if both share a cell).
  /// `visit(const OcTreeKey&)` returns false to stop early. With `clip`, only keys inside it
  /// are visited and the walk stops once it has left the box for good (the walk is monotone
  /// per axis, so a step past the box along the stepping direction never comes back).
  /// Returns false, visiting nothing, when origin or end lies outside the tree's key range
  /// (as computeRayKeys does).
  template <class Visit>
  bool trace(const Eigen::Vector3f& origin, const Eigen::Vector3f& end, Visit&& visit,
             const KeyBox* clip = nullptr) const;

  /// trace(origin, end, ..., &box) for a dense grid over `box` with linear index
  /// (key - box.min) . strides: visits the same cells as linear indices, tracking the index
  /// incrementally (the map's hot loop). `visit(std::int32_t)` returns nothing.
  template <class VisitIndex>
  bool trace_indices(const Eigen::Vector3f& origin, const Eigen::Vector3f& end, const KeyBox& box,
                     const std::int32_t (&strides)[3], VisitIndex&& visit) const;

  /// computeRayKeys equivalent collecting into `keys` (cleared first).
  bool compute_ray_keys(const Eigen::Vector3f& origin, const Eigen::Vector3f& end,
                        std::vector<octomap::OcTreeKey>& keys) const {
    keys.clear();
    return trace(origin, end, [&keys](const octomap::OcTreeKey& k) {
      keys.push_back(k);
      return true;
    });
  }

 private:
  /// The DDA's state after computeRayKeys' initialization phase.
  struct Walk {
    int step[3];
    double t_max[3];
    double t_delta[3];
    float length;

    /// computeRayKeys' choice of the axis to advance (ties go to the later axis).
    [[nodiscard]] int next_axis() const {
      if (t_max[0] < t_max[1]) return t_max[0] < t_max[2] ? 0 : 2;
      return t_max[1] < t_max[2] ? 1 : 2;
    }
    /// OctoMap's guard against discretization drift: past the segment's length.
    [[nodiscard]] bool past_end() const {
      return std::min(std::min(t_max[0], t_max[1]), t_max[2]) > length;
    }
  };

  /// Initialization exactly as computeRayKeys: float direction and length (point3d is float,
  /// Vector3::norm sums in float), double tMax / tDelta from the origin cell's faces.
  [[nodiscard]] Walk start_walk(const Eigen::Vector3f& origin, const Eigen::Vector3f& end,
                                const octomap::OcTreeKey& key_origin) const {
    Walk w;
    const float dx = end.x() - origin.x();
    const float dy = end.y() - origin.y();
    const float dz = end.z() - origin.z();
    w.length = static_cast<float>(std::sqrt(static_cast<double>(dx * dx + dy * dy + dz * dz)));
    const float direction[3] = {dx / w.length, dy / w.length, dz / w.length};
    for (int i = 0; i < 3; ++i) {
      w.step[i] = direction[i] > 0.0f ? 1 : (direction[i] < 0.0f ? -1 : 0);
      if (w.step[i] != 0) {
        double voxel_border = key_to_coord(key_origin[i]);
        voxel_border += static_cast<float>(w.step[i] * resolution_ * 0.5);
        w.t_max[i] = (voxel_border - origin[i]) / direction[i];
        w.t_delta[i] = resolution_ / std::fabs(direction[i]);
      } else {
        w.t_max[i] = std::numeric_limits<double>::max();
        w.t_delta[i] = std::numeric_limits<double>::max();
      }
    }
    return w;
  }

  double resolution_;
  double resolution_factor_;
};

template <class Visit>
bool RayKeyTracer::trace(const Eigen::Vector3f& origin, const Eigen::Vector3f& end, Visit&& visit,
                         const KeyBox* clip) const {
  const auto key_origin = coord_to_key(origin);
  const auto key_end = coord_to_key(end);
  if (!key_origin || !key_end) return false;
  if (*key_origin == *key_end) return true;  // same cell: no free cells

  octomap::OcTreeKey current = *key_origin;
  if ((clip == nullptr || clip->contains(current)) && !visit(current)) return true;
  Walk w = start_walk(origin, end, current);
  while (true) {
    const int dim = w.next_axis();
    current[dim] = static_cast<octomap::key_type>(current[dim] + w.step[dim]);
    w.t_max[dim] += w.t_delta[dim];
    if (current == *key_end || w.past_end()) break;
    if (clip != nullptr) {
      if ((w.step[dim] > 0 && current[dim] > clip->max[dim]) ||
          (w.step[dim] < 0 && current[dim] < clip->min[dim]))
        break;  // left the box for good
      if (!clip->contains(current)) continue;
    }
    if (!visit(current)) break;
  }
  return true;
}

template <class VisitIndex>
bool RayKeyTracer::trace_indices(const Eigen::Vector3f& origin, const Eigen::Vector3f& end,
                                 const KeyBox& box, const std::int32_t (&strides)[3],
                                 VisitIndex&& visit) const {
  auto index_of = [&](const octomap::OcTreeKey& k) {
    return (k[0] - box.min[0]) * strides[0] + (k[1] - box.min[1]) * strides[1] +
           (k[2] - box.min[2]) * strides[2];
  };
  const auto key_origin = coord_to_key(origin);
  if (!key_origin) return false;
  if (!box.contains(*key_origin)) {  // rare: the slow, general walk
    return trace(
        origin, end,
        [&](const octomap::OcTreeKey& k) {
          visit(index_of(k));
          return true;
        },
        &box);
  }
  const auto key_end = coord_to_key(end);
  if (!key_end) return false;
  if (*key_origin == *key_end) return true;

  // From inside the box, the walk stays inside until a step along an axis leaves it, after
  // which it never returns: per axis, count the steps left before the box's face. Inside,
  // key == end <=> index == end's index. The walk state lives in scalars (registers), with
  // computeRayKeys' axis choice and tie rule spelled out per branch.
  std::int32_t index = index_of(*key_origin);
  visit(index);
  const std::int32_t end_index = box.contains(*key_end) ? index_of(*key_end) : -1;
  const Walk w = start_walk(origin, end, *key_origin);
  auto steps_left = [&](int axis) {
    const int k = (*key_origin)[axis];
    return w.step[axis] > 0 ? box.max[axis] - k : (w.step[axis] < 0 ? k - box.min[axis] : 1 << 30);
  };
  int left_x = steps_left(0), left_y = steps_left(1), left_z = steps_left(2);
  const std::int32_t di_x = w.step[0] * strides[0], di_y = w.step[1] * strides[1],
                     di_z = w.step[2] * strides[2];
  double tx = w.t_max[0], ty = w.t_max[1], tz = w.t_max[2];
  const double dtx = w.t_delta[0], dty = w.t_delta[1], dtz = w.t_delta[2];
  const double length = w.length;
  while (true) {
    if (tx < ty && tx < tz) {
      if (--left_x < 0) break;
      index += di_x;
      tx += dtx;
    } else if (!(tx < ty) && ty < tz) {
      if (--left_y < 0) break;
      index += di_y;
      ty += dty;
    } else {
      if (--left_z < 0) break;
      index += di_z;
      tz += dtz;
    }
    if (index == end_index || std::min(std::min(tx, ty), tz) > length) break;
    visit(index);
  }
  return true;
}

}  // namespace tabv::algorithms
