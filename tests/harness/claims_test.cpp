// The claims' verdicts (issue 13) on hand-made samples: clear cases hold or fail, noise and
// too few runs are inconclusive, Holm's correction can take a verdict back, and a level beyond
// the ceiling is judged against the ceiling.

#include "harness/claims.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace tabv::harness {
namespace {

const std::vector<double> kLow = {0.30, 0.31, 0.32, 0.33, 0.34};
const std::vector<double> kHigh = {0.50, 0.51, 0.52, 0.53, 0.54};

TEST(ClaimsTest, AClearOrderingHoldsWithItsExactPAndEffect) {
  const Verdict v = claim_greater(kHigh, kLow, 0.10);
  EXPECT_EQ(v.outcome, ClaimOutcome::kHolds) << v.text();
  EXPECT_NEAR(v.p_value, 1.0 / 252, 1e-12);
  EXPECT_NEAR(v.effect, 0.20, 1e-12);
  EXPECT_EQ(v.n_a, 5u);
  EXPECT_NE(v.text().find("holds"), std::string::npos);
  // The statistic is printed beside its value: all 25 pairs have a above b.
  EXPECT_EQ(v.statistic_name, "U");
  EXPECT_NEAR(v.statistic, 25.0, 1e-12);
  EXPECT_NE(v.text().find("; U 25.00;"), std::string::npos) << v.text();
  const Verdict t = claim_not_less(kHigh, kLow, 0.05);
  EXPECT_EQ(t.statistic_name, "t");
  EXPECT_NE(t.text().find("; t "), std::string::npos) << t.text();
}

TEST(ClaimsTest, AnOrderingBelowItsMinimumEffectOrReversedDoesNotHold) {
  EXPECT_EQ(claim_greater(kHigh, kLow, 0.40).outcome, ClaimOutcome::kDoesNotHold);
  EXPECT_EQ(claim_greater(kLow, kHigh, 0.0).outcome, ClaimOutcome::kDoesNotHold);
}

TEST(ClaimsTest, NoiseAndTooFewRunsAreInconclusive) {
  const std::vector<double> a = {0.2, 0.5, 0.3, 0.6, 0.4}, b = {0.45, 0.25, 0.55, 0.35, 0.3};
  EXPECT_EQ(claim_greater(a, b, 0.0).outcome, ClaimOutcome::kInconclusive);
  const Verdict few = claim_greater({0.9, 0.91, 0.92}, {0.1, 0.11, 0.12}, 0.1);
  EXPECT_EQ(few.outcome, ClaimOutcome::kInconclusive);
  EXPECT_NE(few.reason.find("too few runs"), std::string::npos);
}

// A run that never flew has an infinite modality ratio: the ordering is read from the ranks
// (and the medians), never from a mean that is infinite or undefined.
TEST(ClaimsTest, InfiniteValuesAreOrderedByRank) {
  const double inf = std::numeric_limits<double>::infinity();
  const Verdict v = claim_greater({inf, inf, inf, inf, inf}, {1, 2, 3, 4, 5}, 0.0);
  EXPECT_EQ(v.outcome, ClaimOutcome::kHolds) << v.text();
  EXPECT_NEAR(v.p_value, 1.0 / 252, 1e-12);
  const Verdict mixed = claim_greater({inf, inf, inf, 9, 8}, {inf, 1, 2, 3, 4}, 0.0);
  EXPECT_TRUE(std::isinf(mixed.effect) || mixed.effect > 0) << mixed.text();  // median inf vs 2
  const Verdict both = claim_greater({inf, inf, inf, inf, inf}, {inf, inf, inf, inf, inf}, 0.0);
  EXPECT_EQ(both.outcome, ClaimOutcome::kInconclusive);
  EXPECT_EQ(both.text().find("nan"), std::string::npos) << both.text();
}

TEST(ClaimsTest, NonInferiorityAndEquivalenceWithinTheirMargins) {
  const std::vector<double> near = {0.51, 0.50, 0.53, 0.52, 0.54};  // kHigh, reordered +-0.01
  EXPECT_EQ(claim_not_less(near, kHigh, 0.05).outcome, ClaimOutcome::kHolds);
  EXPECT_EQ(claim_not_less(kLow, kHigh, 0.05).outcome, ClaimOutcome::kDoesNotHold);
  EXPECT_EQ(claim_equivalent(near, kHigh, 0.05).outcome, ClaimOutcome::kHolds);
  EXPECT_EQ(claim_equivalent(kLow, kHigh, 0.05).outcome, ClaimOutcome::kDoesNotHold);
  // Two deterministic planners (no spread): exact.
  EXPECT_EQ(claim_equivalent({0.37, 0.37, 0.37, 0.37, 0.37}, {0.36, 0.36, 0.36, 0.36, 0.36}, 0.05)
                .outcome,
            ClaimOutcome::kHolds);
}

TEST(ClaimsTest, ALevelBeyondTheCeilingIsJudgedAgainstTheCeiling) {
  const std::vector<double> at_ceiling = {0.69, 0.70, 0.71, 0.70, 0.70};
  const Verdict paper = claim_level(at_ceiling, 0.946, 0.10);
  EXPECT_EQ(paper.outcome, ClaimOutcome::kDoesNotHold) << paper.text();
  const Verdict capped = claim_level(at_ceiling, 0.946, 0.10, 0.703);
  EXPECT_EQ(capped.outcome, ClaimOutcome::kHolds) << capped.text();
  EXPECT_NE(capped.target.find("ceiling"), std::string::npos);
  // A target under the ceiling stays the paper's.
  EXPECT_NE(claim_level(at_ceiling, 0.65, 0.10, 0.703).target.find("paper"), std::string::npos);
}

TEST(ClaimsTest, CountsOverRunsNeedEveryRunAndEnoughOfThem) {
  EXPECT_EQ(claim_all(5, 5, "home").outcome, ClaimOutcome::kHolds);
  EXPECT_EQ(claim_all(4, 5, "home").outcome, ClaimOutcome::kDoesNotHold);
  EXPECT_EQ(claim_all(3, 3, "home").outcome, ClaimOutcome::kInconclusive);
}

TEST(ClaimsTest, HolmTakesBackAClaimThatHeldOnlyAlone) {
  // Exact p 1/252 (clear) and three weaker orderings whose p (0.0198) is between alpha/3 and
  // alpha.
  Verdict clear = claim_greater(kHigh, kLow, 0.0);
  Verdict weak = claim_greater({0.40, 0.42, 0.36, 0.45, 0.41}, {0.38, 0.35, 0.33, 0.37, 0.36}, 0.0);
  Verdict weak2 = weak, weak3 = weak;
  ASSERT_EQ(weak.outcome, ClaimOutcome::kHolds) << weak.text();
  ASSERT_GT(weak.p_value, 0.05 / 3);
  Verdict count = claim_all(5, 5, "home");
  holm({&clear, &weak, &weak2, &weak3, &count});  // weak: 3 x 0.0198 > 0.05
  EXPECT_EQ(clear.outcome, ClaimOutcome::kHolds);
  EXPECT_EQ(weak.outcome, ClaimOutcome::kInconclusive) << weak.text();
  EXPECT_NE(weak.reason.find("Holm"), std::string::npos);
  EXPECT_EQ(count.outcome, ClaimOutcome::kHolds);  // not a p-value: untouched
}

}  // namespace
}  // namespace tabv::harness
