// The GL depth engine against analytic geometry (a box room, brute-force ray-triangle
// intersection) and against the reference Bullet engine in several scenes (issue 2: the
// same hits and misses away from silhouettes, every distance within 1 cm where both hit),
// for the pinhole depth camera and the spherical LiDAR and Livox (cube-face renders).

#include <gtest/gtest.h>

#include <thread>
#include "vehicle/gl_cube_rays.hpp"

#include "vehicle/gl_test_support.hpp"

namespace tabv::vehicle {
namespace {

using namespace gltest;  // NOLINT: the shared test helpers
using scenarios::TriangleMesh;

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
      const double t = box_wall_distance(o, d, lo, hi);  // analytic: the first wall plane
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

/// The three sensors of sensor_by_name, aerial and ground (planning_fov) variants.
std::vector<SensorModel> every_sensor() {
  std::vector<SensorModel> out;
  for (const char* name : {"depth", "lidar", "livox"}) {
    out.push_back(sensor_by_name(name));
    out.push_back(planning_fov(out.back(), Modality::kTerrestrial));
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
        const double t = box_wall_distance(o, d, lo, hi);  // analytic: the first wall plane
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
  const SensorModel ground = planning_fov(aerial, Modality::kTerrestrial);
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

}  // namespace
}  // namespace tabv::vehicle
