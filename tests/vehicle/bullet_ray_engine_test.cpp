// Tests of vehicle/bullet_ray_engine: scans in a box room against analytic distances, pose
// and FoV transforms against hand-computed cases, thread-count independence, degenerate rays.

#include "vehicle/bullet_ray_engine.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <tuple>

#include "support/box_room.hpp"

namespace tabv::vehicle {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const Eigen::Vector3d kLo(0.0, 0.0, 0.0);
const Eigen::Vector3d kHi(5.0, 4.0, 3.0);

/// Distance from `p` inside the box [lo, hi] along unit `d` to the box surface.
double exit_distance(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Eigen::Vector3d& p,
                     const Eigen::Vector3d& d) {
  double t = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (d[k] > 0) t = std::min(t, (hi[k] - p[k]) / d[k]);
    if (d[k] < 0) t = std::min(t, (lo[k] - p[k]) / d[k]);
  }
  return t;
}

Eigen::Isometry3d pose(const Eigen::Vector3d& p, double yaw_deg, double pitch_deg = 0.0,
                       double roll_deg = 0.0) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(p);
  t.rotate(Eigen::AngleAxisd(yaw_deg * kDeg, Eigen::Vector3d::UnitZ()) *
           Eigen::AngleAxisd(pitch_deg * kDeg, Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(roll_deg * kDeg, Eigen::Vector3d::UnitX()));
  return t;
}

/// A one-ray sensor looking straight along its +x axis.
SensorModel single_ray(double range_m) {
  SensorModel m;
  m.name = "probe";
  m.columns = 1;
  m.rows = 1;
  m.max_range_m = range_m;
  return m;
}

/// Appends an axis-aligned solid box (outward faces) to `mesh`.
void add_box(scenarios::TriangleMesh& mesh, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const scenarios::TriangleMesh box = test::box_room(lo, hi);
  const int base = static_cast<int>(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), box.vertices.begin(), box.vertices.end());
  for (const auto& t : box.triangles)
    mesh.triangles.emplace_back(base + t[0], base + t[2], base + t[1]);
}

/// Checks every ray of `scan` against the analytic box-room answer.
void expect_matches_box(const Scan& scan, const SensorModel& model) {
  const auto dirs = ray_directions(model);
  ASSERT_EQ(scan.size(), dirs.size());
  const Eigen::Vector3d o = scan.sensor_pose.translation();
  int hits = 0;
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const Eigen::Vector3d d = scan.sensor_pose.linear() * dirs[i].cast<double>();
    const double t = exit_distance(kLo, kHi, o, d);
    const Eigen::Vector3d e = scan.endpoints[i].cast<double>();
    if (t < model.max_range_m - 1e-4) {
      ASSERT_EQ(scan.hit[i], 1) << model.name << " ray " << i << " t " << t;
      EXPECT_LT((e - (o + t * d)).norm(), 1e-4) << model.name << " ray " << i;
      ++hits;
    } else if (t > model.max_range_m + 1e-4) {
      ASSERT_EQ(scan.hit[i], 0) << model.name << " ray " << i << " t " << t;
      EXPECT_LT((e - (o + model.max_range_m * d)).norm(), 1e-5) << model.name << " ray " << i;
    }
  }
  EXPECT_GT(hits, 0) << model.name;
}

TEST(BulletRayEngineTest, ScansMatchAnalyticBoxDistancesFromManyPoses) {
  const scenarios::World world(test::box_room(kLo, kHi));
  BulletRayEngine engine(world);
  const Eigen::Isometry3d poses[] = {pose({1, 2, 1}, 90), pose({2.5, 2, 1.5}, 30, -20, 10),
                                     pose({4.5, 0.5, 0.3}, 200), pose({0.2, 0.2, 0.2}, -45, 60),
                                     pose({3.7, 3.1, 2.6}, 135, 15, -30)};
  for (const char* name : {"depth", "lidar", "livox"}) {
    for (const Modality mod : {Modality::kAerial, Modality::kTerrestrial}) {
      const SensorModel model = planning_fov(sensor_by_name(name), mod);
      for (const auto& p : poses) expect_matches_box(engine.scan(p, model), model);
    }
  }
}

TEST(BulletRayEngineTest, RaysAimedAtCornersHitThem) {
  const scenarios::World world(test::box_room(kLo, kHi));
  BulletRayEngine engine(world);
  const Eigen::Vector3d o(1.3, 2.2, 0.9);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner((i & 1) ? kHi.x() : kLo.x(), (i & 2) ? kHi.y() : kLo.y(),
                                 (i & 4) ? kHi.z() : kLo.z());
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.translate(o);
    p.rotate(Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), corner - o));
    const Scan scan = engine.scan(p, single_ray(10.0));
    ASSERT_EQ(scan.hit[0], 1) << "corner " << i;
    EXPECT_LT((scan.endpoints[0].cast<double>() - corner).norm(), 1e-4) << "corner " << i;
  }
}

