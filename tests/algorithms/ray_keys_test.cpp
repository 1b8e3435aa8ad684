// The tree-free DDA must visit exactly the keys octomap::OcTree::computeRayKeys returns.

#include "algorithms/map/ray_keys.hpp"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <random>
#include <vector>

namespace tabv::algorithms {
namespace {

octomap::point3d to_octomap(const Eigen::Vector3f& p) { return {p.x(), p.y(), p.z()}; }

std::vector<octomap::OcTreeKey> octree_keys(const octomap::OcTree& tree, const Eigen::Vector3f& a,
                                            const Eigen::Vector3f& b, bool* ok) {
  octomap::KeyRay ray;
  *ok = tree.computeRayKeys(to_octomap(a), to_octomap(b), ray);
  return {ray.begin(), ray.end()};
}

/// Random rays of 0-5 m, a third of them starting or ending exactly on voxel faces (multiples
/// of the resolution) or running along an axis, where floating point ties bite.
std::vector<std::pair<Eigen::Vector3f, Eigen::Vector3f>> random_rays(double res, int count,
                                                                     std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> pos(-12.0f, 12.0f);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::uniform_real_distribution<float> len(0.0f, 5.0f);
  std::uniform_int_distribution<int> kind(0, 5);
  std::uniform_int_distribution<int> grid(-100, 100);
  std::vector<std::pair<Eigen::Vector3f, Eigen::Vector3f>> rays;
  for (int i = 0; i < count; ++i) {
    Eigen::Vector3f a(pos(rng), pos(rng), pos(rng));
    Eigen::Vector3f d(unit(rng), unit(rng), unit(rng));
    const int k = kind(rng);
    if (k == 0) a = Eigen::Vector3f(grid(rng), grid(rng), grid(rng)) * static_cast<float>(res);
    if (k == 1) d[i % 3] = 0.0f;                                            // in a plane
    if (k == 2) d = Eigen::Vector3f::Unit(i % 3) * (i % 2 ? 1.0f : -1.0f);  // along an axis
    if (d.norm() < 1e-3f) d = Eigen::Vector3f::UnitX();
    Eigen::Vector3f b = a + d.normalized() * len(rng);
    if (k == 3)
      b = Eigen::Vector3f(grid(rng), grid(rng), grid(rng)) * static_cast<float>(res) * 0.05f + a;
    rays.emplace_back(a, b);
  }
  return rays;
}

class RayKeysTest : public ::testing::TestWithParam<double> {};

TEST_P(RayKeysTest, KeysEqualOcTreeComputeRayKeysOnRandomRays) {
  const double res = GetParam();
  const octomap::OcTree tree(res);
  const RayKeyTracer tracer(res);
  std::vector<octomap::OcTreeKey> mine;
  int compared = 0, total_keys = 0;
  for (const auto& [a, b] : random_rays(res, 20000, 7)) {
    bool ok = false;
    const auto theirs = octree_keys(tree, a, b, &ok);
    ASSERT_EQ(tracer.compute_ray_keys(a, b, mine), ok);
    ASSERT_EQ(mine.size(), theirs.size()) << "ray " << a.transpose() << " -> " << b.transpose();
    for (std::size_t i = 0; i < mine.size(); ++i) ASSERT_EQ(mine[i], theirs[i]) << "key " << i;
    ++compared;
    total_keys += static_cast<int>(mine.size());
  }
  EXPECT_EQ(compared, 20000);
  EXPECT_GT(total_keys, 20000 * 5);  // the rays are long enough to be a real test
}

TEST_P(RayKeysTest, CoordToKeyEqualsOcTree) {
  const double res = GetParam();
  const octomap::OcTree tree(res);
  const RayKeyTracer tracer(res);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<float> pos(-50.0f, 50.0f);
  for (int i = 0; i < 20000; ++i) {
    Eigen::Vector3f p(pos(rng), pos(rng), pos(rng));
    if (i % 4 == 0) p = (p / static_cast<float>(res)).array().round() * static_cast<float>(res);
    octomap::OcTreeKey expected;
    ASSERT_TRUE(tree.coordToKeyChecked(to_octomap(p), expected));
    const auto key = tracer.coord_to_key(p);
    ASSERT_TRUE(key.has_value());
    ASSERT_EQ(*key, expected) << p.transpose();
    const octomap::point3d c = tree.keyToCoord(expected);
    ASSERT_EQ(tracer.key_to_point(expected), Eigen::Vector3f(c.x(), c.y(), c.z()));
  }
}

INSTANTIATE_TEST_SUITE_P(Resolutions, RayKeysTest, ::testing::Values(0.1, 0.05, 0.25));

TEST(RayKeysClipTest, ClippedWalkIsThePrefixInsideTheBox) {
  const double res = 0.1;
  const octomap::OcTree tree(res);
  const RayKeyTracer tracer(res);
  KeyBox box;
  box.extend(tree.coordToKey(-2.0, -2.0, -1.0));
  box.extend(tree.coordToKey(2.0, 2.0, 1.0));
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<float> inside(-1.9f, 1.9f);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  for (int i = 0; i < 5000; ++i) {
    const Eigen::Vector3f a(inside(rng), inside(rng), inside(rng) * 0.5f);
    const Eigen::Vector3f b =
        a + Eigen::Vector3f(unit(rng), unit(rng), unit(rng)).normalized() * 4.5f;
    bool ok = false;
    const auto full = octree_keys(tree, a, b, &ok);
    ASSERT_TRUE(ok);
    std::vector<octomap::OcTreeKey> expected;
    for (const auto& k : full) {
      if (!box.contains(k)) break;
      expected.push_back(k);
    }
    std::vector<octomap::OcTreeKey> clipped;
    tracer.trace(
        a, b,
        [&](const octomap::OcTreeKey& k) {
          clipped.push_back(k);
          return true;
        },
        &box);
    ASSERT_EQ(clipped, expected);

    // The grid's index walk: the same cells as linear indices.
    const std::int32_t dims[3] = {box.max[0] - box.min[0] + 1, box.max[1] - box.min[1] + 1, 0};
    const std::int32_t strides[3] = {1, dims[0], dims[0] * dims[1]};
    std::vector<std::int32_t> indices, expected_indices;
    for (const auto& k : expected)
      expected_indices.push_back((k[0] - box.min[0]) + strides[1] * (k[1] - box.min[1]) +
                                 strides[2] * (k[2] - box.min[2]));
    tracer.trace_indices(a, b, box, strides, [&](std::int32_t index) { indices.push_back(index); });
    ASSERT_EQ(indices, expected_indices);
  }
}

TEST(RayKeysClipTest, IndexWalkFromOutsideTheBoxVisitsTheCellsInside) {
  const double res = 0.1;
  const octomap::OcTree tree(res);
  const RayKeyTracer tracer(res);
  KeyBox box;
  box.extend(tree.coordToKey(0.0, 0.0, 0.0));
  box.extend(tree.coordToKey(0.95, 0.95, 0.95));
  const std::int32_t strides[3] = {1, 10, 100};
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<float> coord(-1.5f, 2.5f);
  int inside_total = 0;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3f a(coord(rng), coord(rng), coord(rng));
    const Eigen::Vector3f b(coord(rng), coord(rng), coord(rng));
    bool ok = false;
    std::vector<std::int32_t> expected, indices;
    for (const auto& k : octree_keys(tree, a, b, &ok))
      if (box.contains(k))
        expected.push_back((k[0] - box.min[0]) + 10 * (k[1] - box.min[1]) +
                           100 * (k[2] - box.min[2]));
    tracer.trace_indices(a, b, box, strides, [&](std::int32_t index) { indices.push_back(index); });
    ASSERT_EQ(indices, expected) << a.transpose() << " -> " << b.transpose();
    inside_total += static_cast<int>(indices.size());
  }
  EXPECT_GT(inside_total, 3000);
}

TEST(RayKeysClipTest, OutOfTreeRangeVisitsNothing) {
  const RayKeyTracer tracer(0.1);
  std::vector<octomap::OcTreeKey> keys{octomap::OcTreeKey(1, 2, 3)};
  EXPECT_FALSE(
      tracer.compute_ray_keys(Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(4000.0f, 0, 0), keys));
  EXPECT_TRUE(keys.empty());
}

}  // namespace
}  // namespace tabv::algorithms
