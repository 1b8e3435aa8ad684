// Tests of the scene ceiling (harness/ceiling_route, harness/ceiling) on tiny scenes: every
// route runs from home back home through explorable space only (sampled every 5 cm against the
// ground truth), a rolled route stays on home's floor, a budget cuts the route to a length it
// can pay for, more budget never covers less, and the whole tour of two rooms sees them; the
// flown tour also visits a storey below home.

#include "harness/ceiling.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "scenarios/scene_loader.hpp"
#include "tests/support/temp_dir.hpp"

namespace tabv::harness {
namespace {

using vehicle::Modality;
const std::string kScenes = std::string(TABV_SOURCE_DIR) + "/harness/experiments/scenes/";

struct World {
  scenarios::Scene scene;
  scenarios::GroundTruth truth;
  vehicle::VehicleParams params;
};

World world(const std::string& name) {
  World w{scenarios::load_scene(kScenes + name, 1), {}, {}};
  w.truth = scenarios::compute_ground_truth(w.scene);
  return w;
}

void expect_home_to_home_through_free_space(const World& w, const CeilingRoute& r) {
  ASSERT_GE(r.points.size(), 3u);
  const Eigen::Vector3d rest = w.scene.home + Eigen::Vector3d(0, 0, w.params.rest_height_m());
  EXPECT_LT((r.points.front() - rest).norm(), 1e-9);
  EXPECT_LT((r.points.back() - rest).norm(), 1e-9);
  for (std::size_t i = 1; i < r.points.size(); ++i) {
    const Eigen::Vector3d a = r.points[i - 1], d = r.points[i] - a;
    const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / 0.05)));
    for (int k = 0; k <= n; ++k) {
      const Eigen::Vector3d p = a + d * (static_cast<double>(k) / n);
      ASSERT_TRUE(w.truth.is_explorable(p)) << "route point " << p.transpose() << " in solid";
    }
  }
}

TEST(CeilingRouteTest, FlownAndRolledToursGoHomeToHomeThroughExplorableSpaceOnly) {
  const World w = world("two_rooms.toml");
  const CeilingRoute air = full_ceiling_route(w.scene, w.truth, Modality::kAerial, w.params);
  expect_home_to_home_through_free_space(w, air);
  const CeilingRoute ground =
      full_ceiling_route(w.scene, w.truth, Modality::kTerrestrial, w.params);
  expect_home_to_home_through_free_space(w, ground);
  for (const Eigen::Vector3d& p : ground.points)  // on home's floor, at the body's rest height
    EXPECT_NEAR(p.z(), w.scene.home.z() + w.params.rest_height_m(), 1e-9);
  // Both rooms: the tours leave home's half of the scene.
  double span = 0.0;
  for (const Eigen::Vector3d& p : air.points)
    span = std::max(span, (p - air.points[0]).head<2>().norm());
  EXPECT_GT(span, 3.0);
}

TEST(CeilingRouteTest, TheFlownTourAlsoVisitsAStoreyBelowHome) {
  // parking_garage in small: home on the entrance floor (z = 0) over a basement 2.5 m high,
  // joined by a stairwell. The flown tour must go down there, not only fly home's storey.
  test::TempDir dir;
  const std::string spec = (dir.path() / "basement.toml").string();
  std::ofstream(spec) << R"(name = "basement"
home = [1.0, 1.0, 0.0]
[footprint]
size = [6.0, 4.0]
base_z = -2.7
wall_thickness = 0.3
[[floors]]
height = 2.5
[[floors]]
height = 2.5
slab = 0.2
voids = [{ min = [4.0, 1.0], max = [5.5, 3.5] }]
)";
  World w{scenarios::load_scene(spec, 1), {}, {}};
  w.truth = scenarios::compute_ground_truth(w.scene);
  const CeilingRoute air = full_ceiling_route(w.scene, w.truth, Modality::kAerial, w.params);
  expect_home_to_home_through_free_space(w, air);
  double lowest = 1e9;
  for (const Eigen::Vector3d& p : air.points) lowest = std::min(lowest, p.z());
  EXPECT_LT(lowest, -0.5);  // below the entrance floor's slab (z -0.2 .. 0): in the basement
}

TEST(CeilingRouteTest, ABudgetCutsTheTourToWhatItCanPayForAndStillComesHome) {
  const World w = world("two_rooms.toml");
  const double full = full_ceiling_route(w.scene, w.truth, Modality::kAerial, w.params).length_m();
  double previous = 0.0;
  for (const double budget : {0.25 * full, 0.5 * full, 0.75 * full}) {
    const CeilingRoute r =
        budget_ceiling_route(w.scene, w.truth, Modality::kAerial, w.params, budget);
    expect_home_to_home_through_free_space(w, r);
    EXPECT_LE(r.length_m(), budget + 1e-6);
    EXPECT_GE(r.length_m(), previous - 1e-9);  // more budget, no shorter tour
    previous = r.length_m();
  }
}

TEST(CeilingTest, MoreBudgetNeverCoversLessAndTheWholeTourSeesBothRooms) {
  const std::string scene = kScenes + "two_rooms.toml";
  const Ceiling none = compute_ceiling(scene, 1, 1.0, 1.0);  // 1 s: not even a take-off
  EXPECT_EQ(none.aerial.coverage, 0.0);
  const Ceiling some = compute_ceiling(scene, 1, 40.0, 600.0);
  const Ceiling all = compute_ceiling(scene, 1, 900.0, 900.0);
  EXPECT_LT(none.best().coverage, some.best().coverage);
  EXPECT_LE(some.best().coverage, all.best().coverage + 1e-12);
  EXPECT_GT(all.best().coverage, 0.9);
  // What each route uses fits the budget: energy = P_M x time (+ the flown share).
  for (const CeilingResult* r : {&some.aerial, &some.terrestrial, &some.bimodal}) {
    EXPECT_LE(r->energy, 40.0 + 1e-6);
    EXPECT_LE(r->time_s, 600.0 + 1e-6);
  }
  EXPECT_NEAR(some.terrestrial.energy, some.terrestrial.time_s * 1.0, 1e-9);
}

}  // namespace
}  // namespace tabv::harness