TEST(BulletRayEngineTest, SensorYawedNinetyDegreesSeesTheFarYWallAhead) {
  const scenarios::World world(test::box_room(kLo, kHi));
  BulletRayEngine engine(world);
  SensorModel m = sensor_by_name("depth");
  m.columns = 3;
  m.rows = 3;
  const Scan scan = engine.scan(pose({1, 2, 1}, 90), m);
  // Centre ray: straight ahead = +y, meets y = 4 at (1, 4, 1).
  EXPECT_LT((scan.endpoints[4] - Eigen::Vector3f(1, 4, 1)).norm(), 1e-4f);
  // Left column, middle row: pixel centre y = tan 45 (1 - 1/3) = 2/3, so sensor (1, 2/3, 0)
  // -> world (-2/3, 1, 0): it reaches the x = 0 wall first, at (0, 3.5, 1).
  EXPECT_LT((scan.endpoints[3] - Eigen::Vector3f(0, 3.5, 1)).norm(), 1e-4f);
  // Right column: world (2/3, 1, 0) meets y = 4 at x = 1 + 4/3.
  EXPECT_LT((scan.endpoints[5] - Eigen::Vector3f(7.0f / 3.0f, 4, 1)).norm(), 1e-4f);
  // Top-centre: sensor (1, 0, tan 30 * 2/3), reaches y = 4 at z = 1 + 2 tan(30) 2/3.
  const float z_top = 1.0f + 2.0f * static_cast<float>(std::tan(30 * kDeg)) * 2.0f / 3.0f;
  EXPECT_LT((scan.endpoints[1] - Eigen::Vector3f(1, 4, z_top)).norm(), 1e-4f);
  for (const auto h : scan.hit) EXPECT_EQ(h, 1);
}

TEST(BulletRayEngineTest, SensorPitchedDownFortyFiveDegreesSeesTheFloor) {
  const scenarios::World world(test::box_room(kLo, kHi));
  BulletRayEngine engine(world);
  const Scan scan = engine.scan(pose({1, 2, 1}, 0, 45), single_ray(3.5));
  ASSERT_EQ(scan.hit[0], 1);
  EXPECT_LT((scan.endpoints[0] - Eigen::Vector3f(2, 2, 0)).norm(), 1e-4f);
  EXPECT_TRUE(scan.sensor_pose.isApprox(pose({1, 2, 1}, 0, 45)));
  EXPECT_FLOAT_EQ(scan.max_range_m, 3.5f);
}

TEST(BulletRayEngineTest, LivoxLeftEdgeRayLooksAlongPlusY) {
  const scenarios::World world(test::box_room(kLo, kHi));
  BulletRayEngine engine(world);
  SensorModel m = sensor_by_name("livox");
  m.rows = 3;  // rows +30, 0, -30 deg
  const Scan scan = engine.scan(pose({2, 1, 1.5}, 0), m);
  const std::size_t left_mid = static_cast<std::size_t>(m.columns);  // row 1, column 0
  EXPECT_LT((scan.endpoints[left_mid] - Eigen::Vector3f(2, 4, 1.5)).norm(), 1e-4f);
  const std::size_t right_mid = left_mid + static_cast<std::size_t>(m.columns) - 1;
  EXPECT_LT((scan.endpoints[right_mid] - Eigen::Vector3f(2, 0, 1.5)).norm(), 1e-4f);
}

TEST(BulletRayEngineTest, MissesEndExactlyAtMaxRangeWithHitZero) {
  const scenarios::World world(test::box_room({-10, -10, -10}, {10, 10, 10}));
  BulletRayEngine engine(world);
  for (const char* name : {"depth", "lidar", "livox"}) {
    const SensorModel m = sensor_by_name(name);
    const Eigen::Isometry3d p = pose({0.5, -0.25, 1}, 33, 12, 5);
    const Scan scan = engine.scan(p, m);
    const auto dirs = ray_directions(m);
    for (std::size_t i = 0; i < scan.size(); ++i) {
      ASSERT_EQ(scan.hit[i], 0) << name << " ray " << i;
      const Eigen::Vector3d expected = p * (m.max_range_m * dirs[i].cast<double>());
      EXPECT_LT((scan.endpoints[i].cast<double>() - expected).norm(), 1e-5) << name << " " << i;
      EXPECT_NEAR((scan.endpoints[i].cast<double>() - p.translation()).norm(), m.max_range_m, 1e-5);
    }
  }
}

