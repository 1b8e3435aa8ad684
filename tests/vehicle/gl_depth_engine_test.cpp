// The GL depth engine against analytic geometry (a box room, brute-force ray-triangle
// intersection) and against the reference Bullet engine in several scenes (issue 2: the
// same hits and misses away from silhouettes, every distance within 1 cm where both hit).

#include "vehicle/gl_depth_engine.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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

TEST(GlDepthEngineTest, KeepsTheRayOrderOfRayDirectionsForAnyPose) {
  // Asymmetric furniture: a flipped row or column would put the boxes on the wrong rays.
  const TriangleMesh room = furnished_room();
  GlDepthEngine engine(room);
  const SensorModel model = sensor_by_name("depth");
  const auto dirs = ray_directions(model);
  for (const auto& p : {pose({0.8, 2.5, 1.0}, 0), pose({1.0, 1.0, 1.5}, 30, 25, 10),
                        pose({5.0, 4.2, 1.2}, -120, -15), pose({3.0, 2.5, 2.2}, 90, 60)}) {
    const Scan scan = engine.scan(p, model);
    std::vector<double> ref_d(dirs.size());
    std::vector<std::uint8_t> ref_hit(dirs.size());
    for (std::size_t i = 0; i < dirs.size(); ++i) {
      const auto t =
          brute_force_distance(room, p.translation(), p.linear() * dirs[i].cast<double>());
      ref_hit[i] = t && *t <= model.max_range_m;
      ref_d[i] = ref_hit[i] ? *t : model.max_range_m;
    }
    const auto test_d = distances(scan);
    const auto skip = near_silhouette(model, ref_d, ref_hit, test_d, scan.hit);
    int compared = 0;
    for (std::size_t i = 0; i < dirs.size(); ++i) {
      const Eigen::Vector3f dir_world = (p.linear() * dirs[i].cast<double>()).cast<float>();
      const Eigen::Vector3f offset = scan.endpoints[i] - p.translation().cast<float>();
      EXPECT_LT((offset.normalized() - dir_world).norm(), 1e-5) << "ray " << i;
      if (skip[i]) continue;
      ++compared;
      ASSERT_EQ(scan.hit[i], ref_hit[i]) << "ray " << i;
      EXPECT_NEAR(test_d[i], ref_d[i], 1e-3) << "ray " << i;
    }
    EXPECT_GT(compared, static_cast<int>(dirs.size()) / 2);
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

TEST(GlDepthEngineTest, SeesNothingWhenLookingAwayFromTheMesh) {
  GlDepthEngine engine(test::box_room({0, 0, 0}, {1, 1, 1}));
  const SensorModel model = sensor_by_name("depth");
  const Scan scan = engine.scan(pose({-2, 0.5, 0.5}, 180), model);
  const auto got = distances(scan);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    EXPECT_EQ(scan.hit[i], 0);
    EXPECT_NEAR(got[i], model.max_range_m, 1e-5);
  }
}

TEST(GlDepthEngineTest, RefusesSphericalSensorsAndBadModels) {
  GlDepthEngine engine(test::box_room({0, 0, 0}, {1, 1, 1}));
  EXPECT_EQ(engine.name(), "gl");
  EXPECT_TRUE(engine.supports(sensor_by_name("depth")));
  EXPECT_FALSE(engine.supports(sensor_by_name("lidar")));
  EXPECT_FALSE(engine.supports(sensor_by_name("livox")));
  EXPECT_THROW((void)engine.scan(pose({0.5, 0.5, 0.5}, 0), sensor_by_name("lidar")),
               std::invalid_argument);
  SensorModel wide = sensor_by_name("depth");
  wide.h_fov_deg = 180.0;
  EXPECT_FALSE(engine.supports(wide));
  SensorModel empty = sensor_by_name("depth");
  empty.rows = 0;
  EXPECT_THROW((void)engine.scan(pose({0.5, 0.5, 0.5}, 0), empty), std::invalid_argument);
  EXPECT_THROW(GlDepthEngine(test::box_room({0, 0, 0}, {1, 1, 1}), {.near_m = 0.0}),
               std::invalid_argument);
}

TEST(GlDepthEngineTest, EnginesInOneProcessDoNotDisturbEachOther) {
  // Each engine owns its context; scans interleaved in one thread, or run in two threads at
  // once (a sweep's worker threads), give the same bytes as a scan alone.
  GlDepthEngine small(test::box_room({0, 0, 0}, {4, 3, 2.5}));
  GlDepthEngine furnished(furnished_room());
  const SensorModel model = sensor_by_name("depth");
  const Eigen::Isometry3d p = pose({1.0, 1.0, 1.5}, 30, 25);
  const Scan small_alone = small.scan(p, model);
  const Scan furnished_alone = furnished.scan(p, model);
  ASSERT_NE(small_alone.endpoints, furnished_alone.endpoints);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(small.scan(p, model).endpoints, small_alone.endpoints);
    EXPECT_EQ(furnished.scan(p, model).endpoints, furnished_alone.endpoints);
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
  EXPECT_TRUE(small_same);
  EXPECT_TRUE(furnished_same);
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

void expect_engines_agree(const TriangleMesh& mesh, std::vector<Eigen::Isometry3d> poses,
                          const std::string& what) {
  scenarios::World world(mesh);
  BulletRayEngine bullet(world);
  GlDepthEngine gl(mesh);
  poses = scripted_poses(world, std::move(poses), 8, 7);
  const SensorModel aerial = sensor_by_name("depth");
  const SensorModel ground = for_modality(aerial, Modality::kTerrestrial);
  SensorModel fine = aerial;
  fine.columns = 160;
  fine.rows = 120;
  Agreement total;
  for (const auto& p : poses)
    for (const SensorModel* m : std::vector<const SensorModel*>{&aerial, &ground, &fine}) {
      const Agreement a = compare(*m, bullet.scan(p, *m), gl.scan(p, *m));
      EXPECT_EQ(a.flag_mismatch, 0) << what << " at " << p.translation().transpose();
      EXPECT_LT(a.max_error_m, 0.01) << what << " at " << p.translation().transpose();
      total.compared += a.compared;
      total.excluded += a.excluded;
      total.both_hit += a.both_hit;
      total.max_error_m = std::max(total.max_error_m, a.max_error_m);
    }
  std::cout << what << ": " << poses.size() << " poses, " << total.compared << " rays compared ("
            << total.both_hit << " both hit), " << total.excluded
            << " next to silhouettes, max distance difference " << total.max_error_m * 1e3
            << " mm\n";
  // Not vacuous: most rays are compared and most compared rays hit.
  EXPECT_GT(total.compared, 4 * total.excluded) << what;
  EXPECT_GT(total.both_hit, total.compared / 3) << what;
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
