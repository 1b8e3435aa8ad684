#pragma once
// The statistics of `report` and `regress` (issue 6): summaries with a Student-t 95%
// confidence interval, the Wilcoxon signed-rank test for paired runs, Holm's correction.

#include <cstddef>
#include <vector>

namespace tabv::harness {

struct Summary {
  std::size_t n = 0;
  double mean = 0;
  double std = 0;       ///< sample standard deviation (n - 1); 0 for n < 2
  double ci95_low = 0;  ///< mean -+ t_{0.975, n-1} std / sqrt(n); equal to mean for n < 2
  double ci95_high = 0;
};

[[nodiscard]] Summary summarize(const std::vector<double>& values);

/// Two-sided Wilcoxon signed-rank test of paired differences `after - before`. Zero
/// differences are dropped (Wilcoxon's convention); ties get mid-ranks. The p-value is exact
/// (the null distribution of W+ by enumeration) for up to 30 non-zero pairs without ties and
/// from the normal approximation with tie correction otherwise. p = 1 when every difference
/// is zero.
struct SignedRankResult {
  std::size_t n_nonzero = 0;
  double w_plus = 0;  ///< sum of ranks of the positive differences
  double p_value = 1;
};
[[nodiscard]] SignedRankResult wilcoxon_signed_rank(const std::vector<double>& before,
                                                    const std::vector<double>& after);

/// Holm-Bonferroni step-down: adjusted p-values (monotone, capped at 1), same order as given.
[[nodiscard]] std::vector<double> holm_adjust(const std::vector<double>& p_values);

}  // namespace tabv::harness
