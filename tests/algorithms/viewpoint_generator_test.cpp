// Raw viewpoint sampling and Alg. 1 on hand-built maps with the real ground segments and
// inflated views (algorithms/viewpoint/raw_viewpoints.hpp, viewpoint_generator.hpp).

#include "algorithms/viewpoint/viewpoint_generator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <set>

#include "algorithms/frontier/frontier_finder.hpp"
#include "algorithms/ground/ground_segments.hpp"
#include "algorithms/inflation/inflated_views.hpp"
#include "algorithms/viewpoint/coverage_greedy.hpp"
#include "algorithms/viewpoint/ground_viewpoint_world.hpp"
#include "algorithms/viewpoint/raw_viewpoints.hpp"
#include "algorithms/viewpoint/yaw_optimizer.hpp"
#include "algorithms/viewpoint_test_world.hpp"

namespace tabv::algorithms {
namespace {

using Eigen::Vector3d;
using test::Fill;
using test::in_box;
using vehicle::Modality;

constexpr double kDeg = std::numbers::pi / 180.0;

// ---- Sampling -------------------------------------------------------------------------------

/// A free 10 x 10 x 4 m map and a cluster (a 1 x 1 m vertical plane of cells at x = 5) whose
/// normal is set to +x.
struct OpenScene {
  OccupancyGrid grid;
  FrontierCluster cluster;
  explicit OpenScene(const std::function<Fill(const Vector3d&)>& classify =
                         [](const Vector3d&) { return Fill::kFree; })
      : grid(test::make_grid(Eigen::AlignedBox3d(Vector3d(0, 0, 0), Vector3d(10, 10, 4)), 0.1,
                             classify)) {
    std::vector<std::int32_t> cells;
    for (int y = 0; y < 10; ++y)
      for (int z = 0; z < 10; ++z)
        cells.push_back(*grid.coord_to_index({5.05, 4.55 + 0.1 * y, 1.55 + 0.1 * z}));
    cluster = test::make_cluster(grid, cells, 7);
    cluster.normal = Vector3d::UnitX();
  }
};

TEST(RawViewpointsTest, AerialSamplesFillTheCylinderAroundTheNormal) {
  const OpenScene s;
  const test::FakeWorld world(s.grid);
  const ViewpointOptions options;
  const std::vector<Vector3d> ps = sample_aerial_positions(s.grid, world, s.cluster, options);
  ASSERT_EQ(ps.size(), 4u * 13u * 3u);  // rings x azimuths (+-90 by 15) x heights
  std::set<long> radii, heights, azimuths;
  for (const Vector3d& p : ps) {
    const Vector3d d = p - s.cluster.mean;
    radii.insert(std::lround(d.head<2>().norm() * 1000));
    heights.insert(std::lround(d.z() * 1000));
    const double az = std::atan2(d.y(), d.x()) / kDeg;
    EXPECT_LE(std::abs(az), 90.0 + 1e-9);
    azimuths.insert(std::lround(az));
  }
  EXPECT_EQ(radii, (std::set<long>{1000, 1667, 2333, 3000}));
  EXPECT_EQ(heights, (std::set<long>{-500, 0, 500}));
  EXPECT_EQ(azimuths.size(), 13u);
  EXPECT_EQ(*azimuths.begin(), -90);
}

TEST(RawViewpointsTest, FlatClusterSamplesTheFullCircle) {
  OpenScene s;
  s.cluster.normal = Vector3d(0.05, 0.0, 1.0).normalized();
  const test::FakeWorld world(s.grid);
  EXPECT_EQ(sample_aerial_positions(s.grid, world, s.cluster, {}).size(), 4u * 24u * 3u);
  EXPECT_EQ(aerial_azimuths(Vector3d::UnitX(), {}).size(), 13u);
  ViewpointOptions all_round;
  all_round.aerial_azimuth_half_range_deg = 180.0;
  EXPECT_EQ(aerial_azimuths(Vector3d::UnitX(), all_round).size(), 24u);  // -180 = +180 once
}

TEST(RawViewpointsTest, AerialSamplesInObstaclesOrUnknownSpaceAreRejected) {
  // An occupied pillar and an unknown block inside the cylinder; clearance 0.3 m.
  auto classify = [](const Vector3d& c) {
    if (in_box(c, {6.5, 4.0, 0.0}, {6.9, 6.0, 4.0})) return Fill::kOccupied;
    if (in_box(c, {5.5, 6.5, 0.0}, {8.5, 8.5, 4.0})) return Fill::kUnknown;
    return Fill::kFree;
  };
  const OpenScene open;
  const OpenScene s(classify);
  const test::FakeWorld all_free(open.grid);
  const test::FakeWorld world(s.grid, 0.3);
  const std::vector<Vector3d> every =
      sample_aerial_positions(open.grid, all_free, open.cluster, {});
  const std::vector<Vector3d> kept = sample_aerial_positions(s.grid, world, s.cluster, {});
  // Independent answer: the full set filtered by the scene's geometry, written out here: a
  // position is bad if its cell lies in the unknown block or the nearest pillar cell centre
  // (x 6.55..6.85, y 4.05..5.95, z 0.05..3.95 on the 0.1 m lattice) is within 0.3 m.
  auto lattice = [](double v, double lo, double hi) {
    return std::clamp(0.05 + 0.1 * std::round((v - 0.05) / 0.1), lo, hi);
  };
  std::vector<Vector3d> expected;
  for (const Vector3d& p : every) {
    const Vector3d cell = s.grid.index_to_coord(*s.grid.coord_to_index(p));
    const Vector3d nearest(lattice(p.x(), 6.55, 6.85), lattice(p.y(), 4.05, 5.95),
                           lattice(p.z(), 0.05, 3.95));
    if (in_box(cell, {5.5, 6.5, 0.0}, {8.5, 8.5, 4.0}) || (nearest - p).norm() <= 0.3) continue;
    expected.push_back(p);
  }
  EXPECT_LT(kept.size(), every.size());
  EXPECT_EQ(kept, expected);
  for (const Vector3d& p : kept) {
    EXPECT_EQ(s.grid.state(p), CellState::kFree);
    EXPECT_FALSE(world.aerial_blocked(p));
  }
}

TEST(RawViewpointsTest, TerrestrialSamplesSitOnGroundWithinRadiusAndSpacing) {
  // A floor (occupied z < 0.1) in a free room; ground cells: the layer above it, everywhere
  // except within 0.3 m of a box obstacle.
  auto classify = [](const Vector3d& c) {
    if (c.z() < 0.1 || in_box(c, {3.0, 4.0, 0.0}, {3.5, 6.0, 1.0})) return Fill::kOccupied;
    return Fill::kFree;
  };
  const OpenScene s(classify);
  test::FakeWorld world(s.grid, 0.25);  // the floor's centres (z 0.05) are 0.3 m below
  for (std::int32_t i = 0; i < s.grid.cell_count(); ++i) {
    const Vector3d c = s.grid.index_to_coord(i);
    if (std::abs(c.z() - 0.15) < 1e-6 && s.grid.state(i) == CellState::kFree) world.ground[i] = 0.1;
  }
  const ViewpointOptions options;
  const std::vector<Vector3d> ps = sample_terrestrial_positions(s.grid, world, s.cluster, options);
  ASSERT_GT(ps.size(), 20u);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    EXPECT_NEAR(ps[i].z(), 0.35, 1e-9);
    EXPECT_LE((ps[i] - s.cluster.mean).norm(), 3.0 + 1e-9);
    EXPECT_FALSE(world.terrestrial_blocked(ps[i]));
    for (std::size_t j = 0; j < i; ++j) EXPECT_GE((ps[i] - ps[j]).norm(), 0.5 - 1e-9);
    if (i > 0)
      EXPECT_GE((ps[i] - s.cluster.mean).norm(), (ps[i - 1] - s.cluster.mean).norm() - 1e-12);
  }
  // Maximal: every valid ground viewpoint within the radius has a sample within the spacing.
  for (const auto& [cell, z] : world.ground) {
    const Vector3d c = s.grid.index_to_coord(cell);
    const Vector3d p(c.x(), c.y(), z + 0.25);
    if ((p - s.cluster.mean).norm() > 3.0 || world.terrestrial_blocked(p)) continue;
    double nearest = 1e9;
    for (const Vector3d& q : ps) nearest = std::min(nearest, (q - p).norm());
    EXPECT_LT(nearest, 0.5) << p.transpose();
  }
}

// ---- Alg. 1 on frontier clusters of hand-built maps ------------------------------------------

/// A map with the real frontier finder, ground segments and inflated views on top.
struct ExploredScene {
  OccupancyGrid grid;
  FrontierFinder finder;
  GroundSegments ground;
  InflatedViews views;
  GroundViewpointWorld world;

