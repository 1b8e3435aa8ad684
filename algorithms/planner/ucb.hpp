#pragma once
// The selection scores of BM-MCTS, eq. (6): smaller is better.

#include <cmath>

namespace tabv::algorithms {

/// Eq. (6b): G(v) = -N(R_p(v)) + R_t(v), with R_t = kappa_E + kappa_T (eq. 5b). A richer
/// subtree (larger normalised process gain) and more resources left both lower G.
[[nodiscard]] inline double g_score(double normalized_process_gain, double terminal_cost) {
  return -normalized_process_gain + terminal_cost;
}

/// Eq. (6a): U(v_k) = G(v_k) - sqrt(2 ln n_s / n(v_k)), n_s = sum of the siblings' visits.
/// The exploration term is subtracted because the minimum is selected. n >= 1, n_s >= n.
[[nodiscard]] inline double ucb_score(double g, int n_siblings, int n_child) {
  return g - std::sqrt(2.0 * std::log(static_cast<double>(n_siblings)) / n_child);
}

}  // namespace tabv::algorithms
