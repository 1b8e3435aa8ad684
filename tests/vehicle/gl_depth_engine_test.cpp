// The GL depth engine against analytic geometry (a box room, brute-force ray-triangle
// intersection) and against the reference Bullet engine in several scenes (issue 2: the
// same hits and misses away from silhouettes, every distance within 1 cm where both hit),
// for the pinhole depth camera and the spherical LiDAR and Livox (cube-face renders).

#include "vehicle/gl_depth_engine.hpp"

#include <gtest/gtest.h>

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
#include "vehicle/gl_cube_rays.hpp"
#include "vehicle/gl_face_culling.hpp"
#include "vehicle/model.hpp"

namespace tabv::vehicle {
namespace {

using scenarios::TriangleMesh;

constexpr double kPi = std::numbers::pi;

/// Pose of a sensor at `p` with yaw about z, then pitch (positive looks down) about y.
Eigen::Isometry3d pose(const Eigen::Vector3d& p, double yaw_deg, double pitch_deg = 0.0,
                       double roll_deg = 0.0) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = p;
  t.linear() = (Eigen::AngleAxisd(yaw_deg * kPi / 180, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch_deg * kPi / 180, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll_deg * kPi / 180, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return t;
}

void append(TriangleMesh& to, const TriangleMesh& from) {
  const int offset = static_cast<int>(to.vertices.size());
  to.vertices.insert(to.vertices.end(), from.vertices.begin(), from.vertices.end());
  for (const auto& t : from.triangles) to.triangles.emplace_back(t.array() + offset);
}

/// A 6 x 5 x 2.5 m room with three boxes that break every symmetry (left/right, up/down).
TriangleMesh furnished_room() {
  TriangleMesh m = test::box_room({0, 0, 0}, {6, 5, 2.5});
  append(m, test::box_room({2.0, 3.2, 0.0}, {2.8, 4.0, 1.6}));  // tall box on the left of +x
  append(m, test::box_room({3.5, 0.6, 0.0}, {4.5, 1.4, 0.7}));  // low box on the right
  append(m, test::box_room({4.8, 2.0, 1.9}, {5.6, 3.0, 2.5}));  // a beam under the ceiling
  return m;
}

/// Brute-force closest crossing of the ray o + t d (t > 0) with any triangle, either face
/// (Moeller-Trumbore in double): the independent answer of the analytic tests.
std::optional<double> brute_force_distance(const TriangleMesh& mesh, const Eigen::Vector3d& o,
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
std::vector<double> distances(const Scan& scan) {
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
std::vector<bool> near_silhouette(const SensorModel& m, const std::vector<double>& ref_d,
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

void count_all(const Scan& ref, const Scan& test, Disagreement& d) {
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

Agreement compare(const SensorModel& m, const Scan& ref, const Scan& test) {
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

// ---------------------------------------------------------------------------------------
// The GL engine alone, against analytic answers.

TEST(GlDepthEngineTest, RayLengthsMatchAnalyticDistancesInABoxRoom) {
  const Eigen::Vector3d lo(0, 0, 0), hi(4, 3, 2.5);
  GlDepthEngine engine(test::box_room(lo, hi));
  SensorModel model = sensor_by_name("depth");
  model.max_range_m = 10.0;  // every ray hits a wall
  const auto dirs = ray_directions(model);
  for (const auto& p :
       {pose({2, 1.5, 1.2}, 0), pose({1, 1, 1}, 37, 20), pose({3.5, 2, 2}, 200, -30)}) {
    const Scan scan = engine.scan(p, model);
    ASSERT_EQ(scan.size(), dirs.size());
    const Eigen::Vector3d o = p.translation();
    for (std::size_t i = 0; i < dirs.size(); ++i) {
      const Eigen::Vector3d d = p.linear() * dirs[i].cast<double>();
      double t = std::numeric_limits<double>::infinity();  // analytic: the first wall plane
      for (int k = 0; k < 3; ++k) {
        if (d[k] > 1e-12) t = std::min(t, (hi[k] - o[k]) / d[k]);
        if (d[k] < -1e-12) t = std::min(t, (lo[k] - o[k]) / d[k]);
      }
      ASSERT_EQ(scan.hit[i], 1) << "ray " << i;
      const Eigen::Vector3d expected = o + t * d;
      EXPECT_LT((scan.endpoints[i].cast<double>() - expected).norm(), 1e-3) << "ray " << i;
    }
  }
}

TEST(GlDepthEngineTest, RangeIsASphereNotAPlane) {
  // A wall 3.3 m ahead: the central rays reach it within 3.5 m, the outer ones (3.3 / cos)
  // would only reach it beyond 3.5 m and must be misses ending exactly at max range.
  GlDepthEngine engine(test::box_room({0, -20, -20}, {3.3, 20, 20}));
  const SensorModel model = sensor_by_name("depth");
  const auto dirs = ray_directions(model);
  const Scan scan = engine.scan(pose({0, 0, 0}, 0), model);
  int hits = 0, misses = 0;
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const double along = 3.3 / dirs[i].x();
    const double got = scan.endpoints[i].cast<double>().norm();
    if (std::abs(along - model.max_range_m) < 0.01) continue;  // on the sphere itself
    if (along < model.max_range_m) {
      ++hits;
      EXPECT_EQ(scan.hit[i], 1) << "ray " << i;
      EXPECT_NEAR(got, along, 1e-3) << "ray " << i;
    } else {
      ++misses;
      EXPECT_EQ(scan.hit[i], 0) << "ray " << i;
      EXPECT_NEAR(got, model.max_range_m, 1e-5) << "ray " << i;
      EXPECT_LT((scan.endpoints[i] / static_cast<float>(got) - dirs[i]).norm(), 1e-5);
    }
  }
  EXPECT_GT(hits, 100);
  EXPECT_GT(misses, 100);
}

/// The three sensors of sensor_by_name, aerial and ground (for_modality) variants.
std::vector<SensorModel> every_sensor() {
  std::vector<SensorModel> out;
  for (const char* name : {"depth", "lidar", "livox"}) {
    out.push_back(sensor_by_name(name));
    out.push_back(for_modality(out.back(), Modality::kTerrestrial));
  }
  return out;
}

/// The Scan's distances checked against brute-force crossings of ray_directions(model) with
/// `room` away from silhouettes (pinhole: 1 mm; spherical: exact crossings, 0.1 mm), and every
/// endpoint on its ray. Returns the rays compared.
int expect_matches_brute_force(const TriangleMesh& room, const SensorModel& model,
                               const Eigen::Isometry3d& p, const Scan& scan) {
  const auto dirs = ray_directions(model);
  EXPECT_EQ(scan.size(), dirs.size()) << model.name;
  if (scan.size() != dirs.size()) return 0;
  std::vector<double> ref_d(dirs.size());
  std::vector<std::uint8_t> ref_hit(dirs.size());
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const auto t = brute_force_distance(room, p.translation(), p.linear() * dirs[i].cast<double>());
    ref_hit[i] = t && *t <= model.max_range_m;
    ref_d[i] = ref_hit[i] ? *t : model.max_range_m;
  }
  const double tolerance = model.projection == Projection::kPinhole ? 1e-3 : 1e-4;
  const auto test_d = distances(scan);
  const auto skip = near_silhouette(model, ref_d, ref_hit, test_d, scan.hit);
  int compared = 0;
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const Eigen::Vector3f dir_world = (p.linear() * dirs[i].cast<double>()).cast<float>();
    const Eigen::Vector3f offset = scan.endpoints[i] - p.translation().cast<float>();
    EXPECT_LT((offset.normalized() - dir_world).norm(), 1e-5) << model.name << " ray " << i;
    if (skip[i]) continue;
    ++compared;
    EXPECT_EQ(scan.hit[i], ref_hit[i]) << model.name << " ray " << i;
    EXPECT_NEAR(test_d[i], ref_d[i], tolerance) << model.name << " ray " << i;
  }
  return compared;
}

TEST(GlDepthEngineTest, KeepsTheRayOrderOfRayDirectionsForAnyPose) {
  // Asymmetric furniture: a flipped row or column would put the boxes on the wrong rays.
  const TriangleMesh room = furnished_room();
  GlDepthEngine engine(room);
  std::vector<SensorModel> models = every_sensor();
  models.erase(models.begin() + 1);  // the ground depth camera: too few rays off silhouettes
  for (const SensorModel& model : models)
    for (const auto& p : {pose({0.8, 2.5, 1.0}, 0), pose({1.0, 1.0, 1.5}, 30, 25, 10),
                          pose({5.0, 4.2, 1.2}, -120, -15), pose({3.0, 2.5, 2.2}, 90, 60)}) {
      const int compared = expect_matches_brute_force(room, model, p, engine.scan(p, model));
      EXPECT_GT(compared, model.ray_count() / 2) << model.name;
    }
}

TEST(GlDepthEngineTest, SphericalRayLengthsMatchAnalyticDistancesInABoxRoom) {
  // Every ray of the LiDAR and the Livox hits a wall, floor or ceiling: exact plane
  // crossings, so the endpoints agree with the analytic ones to float rounding, at grazing
  // angles included (the floor 1.2 m below is met at 4-9 m by the lowest rows).
  const Eigen::Vector3d lo(0, 0, 0), hi(12, 9, 2.5);
  GlDepthEngine engine(test::box_room(lo, hi));
  for (SensorModel model : every_sensor()) {
    if (model.projection == Projection::kPinhole) continue;
    model.max_range_m = 20.0;
    const auto dirs = ray_directions(model);
    for (const auto& p :
         {pose({6, 4.5, 1.2}, 0), pose({1, 1, 1}, 37, 20), pose({11, 8, 2}, 200, -30, 5)}) {
      const Scan scan = engine.scan(p, model);
      ASSERT_EQ(scan.size(), dirs.size());
      const Eigen::Vector3d o = p.translation();
      double worst = 0.0;
      for (std::size_t i = 0; i < dirs.size(); ++i) {
        const Eigen::Vector3d d = p.linear() * dirs[i].cast<double>();
        double t = std::numeric_limits<double>::infinity();  // analytic: the first wall plane
        for (int k = 0; k < 3; ++k) {
          if (d[k] > 1e-12) t = std::min(t, (hi[k] - o[k]) / d[k]);
          if (d[k] < -1e-12) t = std::min(t, (lo[k] - o[k]) / d[k]);
        }
        ASSERT_EQ(scan.hit[i], 1) << model.name << " ray " << i;
        worst = std::max(worst, (scan.endpoints[i].cast<double>() - (o + t * d)).norm());
      }
      EXPECT_LT(worst, 1e-5) << model.name << " rows " << model.rows;
    }
  }
}

TEST(GlDepthEngineTest, SphericalRangeIsASphere) {
  // A square room of half-width 0.75 x max range around the sensor: rays towards the walls'
  // middles hit within range, rays towards the corners reach the walls only beyond it and
  // must be misses ending exactly at max range.
  for (const char* name : {"lidar", "livox"}) {
    const SensorModel model = sensor_by_name(name);
    const double half = 0.75 * model.max_range_m;
    GlDepthEngine engine(test::box_room({-half, -half, -20}, {half, half, 20}));
    const auto dirs = ray_directions(model);
    const Scan scan = engine.scan(pose({0, 0, 0}, 0), model);
    int hits = 0, misses = 0;
    for (std::size_t i = 0; i < dirs.size(); ++i) {
      const double along = half / std::max(std::abs(dirs[i].x()), std::abs(dirs[i].y()));
      const double got = scan.endpoints[i].cast<double>().norm();
      if (std::abs(along - model.max_range_m) < 1e-4) continue;  // on the sphere itself
      if (along < model.max_range_m) {
        ++hits;
        EXPECT_EQ(scan.hit[i], 1) << name << " ray " << i;
        EXPECT_NEAR(got, along, 1e-5) << name << " ray " << i;
      } else {
        ++misses;
        EXPECT_EQ(scan.hit[i], 0) << name << " ray " << i;
        EXPECT_NEAR(got, model.max_range_m, 1e-5) << name << " ray " << i;
        EXPECT_LT((scan.endpoints[i] / static_cast<float>(got) - dirs[i]).norm(), 1e-5);
      }
    }
    EXPECT_GT(hits, 1000) << name;
    EXPECT_GT(misses, 1000) << name;
  }
}

TEST(GlDepthEngineTest, SwitchesBetweenModalityModelsAndResolutions) {
  const Eigen::Vector3d lo(0, 0, 0), hi(4, 3, 2.5);
  GlDepthEngine engine(test::box_room(lo, hi));
  const SensorModel aerial = sensor_by_name("depth");
  SensorModel fine = aerial;
  fine.columns = 160;
  fine.rows = 120;
  fine.max_range_m = 10.0;
  const SensorModel ground = for_modality(aerial, Modality::kTerrestrial);
  const Eigen::Isometry3d p = pose({0.5, 1.5, 1.25}, 0);  // 3.5 m from the far wall
  for (const SensorModel* m :
       std::vector<const SensorModel*>{&aerial, &ground, &fine, &aerial, &ground}) {
    const Scan scan = engine.scan(p, *m);
    const auto dirs = ray_directions(*m);
    ASSERT_EQ(scan.size(), dirs.size());
    const auto got = distances(scan);
    for (std::size_t i = 0; i < dirs.size(); ++i) {
      const Eigen::Vector3d d = dirs[i].cast<double>();
      // Facing +x at the room's mid height and width: the far wall, or a side wall.
      double t = 3.5 / d.x();
      if (d.y() > 1e-12) t = std::min(t, 1.5 / d.y());
      if (d.y() < -1e-12) t = std::min(t, -1.5 / d.y());
      if (d.z() > 1e-12) t = std::min(t, 1.25 / d.z());
      if (d.z() < -1e-12) t = std::min(t, -1.25 / d.z());
      if (std::abs(t - m->max_range_m) < 0.01) continue;
      const bool hit = t < m->max_range_m;
      ASSERT_EQ(scan.hit[i], hit ? 1 : 0) << m->columns << "x" << m->rows << " ray " << i;
      EXPECT_NEAR(got[i], hit ? t : m->max_range_m, 1e-3);
    }
  }
}

TEST(GlDepthEngineTest, AlternatesBetweenPinholeAndSphericalModels) {
  // One engine serving every sensor in turn (per-model constants rebuilt, one context reused
  // at different sizes) gives the same scans as an engine that only ever serves one:
  // spherical scans to the byte, pinhole ones with the same hits and endpoints within 1 mm
  // (llvmpipe's depth at a pixel moves by ~0.2 mm with the buffer size, which only grows;
  // the spherical crossings use no depth values).
  const TriangleMesh room = furnished_room();
  GlDepthEngine shared(room);
  const Eigen::Isometry3d p = pose({1.0, 1.0, 1.5}, 30, 25, 10);
  std::vector<Scan> alone;
  for (const SensorModel& m : every_sensor()) {
    GlDepthEngine own(room);
    alone.push_back(own.scan(p, m));
  }
  const std::vector<SensorModel> models = every_sensor();
  for (int round = 0; round < 2; ++round)
    for (std::size_t k = 0; k < models.size(); ++k) {
      const Scan s = shared.scan(p, models[k]);
      ASSERT_EQ(s.hit, alone[k].hit) << models[k].name << " rows " << models[k].rows;
      if (models[k].projection == Projection::kSpherical) {
        EXPECT_EQ(s.endpoints, alone[k].endpoints) << models[k].name << " rows " << models[k].rows;
        continue;
      }
      double worst = 0.0;
      for (std::size_t i = 0; i < s.size(); ++i)
        worst =
            std::max(worst, static_cast<double>((s.endpoints[i] - alone[k].endpoints[i]).norm()));
      EXPECT_LT(worst, 1e-3) << models[k].name << " rows " << models[k].rows;
    }
}

TEST(GlDepthEngineTest, SeesNothingWhenLookingAwayFromTheMesh) {
  GlDepthEngine engine(test::box_room({0, 0, 0}, {1, 1, 1}));
  for (const char* name : {"depth", "livox"}) {
    const SensorModel model = sensor_by_name(name);
    const Scan scan = engine.scan(pose({-2, 0.5, 0.5}, 180), model);
    const auto got = distances(scan);
    for (std::size_t i = 0; i < scan.size(); ++i) {
      EXPECT_EQ(scan.hit[i], 0) << name;
      EXPECT_NEAR(got[i], model.max_range_m, 1e-5) << name;
    }
  }
  // The LiDAR sees the box behind it: only the rays towards it hit.
  const SensorModel lidar = sensor_by_name("lidar");
  const Scan scan = engine.scan(pose({-2, 0.5, 0.5}, 180), lidar);
  const auto dirs = ray_directions(lidar);
  for (std::size_t i = 0; i < scan.size(); ++i)
    if (dirs[i].x() > -0.9f) EXPECT_EQ(scan.hit[i], 0) << "ray " << i;  // box: within 15 deg of -x
}

TEST(GlDepthEngineTest, SupportsEverySensorAndRefusesBadModels) {
  GlDepthEngine engine(test::box_room({0, 0, 0}, {1, 1, 1}));
  EXPECT_EQ(engine.name(), "gl");
  for (const SensorModel& m : every_sensor()) EXPECT_TRUE(engine.supports(m)) << m.name;
  SensorModel wide = sensor_by_name("depth");
  wide.h_fov_deg = 180.0;
  EXPECT_FALSE(engine.supports(wide));
  SensorModel empty = sensor_by_name("depth");
  empty.rows = 0;
  EXPECT_THROW((void)engine.scan(pose({0.5, 0.5, 0.5}, 0), empty), std::invalid_argument);
  SensorModel dome = sensor_by_name("lidar");
  dome.v_fov_deg = 180.0;  // pole to pole: the top and bottom faces too
  EXPECT_TRUE(engine.supports(dome));
  SensorModel beyond = dome;
  beyond.v_fov_deg = 181.0;
  EXPECT_FALSE(engine.supports(beyond));
  EXPECT_THROW((void)engine.scan(pose({0.5, 0.5, 0.5}, 0), beyond), std::invalid_argument);
  beyond = sensor_by_name("lidar");
  beyond.h_fov_deg = 361.0;
  EXPECT_FALSE(engine.supports(beyond));
  SensorModel fine = sensor_by_name("lidar");
  fine.columns = 36000;  // 0.01 deg: beyond 2048-pixel faces
  EXPECT_FALSE(engine.supports(fine));
  EXPECT_THROW(GlDepthEngine(test::box_room({0, 0, 0}, {1, 1, 1}), {.near_m = 0.0}),
               std::invalid_argument);
  EXPECT_THROW(GlDepthEngine(test::box_room({0, 0, 0}, {1, 1, 1}), {.spherical_oversampling = 0.5}),
               std::invalid_argument);
}

TEST(GlDepthEngineTest, SphericalDomeSeesEveryWall) {
  // A pole-to-pole LiDAR uses all six cube faces; in a box room every ray hits at the
  // analytic distance, the zenith and nadir rows included.
  const Eigen::Vector3d lo(0, 0, 0), hi(4, 3, 2.5);
  GlDepthEngine engine(test::box_room(lo, hi));
  SensorModel dome = sensor_by_name("lidar");
  dome.v_fov_deg = 180.0;
  dome.rows = 145;
  dome.max_range_m = 10.0;
  const auto dirs = ray_directions(dome);
  const Eigen::Isometry3d p = pose({1.5, 1.0, 1.0}, 10, 5, 3);
  const Scan scan = engine.scan(p, dome);
  const Eigen::Vector3d o = p.translation();
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const Eigen::Vector3d d = p.linear() * dirs[i].cast<double>();
    double t = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
      if (d[k] > 1e-12) t = std::min(t, (hi[k] - o[k]) / d[k]);
      if (d[k] < -1e-12) t = std::min(t, (lo[k] - o[k]) / d[k]);
    }
    ASSERT_EQ(scan.hit[i], 1) << "ray " << i;
    EXPECT_LT((scan.endpoints[i].cast<double>() - (o + t * d)).norm(), 1e-5) << "ray " << i;
  }
}

TEST(GlDepthEngineTest, EnginesInOneProcessDoNotDisturbEachOther) {
  // Each engine owns its context; scans interleaved in one thread, or run in two threads at
  // once (a sweep's worker threads), give the same bytes as a scan alone.
  for (const char* name : {"depth", "lidar"}) {
    GlDepthEngine small(test::box_room({0, 0, 0}, {4, 3, 2.5}));
    GlDepthEngine furnished(furnished_room());
    const SensorModel model = sensor_by_name(name);
    const Eigen::Isometry3d p = pose({1.0, 1.0, 1.5}, 30, 25);
    const Scan small_alone = small.scan(p, model);
    const Scan furnished_alone = furnished.scan(p, model);
    ASSERT_NE(small_alone.endpoints, furnished_alone.endpoints);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(small.scan(p, model).endpoints, small_alone.endpoints) << name;
      EXPECT_EQ(furnished.scan(p, model).endpoints, furnished_alone.endpoints) << name;
    }
    bool small_same = true, furnished_same = true;
    std::thread a([&] {
      for (int k = 0; k < 50; ++k)
        small_same &= small.scan(p, model).endpoints == small_alone.endpoints;
    });
    std::thread b([&] {
      for (int k = 0; k < 50; ++k)
        furnished_same &= furnished.scan(p, model).endpoints == furnished_alone.endpoints;
    });
    a.join();
    b.join();
    EXPECT_TRUE(small_same) << name;
    EXPECT_TRUE(furnished_same) << name;
  }
}

TEST(GlCubeRaysTest, LaysTheSensorsOnTheCubeFacesTheyNeed) {
  // The LiDAR's elevation band fits the four side faces (atan(tan 30 / cos 45) = 39.2 deg
  // at the face corners); the Livox needs the front face and a half face on either side;
  // every ray's 4 x 4 pixel block lies in its own face.
  struct Expect {
    const char* sensor;
    std::size_t faces;
    double half_height;  // of the image-plane box the rays cover (margin excluded)
  };
  const double band = std::tan(30.0 * kPi / 180) / std::cos(45.0 * kPi / 180);
  for (const Expect& e : {Expect{"lidar", 4, band}, Expect{"livox", 3, band}}) {
    const SensorModel m = sensor_by_name(e.sensor);
    const auto dirs = ray_directions(m);
    const double pitch = 0.02;
    const CubeRayLayout layout = layout_cube_rays(dirs, pitch);
    ASSERT_EQ(layout.faces.size(), e.faces) << e.sensor;
    ASSERT_EQ(layout.cell.size(), dirs.size());
    int width = 0;
    for (const CubeFaceView& f : layout.faces) {
      EXPECT_EQ(f.x_offset, width);
      width += f.width;
      // The band plus kCubeFaceMargin pixels (and at most two of rounding); the rays nearest
      // the corners lie up to a ray step (~0.02 rad) inside it.
      const double lowest = -e.half_height - kCubeFaceMargin * pitch;
      EXPECT_GE(f.bottom, lowest - 1e-9) << e.sensor;
      EXPECT_LT(f.bottom, lowest + 0.02) << e.sensor;
      EXPECT_LE(f.height * pitch, 2 * e.half_height + (2 * kCubeFaceMargin + 2) * pitch);
    }
    EXPECT_EQ(layout.atlas_width, width);
    std::cout << e.sensor << ": " << layout.faces.size() << " faces, atlas " << layout.atlas_width
              << " x " << layout.atlas_height << " at pitch " << pitch << "\n";
  }
  SensorModel dome = sensor_by_name("lidar");
  dome.v_fov_deg = 180.0;
  EXPECT_EQ(layout_cube_rays(ray_directions(dome), 0.02).faces.size(), 6u);
  EXPECT_THROW((void)layout_cube_rays(ray_directions(dome), 0.0), std::invalid_argument);
}

TEST(GlCubeRaysTest, CullingKeepsEveryTriangleThatShows) {
  // Conservative: with the culled lists the scan is identical to one drawing every triangle
  // is checked by the cross-engine tests; here the lists themselves: a triangle straight
  // ahead is kept by the front face only, one beyond range by none.
  TriangleMesh mesh;
  mesh.vertices = {{2, -0.1, -0.1},  {2, 0.1, -0.1},  {2, 0, 0.1},    // 2 m ahead (+x)
                   {9, -0.1, -0.1},  {9, 0.1, -0.1},  {9, 0, 0.1},    // 9 m ahead
                   {-2, -0.1, -0.1}, {-2, 0.1, -0.1}, {-2, 0, 0.1}};  // 2 m behind
  mesh.triangles = {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}};
  const SensorModel m = sensor_by_name("lidar");
  const CubeRayLayout layout = layout_cube_rays(ray_directions(m), 0.02);
  std::vector<std::array<Eigen::Vector3d, 4>> planes;
  for (const CubeFaceView& f : layout.faces) planes.push_back(cube_face_side_planes(f, 0.02));
  FaceCuller culler(mesh);
  std::vector<std::vector<std::uint32_t>> lists;
  culler.cull(Eigen::Isometry3d::Identity(), m.max_range_m, planes, lists);
  ASSERT_EQ(lists.size(), layout.faces.size());
  std::vector<std::uint32_t> all;
  for (std::size_t f = 0; f < lists.size(); ++f) {
    const Eigen::Vector3d axis = layout.faces[f].sensor_to_face.row(0).transpose();
    if (axis.x() > 0.5) {
      EXPECT_EQ(lists[f], (std::vector<std::uint32_t>{0, 1, 2})) << "front face";
    } else if (axis.x() < -0.5) {
      EXPECT_EQ(lists[f], (std::vector<std::uint32_t>{6, 7, 8})) << "back face";
    } else {
      EXPECT_TRUE(lists[f].empty()) << "side face " << f;
    }
  }
}

// ---------------------------------------------------------------------------------------
// The GL engine against the Bullet reference: scripted frames in several scenes.

/// Scripted poses: the given ones, plus seeded random ones inside the mesh's box whose
/// six axis rays all hit something at least 0.3 m away (inside the building, off walls).
std::vector<Eigen::Isometry3d> scripted_poses(const scenarios::World& world,
                                              std::vector<Eigen::Isometry3d> poses, int random,
                                              std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const Eigen::AlignedBox3d box = world.bounds();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int tries = 0; random > 0 && tries < 10000; ++tries) {
    const Eigen::Vector3d p =
        box.min() + box.sizes().cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
    bool inside = true;
    for (int k = 0; k < 6 && inside; ++k) {
      Eigen::Vector3d d = Eigen::Vector3d::Zero();
      d[k / 2] = (k % 2) ? 100.0 : -100.0;
      const auto hit = world.cast(p, p + d);
      inside = hit && *hit > 0.3;
    }
    if (!inside) continue;
    poses.push_back(pose(p, 360 * u(rng), 120 * u(rng) - 60, 20 * u(rng) - 10));
    --random;
  }
  return poses;
}

