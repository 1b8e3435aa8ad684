#include "harness/claims.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "harness/stats.hpp"

namespace tabv::harness {
namespace {

std::string num(double v, const char* fmt = "%.3g") {
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[40];
  std::snprintf(buf, sizeof(buf), fmt, v);
  return buf;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// The outcome from the p-values (too few runs: inconclusive whatever they say).
void decide(Verdict& v, const ClaimOptions& o) {
  if (v.too_few) {
    v.outcome = ClaimOutcome::kInconclusive;
    return;
  }
  if (v.p_adjusted < o.alpha && v.effect_ok) {
    v.outcome = ClaimOutcome::kHolds;
  } else if (v.p_against < o.alpha) {
    v.outcome = ClaimOutcome::kDoesNotHold;
  } else {
    v.outcome = ClaimOutcome::kInconclusive;
  }
}

/// Sets too_few (and the reason) where a group is smaller than min_runs.
bool enough(Verdict& v, const ClaimOptions& o) {
  if (v.n_a >= o.min_runs && (v.n_b == 0 || v.n_b >= o.min_runs)) return true;
  v.too_few = true;
  v.reason = "too few runs (" + std::to_string(v.n_a) +
             (v.n_b ? " and " + std::to_string(v.n_b) : std::string()) + "; at least " +
             std::to_string(o.min_runs) + " per group)";
  return false;
}

/// A verdict on samples a and b, its sizes filled in.
Verdict on(const std::vector<double>& a, const std::vector<double>& b) {
  Verdict v;
  v.n_a = a.size();
  v.n_b = b.size();
  return v;
}

/// enough() and decide(), and the reason for each outcome.
void conclude(Verdict& v, const ClaimOptions& o, const std::string& holds,
              const std::string& fails) {
  if (!enough(v, o)) return;
  decide(v, o);
  v.reason = v.outcome == ClaimOutcome::kHolds         ? holds
             : v.outcome == ClaimOutcome::kDoesNotHold ? fails + " (p " + num(v.p_against) + ")"
                                                       : "too much spread to tell";
}

}  // namespace

const char* to_string(ClaimOutcome o) {
  switch (o) {
    case ClaimOutcome::kHolds:
      return "holds";
    case ClaimOutcome::kDoesNotHold:
      return "does not hold";
    case ClaimOutcome::kInconclusive:
      return "inconclusive";
  }
  return "?";
}

std::string Verdict::text(bool with_test) const {
  // Appended piece by piece (GCC 12 warns, wrongly, about a chain of + on std::string here).
  std::string s = to_string(outcome);
  s.append(" (");
  if (with_test) s.append(test).append("; ");
  s.append("n ").append(std::to_string(n_a));
  if (n_b) s.append("/").append(std::to_string(n_b));
  if (p_based) {
    if (!statistic_name.empty())
      s.append("; ").append(statistic_name).append(" ").append(num(statistic, "%.2f"));
    s.append("; effect ").append(num(effect, "%+.3f")).append("; p ").append(num(p_value));
    if (p_adjusted != p_value) s.append(", Holm ").append(num(p_adjusted));
  }
  s.append(")");
  if (!reason.empty()) s.append(": ").append(reason);
  return s;
}

Verdict claim_greater(const std::vector<double>& a, const std::vector<double>& b,
                      double min_effect, const ClaimOptions& o) {
  Verdict v = on(a, b);
  v.effect = summarize(a).mean - summarize(b).mean;
  // Infinite values (a run that never flew has an infinite modality ratio): the medians'
  // difference, and where that is undefined too (both infinite) the ranks alone decide.
  bool ranks_only = false;
  if (!std::isfinite(v.effect)) {
    v.effect = median(a) - median(b);
    ranks_only = std::isnan(v.effect);
  }
  const RankSumResult mw = mann_whitney_greater(a, b);
  v.test = std::string("Mann-Whitney U one-sided") + (mw.exact ? " (exact)" : " (normal)") +
           ", min effect " + num(min_effect);
  v.statistic = mw.u;
  v.statistic_name = "U";
  v.p_value = v.p_adjusted = mw.p_value;
  v.effect_ok = ranks_only || v.effect >= min_effect;
  // Against: the difference is below the minimum effect (Welch: b + min_effect > a).
  v.p_against = welch_greater(b, a, -min_effect).p_value;
  if (enough(v, o)) {
    decide(v, o);
    if (v.outcome == ClaimOutcome::kHolds)
      v.reason = "greater, by " + num(v.effect, "%.3f") + " >= " + num(min_effect);
    else if (v.outcome == ClaimOutcome::kDoesNotHold)
      v.reason = "the difference is below " + num(min_effect) + " (Welch p " + num(v.p_against) + ")";
    else
      v.reason = !v.effect_ok ? "the mean difference " + num(v.effect, "%.3f") +
                                    " is under the minimum effect, but not significantly"
                              : "too much spread for a significant ordering";
  }
  return v;
}

Verdict claim_not_less(const std::vector<double>& a, const std::vector<double>& b, double margin,
                       const ClaimOptions& o) {
  Verdict v = on(a, b);
  const ShiftTestResult t = welch_greater(a, b, -margin);
  v.test = "non-inferiority (Welch one-sided), margin " + num(margin);
  v.effect = summarize(a).mean - summarize(b).mean;
  v.statistic = t.t;
  v.statistic_name = "t";
  v.p_value = v.p_adjusted = t.p_value;
  v.p_against = welch_greater(b, a, margin).p_value;  // b above a by more than the margin
  conclude(v, o, "not lower by more than " + num(margin), "lower by more than " + num(margin));
  return v;
}

Verdict claim_equivalent(const std::vector<double>& a, const std::vector<double>& b, double margin,
                         const ClaimOptions& o) {
  Verdict v = on(a, b);
  const ShiftTestResult lower = welch_greater(a, b, -margin);  // a - b > -margin
  const ShiftTestResult upper = welch_greater(b, a, -margin);  // a - b < +margin
  v.test = "equivalence (TOST, Welch), margin " + num(margin);
  v.effect = summarize(a).mean - summarize(b).mean;
  v.statistic = lower.p_value > upper.p_value ? lower.t : upper.t;
  v.statistic_name = "t";
  v.p_value = v.p_adjusted = std::max(lower.p_value, upper.p_value);
  v.p_against = std::min(welch_greater(a, b, margin).p_value, welch_greater(b, a, margin).p_value);
  conclude(v, o, "within +-" + num(margin), "apart by more than " + num(margin));
  return v;
}

Verdict claim_level(const std::vector<double>& a, double target, double tolerance,
                    std::optional<double> ceiling, const ClaimOptions& o) {
  Verdict v;
  v.n_a = a.size();
  double aim = target;
  v.target = "paper " + num(target);
  if (ceiling && target > *ceiling) {
    aim = *ceiling;
    v.target = "ceiling " + num(*ceiling) + " (the paper's " + num(target) + " exceeds it)";
  }
  // The mean minus the aim, tested both ways (one-sample TOST).
  std::vector<double> shifted;
  for (const double x : a) shifted.push_back(x - aim);
  const ShiftTestResult above = one_sample_greater(shifted, -tolerance);
  std::vector<double> negated;
  for (const double x : shifted) negated.push_back(-x);
  const ShiftTestResult below = one_sample_greater(negated, -tolerance);
  v.test = "level (one-sample TOST) against the " + v.target + ", tolerance " + num(tolerance);
  v.effect = summarize(a).mean - aim;
  v.statistic = above.p_value > below.p_value ? above.t : below.t;
  v.statistic_name = "t";
  v.p_value = v.p_adjusted = std::max(above.p_value, below.p_value);
  v.p_against = std::min(one_sample_greater(shifted, tolerance).p_value,
                         one_sample_greater(negated, tolerance).p_value);
  conclude(v, o, "mean within +-" + num(tolerance) + " of the " + v.target,
           "mean " + num(v.effect, "%+.3f") + " off the " + v.target);
  return v;
}

Verdict claim_all(std::size_t satisfied, std::size_t runs, const std::string& what,
                  const ClaimOptions& o) {
  Verdict v;
  v.p_based = false;
  v.n_a = runs;
  v.test = "count: " + what + " in " + std::to_string(satisfied) + " of " + std::to_string(runs);
  if (satisfied < runs) {
    v.outcome = ClaimOutcome::kDoesNotHold;
    v.reason = std::to_string(runs - satisfied) + " run(s) do not";
  } else if (runs < o.min_runs) {
    v.too_few = true;
    v.outcome = ClaimOutcome::kInconclusive;
    v.reason = "too few runs (" + std::to_string(runs) + "; at least " +
               std::to_string(o.min_runs) + ")";
  } else {
    v.outcome = ClaimOutcome::kHolds;
    v.reason = "every run";
  }
  return v;
}

Verdict all_of(const std::vector<Verdict>& parts) {
  Verdict v;
  v.p_based = false;
  std::size_t holds = 0, fails = 0;
  for (const Verdict& p : parts) {
    holds += p.outcome == ClaimOutcome::kHolds;
    fails += p.outcome == ClaimOutcome::kDoesNotHold;
  }
  v.n_a = parts.size();
  v.test = parts.empty() ? std::string("no pairs to test") : parts.front().test;
  v.outcome = fails > 0                                   ? ClaimOutcome::kDoesNotHold
              : !parts.empty() && holds == parts.size() ? ClaimOutcome::kHolds
                                                        : ClaimOutcome::kInconclusive;
  v.reason = std::to_string(holds) + " of " + std::to_string(parts.size()) + " hold, " +
             std::to_string(fails) + " do not";
  return v;
}

void holm(std::vector<Verdict*> claims, const ClaimOptions& o) {
  std::vector<Verdict*> tested;
  std::vector<double> p;
  for (Verdict* v : claims)
    if (v->p_based) {
      tested.push_back(v);
      p.push_back(v->p_value);
    }
  const std::vector<double> adjusted = holm_adjust(p);
  for (std::size_t i = 0; i < tested.size(); ++i) {
    Verdict& v = *tested[i];
    v.p_adjusted = adjusted[i];
    const ClaimOutcome before = v.outcome;
    decide(v, o);
    if (before == ClaimOutcome::kHolds && v.outcome != ClaimOutcome::kHolds)
      v.reason = "significant alone, not after Holm's correction over " +
                 std::to_string(tested.size()) + " claims";
  }
}

}  // namespace tabv::harness