  ExploredScene(const Eigen::AlignedBox3d& box,
                const std::function<Fill(const Vector3d&)>& classify)
      : grid(test::make_grid(box, 0.1, classify)),
        finder(grid),
        ground(grid),
        views(grid, ground),
        world(ground, views) {}

  [[nodiscard]] const FrontierCluster& cluster_at(const Vector3d& p) const {
    const int id = finder.cluster_id_of(*grid.coord_to_index(p));
    EXPECT_GE(id, 0) << "no cluster at " << p.transpose();
    return *finder.find(id);
  }
};

/// Coverage (weight fraction) reached by a strategy's viewpoints, recounted from scratch.
double coverage_of(const std::vector<Viewpoint>& vps, const RawViewpoints& raw) {
  std::vector<std::uint8_t> covered(raw.targets.size(), 0);
  for (const Viewpoint& v : vps) {
    const auto& pool = v.modality == Modality::kAerial ? raw.air : raw.ground;
    const auto it = std::find_if(pool.begin(), pool.end(), [&](const ViewpointCoverage& c) {
      return c.viewpoint.position == v.position;
    });
    EXPECT_NE(it, pool.end());
    for (const std::int32_t t : it->visible) covered[static_cast<std::size_t>(t)] = 1;
  }
  std::int32_t w = 0;
  for (std::size_t i = 0; i < covered.size(); ++i) w += covered[i] ? raw.targets.weights[i] : 0;
  return static_cast<double>(w) / raw.targets.total_weight;
}

/// A 6 x 6 x 2.5 m room with a floor and a pillar of `top_m` x `top_m` up to z = 1.5 m; the
/// 0.6 x 0.6 x 0.3 m block above the pillar's centre is unknown, so the frontier sits on and
/// around the pillar's top.
ExploredScene pillar_scene(double top_m) {
  const double lo = 3.0 - 0.5 * top_m, hi = 3.0 + 0.5 * top_m;
  return ExploredScene(Eigen::AlignedBox3d(Vector3d(0, 0, 0), Vector3d(6, 6, 2.5)),
                       [=](const Vector3d& c) {
                         if (c.z() < 0.1) return Fill::kOccupied;
                         if (in_box(c, {lo, lo, 0.0}, {hi, hi, 1.5})) return Fill::kOccupied;
                         if (in_box(c, {2.7, 2.7, 1.6}, {3.3, 3.3, 1.9})) return Fill::kUnknown;
                         return Fill::kFree;
                       });
}

TEST(ViewpointGeneratorTest, ClusterOnAnUnreachablePlatformGetsNoTerrestrialViewpoint) {
  // The pillar's 0.6 x 0.6 m top (36 cells) is below the ground segments' minimum size: no
  // ground there; from the floor (sensor at 0.35 m, +-15 deg) the cluster at 1.5-2.0 m is out
  // of the vertical FoV within 3 m. So HS is completed by aerial viewpoints alone.
  const ExploredScene s = pillar_scene(0.6);
  const FrontierCluster& cluster = s.cluster_at({3.05, 3.05, 1.55});
  const ViewpointGenerator gen(s.grid, s.world, vehicle::sensor_by_name("depth"));
  const std::vector<Vector3d> ground_ps =
      sample_terrestrial_positions(s.grid, s.world, cluster, gen.options());
  ASSERT_FALSE(ground_ps.empty());                                     // the floor around is ground
  for (const Vector3d& p : ground_ps) EXPECT_NEAR(p.z(), 0.35, 1e-9);  // none on the pillar
  const RawViewpoints raw = gen.raw_viewpoints(cluster);
  EXPECT_TRUE(raw.ground.empty());
  const ViewpointGroup g = gen.select(cluster.id, raw);
  ASSERT_FALSE(g.hs.empty());
  for (const Viewpoint& v : g.hs) EXPECT_EQ(v.modality, Modality::kAerial);
  ASSERT_EQ(g.hs.size(), g.as.size());  // the aerial top-up from nothing is the AS greedy
  for (std::size_t i = 0; i < g.hs.size(); ++i) EXPECT_EQ(g.hs[i].position, g.as[i].position);
}

TEST(ViewpointGeneratorTest, PlatformLargeEnoughToBeGroundGetsTerrestrialViewpointsOnIt) {
  // The same scene with a 1.6 x 1.6 m top: a ground segment, so the vehicle may land there and
  // roll; its terrestrial viewpoints sit 0.25 m above the top. (The cluster lies below their
  // sensor: with the planner's upper-half FoV they would see none of it, so this eligibility
  // test uses the half about the horizon.)
  const ExploredScene s = pillar_scene(1.6);
  const FrontierCluster& cluster = s.cluster_at({3.05, 3.05, 1.55});
  ViewpointOptions o;
  o.terrestrial_fov_upper_half = false;
  const ViewpointGenerator gen(s.grid, s.world, vehicle::sensor_by_name("depth"), o);
  const ViewpointGroup g = gen.generate(cluster);
  ASSERT_FALSE(g.hs.empty());
  EXPECT_EQ(g.hs.front().modality, Modality::kTerrestrial);
  EXPECT_NEAR(g.hs.front().position.z(), 1.75, 1e-9);
}

TEST(ViewpointGeneratorTest, ClusterVisibleOnlyFromAboveGetsHsCompletedByAerialViewpoints) {
  // An 8 x 8 x 2.5 m room, floor; the part x > 5 unknown over the full height. Its
  // x = 5 face is a frontier from 0.1 to 2.5 m; the rolling sensor (0.35 m, +-15 deg) sees
  // only its lower part, so HS takes terrestrial viewpoints first and aerial ones after.
  const ExploredScene s(Eigen::AlignedBox3d(Vector3d(0, 0, 0), Vector3d(8, 8, 2.5)),
                        [](const Vector3d& c) {
                          if (c.z() < 0.1) return Fill::kOccupied;
                          if (in_box(c, {5.0, 0.0, 0.1}, {8.0, 8.0, 2.5})) return Fill::kUnknown;
                          return Fill::kFree;
                        });
  const FrontierCluster& cluster = s.cluster_at({4.95, 4.05, 1.25});
  EXPECT_GT(std::abs(cluster.normal.x()), 0.9);
  const ViewpointGenerator gen(s.grid, s.world, vehicle::sensor_by_name("depth"));
  const RawViewpoints raw = gen.raw_viewpoints(cluster);
  ASSERT_FALSE(raw.ground.empty());
  ASSERT_FALSE(raw.air.empty());
  // Independent answer: even all terrestrial candidates together miss the upper part.
  std::vector<ViewpointCoverage> all_ground = raw.ground;
  std::vector<Viewpoint> everything;
  for (const auto& c : all_ground) everything.push_back(c.viewpoint);
  EXPECT_LT(coverage_of(everything, raw), 0.95);

  const ViewpointGroup g = gen.select(cluster.id, raw);
  ASSERT_GE(g.hs.size(), 2u);
  EXPECT_EQ(g.hs.front().modality, Modality::kTerrestrial);
  EXPECT_EQ(g.hs.back().modality, Modality::kAerial);
  for (std::size_t i = 1; i < g.hs.size(); ++i)  // terrestrial first, then aerial only
    EXPECT_FALSE(g.hs[i - 1].modality == Modality::kAerial &&
                 g.hs[i].modality == Modality::kTerrestrial);
  for (const Viewpoint& v : g.as) EXPECT_EQ(v.modality, Modality::kAerial);
  // Each pick's gain meets the 15 % rule; gains add up to the recounted coverage.
  for (const auto* set : {&g.as, &g.hs}) {
    std::int32_t sum = 0;
    for (const Viewpoint& v : *set) {
      EXPECT_GE(v.gain, 0.15 * cluster.size());
      EXPECT_GE(v.ig, v.gain);
      EXPECT_GE(v.ig, gen.options().min_visible_cells);
      sum += v.gain;
    }
    EXPECT_NEAR(static_cast<double>(sum) / cluster.size(), coverage_of(*set, raw), 1e-12);
  }
  // Terrestrial sensor positions sit 0.25 m above the floor's surface (z = 0.1).
  for (const Viewpoint& v : g.hs)
    if (v.modality == Modality::kTerrestrial) EXPECT_NEAR(v.position.z(), 0.35, 1e-9);
  // Means.
  EXPECT_TRUE(g.mean_as.position.isApprox(mean_pose(g.as).position));
  EXPECT_EQ(g.cluster_id, cluster.id);
}

TEST(ViewpointGeneratorTest, GreedyOnRealCandidatesReachesOneMinusInvEOfBruteForce) {
  // The tall-face scene with a coarse cylinder (2 rings x 7 azimuths x 3 heights) so that
  // every subset of the greedy's size can be enumerated.
  const ExploredScene s(Eigen::AlignedBox3d(Vector3d(0, 0, 0), Vector3d(8, 8, 2.5)),
                        [](const Vector3d& c) {
                          if (c.z() < 0.1) return Fill::kOccupied;
                          if (in_box(c, {5.0, 0.0, 0.1}, {8.0, 8.0, 2.5})) return Fill::kUnknown;
                          return Fill::kFree;
                        });
  ViewpointOptions options;
  options.aerial_rings = 2;
  options.aerial_azimuth_step_deg = 30.0;
  options.terrestrial_min_spacing_m = 1.0;
  const ViewpointGenerator gen(s.grid, s.world, vehicle::sensor_by_name("depth"), options);
  const RawViewpoints raw = gen.raw_viewpoints(s.cluster_at({4.95, 4.05, 1.25}));
  for (const auto* pool : {&raw.air, &raw.ground}) {
    ASSERT_LE(pool->size(), 40u);
    CoverageState state = CoverageState::empty_for(raw.targets);
    const auto picks = greedy_cover(*pool, raw.targets.weights, {1.0, 0.0}, state);
    ASSERT_FALSE(picks.empty());
    const std::size_t k = std::min<std::size_t>(picks.size(), 3);
    std::int32_t greedy_k = 0;
    for (std::size_t i = 0; i < k; ++i) greedy_k += picks[i].gain;
    // Brute force over all k-subsets.
    std::int32_t best = 0;
    std::vector<std::size_t> idx;
    std::function<void(std::size_t)> rec = [&](std::size_t from) {
      if (idx.size() == k) {
        std::vector<std::uint8_t> cov(raw.targets.size(), 0);
        std::int32_t w = 0;
        for (const std::size_t c : idx)
          for (const std::int32_t t : (*pool)[c].visible)
            if (!cov[static_cast<std::size_t>(t)]) {
              cov[static_cast<std::size_t>(t)] = 1;
              w += raw.targets.weights[static_cast<std::size_t>(t)];
            }
        best = std::max(best, w);
        return;
      }
      for (std::size_t i = from; i < pool->size(); ++i) {
        idx.push_back(i);
        rec(i + 1);
        idx.pop_back();
      }
    };
    rec(0);
    EXPECT_GE(greedy_k, (1.0 - 1.0 / std::exp(1.0)) * best);
    EXPECT_LE(greedy_k, best);
  }
}

/// generate() (lazy greedy) against select(raw_viewpoints()) (every candidate scored).
void expect_same_group(const ViewpointGroup& lazy, const ViewpointGroup& eager) {
  EXPECT_EQ(lazy.cluster_id, eager.cluster_id);
  for (const auto& [a, b] : {std::pair{&lazy.as, &eager.as}, std::pair{&lazy.hs, &eager.hs}}) {
    ASSERT_EQ(a->size(), b->size());
    for (std::size_t i = 0; i < a->size(); ++i) {
      EXPECT_EQ((*a)[i].position, (*b)[i].position);
      EXPECT_EQ((*a)[i].yaw_rad, (*b)[i].yaw_rad);
      EXPECT_EQ((*a)[i].modality, (*b)[i].modality);
      EXPECT_EQ((*a)[i].ig, (*b)[i].ig);
      EXPECT_EQ((*a)[i].gain, (*b)[i].gain);
    }
  }
}

TEST(ViewpointGeneratorTest, LazyGenerationEqualsEvaluatingEveryCandidate) {
  const ExploredScene pillar = pillar_scene(1.6);
  const ExploredScene face(Eigen::AlignedBox3d(Vector3d(0, 0, 0), Vector3d(8, 8, 2.5)),
                           [](const Vector3d& c) {
                             if (c.z() < 0.1) return Fill::kOccupied;
                             if (in_box(c, {4.0, 2.0, 1.0}, {4.3, 5.0, 2.5}))
                               return Fill::kOccupied;  // an occluder
                             if (in_box(c, {5.0, 0.0, 0.1}, {8.0, 8.0, 2.5})) return Fill::kUnknown;
                             return Fill::kFree;
                           });
  int groups = 0;
  for (const ExploredScene* s : {&pillar, &face}) {
    for (const char* sensor : {"depth", "lidar", "livox"}) {
      for (const bool literal : {false, true}) {
        ViewpointOptions options;
        options.hs_excludes_as_viewpoints = literal;
        const ViewpointGenerator gen(s->grid, s->world, vehicle::sensor_by_name(sensor), options);
        for (const FrontierCluster& c : s->finder.clusters()) {
          expect_same_group(gen.generate(c), gen.select(c.id, gen.raw_viewpoints(c)));
          ++groups;
        }
      }
    }
  }
  EXPECT_GT(groups, 12);
}

TEST(ViewpointGeneratorTest, GenerationIsDeterministic) {
  const ExploredScene s = pillar_scene(1.6);
  const FrontierCluster& cluster = s.cluster_at({3.05, 3.05, 1.55});
  const ViewpointGenerator gen(s.grid, s.world, vehicle::sensor_by_name("lidar"));
  const ViewpointGroup a = gen.generate(cluster), b = gen.generate(cluster);
  ASSERT_EQ(a.as.size(), b.as.size());
  ASSERT_EQ(a.hs.size(), b.hs.size());
  for (std::size_t i = 0; i < a.as.size(); ++i) {
    EXPECT_EQ(a.as[i].position, b.as[i].position);
    EXPECT_EQ(a.as[i].yaw_rad, b.as[i].yaw_rad);
  }
}

TEST(ViewpointGeneratorTest, RejectsBadOptions) {
  const OpenScene s;
  const test::FakeWorld world(s.grid);
  ViewpointOptions bad;
  bad.aerial_radius_max_m = 0.5;  // below d_min
  EXPECT_THROW(ViewpointGenerator(s.grid, world, vehicle::sensor_by_name("depth"), bad),
               std::invalid_argument);
  bad = {};
  bad.coverage_target = 1.5;
  EXPECT_THROW(ViewpointGenerator(s.grid, world, vehicle::sensor_by_name("depth"), bad),
               std::invalid_argument);
}

}  // namespace
}  // namespace tabv::algorithms