/// The cross-engine test's models: the depth camera (aerial, ground, and 160 x 120), and
/// the LiDAR and the Livox (aerial and ground).
std::vector<SensorModel> pinhole_models() {
  const SensorModel aerial = sensor_by_name("depth");
  SensorModel fine = aerial;
  fine.columns = 160;
  fine.rows = 120;
  return {aerial, for_modality(aerial, Modality::kTerrestrial), fine};
}
std::vector<SensorModel> lidar_models(const char* name) {
  const SensorModel aerial = sensor_by_name(name);
  return {aerial, for_modality(aerial, Modality::kTerrestrial)};
}

void expect_engines_agree(const TriangleMesh& mesh, std::vector<Eigen::Isometry3d> poses,
                          const std::string& what,
                          const std::vector<std::vector<SensorModel>>& sensors = {
                              pinhole_models(), lidar_models("lidar"), lidar_models("livox")}) {
  scenarios::World world(mesh);
  BulletRayEngine bullet(world);
  GlDepthEngine gl(mesh);
  poses = scripted_poses(world, std::move(poses), 8, 7);
  for (const auto& models : sensors) {
    Agreement total;
    Disagreement all;
    for (const auto& p : poses)
      for (const SensorModel& m : models) {
        const Scan ref = bullet.scan(p, m);
        const Scan test = gl.scan(p, m);
        count_all(ref, test, all);
        const Agreement a = compare(m, ref, test);
        EXPECT_EQ(a.flag_mismatch, 0)
            << what << " " << m.name << " rows " << m.rows << " at " << p.translation().transpose();
        EXPECT_LT(a.max_error_m, 0.01)
            << what << " " << m.name << " rows " << m.rows << " at " << p.translation().transpose();
        total.compared += a.compared;
        total.excluded += a.excluded;
        total.both_hit += a.both_hit;
        total.flag_mismatch += a.flag_mismatch;
        total.max_error_m = std::max(total.max_error_m, a.max_error_m);
      }
    const std::string sensor = what + " / " + models.front().name;
    std::cout << sensor << ": " << poses.size() << " poses, " << total.compared
              << " rays compared (" << total.both_hit << " both hit), " << total.excluded
              << " next to silhouettes, " << total.flag_mismatch
              << " hit/miss mismatches, max distance difference " << total.max_error_m * 1e3
              << " mm; all " << all.rays << " rays: " << all.flag_mismatch
              << " hit/miss mismatches, " << all.beyond_1cm << " beyond 1 cm\n";
    // Not vacuous: most rays are compared and most compared rays hit. A spherical sensor
    // sees more silhouettes (all around, not 90 deg ahead) and its lowest rows meet floors
    // at grazing angles out to 4.5-5 m, where the distance profile's second difference
    // exceeds the kink threshold: at least 3x as many rays compared as excluded.
    const int ratio = models.front().projection == Projection::kPinhole ? 4 : 3;
    EXPECT_GT(total.compared, ratio * total.excluded) << sensor;
    EXPECT_GT(total.both_hit, total.compared / 3) << sensor;
  }
}

TEST(GlVsBulletTest, SameHitsAndDistancesInAFurnishedBoxRoom) {
  expect_engines_agree(furnished_room(),
                       {pose({0.8, 2.5, 1.0}, 0), pose({1.0, 1.0, 1.5}, 30, 25, 10),
                        pose({5.0, 4.2, 1.2}, -120, -15), pose({3.0, 2.5, 2.2}, 90, 60),
                        pose({2.4, 2.0, 0.25}, 75, 0)},
                       "furnished room");
}

TEST(GlVsBulletTest, SameHitsAndDistancesInTheBuiltInScenes) {
  for (const char* name : {"two_story_house", "office_partition", "one_way", "large_two_story",
                           "single_path_elevated", "parking_garage"}) {
    const scenarios::Scene scene = scenarios::load_scene(name, 1);
    const Eigen::Vector3d eye = scene.home + Eigen::Vector3d(0, 0, 1.0);
    expect_engines_agree(scene.mesh,
                         {pose(eye, 0), pose(eye, 90, 20), pose(eye, 180, -20), pose(eye, 270, 45),
                          pose(scene.home + Eigen::Vector3d(0, 0, 0.25), 45)},
                         name);
  }
}

}  // namespace
}  // namespace tabv::vehicle
