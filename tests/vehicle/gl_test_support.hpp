#pragma once
// Shared by the GL engine tests (gl_depth_engine_test, gl_vs_bullet_test): poses, a furnished
// box room, and the cross-engine comparison with its silhouette exclusion.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>
#include "scenarios/scene_loader.hpp"
#include "scenarios/world.hpp"
#include "support/box_room.hpp"
#include "vehicle/bullet_ray_engine.hpp"
#include "vehicle/model.hpp"
#include "vehicle/gl_depth_engine.hpp"

namespace tabv::vehicle::gltest {

using scenarios::TriangleMesh;

inline constexpr double kPi = std::numbers::pi;

/// Pose of a sensor at `p` with yaw about z, then pitch (positive looks down) about y.
inline Eigen::Isometry3d pose(const Eigen::Vector3d& p, double yaw_deg, double pitch_deg = 0.0,
                       double roll_deg = 0.0) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = p;
  t.linear() = (Eigen::AngleAxisd(yaw_deg * kPi / 180, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch_deg * kPi / 180, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll_deg * kPi / 180, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return t;
}

inline void append(TriangleMesh& to, const TriangleMesh& from) {
  const int offset = static_cast<int>(to.vertices.size());
  to.vertices.insert(to.vertices.end(), from.vertices.begin(), from.vertices.end());
  for (const auto& t : from.triangles) to.triangles.emplace_back(t.array() + offset);
}

/// A 6 x 5 x 2.5 m room with three boxes that break every symmetry (left/right, up/down).
inline TriangleMesh furnished_room() {
  TriangleMesh m = test::box_room({0, 0, 0}, {6, 5, 2.5});
  append(m, test::box_room({2.0, 3.2, 0.0}, {2.8, 4.0, 1.6}));  // tall box on the left of +x
  append(m, test::box_room({3.5, 0.6, 0.0}, {4.5, 1.4, 0.7}));  // low box on the right
  append(m, test::box_room({4.8, 2.0, 1.9}, {5.6, 3.0, 2.5}));  // a beam under the ceiling
  return m;
}

/// Brute-force closest crossing of the ray o + t d (t > 0) with any triangle, either face
/// (Moeller-Trumbore in double): the independent answer of the analytic tests.
inline std::optional<double> brute_force_distance(const TriangleMesh& mesh, const Eigen::Vector3d& o,
                                           const Eigen::Vector3d& d) {
  std::optional<double> best;
  for (const auto& tri : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[tri[0]];
    const Eigen::Vector3d e1 = mesh.vertices[tri[1]] - a;
    const Eigen::Vector3d e2 = mesh.vertices[tri[2]] - a;
    const Eigen::Vector3d p = d.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-12) continue;
    const Eigen::Vector3d s = o - a;
    const double u = s.dot(p) / det;
    if (u < 0 || u > 1) continue;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = d.dot(q) / det;
    if (v < 0 || u + v > 1) continue;
    const double t = e2.dot(q) / det;
    if (t > 1e-9 && (!best || t < *best)) best = t;
  }
  return best;
}

/// Distance from the scan's origin to each endpoint.
inline std::vector<double> distances(const Scan& scan) {
  std::vector<double> out;
  const Eigen::Vector3d o = scan.sensor_pose.translation();
  for (const auto& e : scan.endpoints) out.push_back((e.cast<double>() - o).norm());
  return out;
}

/// Rays next to a silhouette, where rasterisation and ray casting may legitimately pick
/// different surfaces. Issue 2 / the brief: exclude rays whose neighbouring reference rays
/// differ in hit flag or by more than 5 cm. Taken literally, the 5 cm also excludes smooth
/// walls seen at a grazing angle (at the voxel-matched 1.6 deg step neighbouring rays there
/// land dm apart: 28% of all rays were excluded), so the distance part is applied to the
/// depth profile's kinks instead: a ray is a kink when the second difference of reference
/// distances along its row, column or a diagonal exceeds 5 cm, and excluded when it or an
/// 8-neighbour is a kink or an 8-neighbour differs in hit flag. Every real silhouette is a
/// kink on both of its sides, so this excludes every ray the literal rule must, and fewer
/// smooth ones: the comparison is stricter. Rays whose reference or tested distance lies
/// within 1 cm of max range (for a hit) are excluded too (the range sphere is a silhouette of its
/// own: 24-bit depth may put such a surface on either side of it).
inline std::vector<bool> near_silhouette(const SensorModel& m, const std::vector<double>& ref_d,
                                  const std::vector<std::uint8_t>& ref_hit,
                                  const std::vector<double>& test_d,
                                  const std::vector<std::uint8_t>& test_hit) {
  const auto at = [&](int r, int c) { return static_cast<std::size_t>(r) * m.columns + c; };
  const auto inside = [&](int r, int c) { return r >= 0 && r < m.rows && c >= 0 && c < m.columns; };
  std::vector<bool> kink(ref_d.size(), false);
  const int steps[4][2] = {{0, 1}, {1, 0}, {1, 1}, {1, -1}};
  for (int r = 0; r < m.rows; ++r)
    for (int c = 0; c < m.columns; ++c)
      for (const auto& s : steps) {
        if (!inside(r - s[0], c - s[1]) || !inside(r + s[0], c + s[1])) continue;
        const double second =
            ref_d[at(r - s[0], c - s[1])] + ref_d[at(r + s[0], c + s[1])] - 2.0 * ref_d[at(r, c)];
        if (std::abs(second) > 0.05) kink[at(r, c)] = true;
      }
  std::vector<bool> out(ref_d.size(), false);
  for (int r = 0; r < m.rows; ++r)
    for (int c = 0; c < m.columns; ++c) {
      const std::size_t i = at(r, c);
      bool edge = (ref_hit[i] && std::abs(ref_d[i] - m.max_range_m) < 0.01) ||
                  (test_hit[i] && std::abs(test_d[i] - m.max_range_m) < 0.01);
      for (int dr = -1; dr <= 1 && !edge; ++dr)
        for (int dc = -1; dc <= 1 && !edge; ++dc) {
          if (!inside(r + dr, c + dc)) continue;
          const std::size_t j = at(r + dr, c + dc);
          edge = kink[j] || ref_hit[j] != ref_hit[i];
        }
      out[i] = edge;
    }
  return out;
}

struct Agreement {
  int compared = 0;  ///< rays away from silhouettes
  int excluded = 0;  ///< rays next to a silhouette
  int both_hit = 0;
  int flag_mismatch = 0;   ///< hit in one engine, miss in the other
  double max_error_m = 0;  ///< largest distance difference where both hit
};

/// Over every ray, silhouettes included (reported, not asserted): rays whose hit flags
/// differ, and rays where both hit more than 1 cm apart.
struct Disagreement {
  int rays = 0;
  int flag_mismatch = 0;
  int beyond_1cm = 0;
};

inline void count_all(const Scan& ref, const Scan& test, Disagreement& d) {
  const auto ref_d = distances(ref);
  const auto test_d = distances(test);
  for (std::size_t i = 0; i < ref_d.size(); ++i) {
    ++d.rays;
    if (ref.hit[i] != test.hit[i])
      ++d.flag_mismatch;
    else if (ref.hit[i] && std::abs(ref_d[i] - test_d[i]) > 0.01)
      ++d.beyond_1cm;
  }
}

inline Agreement compare(const SensorModel& m, const Scan& ref, const Scan& test) {
  const auto ref_d = distances(ref);
  const auto test_d = distances(test);
  const auto skip = near_silhouette(m, ref_d, ref.hit, test_d, test.hit);
  Agreement a;
  for (std::size_t i = 0; i < ref_d.size(); ++i) {
    if (skip[i]) {
      ++a.excluded;
      continue;
    }
    ++a.compared;
    if (ref.hit[i] != test.hit[i]) {
      ++a.flag_mismatch;
    } else if (ref.hit[i]) {
      ++a.both_hit;
      a.max_error_m = std::max(a.max_error_m, std::abs(ref_d[i] - test_d[i]));
    }
  }
  return a;
}

/// Distance from `o` inside the box [lo, hi] along the unit direction `d` to its first wall.
inline double box_wall_distance(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  double t = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (d[k] > 1e-12) t = std::min(t, (hi[k] - o[k]) / d[k]);
    if (d[k] < -1e-12) t = std::min(t, (lo[k] - o[k]) / d[k]);
  }
  return t;
}

}  // namespace tabv::vehicle::gltest
