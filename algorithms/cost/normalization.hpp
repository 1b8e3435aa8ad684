#pragma once
// The IG normalisation N(x) of eq. (6b) and Supp. 9.2.

#include <span>

namespace tabv::algorithms {

/// N linearly maps [min, max] of a set of values to [epsilon, 1]; inside the dead zone
/// (max - min <= dead_zone) every value maps to 0.5 (Supp. 9.2).
struct NormalizationParams {
  double epsilon = 0.05;  ///< smallest normalised gain (Sec. V-B, Supp. 9.2)
  /// delta of Supp. 9.2, in IG units (visible frontier voxels): not given by the paper
  /// ("small"). 0.5 voxel: a spread below half a voxel is below the resolution of the
  /// integer IG counts it averages, so it is not a real preference.
  double dead_zone = 0.5;

  /// Throws std::invalid_argument naming a value outside epsilon in [0, 1), dead_zone >= 0.
  void validate() const;

  template <class Visitor>
  void visit(Visitor&& v) {
    v("epsilon", epsilon, "smallest normalised gain (Sec. V-B, Supp. 9.2)");
    v("dead_zone", dead_zone, "delta, the normalisation's dead zone in IG units (Supp. 9.2; chosen 0.5)");
  }
};

/// N over one set of values: built from their min and max, applied to each of them.
class Normalizer {
 public:
  Normalizer(double min_value, double max_value, const NormalizationParams& params);
  /// Over `values` (empty: every value maps to 0.5).
  static Normalizer over(std::span<const double> values, const NormalizationParams& params);

  /// N(x): 0.5 in the dead zone, else epsilon + (1 - epsilon)(x - min)/(max - min).
  [[nodiscard]] double operator()(double x) const;

 private:
  double min_;
  double range_;
  double epsilon_;
  bool dead_;
};

}  // namespace tabv::algorithms