TEST(BulletRayEngineTest, ScansAreByteIdenticalForAnyThreadCount) {
  scenarios::TriangleMesh mesh = test::box_room(kLo, kHi);
  add_box(mesh, {1.0, 1.0, 0.0}, {1.6, 1.4, 1.2});
  add_box(mesh, {3.2, 2.5, 0.5}, {4.0, 3.3, 2.9});
  add_box(mesh, {2.0, 0.2, 2.0}, {2.7, 0.9, 2.4});
  const scenarios::World world(mesh);
  BulletRayEngine one(world, {.threads = 1});
  BulletRayEngine two(world, {.threads = 2});
  BulletRayEngine three(world, {.threads = 3, .rays_per_task = 17});
  for (const char* name : {"lidar", "depth"}) {
    const SensorModel m = sensor_by_name(name, 0.05);
    for (const auto& p : {pose({2.5, 2, 1.5}, 10, 5), pose({0.5, 3.5, 0.4}, -120, -10, 3)}) {
      const Scan a = one.scan(p, m);
      for (BulletRayEngine* other : {&two, &three}) {
        const Scan b = other->scan(p, m);
        ASSERT_EQ(a.size(), b.size());
        EXPECT_EQ(
            std::memcmp(a.endpoints.data(), b.endpoints.data(), a.size() * sizeof(Eigen::Vector3f)),
            0)
            << name << " threads " << other->options().threads;
        EXPECT_EQ(a.hit, b.hit) << name;
      }
    }
  }
}

TEST(BulletRayEngineTest, RaysStartingOnAWallBehaveSanely) {
  const scenarios::World world(test::box_room(kLo, kHi));
  BulletRayEngine engine(world);
  // From the x = 0 wall into the room: the far wall at x = 5.
  Scan in = engine.scan(pose({0, 2, 1}, 0), single_ray(10.0));
  ASSERT_EQ(in.hit[0], 1);
  EXPECT_LT((in.endpoints[0] - Eigen::Vector3f(5, 2, 1)).norm(), 1e-4f);
  // From the same wall outwards: nothing, the endpoint at max range.
  Scan out = engine.scan(pose({0, 2, 1}, 180), single_ray(10.0));
  EXPECT_EQ(out.hit[0], 0);
  EXPECT_LT((out.endpoints[0] - Eigen::Vector3f(-10, 2, 1)).norm(), 1e-5f);
}

TEST(BulletRayEngineTest, RaysAlongAFaceOrEdgeStayFinite) {
  const scenarios::World world(test::box_room(kLo, kHi));
  BulletRayEngine engine(world);
  const std::tuple<Eigen::Isometry3d, Eigen::Vector3f> cases[] = {
      {pose({1, 2, 0}, 0), {5, 2, 0}},       // in the floor's plane, towards the x = 5 wall
      {pose({0, 0, 1}, 0, -90), {0, 0, 3}},  // along the vertical x = 0, y = 0 edge, up
      {pose({0, 2, 0}, 0), {5, 2, 0}},       // along the floor / x = 0 wall edge line
  };
  for (const auto& [p, expected] : cases) {
    const Scan scan = engine.scan(p, single_ray(10.0));
    ASSERT_TRUE(scan.endpoints[0].allFinite());
    if (scan.hit[0]) {
      EXPECT_LT((scan.endpoints[0] - expected).norm(), 1e-4f) << scan.endpoints[0].transpose();
    } else {
      EXPECT_NEAR((scan.endpoints[0].cast<double>() - p.translation()).norm(), 10.0, 1e-5);
    }
  }
  // Straight down onto the diagonal shared by the floor's two triangles: one clean hit.
  const Scan diag = engine.scan(pose({2.5, 2, 1.5}, 0, 90), single_ray(10.0));
  ASSERT_EQ(diag.hit[0], 1);
  EXPECT_LT((diag.endpoints[0] - Eigen::Vector3f(2.5, 2, 0)).norm(), 1e-4f);
}

TEST(BulletRayEngineTest, SupportsEveryModelAndRejectsBadInput) {
  const scenarios::World world(test::box_room(kLo, kHi));
  BulletRayEngine engine(world);
  EXPECT_EQ(engine.name(), "bullet");
  for (const char* name : {"depth", "lidar", "livox"})
    EXPECT_TRUE(engine.supports(sensor_by_name(name)));
  SensorModel bad = sensor_by_name("depth");
  bad.max_range_m = -1.0;
  EXPECT_FALSE(engine.supports(bad));
  EXPECT_THROW(std::ignore = engine.scan(Eigen::Isometry3d::Identity(), bad),
               std::invalid_argument);
  SensorModel wide = sensor_by_name("depth");
  wide.h_fov_deg = 180.0;
  EXPECT_FALSE(engine.supports(wide));
  EXPECT_THROW(BulletRayEngine(world, {.threads = 0}), std::invalid_argument);
  EXPECT_THROW((BulletRayEngine(world, {.threads = 1, .rays_per_task = 0})), std::invalid_argument);
}

TEST(BulletRayEngineTest, AlternatingModelsUseTheRightRays) {
  const scenarios::World world(test::box_room(kLo, kHi));
  BulletRayEngine engine(world);
  const SensorModel air = sensor_by_name("depth");
  const SensorModel ground = planning_fov(air, Modality::kTerrestrial);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(engine.scan(pose({2, 2, 1}, 0), air).size(), 56u * 38u);
    const Scan g = engine.scan(pose({2, 2, 1}, 0), ground);
    ASSERT_EQ(g.size(), 56u * 19u);
    expect_matches_box(g, ground);
  }
}

}  // namespace
}  // namespace tabv::vehicle
