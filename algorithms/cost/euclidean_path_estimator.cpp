#include "algorithms/cost/euclidean_path_estimator.hpp"

#include <algorithm>
#include <cmath>

namespace tabv::algorithms {
namespace {

/// Parameter interval [t0, t1] of a + t (b - a), t in [0, 1], inside the xy box (slab
/// method); empty when t0 > t1.
std::pair<double, double> clip_to_box(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                      const Eigen::AlignedBox2d& box) {
  double t0 = 0.0;
  double t1 = 1.0;
  const Eigen::Vector2d d = b - a;
  for (int k = 0; k < 2; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (a[k] < box.min()[k] || a[k] > box.max()[k]) return {1.0, 0.0};
      continue;
    }
    double ta = (box.min()[k] - a[k]) / d[k];
    double tb = (box.max()[k] - a[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return {t0, t1};
}

}  // namespace

EuclideanPathEstimator::EuclideanPathEstimator(EuclideanPathOptions options)
    : options_(std::move(options)) {}

double EuclideanPathEstimator::blocked_fraction(const Eigen::Vector3d& a,
                                                const Eigen::Vector3d& b) const {
  double fraction = 0.0;
  for (const Eigen::AlignedBox2d& box : options_.terrestrial_blocked) {
    const auto [t0, t1] = clip_to_box(a.head<2>(), b.head<2>(), box);
    if (t1 >= t0) fraction += t1 - t0;
  }
  return std::min(fraction, 1.0);
}

double EuclideanPathEstimator::length(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                      CostModality m) const {
  if (m == CostModality::kTerrestrial) {
    for (const Eigen::AlignedBox2d& box : options_.terrestrial_blocked) {
      const auto [t0, t1] = clip_to_box(a.head<2>(), b.head<2>(), box);
      if (t1 >= t0) return kInfeasibleLength;  // touches a region the wheels cannot enter
    }
  }
  return (b - a).norm();
}

ReturnLegs EuclideanPathEstimator::return_home(const Eigen::Vector3d& from) const {
  const double total = (options_.home - from).norm();
  const double flown = options_.return_terrestrial_where_possible ? blocked_fraction(from, options_.home) * total : total;
  ReturnLegs legs{.terrestrial_m = total - flown, .aerial_m = flown, .feasible = true, .flights = flown > 0.0 ? 1 : 0};
  legs.rolled_terrestrial_m = legs.terrestrial_m;  // a straight line: nothing more to roll
  legs.rolled_aerial_m = legs.aerial_m;
  legs.rolled_flights = legs.flights;
  return legs;
}

}  // namespace tabv::algorithms
