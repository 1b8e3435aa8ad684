// Tests of vehicle/model.cpp: the paper's sensors (Supp. 7, 10; PARAMETERS.md "Sensors"),
// the voxel-matched ray counts, the terrestrial FoV and the ray layouts, against
// hand-computed answers.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>
#include <tuple>

#include "vehicle/model.hpp"

namespace tabv::vehicle {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double azimuth_deg(const Eigen::Vector3f& d) { return std::atan2(d.y(), d.x()) / kDeg; }
double elevation_deg(const Eigen::Vector3f& d) {
  return std::atan2(d.z(), std::hypot(d.x(), d.y())) / kDeg;
}

TEST(SensorModelTest, DepthCameraAtTenCentimetresHas56By38Rays) {
  const SensorModel m = sensor_by_name("depth", 0.1);
  EXPECT_EQ(m.projection, Projection::kPinhole);
  EXPECT_DOUBLE_EQ(m.h_fov_deg, 90.0);
  EXPECT_DOUBLE_EQ(m.v_fov_deg, 60.0);
  EXPECT_DOUBLE_EQ(m.max_range_m, 3.5);
  EXPECT_EQ(m.columns, 56);  // ceil(pi/2 * 3.5 / 0.1) = 55 intervals, 56 rays
  EXPECT_EQ(m.rows, 38);     // ceil(pi/3 * 3.5 / 0.1) = 37 intervals, 38 rays
  EXPECT_EQ(m.ray_count(), 56 * 38);
}

TEST(SensorModelTest, LidarWrapsAroundWithoutRepeatingItsFirstColumn) {
  const SensorModel m = sensor_by_name("lidar", 0.1);
  EXPECT_EQ(m.projection, Projection::kSpherical);
  EXPECT_DOUBLE_EQ(m.h_fov_deg, 360.0);
  EXPECT_DOUBLE_EQ(m.max_range_m, 4.5);
  EXPECT_EQ(m.columns, 283);  // ceil(2 pi * 4.5 / 0.1) = 283 intervals = 283 columns (wraps)
  EXPECT_EQ(m.rows, 49);      // ceil(pi/3 * 4.5 / 0.1) = 48 intervals, 49 rows
}

TEST(SensorModelTest, LivoxIs180By60DegreesAtFiveMetres) {
  const SensorModel m = sensor_by_name("livox", 0.1);
  EXPECT_EQ(m.projection, Projection::kSpherical);
  EXPECT_DOUBLE_EQ(m.h_fov_deg, 180.0);
  EXPECT_DOUBLE_EQ(m.v_fov_deg, 60.0);
  EXPECT_DOUBLE_EQ(m.max_range_m, 5.0);
  EXPECT_EQ(m.columns, 159);  // ceil(pi * 5 / 0.1) = 158 intervals
  EXPECT_EQ(m.rows, 54);      // ceil(pi/3 * 5 / 0.1) = 53 intervals
}

TEST(SensorModelTest, RejectsUnknownNamesAndNonPositiveVoxels) {
  EXPECT_THROW(std::ignore = sensor_by_name("sonar"), std::invalid_argument);
  EXPECT_THROW(std::ignore = sensor_by_name("depth", 0.0), std::invalid_argument);
  EXPECT_THROW(std::ignore = sensor_by_name("depth", -0.1), std::invalid_argument);
}

TEST(SensorModelTest, MatchedRaysAreTheFewestWithinOneVoxelAtMaxRange) {
  for (const double voxel : {0.05, 0.1, 0.2, 0.37}) {
    for (const double fov : {30.0, 60.0, 90.0, 180.0}) {
      const int n = rays_matched_to_voxel(fov, 4.0, voxel, false);
      const double arc = fov * kDeg * 4.0;
      EXPECT_LE(arc / (n - 1), voxel + 1e-12) << fov << " " << voxel;
      if (n > 2) {
        EXPECT_GT(arc / (n - 2), voxel) << fov << " " << voxel;
      }
    }
    const int wrap = rays_matched_to_voxel(360.0, 4.0, voxel, true);
    EXPECT_LE(2 * std::numbers::pi * 4.0 / wrap, voxel + 1e-12);
    EXPECT_GT(2 * std::numbers::pi * 4.0 / (wrap - 1), voxel);
  }
  // An arc of exactly k voxels needs k intervals, not k + 1.
  EXPECT_EQ(rays_matched_to_voxel(180.0 / std::numbers::pi, 1.0, 0.1, false), 11);
}

TEST(SensorModelTest, PlanningFovWhileRollingIsTheUpperHalfAtTheSameStep) {
  for (const char* name : {"depth", "lidar", "livox"}) {
    const SensorModel air = sensor_by_name(name);
    EXPECT_EQ(planning_fov(air, Modality::kAerial), air) << name;
    const SensorModel ground = planning_fov(air, Modality::kTerrestrial);
    EXPECT_DOUBLE_EQ(ground.v_fov_deg, air.v_fov_deg / 2.0) << name;
    EXPECT_DOUBLE_EQ(ground.v_center_deg, air.v_fov_deg / 4.0) << name;  // [0, +v/2]
    EXPECT_DOUBLE_EQ(ground.h_fov_deg, air.h_fov_deg) << name;
    EXPECT_EQ(ground.columns, air.columns) << name;
    EXPECT_DOUBLE_EQ(ground.max_range_m, air.max_range_m) << name;
    EXPECT_EQ(ground.projection, air.projection) << name;
  }
  // Depth: 38 rows over 60 deg -> 19 rows over 30 deg (same pixel pitch).
  EXPECT_EQ(planning_fov(sensor_by_name("depth"), Modality::kTerrestrial).rows, 19);
  // LiDAR: 49 rows = 48 steps of 1.25 deg -> 25 rows = 24 steps of 1.25 deg.
  EXPECT_EQ(planning_fov(sensor_by_name("lidar"), Modality::kTerrestrial).rows, 25);
}

TEST(SensorModelTest, AllRayDirectionsAreUnitVectorsInRowMajorCount) {
  for (const char* name : {"depth", "lidar", "livox"}) {
    for (const Modality mod : {Modality::kAerial, Modality::kTerrestrial}) {
      const SensorModel m = planning_fov(sensor_by_name(name), mod);
      const auto dirs = ray_directions(m);
      ASSERT_EQ(dirs.size(), static_cast<std::size_t>(m.ray_count())) << name;
      for (const auto& d : dirs) EXPECT_NEAR(d.norm(), 1.0f, 1e-6f) << name;
    }
  }
}

TEST(SensorModelTest, PinholeCornerRaysPassThroughThePixelCentres) {
  const SensorModel m = sensor_by_name("depth");
  const auto dirs = ray_directions(m);
  // Image plane at x = 1 spans y in [-tan 45, tan 45] and z in [-tan 30, tan 30]; the top-left
  // pixel centre is half a pixel in from the corner (y left, z up).
  const double y0 = std::tan(45 * kDeg) * (1.0 - 1.0 / 56.0);
  const double z0 = std::tan(30 * kDeg) * (1.0 - 1.0 / 38.0);
  const Eigen::Vector3d top_left = Eigen::Vector3d(1.0, y0, z0).normalized();
  const Eigen::Vector3d bottom_right = Eigen::Vector3d(1.0, -y0, -z0).normalized();
  const Eigen::Vector3d top_right = Eigen::Vector3d(1.0, -y0, z0).normalized();
  EXPECT_LT((dirs.front().cast<double>() - top_left).norm(), 1e-6);
  EXPECT_LT((dirs.back().cast<double>() - bottom_right).norm(), 1e-6);
  EXPECT_LT((dirs[55].cast<double>() - top_right).norm(), 1e-6);
  // Every ray lies inside the FoV, and the image-plane pitch is even (an OpenGL render's).
  for (int r = 0; r < m.rows; ++r) {
    for (int c = 0; c < m.columns; ++c) {
      const Eigen::Vector3f d = dirs[static_cast<std::size_t>(r * m.columns + c)];
      ASSERT_GT(d.x(), 0.0f);
      EXPECT_LT(std::abs(d.y() / d.x()), 1.0);
      EXPECT_LT(std::abs(d.z() / d.x()), std::tan(30 * kDeg));
      EXPECT_NEAR(d.y() / d.x(), std::tan(45 * kDeg) * (1.0 - 2.0 * (c + 0.5) / 56.0), 1e-5);
      EXPECT_NEAR(d.z() / d.x(), std::tan(30 * kDeg) * (1.0 - 2.0 * (r + 0.5) / 38.0), 1e-5);
    }
  }
}

TEST(SensorModelTest, OddPinholeHasAStraightAheadCentreRay) {
  SensorModel m = sensor_by_name("depth");
  m.columns = 3;
  m.rows = 3;
  const auto dirs = ray_directions(m);
  EXPECT_LT((dirs[4] - Eigen::Vector3f::UnitX()).norm(), 1e-7f);
}

TEST(SensorModelTest, LidarSpansItsVerticalFovEdgesAndTheFullCircle) {
  const SensorModel m = sensor_by_name("lidar");
  const auto dirs = ray_directions(m);
  const auto at = [&](int r, int c) { return dirs[static_cast<std::size_t>(r * m.columns + c)]; };
  // Rows: +30 deg at the top to -30 deg at the bottom, evenly.
  for (int r = 0; r < m.rows; ++r)
    EXPECT_NEAR(elevation_deg(at(r, 7)), 30.0 - 60.0 * r / (m.rows - 1), 1e-4);
  // Columns: from azimuth 180 deg going clockwise in steps of 360 / columns; the last column is
  // one step short of the first (no duplicate).
  const double step = 360.0 / m.columns;
  std::set<std::tuple<long, long, long>> seen;
  for (int c = 0; c < m.columns; ++c) {
    const double expected = 180.0 - step * c;
    double got = azimuth_deg(at(m.rows / 2, c));
    if (c == 0 && got < 0) got += 360.0;  // atan2 may return -180 for +180
    EXPECT_NEAR(got, expected, 1e-4) << "column " << c;
    const Eigen::Vector3f d = at(m.rows / 2, c);
    seen.emplace(std::lround(d.x() * 1e5), std::lround(d.y() * 1e5), std::lround(d.z() * 1e5));
  }
  EXPECT_EQ(seen.size(), static_cast<std::size_t>(m.columns));
  const Eigen::Vector3f first = at(m.rows / 2, 0);
  const Eigen::Vector3f last = at(m.rows / 2, m.columns - 1);
  EXPECT_NEAR(std::acos(std::clamp(first.dot(last), -1.0f, 1.0f)) / kDeg, step, 1e-3);
}

TEST(SensorModelTest, LivoxColumnsRunFromLeftToRightEdge) {
  const SensorModel m = sensor_by_name("livox");
  const auto dirs = ray_directions(m);
  const int mid = m.rows / 2;  // 54 rows: no exact horizon row, use the azimuth only
  EXPECT_NEAR(azimuth_deg(dirs[static_cast<std::size_t>(mid * m.columns)]), 90.0, 1e-4);
  EXPECT_NEAR(azimuth_deg(dirs[static_cast<std::size_t>(mid * m.columns + m.columns - 1)]), -90.0,
              1e-4);
  EXPECT_NEAR(elevation_deg(dirs.front()), 30.0, 1e-4);
  EXPECT_NEAR(elevation_deg(dirs.back()), -30.0, 1e-4);
}

TEST(SensorModelTest, UpperHalfDepthRowsSpanTheHorizonToThirtyDegrees) {
  const SensorModel m = planning_fov(sensor_by_name("depth"), Modality::kTerrestrial);
  const auto dirs = ray_directions(m);
  // 19 rows from tan(30 deg) down to tan(0): the top row's centre half a row below the top.
  EXPECT_NEAR(dirs.front().z() / dirs.front().x(), std::tan(30 * kDeg) * (1.0 - 0.5 / 19.0), 1e-6);
  EXPECT_NEAR(dirs.back().z() / dirs.back().x(), std::tan(30 * kDeg) * (0.5 / 19.0), 1e-6);
  // Spherical: elevations 30 deg down to 0 exactly.
  const SensorModel l = planning_fov(sensor_by_name("lidar"), Modality::kTerrestrial);
  const auto ld = ray_directions(l);
  EXPECT_NEAR(elevation_deg(ld.front()), 30.0, 1e-4);
  EXPECT_NEAR(elevation_deg(ld.back()), 0.0, 1e-4);
}

TEST(SensorModelTest, RejectsModelsWithoutRays) {
  SensorModel m;
  m.columns = 0;
  EXPECT_THROW(std::ignore = ray_directions(m), std::invalid_argument);
}

TEST(SensorModelTest, ModalityNamesMatchTheTrajectoryCsv) {
  EXPECT_STREQ(to_string(Modality::kTerrestrial), "ground");
  EXPECT_STREQ(to_string(Modality::kAerial), "air");
}

}  // namespace
}  // namespace tabv::vehicle
