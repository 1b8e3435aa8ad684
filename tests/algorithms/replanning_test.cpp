// Replanning triggers of Supp. 4.
#include <gtest/gtest.h>

#include "algorithms/planner/exit_check.hpp"

namespace tabv::algorithms {
namespace {

TEST(ReplanningTest, TriggersInTheOrderOfSupp4) {
  const ReplanOptions o;  // > 50% covered, 2 s interval
  ReplanInputs in;
  EXPECT_EQ(replan_trigger(in, o), ReplanTrigger::kNone);
  in.goal_cluster_covered_fraction = 0.5;
  EXPECT_EQ(replan_trigger(in, o), ReplanTrigger::kNone);  // "exceeds 50%"
  in.goal_cluster_covered_fraction = 0.51;
  EXPECT_EQ(replan_trigger(in, o), ReplanTrigger::kGoalCovered);
  in = {};
  in.goal_cluster_gone = true;
  EXPECT_EQ(replan_trigger(in, o), ReplanTrigger::kGoalCovered);
  in = {};
  in.trajectory_finished = true;
  in.time_since_plan_s = 5.0;
  EXPECT_EQ(replan_trigger(in, o), ReplanTrigger::kTrajectoryFinished);
  in.trajectory_finished = false;
  EXPECT_EQ(replan_trigger(in, o), ReplanTrigger::kInterval);
  in.time_since_plan_s = 1.9;
  EXPECT_EQ(replan_trigger(in, o), ReplanTrigger::kNone);
}

}  // namespace
}  // namespace tabv::algorithms
