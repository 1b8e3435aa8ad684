#pragma once
// The statistics of `report` and `regress` (issue 6): summaries with a Student-t 95%
// confidence interval, the Wilcoxon signed-rank test for paired runs, Holm's correction.

#include <cstddef>
#include <vector>

namespace tabv::harness {

struct Summary {
  std::size_t n = 0;
  double mean = 0;
  double var = 0;       ///< sample variance (n - 1); 0 for n < 2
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

/// One-sided Mann-Whitney (Wilcoxon rank-sum) test that `a` tends to be greater than `b`
/// (unpaired; issue 13's orderings over seeds). U = #{(i, j): a_i > b_j} + #{a_i = b_j} / 2.
/// The p-value P(U >= u) is exact, by enumerating every split of the pooled mid-ranks into
/// groups of |a| and |b| (ties included), while there are at most 200,000 splits (|a| = |b| =
/// 9); beyond, the normal approximation with tie and continuity correction. p = 1 for an
/// empty group.
struct RankSumResult {
  double u = 0;
  double p_value = 1;
  bool exact = true;
};
[[nodiscard]] RankSumResult mann_whitney_greater(const std::vector<double>& a,
                                                 const std::vector<double>& b);

/// Welch's one-sided test of H0: mean(a) - mean(b) <= delta against mean(a) - mean(b) > delta
/// (a shifted comparison: delta = -margin is non-inferiority, delta = +effect a minimum
/// effect). Each group needs 2 values (p = 1 otherwise). Two groups without spread are exact:
/// p = 0 where the difference exceeds delta, else 1. An infinite value (a run that never flew
/// has an infinite modality ratio) gives no t-test: p = 1.
struct ShiftTestResult {
  double difference = 0;  ///< mean(a) - mean(b)
  double t = 0, df = 0;
  double p_value = 1;
};
[[nodiscard]] ShiftTestResult welch_greater(const std::vector<double>& a,
                                            const std::vector<double>& b, double delta);

/// One sample: H0 mean(a) <= delta against mean(a) > delta (Student t; exact without spread).
[[nodiscard]] ShiftTestResult one_sample_greater(const std::vector<double>& a, double delta);

}  // namespace tabv::harness
