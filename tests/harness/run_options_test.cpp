// The options' visit lists (harness/run_options.hpp): every key listed once with a source,
// every value reads back as it is written, sets reach the struct they name, bad input names
// its key.
#include "harness/run_options.hpp"

#include <gtest/gtest.h>

#include <set>

#include "scenarios/input_error.hpp"

namespace tabv::harness {
namespace {

TEST(RunOptionsTest, EveryKeyIsListedOnceWithASource) {
  const auto list = list_options();
  EXPECT_GT(list.size(), 100u);
  std::set<std::string> keys;
  for (const auto& o : list) {
    EXPECT_TRUE(keys.insert(o.key).second) << "listed twice: " << o.key;
    EXPECT_FALSE(o.source.empty()) << o.key;
    EXPECT_TRUE(is_option(o.key));
  }
  for (const char* k :
       {"stack.map.resolution_m", "stack.viewpoints.aerial_radius_max_m", "planner.penalty.a1",
        "bm_mcts.iterations", "tsp.max_clusters", "fuel.refine_count", "motion.aerial_penalty",
        "replan.goal_covered_fraction", "return.exact_home_window_s", "vehicle.takeoff_time_s",
        "episode.sense_hz", "home_pad_radius_m"})
    EXPECT_TRUE(keys.count(k)) << k;
  EXPECT_FALSE(is_option("bm_mcts"));  // a group is not an option
}

TEST(RunOptionsTest, EveryValueReadsBackAsItIsWritten) {
  RunOptions o;
  for (const auto& info : list_options()) set_option(o, info.key, info.value);
  EXPECT_EQ(options_json(o), options_json(RunOptions{}));
  const auto json = options_json(o);
  EXPECT_EQ(json.size(), list_options().size());
}

TEST(RunOptionsTest, ASetReachesTheFieldItNames) {
  RunOptions o;
  set_option(o, "vehicle.power_aerial", "5");
  set_option(o, "bm_mcts.gamma_ig", "0.65");
  set_option(o, "planner.ig_source", "marginal_gain");
  set_option(o, "stack.viewpoints.use_downsampled", "false");
  set_option(o, "motion.max_expansions", "1000");
  EXPECT_EQ(o.vehicle.power_aerial, 5.0);
  EXPECT_EQ(o.explorer.bm_mcts.gamma_ig, 0.65);
  EXPECT_EQ(o.explorer.planner.ig_source, algorithms::IgSource::kMarginalGain);
  EXPECT_FALSE(o.explorer.stack.viewpoints.use_downsampled);
  EXPECT_EQ(o.explorer.motion.max_expansions, 1000);
}

TEST(RunOptionsTest, BadValuesAreRejectedNamingTheKey) {
  RunOptions o;
  auto rejects = [&](const char* key, const char* value) {
    try {
      set_option(o, key, value);
      ADD_FAILURE() << key << " = " << value << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  rejects("bm_mcts.gamma", "0.8");               // unknown
  rejects("bm_mcts.gamma_ig", "0.8x");           // trailing junk
  rejects("bm_mcts.gamma_ig", "inf");            // not finite
  rejects("bm_mcts.iterations", "1e3");          // not an integer
  rejects("bm_mcts.iterations", "99999999999");  // out of range
  rejects("stack.viewpoints.use_downsampled", "1");
  rejects("planner.ig_source", "magic");
}

TEST(RunOptionsTest, OnlyOptionsThatDifferFromTheirDefaultsAreKept) {
  RunOptions o;
  const auto kept = apply_options(
      o, {{"replan.interval_s", "3.0"}, {"bm_mcts.gamma_ig", "0.70"}, {"tsp.max_clusters", "8"}},
      "spec.toml");
  // In visit order, canonical text, the default interval dropped.
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept[0], (std::pair<std::string, std::string>{"bm_mcts.gamma_ig", "0.7"}));
  EXPECT_EQ(kept[1], (std::pair<std::string, std::string>{"tsp.max_clusters", "8"}));
  try {
    (void)apply_options(o, {{"return.factor", "0.5"}}, "spec.toml");  // less than the bare estimate
    ADD_FAILURE() << "accepted";
  } catch (const scenarios::InputError& e) {
    EXPECT_EQ(e.key(), "options");
    EXPECT_NE(std::string(e.what()).find("return.factor"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tabv::harness
