// The cost model (eq. 3-4), the penalties (Supp. 9.1), N (Supp. 9.2) and the scores of
// eq. (6), against hand-computed numbers.
#include "algorithms/cost/cost_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <tuple>
#include <vector>

#include "algorithms/cost/euclidean_path_estimator.hpp"
#include "algorithms/cost/normalization.hpp"
#include "algorithms/cost/penalty.hpp"
#include "algorithms/planner/ucb.hpp"

namespace tabv::algorithms {
namespace {

TEST(CostModelTest, TimeIsTheSlowerOfTravelAndTurning) {
  const CostModel model;  // P_T 1, P_A 7, v_T 0.5, v_A 1, omega 1 rad/s
  EXPECT_DOUBLE_EQ(model.time_s(3.0, 0.5, CostModality::kTerrestrial), 6.0);  // 3 / 0.5
  EXPECT_DOUBLE_EQ(model.time_s(3.0, 0.5, CostModality::kAerial), 3.0);
  EXPECT_DOUBLE_EQ(model.time_s(0.5, 2.0, CostModality::kAerial), 2.0);  // turning dominates
  // (T+A)/2: v = 0.75 m/s, P = 4.
  EXPECT_DOUBLE_EQ(model.time_s(3.0, 0.0, CostModality::kAverage), 4.0);
  EXPECT_DOUBLE_EQ(model.move(3.0, 0.0, CostModality::kAverage).energy, 16.0);
  EXPECT_DOUBLE_EQ(model.move(3.0, 0.0, CostModality::kTerrestrial).energy, 6.0);
  EXPECT_DOUBLE_EQ(model.move(3.0, 0.0, CostModality::kAerial).energy, 21.0);
}

// The other reading of (T+A)/2 (VehicleCostParams::mean_cost_average): a straight move costs
// the mean of what rolling and flying it cost, in time and in energy, on random lengths and
// vehicles.
TEST(CostModelTest, MeanCostAverageIsTheMeanOfTheTwoModalitiesCosts) {
  for (const double len : {0.3, 3.0, 17.5}) {
    for (const auto& [pt, pa, vt, va] : {std::tuple{1.0, 7.0, 0.5, 1.0}, std::tuple{2.0, 5.0, 0.8, 2.5}}) {
      VehicleCostParams p;
      p.power_terrestrial = pt;
      p.power_aerial = pa;
      p.speed_terrestrial_mps = vt;
      p.speed_aerial_mps = va;
      p.mean_cost_average = true;
      const CostModel model(p);
      const Cost rolled = model.move(len, 0.0, CostModality::kTerrestrial);
      const Cost flown = model.move(len, 0.0, CostModality::kAerial);
      const Cost mean = model.move(len, 0.0, CostModality::kAverage);
      EXPECT_NEAR(mean.time_s, 0.5 * (rolled.time_s + flown.time_s), 1e-9);
      EXPECT_NEAR(mean.energy, 0.5 * (rolled.energy + flown.energy), 1e-9);
      EXPECT_NEAR(model.energy_for(mean.time_s, CostModality::kAverage), mean.energy, 1e-9);
    }
  }
  // The paper's numbers: 1.5 s and 4.5 energy per metre (the default reading: 1.33 s, 5.33).
  VehicleCostParams p;
  p.mean_cost_average = true;
  EXPECT_DOUBLE_EQ(CostModel(p).move(3.0, 0.0, CostModality::kAverage).time_s, 4.5);
  EXPECT_DOUBLE_EQ(CostModel(p).move(3.0, 0.0, CostModality::kAverage).energy, 13.5);
}

TEST(CostModelTest, YawDifferenceIsTheShortWayRound) {
  EXPECT_NEAR(yaw_difference(3.0, -3.0), 2.0 * std::numbers::pi - 6.0, 1e-12);
  EXPECT_NEAR(yaw_difference(0.1, 0.4), 0.3, 1e-12);
  EXPECT_NEAR(yaw_difference(0.0, 7.0 * std::numbers::pi), std::numbers::pi, 1e-9);
}

TEST(CostModelTest, RejectsNonPositiveParametersNamingThem) {
  VehicleCostParams p;
  p.speed_aerial_mps = 0.0;
  try {
    CostModel model(p);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("speed_aerial_mps"), std::string::npos);
  }
}

TEST(PenaltyTest, MatchesSupp91AtTheEndsOfTheBudget) {
  // kappa_E: 10 with nothing left, 0.3 with everything left; kappa_T: 3 and 0.7.
  EXPECT_NEAR(kappa_energy(0.0, 700.0), 10.0, 1e-12);
  EXPECT_NEAR(kappa_energy(700.0, 700.0), 0.3, 1e-12);
  EXPECT_NEAR(kappa_time(0.0, 300.0), 3.0, 1e-12);
  EXPECT_NEAR(kappa_time(300.0, 300.0), 0.7, 1e-12);
  // Half the budget: 10 * 0.03^0.5 and 3 * (0.7/3)^0.5.
  EXPECT_NEAR(kappa_energy(350.0, 700.0), 10.0 * std::sqrt(0.03), 1e-12);
  EXPECT_NEAR(kappa_time(150.0, 300.0), 3.0 * std::sqrt(0.7 / 3.0), 1e-12);
  // Overdrawn budgets cost more than empty ones, and stay finite however far overdrawn.
  EXPECT_GT(kappa_energy(-10.0, 700.0), 10.0);
  EXPECT_TRUE(std::isfinite(kappa_energy(-7.0e6, 700.0)));
  EXPECT_THROW((void)kappa_energy(1.0, 0.0), std::invalid_argument);
}

TEST(NormalizationTest, MapsLinearlyOntoEpsilonToOne) {
  const std::vector<double> rp = {10.0, 20.0, 30.0};
  const Normalizer n = Normalizer::over(rp, NormalizationParams{});
  EXPECT_DOUBLE_EQ(n(10.0), 0.05);
  EXPECT_DOUBLE_EQ(n(20.0), 0.525);  // 0.05 + 0.95 * 0.5
  EXPECT_DOUBLE_EQ(n(30.0), 1.0);
}

TEST(NormalizationTest, DeadZoneGivesOneHalf) {
  NormalizationParams p;  // dead zone 0.5 IG units
  const std::vector<double> close = {10.0, 10.3, 10.5};
  const Normalizer n = Normalizer::over(close, p);
  EXPECT_DOUBLE_EQ(n(10.0), 0.5);
  EXPECT_DOUBLE_EQ(n(10.5), 0.5);
  const std::vector<double> apart = {10.0, 10.6};
  EXPECT_DOUBLE_EQ(Normalizer::over(apart, p)(10.6), 1.0);
  const std::vector<double> one = {42.0};
  EXPECT_DOUBLE_EQ(Normalizer::over(one, p)(42.0), 0.5);
}

TEST(UcbTest, SignsOfEquationSix) {
  // G = -N(R_p) + R_t: a richer child (N = 1) with R_t = 1.2 scores 0.2; a poorer one
  // (N = 0.05) with the same R_t scores 1.15: the richer is the smaller, i.e. preferred.
  EXPECT_DOUBLE_EQ(g_score(1.0, 1.2), 0.2);
  EXPECT_DOUBLE_EQ(g_score(0.05, 1.2), 1.15);
  // More remaining resources = smaller kappa = smaller G.
  EXPECT_LT(g_score(0.5, kappa_energy(500, 700) + kappa_time(200, 300)),
            g_score(0.5, kappa_energy(100, 700) + kappa_time(200, 300)));
  // U = G - sqrt(2 ln n_s / n): 0.2 - sqrt(2 ln 10 / 2) = 0.2 - 1.5174271...
  EXPECT_NEAR(ucb_score(0.2, 10, 2), 0.2 - std::sqrt(std::log(10.0)), 1e-12);
  // Fewer visits = a larger bonus subtracted = smaller U: the less visited is explored.
  EXPECT_LT(ucb_score(0.2, 10, 1), ucb_score(0.2, 10, 9));
  // A single child visited once has no bonus (ln 1 = 0).
  EXPECT_DOUBLE_EQ(ucb_score(0.7, 1, 1), 0.7);
}

TEST(EuclideanPathEstimatorTest, TerrestrialPathsAvoidBlockedRegions) {
  EuclideanPathOptions o;
  o.home = Eigen::Vector3d(0, 0, 0);
  o.terrestrial_blocked.emplace_back(Eigen::Vector2d(4, -1), Eigen::Vector2d(6, 1));
  const EuclideanPathEstimator est(o);
  const Eigen::Vector3d a(0, 0, 0), b(10, 0, 0), c(0, 5, 0);
  EXPECT_DOUBLE_EQ(est.length(a, b, CostModality::kAerial), 10.0);
  EXPECT_DOUBLE_EQ(est.length(a, b, CostModality::kAverage), 10.0);
  EXPECT_EQ(est.length(a, b, CostModality::kTerrestrial), kInfeasibleLength);
  EXPECT_DOUBLE_EQ(est.length(a, c, CostModality::kTerrestrial), 5.0);
  // Home from (10, 0, 0): 2 m of the 10 m cross the blocked box and are flown.
  const ReturnLegs legs = est.return_home(b);
  EXPECT_NEAR(legs.aerial_m, 2.0, 1e-12);
  EXPECT_NEAR(legs.terrestrial_m, 8.0, 1e-12);
  const Cost cost = return_cost(legs, CostModel{});
  EXPECT_NEAR(cost.time_s, 8.0 / 0.5 + 2.0 / 1.0, 1e-12);
  EXPECT_NEAR(cost.energy, 16.0 * 1.0 + 2.0 * 7.0, 1e-12);
}

}  // namespace
}  // namespace tabv::algorithms
