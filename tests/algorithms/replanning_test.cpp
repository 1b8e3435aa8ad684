// The replanning triggers of Supp. 4 (the explorer's one implementation).
#include <gtest/gtest.h>

#include "algorithms/exploration/explorer.hpp"

namespace tabv::algorithms {
namespace {

TEST(ReplanningTest, TriggersInTheOrderOfSupp4) {
  ReplanOptions o;  // > 50% covered, 3 s interval, 1 s retry
  o.goal_covered_min_s = 0.0;
  TriggerInputs in;
  in.has_trajectory = true;
  EXPECT_EQ(replan_trigger(in, o), std::nullopt);
  in.goal_covered_fraction = 0.5;
  EXPECT_EQ(replan_trigger(in, o), std::nullopt);  // "more than half"
  in.goal_covered_fraction = 0.51;
  EXPECT_EQ(replan_trigger(in, o), ReplanTrigger::kGoalCovered);
  in.goal_covered_fraction = 0.0;
  in.since_decision_s = 2.9;
  EXPECT_EQ(replan_trigger(in, o), std::nullopt);
  in.since_decision_s = 3.0;
  EXPECT_EQ(replan_trigger(in, o), ReplanTrigger::kInterval);
  in.finished = true;  // the trajectory ended: ii) first, whatever the time
  in.since_decision_s = 0.1;
  EXPECT_EQ(replan_trigger(in, o), ReplanTrigger::kTrajectoryFinished);
}

TEST(ReplanningTest, ATransitionUnderWayIsNotInterrupted) {
  const ReplanOptions o;
  TriggerInputs in;
  in.has_trajectory = true;
  in.switching = true;
  in.goal_covered_fraction = 1.0;
  in.since_decision_s = 100.0;
  in.budget_check_due = true;
  EXPECT_EQ(replan_trigger(in, o), std::nullopt);
  in.diverged = true;  // but a diverged track is replanned even then
  EXPECT_EQ(replan_trigger(in, o), ReplanTrigger::kDiverged);
}

TEST(ReplanningTest, WithoutATrajectoryTheRetryIntervalApplies) {
  const ReplanOptions o;
  TriggerInputs in;
  in.finished = true;  // nothing to follow
  in.since_decision_s = 0.9;
  EXPECT_EQ(replan_trigger(in, o), std::nullopt);
  in.since_decision_s = 1.0;
  EXPECT_EQ(replan_trigger(in, o), ReplanTrigger::kInterval);
}

TEST(ReplanningTest, ACoveredGoalCountsOnlyAfterTheMinimumTime) {
  ReplanOptions o;
  o.goal_covered_min_s = 1.0;
  TriggerInputs in;
  in.has_trajectory = true;
  in.goal_covered_fraction = 0.9;
  in.since_decision_s = 0.5;
  EXPECT_EQ(replan_trigger(in, o), std::nullopt);
  in.since_decision_s = 1.0;
  EXPECT_EQ(replan_trigger(in, o), ReplanTrigger::kGoalCovered);
}

TEST(ReplanningTest, TheBudgetCheckComesLast) {
  const ReplanOptions o;
  TriggerInputs in;
  in.has_trajectory = true;
  in.budget_check_due = true;
  EXPECT_EQ(replan_trigger(in, o), ReplanTrigger::kBudgetCheck);
}

}  // namespace
}  // namespace tabv::algorithms
