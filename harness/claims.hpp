#pragma once
// The paper's claims as statistical tests over seeds (issue 13): each verdict is holds, does
// not hold or inconclusive, with the statistic, the group sizes, the effect and the p-value it
// rests on, and the reason in words. Orderings are one-sided Mann-Whitney tests that must also
// clear a minimum effect; "at least as much" is non-inferiority within a margin, "about equal"
// an equivalence test (two one-sided Welch tests, TOST), a level an equivalence of the mean
// with the paper's number (or with the scene's ceiling, where the paper's number exceeds it).
// A verdict never rests on one run: fewer than ClaimOptions::min_runs per group is
// inconclusive ("too few runs"). The claims of one experiment are Holm-corrected together.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tabv::harness {

enum class ClaimOutcome { kHolds, kDoesNotHold, kInconclusive };
[[nodiscard]] const char* to_string(ClaimOutcome o);

struct ClaimOptions {
  std::size_t min_runs = 5;  ///< per group (issue 13: >= 5 seeds per cell)
  double alpha = 0.05;       ///< family-wise, after Holm's correction
};

struct Verdict {
  ClaimOutcome outcome = ClaimOutcome::kInconclusive;
  std::string test;         ///< "Mann-Whitney U one-sided (exact)", "TOST (Welch)", ...
  std::size_t n_a = 0, n_b = 0;
  double statistic = 0;     ///< U, t, or the TOST's larger p's t
  std::string_view statistic_name;  ///< "U" or "t" (printed beside its value); empty: none
  double effect = 0;        ///< mean(a) - mean(b), or mean - target for a level
  double p_value = 1;       ///< the test's own p
  double p_adjusted = 1;    ///< after holm() (= p_value before)
  /// The evidence against the claim (the opposite one-sided test), unadjusted: below alpha,
  /// the claim does not hold.
  double p_against = 1;
  std::string reason;       ///< why this outcome, in words
  /// For levels, what the target was ("paper 94.6" or "ceiling 0.703 (paper 94.6 exceeds
  /// it)"); the bar a claim is tested against is in `test`.
  std::string target;
  /// How holm() re-derives the outcome: p-based claims hold when p_adjusted < alpha and the
  /// effect clears its bar (effect_ok); claim_all's are not p-based; too_few marks a verdict
  /// that stays inconclusive whatever the p.
  bool p_based = true, effect_ok = true, too_few = false;

  /// "holds" / "does not hold" / "inconclusive", then "(<test>; n 5/5; U 23.0; effect +0.120;
  /// p 0.004): reason" (without the test's name where a table has a column for it).
  [[nodiscard]] std::string text(bool with_test = true) const;
};

/// "a covers more than b by at least min_effect": one-sided Mann-Whitney (a > b), holds when
/// p_adjusted < alpha and mean(a) - mean(b) >= min_effect; does not hold when Welch's test
/// finds the difference below min_effect (p_against < alpha).
[[nodiscard]] Verdict claim_greater(const std::vector<double>& a, const std::vector<double>& b,
                                    double min_effect, const ClaimOptions& o = {});

/// "a covers at least as much as b", within `margin`: non-inferiority by Welch's test of
/// mean(a) - mean(b) > -margin; does not hold when b is greater than a by more than the
/// margin (Welch, p_against < alpha).
[[nodiscard]] Verdict claim_not_less(const std::vector<double>& a, const std::vector<double>& b,
                                     double margin, const ClaimOptions& o = {});

/// "a and b are about equal", within +- margin: TOST (p = the larger of the two one-sided
/// Welch p-values); does not hold when either one-sided test beyond the margin rejects.
[[nodiscard]] Verdict claim_equivalent(const std::vector<double>& a, const std::vector<double>& b,
                                       double margin, const ClaimOptions& o = {});

/// "a's mean is `target` within +- tolerance" (one-sample TOST). Where a `ceiling` is given and
/// the target exceeds it, the ceiling is the target instead, and the verdict says so.
[[nodiscard]] Verdict claim_level(const std::vector<double>& a, double target, double tolerance,
                                  std::optional<double> ceiling = std::nullopt,
                                  const ClaimOptions& o = {});

/// "every run does X" (a condition counted over runs, e.g. returned home): holds when all of
/// at least min_runs runs do, does not hold when any does not, inconclusive with fewer runs.
[[nodiscard]] Verdict claim_all(std::size_t satisfied, std::size_t runs, const std::string& what,
                                const ClaimOptions& o = {});

/// A claim made of parts (a trend: each pair of neighbouring cells in order), after holm() has
/// adjusted them: holds when every part holds, does not hold when any part does not,
/// inconclusive otherwise (and with no parts); the reason counts them.
[[nodiscard]] Verdict all_of(const std::vector<Verdict>& parts);

/// Holm's correction over the p-based claims of one experiment (claim_all's are left as they
/// are), re-deriving each outcome from its adjusted p.
void holm(std::vector<Verdict*> claims, const ClaimOptions& o = {});

}  // namespace tabv::harness
