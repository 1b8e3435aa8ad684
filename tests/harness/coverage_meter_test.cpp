// The coverage meter against hand-made truth and maps: the global fraction and the local one
// around a point (issue 12's "time in covered space"), counted by brute force over the voxels.

#include "harness/coverage_meter.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace tabv::harness {
namespace {

using Eigen::Vector3d;

// A 4 x 4 x 1 m box, every 0.1 m voxel explorable, and a map of the same box and resolution.
scenarios::GroundTruth open_box() {
  scenarios::GroundTruth t;
  t.resolution_m = 0.1;
  t.origin = Vector3d(0, 0, 0);
  t.dims = Eigen::Vector3i(40, 40, 10);
  t.explorable.assign(40 * 40 * 10, 1);
  t.explorable_count = t.explorable.size();
  return t;
}

TEST(CoverageMeterTest, LocalCoverageIsTheObservedShareOfTheBallByBruteForce) {
  const scenarios::GroundTruth truth = open_box();
  algorithms::OccupancyGrid map(Eigen::AlignedBox3d(Vector3d(0, 0, 0), Vector3d(4, 4, 1)));
  CoverageMeter meter(truth, map);
  // Everything west of x = 1.5 observed (free).
  std::vector<std::int32_t> west;
  for (int z = 0; z < 10; ++z)
    for (int y = 0; y < 40; ++y)
      for (int x = 0; x < 15; ++x) {
        const auto i = map.coord_to_index(Vector3d(0.05 + 0.1 * x, 0.05 + 0.1 * y, 0.05 + 0.1 * z));
        ASSERT_TRUE(i);
        west.push_back(*i);
      }
  meter.add(map.update_cells(west, {}), map);
  EXPECT_NEAR(meter.coverage(), 15.0 / 40.0, 1e-12);

  for (const Vector3d& p : {Vector3d(1.5, 2.0, 0.5), Vector3d(0.6, 0.7, 0.3), Vector3d(3.2, 2.0, 0.5)}) {
    // Brute force: voxel centres within 1 m of p, observed if x < 1.5.
    int all = 0, seen = 0;
    for (int z = 0; z < 10; ++z)
      for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 40; ++x) {
          const Vector3d c(0.05 + 0.1 * x, 0.05 + 0.1 * y, 0.05 + 0.1 * z);
          if ((c - p).norm() > 1.0) continue;
          ++all;
          seen += x < 15;
        }
    EXPECT_NEAR(meter.local_coverage(p, 1.0, map), static_cast<double>(seen) / all, 1e-12)
        << p.transpose();
  }
  EXPECT_EQ(meter.local_coverage(Vector3d(0.4, 2.0, 0.5), 1.0, map), 1.0);  // all west
  EXPECT_EQ(meter.local_coverage(Vector3d(3.2, 2.0, 0.5), 1.0, map), 0.0);  // all east
  EXPECT_EQ(meter.local_coverage(Vector3d(9, 9, 9), 1.0, map), 1.0);        // outside: nothing to see
}

}  // namespace
}  // namespace tabv::harness
