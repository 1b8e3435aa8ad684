// Tests of scenarios/world: the Bullet static world built from a TriangleMesh, checked against
// analytic box-room geometry (tests/support/box_room.hpp).

#include "scenarios/world.hpp"

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include "support/box_room.hpp"

namespace tabv::scenarios {
namespace {

const Eigen::Vector3d kLo(-1.0, 0.5, 0.0);
const Eigen::Vector3d kHi(4.0, 3.5, 2.5);

/// Distance from `p` inside the box [lo, hi] along unit `d` to the box surface.
double exit_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& d) {
  double t = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (d[k] > 0) t = std::min(t, (kHi[k] - p[k]) / d[k]);
    if (d[k] < 0) t = std::min(t, (kLo[k] - p[k]) / d[k]);
  }
  return t;
}

/// Distance from `p` to the nearest of the box's six face planes.
double distance_to_box_surface(const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k)
    best = std::min({best, std::abs(p[k] - kLo[k]), std::abs(p[k] - kHi[k])});
  return best;
}

TEST(WorldTest, CopiesTheMeshAndReportsItsSize) {
  World world(test::box_room(kLo, kHi));
  EXPECT_EQ(world.triangle_count(), 12u);
  EXPECT_TRUE(world.bounds().min().isApprox(kLo));
  EXPECT_TRUE(world.bounds().max().isApprox(kHi));
}

TEST(WorldTest, CastsAxisRaysToTheAnalyticWallDistance) {
  World world(test::box_room(kLo, kHi));
  const Eigen::Vector3d p(0.3, 1.1, 0.9);
  for (int k = 0; k < 3; ++k) {
    for (const double sign : {1.0, -1.0}) {
      Eigen::Vector3d d = Eigen::Vector3d::Zero();
      d[k] = sign;
      const double expected = sign > 0 ? kHi[k] - p[k] : p[k] - kLo[k];
      const auto got = world.cast(p, p + 10.0 * d);
      ASSERT_TRUE(got.has_value()) << "axis " << k << " sign " << sign;
      EXPECT_NEAR(*got, expected, 1e-4) << "axis " << k << " sign " << sign;
    }
  }
}

TEST(WorldTest, ASegmentEndingBeforeTheWallMisses) {
  World world(test::box_room(kLo, kHi));
  const Eigen::Vector3d p(0.0, 2.0, 1.0);
  EXPECT_FALSE(world.cast(p, p + Eigen::Vector3d(3.9, 0, 0)).has_value());  // wall at 4.0
  EXPECT_TRUE(world.cast(p, p + Eigen::Vector3d(4.1, 0, 0)).has_value());
  EXPECT_FALSE(world.cast(p, p).has_value());  // zero length
}

TEST(WorldTest, HitsWallsFromOutsideToo) {
  // The box's triangles face inward: from outside the ray meets their back faces first.
  World world(test::box_room(kLo, kHi));
  const Eigen::Vector3d p(-3.0, 2.0, 1.0);
  const auto got = world.cast(p, Eigen::Vector3d(10.0, 2.0, 1.0));
  ASSERT_TRUE(got.has_value());
  EXPECT_NEAR(*got, 2.0, 1e-4);
  const auto fraction = world.closest_hit_fraction(p.cast<float>(), Eigen::Vector3f(10, 2, 1));
  ASSERT_TRUE(fraction.has_value());
  EXPECT_NEAR(*fraction, 2.0 / 13.0, 1e-6);
}

TEST(WorldTest, ThousandsOfRandomRaysFromInsideAllHitTheSurface) {
  World world(test::box_room(kLo, kHi));
  std::mt19937_64 rng(20250721);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  const double reach = (kHi - kLo).norm() + 1.0;
  for (int i = 0; i < 5000; ++i) {
    const Eigen::Vector3d p(kLo.x() + 1e-3 + u(rng) * (kHi.x() - kLo.x() - 2e-3),
                            kLo.y() + 1e-3 + u(rng) * (kHi.y() - kLo.y() - 2e-3),
                            kLo.z() + 1e-3 + u(rng) * (kHi.z() - kLo.z() - 2e-3));
    Eigen::Vector3d d(g(rng), g(rng), g(rng));
    d.normalize();
    const auto got = world.cast(p, p + reach * d);
    ASSERT_TRUE(got.has_value()) << "ray " << i;
    const Eigen::Vector3d hit = p + *got * d;
    EXPECT_LT(distance_to_box_surface(hit), 1e-4) << "ray " << i;
    EXPECT_NEAR(*got, exit_distance(p, d), 1e-4) << "ray " << i;
  }
}

TEST(WorldTest, RejectsMeshesItCannotBuild) {
  EXPECT_THROW(World{TriangleMesh{}}, std::invalid_argument);
  TriangleMesh bad_index = test::box_room(kLo, kHi);
  bad_index.triangles[3] = Eigen::Vector3i(0, 1, 8);
  try {
    World world(bad_index);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("8"), std::string::npos) << e.what();
  }
  TriangleMesh negative = test::box_room(kLo, kHi);
  negative.triangles[0] = Eigen::Vector3i(-1, 1, 2);
  EXPECT_THROW(World{negative}, std::invalid_argument);
  TriangleMesh nan_vertex = test::box_room(kLo, kHi);
  nan_vertex.vertices[2].y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(World{nan_vertex}, std::invalid_argument);
}

TEST(WorldTest, HoldsTheBuildingAsAStaticBodyUnderGravity) {
  World world(test::box_room(kLo, kHi));
  btDiscreteDynamicsWorld& dyn = world.dynamics();
  EXPECT_EQ(dyn.getNumCollisionObjects(), 1);
  EXPECT_TRUE(world.static_body().isStaticObject());
  EXPECT_EQ(world.static_body().getCollisionShape(), &world.mesh_shape());
  EXPECT_NEAR(dyn.getGravity().z(), -9.81, 1e-6);

  // A ball dropped inside comes to rest on the floor mesh (z = kLo.z), not through it.
  btSphereShape ball_shape(0.1f);
  btVector3 inertia(0, 0, 0);
  ball_shape.calculateLocalInertia(1.0f, inertia);
  btDefaultMotionState motion(
      btTransform(btQuaternion::getIdentity(), btVector3(1.0f, 2.0f, 1.0f)));
  btRigidBody ball(btRigidBody::btRigidBodyConstructionInfo(1.0f, &motion, &ball_shape, inertia));
  dyn.addRigidBody(&ball);
  for (int i = 0; i < 480; ++i) dyn.stepSimulation(1.0f / 240.0f, 0);
  const double z = ball.getCenterOfMassPosition().z();
  dyn.removeRigidBody(&ball);
  EXPECT_NEAR(z, kLo.z() + 0.1, 0.01);
}

}  // namespace
}  // namespace tabv::scenarios
