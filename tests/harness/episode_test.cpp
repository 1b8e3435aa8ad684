// End-to-end episodes on tiny scenes (issue 5 "Tests"), each in well under a second: the closed
// loop explores, returns home when a budget says so, meters energy as power x time per modality,
// and a vehicle that never flies never crosses the partition it cannot roll over.

#include "harness/episode.hpp"
#include "harness/run_options.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace tabv::harness {
namespace {

const std::string kScenes = std::string(TABV_SOURCE_DIR) + "/harness/experiments/scenes/";

EpisodeResult run(const std::string& scene, const std::string& planner, double energy, double time) {
  EpisodeOptions o;
  o.params.scene = kScenes + scene;
  o.params.planner = planner;
  o.params.energy = energy;
  o.params.time = time;
  return run_episode(o);
}

// A built-in scene's episode with the given options (name -> value).
EpisodeResult run_builtin_set(const std::string& scene, const std::string& planner, double energy,
                              double time, long long scene_seed, long long seed,
                              const OptionOverrides& options) {
  EpisodeOptions o;
  o.params.scene = scene;
  o.params.scene_seed = scene_seed;
  o.params.seed = seed;
  o.params.planner = planner;
  o.params.energy = energy;
  o.params.time = time;
  o.params.options = apply_options(o.options, options, "test");
  return run_episode(o);
}

// A built-in scene's episode with one bool option on or off: the on/off comparisons below.
EpisodeResult run_builtin_with(const std::string& scene, const std::string& planner, double energy,
                               double time, const std::string& option, bool on,
                               long long scene_seed = 1, long long seed = 1) {
  return run_builtin_set(scene, planner, energy, time, scene_seed, seed,
                         {{option, on ? "true" : "false"}});
}

// The options below plus the changes of 2026-12-25 that alter what these episodes do before
// their case (motion.landing_turn_on_ground, return.check_flights_in_energy_window,
// return.replan_on_seek_arrival) off: each option-pair test runs its episode as it ran when the
// case was found, so that its control still shows the case the option is for.
OptionOverrides as_found(OptionOverrides options) {
  options.emplace_back("motion.landing_turn_on_ground", "false");
  options.emplace_back("return.check_flights_in_energy_window", "false");
  options.emplace_back("return.replan_on_seek_arrival", "false");
  return options;
}

// energy_used == P_T x ground_time + P_A x air_time (+- 0.5%), the meter against its own clock.
void expect_energy_identity(const SummaryRow& r) {
  const double expected = 1.0 * r.ground_time + 7.0 * r.air_time;
  EXPECT_NEAR(r.energy_used, expected, 0.005 * expected + 1e-9) << r.scene << " " << r.planner;
  EXPECT_NEAR(r.time_used, r.ground_time + r.air_time, 1e-6);
}

// An option-pair case: with the option (`fixed`) the run is home within both budgets and meters
// its energy right; without it (`control`) it is not home, the case the option is for.
void expect_home_only_with_the_option(const EpisodeResult& fixed, const EpisodeResult& control,
                                      const char* what) {
  ASSERT_EQ(fixed.summary.status, "ok") << fixed.summary.error;
  ASSERT_EQ(control.summary.status, "ok") << control.summary.error;
  EXPECT_FALSE(control.summary.returned_home) << what;
  EXPECT_TRUE(fixed.summary.returned_home);
  EXPECT_GE(fixed.summary.energy_remaining, 0.0);
  EXPECT_GE(fixed.summary.time_remaining, 0.0);
  expect_energy_identity(fixed.summary);
}

TEST(EpisodeTest, TwoRoomsWithAmpleBudgetIsExploredAndTheVehicleEndsHome) {
  const EpisodeResult e = run("two_rooms.toml", "bm-mcts", 900, 900);
  const SummaryRow& r = e.summary;
  EXPECT_EQ(r.status, "ok") << r.error;
  EXPECT_GE(r.coverage, 0.95);
  EXPECT_TRUE(r.returned_home);
  EXPECT_EQ(r.exit_reason, "no_clusters");
  EXPECT_GT(r.energy_remaining, 0.0);
  expect_energy_identity(r);
  // The gain measure (metrics.csv low_gain_share): whole 2 s windows of exploring time, within
  // the episode; the last windows, with the scene covered, buy nothing, the first ones much.
  const auto& m = e.motion;
  EXPECT_GT(m.exploring_s, 2.0);
  EXPECT_LE(m.exploring_s, r.time_used + 1e-9);
  EXPECT_NEAR(std::fmod(m.exploring_s + 1e-6, EpisodeMotionMetrics::kGainWindowS), 0.0, 0.2);
  EXPECT_GT(m.low_gain_s, 0.0);
  EXPECT_LT(m.low_gain_s, m.exploring_s);
  // Tracked frontiers (FrontierCluster::track): every goto names its cluster's track, and the
  // next decision taken while that goal is under way names it as the previous one.
  int previous_goto_track = -1, gotos = 0;
  for (const auto& d : e.decisions) {
    if (d.previous_track >= 0) EXPECT_EQ(d.previous_track, previous_goto_track) << "t = " << d.t;
    if (!d.goal) continue;
    EXPECT_GE(d.cluster_track, 0) << "t = " << d.t;
    if (d.motion_status == "ok") previous_goto_track = d.cluster_track, ++gotos;
  }
  EXPECT_GT(gotos, 3);
}

// A tight energy budget: a budget exit brings it home with energy to spare, Supp. 4 ii's
// (`budget_return`: E_r no greater than the cost home) or, when every cluster is pruned first,
// Supp. 4 i's (`no_valid_node`; both happen within this range of E).
class TightEnergy : public ::testing::TestWithParam<double> {};

TEST_P(TightEnergy, VehicleReturnsHomeWithEnergyRemaining) {
  const EpisodeResult e = run("two_rooms.toml", "bm-mcts", GetParam(), 600);
  const SummaryRow& r = e.summary;
  EXPECT_EQ(r.status, "ok") << r.error;
  EXPECT_TRUE(r.exit_reason == "budget_return" || r.exit_reason == "no_valid_node") << r.exit_reason;
  EXPECT_TRUE(r.returned_home);
  EXPECT_GE(r.energy_remaining, 0.0);
  // The budget really was tight: with an ample one the scene ends no_clusters at >= 0.998
  // (the test above); a rolling robot holds no take-off reserve back, so E = 100 reaches 0.95.
  EXPECT_LT(r.coverage, 0.99);
  expect_energy_identity(r);
}

INSTANTIATE_TEST_SUITE_P(TwoRooms, TightEnergy, ::testing::Values(60.0, 80.0, 100.0));

// Supp. 6's extreme budget (E = 25, T = 30): the paper's robot leaves, explores a little and
// comes back with E_r 5, T_r 10. A rolling robot holds no take-off reserve back (4 s at P_A =
// 28 > E), so it leaves; with the reserve held back at every decision it never does.
double farthest_from_home(const EpisodeResult& e) {
  double d = 0.0;
  for (const auto& row : e.trajectory)
    d = std::max(d, std::hypot(row.x - e.trajectory.front().x, row.y - e.trajectory.front().y));
  return d;
}

TEST(EpisodeTest, AnExtremeBudgetLeavesHomeAndComesBackWithSomeLeft) {
  const EpisodeResult e = run("two_rooms.toml", "bm-mcts", 25, 30);
  const SummaryRow& r = e.summary;
  ASSERT_EQ(r.status, "ok") << r.error;
  ASSERT_FALSE(e.trajectory.empty());
  EXPECT_GE(farthest_from_home(e), 1.0);
  EXPECT_TRUE(r.returned_home);
  EXPECT_GT(r.energy_remaining, 0.0);
  EXPECT_GT(r.time_remaining, 0.0);
  EXPECT_GT(r.coverage, 0.3);
  expect_energy_identity(r);

  EpisodeOptions held;
  held.params.scene = kScenes + "two_rooms.toml";
  held.params.planner = "bm-mcts";
  held.params.energy = 25;
  held.params.time = 30;
  held.params.options =
      apply_options(held.options, {{"return.reserve_only_to_fly", "false"}}, "test");
  const EpisodeResult h = run_episode(held);
  EXPECT_LT(h.trajectory.empty() ? 0.0 : farthest_from_home(h), 0.5);
  EXPECT_LT(h.summary.coverage, r.coverage);
}

// The other budget exit, Supp. 4 i (`no_valid_node`: every cluster pruned by Sec. V-E, none
// can be visited with enough left to return), comes first for some budgets in this range
// (which ones shifts with the vehicle's behaviour): those runs end home with energy left too.
TEST(EpisodeTest, NoValidNodeExitAlsoEndsHomeWithEnergyRemaining) {
  int no_valid_node = 0;
  for (const double energy : {130.0, 150.0, 160.0, 170.0, 200.0}) {
    const EpisodeResult e = run("two_rooms.toml", "bm-mcts", energy, 600);
    SCOPED_TRACE("E = " + std::to_string(energy) + ": " + e.summary.exit_reason);
    no_valid_node += e.summary.exit_reason == "no_valid_node";
    EXPECT_TRUE(e.summary.returned_home);
    EXPECT_GE(e.summary.energy_remaining, 0.0);
    expect_energy_identity(e.summary);
  }
  EXPECT_GE(no_valid_node, 1);
}

// Time is soft (paper-gaps): a tight time budget also returns, with the overrun visible.
TEST(EpisodeTest, TightTimeBudgetReturnsHome) {
  const EpisodeResult e = run("two_rooms.toml", "bm-mcts", 900, 25);
  // Time ends the exploration, not the rooms: every node pruned on time (Supp. 4 i,
  // bm_mcts.prune_time) or the return check (Supp. 4 ii), whichever comes first.
  EXPECT_TRUE(e.summary.exit_reason == "no_valid_node" || e.summary.exit_reason == "budget_return")
      << e.summary.exit_reason;
  EXPECT_LE(e.summary.time_used, 1.02 * 25);
  EXPECT_TRUE(e.summary.returned_home);
  expect_energy_identity(e.summary);
}

// Time is soft, but the overrun stays moderate (paper-gaps): with energy plenty and time
// short the way home is the fastest one, and near the end the return waits for no estimate
// that the planned way home would break. The built-in two-storey house, which the vehicle
// leaves by flying up: rolling home took 64 s of a 60 s budget before (2026-12-12).
TEST(EpisodeTest, ShortTimeWithAmpleEnergyEndsHomeWithinTheTimeBudget) {
  EpisodeOptions o;
  o.params.scene = "two_story_house";
  o.params.energy = 2000;
  o.params.time = 60;
  const EpisodeResult e = run_episode(o);
  EXPECT_EQ(e.summary.status, "ok") << e.summary.error;
  EXPECT_EQ(e.summary.exit_reason, "budget_return");
  EXPECT_TRUE(e.summary.returned_home);
  EXPECT_LE(e.summary.time_used, 1.02 * o.params.time);
  EXPECT_GT(e.summary.air_time, 0.0);
  expect_energy_identity(e.summary);
}

// The conservative estimate of the way home (x1.25, a take-off and landing per flight) calls
// the return early; planned for real first (return.plan_before_return), the way home lets the
// robot explore on and still come back within the budget: over four planner seeds it never
// returns earlier, returns later in all, and is home within T every time. (Its time used in
// all may be less: the real way home from where it ends can be shorter. One seed is not a
// claim: with the braking start of motion.brake_first, an option, seed 1 returns at 45.5 s
// either way.)
TEST(EpisodeTest, PlanningTheWayHomeBeforeABudgetReturnUsesMoreOfTheBudgetAndStillEndsHome) {
  const auto return_time = [](const EpisodeResult& e) {
    for (const auto& d : e.decisions)
      if (d.kind == algorithms::DecisionKind::kReturnHome) return d.t;
    return e.summary.time_used;
  };
  double planned_sum = 0.0, estimated_sum = 0.0;
  for (long long seed = 1; seed <= 4; ++seed) {
    auto with = [&](bool plan) {
      return run_builtin_with("two_story_house", "bm-mcts", 2000, 60, "return.plan_before_return",
                              plan, 1, seed);
    };
    const EpisodeResult planned = with(true), estimated = with(false);
    ASSERT_EQ(planned.summary.status, "ok") << planned.summary.error;
    EXPECT_EQ(planned.summary.exit_reason, "budget_return") << "seed " << seed;
    EXPECT_TRUE(planned.summary.returned_home) << "seed " << seed;
    EXPECT_TRUE(estimated.summary.returned_home) << "seed " << seed;
    EXPECT_GE(return_time(planned), return_time(estimated)) << "seed " << seed;
    EXPECT_LE(planned.summary.time_used, 60.0) << "seed " << seed;
    expect_energy_identity(planned.summary);
    planned_sum += return_time(planned);
    estimated_sum += return_time(estimated);
  }
  EXPECT_GT(planned_sum, estimated_sum);
}

// one_way E300/T300 at 400 iterations, seed 3 (found by harness/experiments/every_scene.toml):
// near the end the robot rolls toward a goal whose plan hops a box (take-off and landing, 31
// energy) that the decision priced as rolling; the way home from there no longer fits. With the
// transition reserve required of such a plan near the end the goal is passed over and the
// robot is home with energy left; without it, it runs dry short of home.
TEST(EpisodeTest, AnUnforeseenTakeOffNearTheEndNeedsTheTransitionReserve) {
  auto with = [](bool reserve) {
    EpisodeOptions o;
    o.params.scene = "one_way";
    o.params.planner = "bm-mcts";
    o.params.energy = 300;
    o.params.time = 300;
    o.params.seed = 3;
    o.params.iterations = 400;
    // The episode where the case was found, with the tree of Sec. V-A it was found with.
    o.params.options =
        apply_options(o.options,
                      as_found({{"return.reserve_unforeseen_flight", reserve ? "true" : "false"},
                                {"bm_mcts.terrestrial_subtrees_when_energy_binds", "false"}}),
                      "test");
    return run_episode(o);
  };
  const EpisodeResult reserved = with(true), unreserved = with(false);
  ASSERT_EQ(reserved.summary.status, "ok") << reserved.summary.error;
  EXPECT_TRUE(reserved.summary.returned_home);
  EXPECT_GE(reserved.summary.energy_remaining, 0.0);
  expect_energy_identity(reserved.summary);
  EXPECT_FALSE(unreserved.summary.returned_home) << "the case the reserve is for";
}

// small_partition: a 1 m partition at y = 3 splits the room; home is south of it. A vehicle
// that never flies stays south (body centre plus its half width), never takes off, and is home.
TEST(EpisodeTest, UgvOnlyNeverCrossesThePartitionAndNeverFlies) {
  const EpisodeResult e = run("small_partition.toml", "ugv-only", 900, 900);
  const SummaryRow& r = e.summary;
  EXPECT_EQ(r.status, "ok") << r.error;
  EXPECT_EQ(r.air_time, 0.0);
  EXPECT_EQ(r.mode_switches, 0);
  EXPECT_TRUE(r.returned_home);
  ASSERT_FALSE(e.path.empty());
  for (const auto& p : e.path) EXPECT_LT(p.y(), 3.0 - 0.05 - 0.15) << p.transpose();
  expect_energy_identity(r);
  // Turning in place at a goal is a part of turning in place, and of ground time.
  const auto& m = e.motion;
  EXPECT_GT(m.ground_turn_s, 0.0);
  EXPECT_GE(m.ground_turn_at_goal_s, 0.0);
  EXPECT_LE(m.ground_turn_at_goal_s, m.ground_turn_s);
  EXPECT_LE(m.ground_turn_s + m.ground_drive_s, r.ground_time + 1e-6);
}

// single_path_elevated's preset flight leaves ugv-only hovering over floor its camera has not
// seen: no rolling path is known, no group is within reach and it turns home. Once the return
// has landed it (return.redecide_on_landing) it decides again from the floor and rolls on:
// more ground time and more coverage than turning home for good, home both ways.
TEST(EpisodeTest, ARollingOnlyVehicleLeftInTheAirByThePresetDecidesAgainOnceLanded) {
  auto with = [](bool redecide) {
    return run_builtin_with("single_path_elevated", "ugv-only", 300, 400,
                            "return.redecide_on_landing", redecide);
  };
  const EpisodeResult again = with(true), home = with(false);
  ASSERT_EQ(again.summary.status, "ok") << again.summary.error;
  ASSERT_EQ(home.summary.status, "ok") << home.summary.error;
  EXPECT_TRUE(again.summary.returned_home);
  EXPECT_TRUE(home.summary.returned_home);
  EXPECT_TRUE(std::any_of(again.decisions.begin(), again.decisions.end(), [](const auto& d) {
    return d.trigger == algorithms::ReplanTrigger::kLanded &&
           d.kind == algorithms::DecisionKind::kGoto;
  }));
  for (const auto& d : home.decisions) EXPECT_NE(d.trigger, algorithms::ReplanTrigger::kLanded);
  EXPECT_GT(again.summary.ground_time, home.summary.ground_time + 30.0);
  EXPECT_GT(again.summary.coverage, home.summary.coverage);
  EXPECT_GE(again.summary.energy_remaining, 0.0);
  expect_energy_identity(again.summary);
}

// single_path_elevated at scene seed 3: the preset flight lands ugv-only in room 3 beyond
// room 2's floor, which its camera saw only from 1.2 m up, speckled: the known map holds no
// rolling way home. Holding still learns nothing (the run ended at its time limit, 2026-12-25);
// seeking a way home (return.seek_way_home) rolls to where its known floor ends nearest home,
// sees that floor from close by and rolls home, with energy left.
TEST(EpisodeTest, AReturnThatKnowsNoWayHomeGoesToFindOne) {
  auto with = [](bool seek) {
    return run_builtin_with("single_path_elevated", "ugv-only", 2000, 100, "return.seek_way_home",
                            seek, /*scene_seed=*/3);
  };
  const EpisodeResult sought = with(true), held = with(false);
  ASSERT_EQ(sought.summary.status, "ok") << sought.summary.error;
  ASSERT_EQ(held.summary.status, "ok") << held.summary.error;
  EXPECT_FALSE(held.summary.returned_home) << "the case the option is for";
  EXPECT_EQ(held.summary.exit_reason, "sim_time_limit");
  EXPECT_TRUE(sought.summary.returned_home);
  EXPECT_GE(sought.summary.energy_remaining, 0.0);
  EXPECT_EQ(sought.summary.collisions, 0);
  EXPECT_EQ(sought.summary.air_time, held.summary.air_time) << "only the preset flies";
  int seeks = 0;
  for (const auto& d : sought.decisions) {
    if (d.motion_status != "seek_home") continue;
    ++seeks;
    EXPECT_EQ(d.kind, algorithms::DecisionKind::kReturnHome);
    ASSERT_TRUE(d.goal.has_value());
    EXPECT_EQ(d.goal->modality, vehicle::Modality::kTerrestrial);
  }
  EXPECT_GE(seeks, 1);
  for (const auto& d : held.decisions) EXPECT_NE(d.motion_status, "seek_home");
  expect_energy_identity(sought.summary);
}

// The same case near its end: the estimate prices the way home through room 2's unseen floor
// as if it were known, and with it alone ugv-only explored on for 17 s with no way home planned,
// returned on the estimate (44 s), sought the way for 25 s and was home 6-8 s after T (seeds 1
// and 3, 2026-12-25). Within the exact rule's window a way home the motion planner cannot find
// is not relied on (return.unplanned_way_home_returns): the robot returns then, seeking it, and
// is home within both budgets. (As found: with the landing turn on the wheels the preset's landing
// differs and seed 1's seek took 52 s, home 9.5 s after T all the same; 3.1 s after it since
// return.replan_on_seek_arrival: the next test.)
TEST(EpisodeTest, NearTheEndAWayHomeNotPlannedIsSoughtWhileTheSlackLasts) {
  for (const long long seed : {1LL, 3LL}) {
    auto with = [&](bool on) {
      return run_builtin_set("single_path_elevated", "ugv-only", 2000, 100, /*scene_seed=*/3, seed,
                             as_found({{"return.unplanned_way_home_returns", on ? "true" : "false"}}));
    };
    const EpisodeResult early = with(true), late = with(false);
    ASSERT_EQ(early.summary.status, "ok") << early.summary.error;
    ASSERT_EQ(late.summary.status, "ok") << late.summary.error;
    EXPECT_TRUE(late.summary.returned_home) << "seed " << seed;
    EXPECT_LT(late.summary.time_remaining, 0.0) << "the case the option is for, seed " << seed;
    EXPECT_TRUE(early.summary.returned_home) << "seed " << seed;
    EXPECT_GE(early.summary.time_remaining, 0.0) << "seed " << seed;
    EXPECT_GE(early.summary.energy_remaining, 0.0) << "seed " << seed;
    expect_energy_identity(early.summary);
    // The return was the rule's, taken while no way home could be planned.
    const auto first_return = std::find_if(early.decisions.begin(), early.decisions.end(),
                                           [](const auto& d) { return d.kind == algorithms::DecisionKind::kReturnHome; });
    ASSERT_NE(first_return, early.decisions.end()) << "seed " << seed;
    EXPECT_EQ(first_return->decided_by, algorithms::DecidedBy::kReturnRule) << "seed " << seed;
    EXPECT_EQ(first_return->motion_status, "seek_home") << "seed " << seed;
  }
}

// The same episode at seed 1 and today's defaults: the return seeks a way home through five
// places in turn. At each one reached, the way home is planned again after the retry interval
// (return.replan_on_seek_arrival), not after the 3 s replan interval: the robot stood at each
// place until that ran out and came home 9.5 s after T (2026-12-25); now 3.1 s after it (the
// seek's own legs are slow), sooner by more than 5 s, and some replans of the return come
// sooner than the interval.
TEST(EpisodeTest, APlaceSoughtForAWayHomeIsPlannedFromOnArrival) {
  auto with = [](bool on) {
    return run_builtin_with("single_path_elevated", "ugv-only", 2000, 100,
                            "return.replan_on_seek_arrival", on, /*scene_seed=*/3, /*seed=*/1);
  };
  const EpisodeResult prompt = with(true), waiting = with(false);
  ASSERT_EQ(prompt.summary.status, "ok") << prompt.summary.error;
  ASSERT_EQ(waiting.summary.status, "ok") << waiting.summary.error;
  EXPECT_TRUE(prompt.summary.returned_home);
  EXPECT_TRUE(waiting.summary.returned_home);
  expect_energy_identity(prompt.summary);
  EXPECT_GT(prompt.summary.time_remaining, waiting.summary.time_remaining + 5.0);
  auto early_replans = [](const EpisodeResult& r) {
    int n = 0;
    double last = -1.0;
    for (const auto& d : r.decisions) {
      const bool replan = d.decided_by == algorithms::DecidedBy::kReturning &&
                          d.trigger == algorithms::ReplanTrigger::kInterval;
      if (replan && last >= 0.0 && d.t - last < 3.0 - 0.05) ++n;
      last = d.t;
    }
    return n;
  };
  EXPECT_GT(early_replans(prompt), 0);
  EXPECT_EQ(early_replans(waiting), 0) << "the control replans at the interval only";
}

// The large house's case 2 (E800/T100), seed 1: the run ends for no_valid_node at 69.4 s with
// 30.6 s and 311 energy left and rolls home for 28 s, the least-energy way that fits the time
// (2026-12-25). With return.fastest_when_time_tighter (off: within noise over every scene) the
// way home is the fastest once time is its tighter slack: the robot flies home and is there
// with more than 10 s more of its time.
TEST(EpisodeTest, WhereTimeIsTheTighterSlackTheWayHomeIsTheFastest) {
  auto with = [](bool on) {
    return run_builtin_with("large_two_story", "bm-mcts", 800, 100,
                            "return.fastest_when_time_tighter", on);
  };
  const EpisodeResult fastest = with(true), rolled = with(false);
  ASSERT_EQ(fastest.summary.status, "ok") << fastest.summary.error;
  ASSERT_EQ(rolled.summary.status, "ok") << rolled.summary.error;
  EXPECT_TRUE(fastest.summary.returned_home);
  EXPECT_TRUE(rolled.summary.returned_home);
  EXPECT_GE(fastest.summary.energy_remaining, 0.0);
  expect_energy_identity(fastest.summary);
  EXPECT_GT(fastest.summary.time_remaining, rolled.summary.time_remaining + 10.0);
  auto flew_home = [](const EpisodeResult& r) {
    return std::any_of(r.decisions.begin(), r.decisions.end(), [](const auto& d) {
      return d.kind == algorithms::DecisionKind::kReturnHome && d.motion_status == "ok_fastest";
    });
  };
  EXPECT_TRUE(flew_home(fastest));
  EXPECT_FALSE(flew_home(rolled)) << "the case the option is for";
}

// parking_garage at scene seed 7, ugv-cross with E = 100: a rolled goal 1.1 m ahead whose plan
// takes off (the wheels do not fit where it goes) was decided with 38 energy of slack over the
// way home, above the 28 of the take-off and landing reserve, so its flight went unchecked; the
// climb and the landing back took 6.7 s at P_A and the robot ran dry 2 m from home (2026-12-25).
// Within the exact rule's window of energy slack (return.check_flights_in_energy_window) that
// plan and the real way home from its end must fit together: the goal is passed over and the
// robot is home.
TEST(EpisodeTest, AFlightWithinTheWindowNeedsARealWayHomeEvenAboveTheReserve) {
  auto with = [](bool on) {
    return run_builtin_with("parking_garage", "ugv-cross", 100, 600,
                            "return.check_flights_in_energy_window", on, /*scene_seed=*/7);
  };
  const EpisodeResult checked = with(true), unchecked = with(false);
  expect_home_only_with_the_option(checked, unchecked, "the case the option is for");
  EXPECT_TRUE(std::any_of(checked.decisions.begin(), checked.decisions.end(), [](const auto& d) {
    return d.motion_status == "flight_unaffordable";
  }));
}

// The same building at scene seed 4, E = 150: the viewpoints nearer home lie beyond unseen floor,
// out of reach, and the drivable cell nearest home is against a wall; the robot must drive to
// where its known floor ends nearest home and look at it (BimodalMotionPlanner::floor_lookout),
// and from there it starts within the edge margin of the floor it just saw (the rolling start's
// snap). Without either it ran dry in room 3 (2026-12-25).
TEST(EpisodeTest, AReturnThatKnowsNoWayHomeLooksWhereItsKnownFloorEnds) {
  auto with = [](bool seek) {
    return run_builtin_with("single_path_elevated", "ugv-only", 150, 300, "return.seek_way_home",
                            seek, /*scene_seed=*/4);
  };
  const EpisodeResult sought = with(true), held = with(false);
  expect_home_only_with_the_option(sought, held, "the case the lookout is for");
}

// parking_garage scene seed 4, nbv E150: the way home passes the stairwell, whose top tread
// lies 0.12-0.19 m below the slab, one cell's step in the 0.1 m map. By whole cells the robot
// rolls onto it, cannot climb out with its 0.1 m wheels and runs dry; by the measured hit
// points the tread is a step too high and the way home keeps to the slab.
TEST(EpisodeTest, AWayHomePastAStairwellDoesNotRollOntoItsTopTread) {
  auto with = [](bool measured) {
    return run_builtin_set("parking_garage", "nbv", 150, 300, /*scene_seed=*/4, 1,
                           as_found({{"stack.ground.measured_step_heights", measured ? "true" : "false"}}));
  };
  const EpisodeResult measured = with(true), cells = with(false);
  expect_home_only_with_the_option(measured, cells, "the case the measured steps are for");
}

// parking_garage scene seed 2, bm-mcts E300/T600 seed 1, with the measured step heights: the
// way home is planned from under the slab's edge in the stairwell while the vehicle flies on
// at 0.8 m/s; a plan that starts at rest there has it overshoot, climb under the slab, strike
// its underside and land straight down onto the garage floor, where it runs dry. With the
// braking start (motion.brake_first) or the landing compared with its surface
// (replan.landing_divergence) it is home; with neither, as the control, it is not. (The check
// of return.check_foreseen_flight is off here: it changes where that run goes before.)
TEST(EpisodeTest, AWayHomeOutOfAStairwellBrakesFirstAndNeverLandsUnderTheSlab) {
  auto with = [](bool brake, bool landing) {
    return run_builtin_set("parking_garage", "bm-mcts", 300, 600, 2, 1,
                           as_found({{"stack.ground.measured_step_heights", "true"},
                                     {"return.check_foreseen_flight", "false"},
                                     {"motion.brake_first", brake ? "true" : "false"},
                                     {"replan.landing_divergence", landing ? "true" : "false"}}));
  };
  const EpisodeResult neither = with(false, false);
  ASSERT_EQ(neither.summary.status, "ok") << neither.summary.error;
  EXPECT_FALSE(neither.summary.returned_home) << "the case the two are for";
  for (const auto& [brake, landing] : {std::pair{true, false}, {false, true}}) {
    const EpisodeResult e = with(brake, landing);
    ASSERT_EQ(e.summary.status, "ok") << e.summary.error;
    EXPECT_TRUE(e.summary.returned_home) << "brake " << brake << " landing " << landing;
    EXPECT_GE(e.summary.energy_remaining, 0.0);
    expect_energy_identity(e.summary);
  }
}

// single_path_elevated scene seed 2, bm-mcts E300/T400 seed 2, with the measured step heights:
// near the end the robot takes off for an aerial goal 1 m away; its real way home, 79 energy
// from the ground, is 105 from the air with 101 left, and it runs dry 1 m from home. With the
// goal's plan and the real way home from its end required to fit (return.check_foreseen_flight)
// it is home; without, as the control, it is not.
TEST(EpisodeTest, AFlightNearTheEndNeedsARealWayHomeFromItsEnd) {
  auto with = [](bool check) {
    return run_builtin_set("single_path_elevated", "bm-mcts", 300, 400, 2, 2,
                           as_found({{"stack.ground.measured_step_heights", "true"},
                                     {"return.check_foreseen_flight", check ? "true" : "false"}}));
  };
  const EpisodeResult checked = with(true), unchecked = with(false);
  expect_home_only_with_the_option(checked, unchecked, "the case the check is for");
}

// The bimodal planner crosses it by flying, and explores both halves.
TEST(EpisodeTest, BmMctsFliesOverThePartitionAndExploresBothHalves) {
  const EpisodeResult e = run("small_partition.toml", "bm-mcts", 900, 900);
  const SummaryRow& r = e.summary;
  EXPECT_EQ(r.status, "ok") << r.error;
  EXPECT_GE(r.coverage, 0.95);
  EXPECT_TRUE(r.returned_home);
  EXPECT_GT(r.air_time, 0.0);
  bool north = false;
  for (const auto& p : e.path) north = north || p.y() > 3.2;
  EXPECT_TRUE(north);
  expect_energy_identity(r);
}

// Same options, same result: the episode has no hidden source of randomness or timing.
TEST(EpisodeTest, SameSeedGivesTheSameEpisode) {
  const EpisodeResult a = run("two_rooms.toml", "bm-mcts", 300, 600);
  const EpisodeResult b = run("two_rooms.toml", "bm-mcts", 300, 600);
  EXPECT_EQ(a.summary.coverage, b.summary.coverage);
  EXPECT_EQ(a.summary.energy_used, b.summary.energy_used);
  EXPECT_EQ(a.summary.sim_time, b.summary.sim_time);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) EXPECT_EQ(a.path[i], b.path[i]);
}

}  // namespace
}  // namespace tabv::harness
