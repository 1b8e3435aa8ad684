#include "harness/csv.hpp"

#include <gtest/gtest.h>

#include "harness/summary_row.hpp"

namespace tabv::harness {
namespace {

TEST(CsvTest, QuotesOnlyWhenNeededAndRoundTrips) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  const std::vector<std::string> fields = {"x", "a,b", "q\"q", "", "line\nbreak"};
  std::vector<std::string> quoted;
  for (const auto& f : fields) quoted.push_back(csv_field(f));
  const auto table = parse_csv("h1,h2,h3,h4,h5\n" + csv_line(quoted) + "\n");
  ASSERT_EQ(table.rows.size(), 1u);
  EXPECT_EQ(table.rows[0], fields);
}

TEST(CsvTest, NumbersUseShortestRoundTripWithDotDecimal) {
  EXPECT_EQ(csv_number(0.1), "0.1");
  EXPECT_EQ(csv_number(20.0), "20");
  EXPECT_EQ(csv_number(-3.25), "-3.25");
  const double third = 1.0 / 3.0;
  EXPECT_EQ(std::stod(csv_number(third)), third);
}

TEST(CsvTest, RaggedRowIsRejected) {
  EXPECT_THROW(parse_csv("a,b\n1,2,3\n"), std::invalid_argument);
  EXPECT_THROW(parse_csv("a\n\"open\n"), std::invalid_argument);
}

TEST(SummaryRowTest, HeaderMatchesContractOrder) {
  const std::string expected =
      "run_id,scene,scene_seed,planner,seed,sensor,iterations,energy_budget,time_budget,"
      "coverage,energy_used,time_used,energy_remaining,time_remaining,ground_time,air_time,"
      "modality_ratio,mode_switches,returned_home,exit_reason,collisions,plan_calls,"
      "plan_ms_mean,plan_ms_p95,sim_time,wall_s,status,error";
  EXPECT_EQ(csv_line(summary_columns()), expected);
}

TEST(SummaryRowTest, RowRoundTripsThroughCsv) {
  SummaryRow r;
  r.run_id = "house_bm-mcts_e1000_t600_s1_abcd1234";
  r.scene = "two_story_house";
  r.planner = "bm-mcts";
  r.sensor = "depth";
  r.iterations = 10;
  r.energy_budget = 1000;
  r.time_budget = 600;
  r.coverage = 0.934;
  r.ground_time = 120.5;
  r.air_time = 40.25;
  r.modality_ratio = r.ground_time / r.air_time;
  r.returned_home = true;
  r.exit_reason = "no_clusters";
  r.error = "a \"quoted\", message";
  const auto table = parse_csv(summary_csv({r}));
  ASSERT_EQ(table.rows.size(), 1u);
  const auto back = parse_summary_row(table.header, table.rows[0]);
  EXPECT_EQ(back.run_id, r.run_id);
  EXPECT_DOUBLE_EQ(back.coverage, r.coverage);
  ASSERT_TRUE(back.modality_ratio);
  EXPECT_DOUBLE_EQ(*back.modality_ratio, *r.modality_ratio);
  EXPECT_TRUE(back.returned_home);
  EXPECT_EQ(back.error, r.error);
}

TEST(SummaryRowTest, ModalityRatioEmptyWithoutAirTime) {
  SummaryRow r;
  const auto fields = to_fields(r);
  EXPECT_EQ(fields[16], "");
  EXPECT_EQ(fields.back(), "\"\"");  // error is always quoted
}

}  // namespace
}  // namespace tabv::harness
