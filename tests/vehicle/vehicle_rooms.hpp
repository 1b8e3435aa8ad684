#pragma once
// Test buildings for the vehicle tests: the analytic box room (tests/support/box_room.hpp)
// plus solid boxes (a wall, a step, a ledge) with outward-facing triangles, and helpers that
// check the metering invariant.

#include <gtest/gtest.h>

#include "scenarios/mesh.hpp"
#include "support/box_room.hpp"
#include "vehicle/meter.hpp"
#include "vehicle/model.hpp"

namespace tabv::test {

/// Appends a closed solid box [lo, hi] whose triangles face outward (into free space).
inline void add_solid_box(scenarios::TriangleMesh& mesh, const Eigen::Vector3d& lo,
                          const Eigen::Vector3d& hi) {
  const scenarios::TriangleMesh box = box_room(lo, hi);  // faces inward: flip each triangle
  const int base = static_cast<int>(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), box.vertices.begin(), box.vertices.end());
  for (const Eigen::Vector3i& t : box.triangles)
    mesh.triangles.emplace_back(base + t[0], base + t[2], base + t[1]);
}

/// A long room: floor z = 0, 20 x 6 x 3 m, x in [-2, 18], y in [-3, 3].
inline scenarios::TriangleMesh long_room() { return box_room({-2, -3, 0}, {18, 3, 3}); }

/// energy_used == P_T x ground_time + P_A x air_time (+- 0.5%, issue 5), and the times add up.
inline void expect_energy_invariant(const vehicle::MeterReading& r, const vehicle::VehicleParams& p,
                                    double elapsed_s) {
  const double expected = p.power_terrestrial * r.ground_time_s + p.power_aerial * r.air_time_s;
  EXPECT_NEAR(r.energy_used, expected, 0.005 * expected + 1e-9);
  EXPECT_NEAR(r.time_used_s(), elapsed_s, 1e-6);
}

}  // namespace tabv::test
