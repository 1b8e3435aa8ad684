#include "algorithms/exploration/explorer_options.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tabv::algorithms {
namespace {

// Throws std::invalid_argument naming `key` when `v` is not finite or not `ok`.
void check_option(const std::string& key, double v, bool ok) {
  if (!std::isfinite(v) || !ok)
    throw std::invalid_argument(key + " = " + std::to_string(v) + " is out of range");
}

}  // namespace

void ReplanOptions::validate() const {
  auto check = [](const char* name, double v, bool ok) {
    check_option(std::string("replan.") + name, v, ok);
  };
  check("goal_covered_fraction", goal_covered_fraction,
        goal_covered_fraction >= 0.0 && goal_covered_fraction <= 1.0);
  check("goal_covered_min_s", goal_covered_min_s, goal_covered_min_s >= 0.0);
  check("tour_goal_covered_min_s", tour_goal_covered_min_s, tour_goal_covered_min_s >= 0.0);
  check("reached_goal_m", reached_goal_m, reached_goal_m >= 0.0);
  check("interval_s", interval_s, interval_s > 0.0);
  check("retry_interval_s", retry_interval_s, retry_interval_s > 0.0);
  check("divergence_m", divergence_m, divergence_m > 0.0);
  check("max_motion_failures", max_motion_failures, max_motion_failures >= 1);
}

void ReturnPolicy::validate() const {
  auto check = [](const char* name, double v, bool ok) {
    check_option(std::string("return.") + name, v, ok);
  };
  check("factor", factor, factor >= 1.0);
  check("exact_home_window_s", exact_home_window_s, exact_home_window_s >= 0.0);
  check("min_budget_check_s", min_budget_check_s, min_budget_check_s > 0.0);
  check("margin_factor", margin_factor, margin_factor >= 1.0);
  check("margin_s", margin_s, margin_s >= 0.0);
  check("max_home_attempts", max_home_attempts, max_home_attempts >= 1);
}

void ExplorerOptions::validate() const {
  auto check = [](const char* name, double v, bool ok) { check_option(name, v, ok); };
  check("home_pad_radius_m", home_pad_radius_m, home_pad_radius_m >= 0.0);
  check("home_pad_clearance_m", home_pad_clearance_m, home_pad_clearance_m >= 0.0);
  replan.validate();
  ret.validate();
  planner.validate();
  bm_mcts.validate();
  tsp.validate();
  fuel.validate();
  motion.validate();
}

}  // namespace tabv::algorithms
