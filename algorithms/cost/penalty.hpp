#pragma once
// The terminal-cost penalties kappa_E, kappa_T of eq. (2) and (5b), Supp. 9.1.

#include <cmath>

namespace tabv::algorithms {

/// kappa_E(x) = exp(-a1 x / E_all + b1), kappa_T(x) = exp(-a2 x / T_all + b2).
/// Defaults: Supp. 9.1 (PARAMETERS.md "BM-MCTS"): b1 = ln 10, a1 = b1 - ln 0.3 (energy: 10
/// with nothing left, 0.3 with the whole budget left), b2 = ln 3, a2 = b2 - ln 0.7 (time: 3
/// and 0.7): the energy penalty is the steeper one.
struct PenaltyParams {
  double a1 = std::log(10.0) - std::log(0.3);
  double b1 = std::log(10.0);
  double a2 = std::log(3.0) - std::log(0.7);
  double b2 = std::log(3.0);

  /// Throws std::invalid_argument naming a non-finite field.
  void validate() const;

  template <class Visitor>
  void visit(Visitor&& v) {
    v("a1", a1, "kappa_E constant a1 (Supp. 9.1, PARAMETERS.md)");
    v("b1", b1, "kappa_E constant b1 (Supp. 9.1, PARAMETERS.md)");
    v("a2", a2, "kappa_T constant a2 (Supp. 9.1, PARAMETERS.md)");
    v("b2", b2, "kappa_T constant b2 (Supp. 9.1, PARAMETERS.md)");
  }
};

/// The largest exponent evaluated: keeps "infeasible" remainders (about -1e6) finite so that
/// sums and means of penalties never become inf or NaN.
inline constexpr double kMaxPenaltyExponent = 700.0;

/// kappa_E(E_r) for a remaining energy `energy_remaining` (may be negative) of a total budget
/// `energy_all` > 0 (Supp. 9.1). Throws std::invalid_argument for energy_all <= 0.
[[nodiscard]] double kappa_energy(double energy_remaining, double energy_all,
                                  const PenaltyParams& p = {});
/// kappa_T(T_r) for a remaining time (s, may be negative) of a total `time_all_s` > 0.
[[nodiscard]] double kappa_time(double time_remaining_s, double time_all_s,
                                const PenaltyParams& p = {});

}  // namespace tabv::algorithms
