// The GL engine against the Bullet reference engine (issue 2): the same hits and misses away
// from silhouettes, every distance within 1 cm where both hit, for the depth camera, the LiDAR
// and the Livox, in a furnished room and in every built-in scene.

#include <gtest/gtest.h>

#include "vehicle/bullet_ray_engine.hpp"

#include "vehicle/gl_test_support.hpp"

namespace tabv::vehicle {
namespace {

using namespace gltest;  // NOLINT: the shared test helpers
using scenarios::TriangleMesh;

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
  return {aerial, planning_fov(aerial, Modality::kTerrestrial), fine};
}
std::vector<SensorModel> lidar_models(const char* name) {
  const SensorModel aerial = sensor_by_name(name);
  return {aerial, planning_fov(aerial, Modality::kTerrestrial)};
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
