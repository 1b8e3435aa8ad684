#pragma once
// The TSP baseline of Supp. 8.3: for n clusters, every one of the 2^n AS/HS assignments gets
// its own optimal tour, scored by Supp. eq. (2)-(3); the best tour is executed.

#include <string_view>

#include "algorithms/planner/planner.hpp"
#include "algorithms/planner/planner_options.hpp"

namespace tabv::algorithms {

struct TspOptions {
  /// The enumeration really visits 2^n assignments (the cost Supp. Fig. 14 shows), so n is
  /// capped: with more clusters only the `max_clusters` nearest to the robot are planned over
  /// (diagnostics.truncated). 10 = 1024 tours per decision; the CLI can raise it (at most 20).
  int max_clusters = 10;

  /// Throws std::invalid_argument naming a value out of range.
  void validate() const;

  template <class Visitor>
  void visit(Visitor&& v) {
    v("max_clusters", max_clusters, "tsp baseline: nearest clusters whose 2^n assignments are enumerated (Supp. 8.2; chosen 10)");
  }
};

/// Each cluster under strategy S is visited as its S viewpoints in the greedy's order: the
/// tour leg enters the set's mean pose in the modality of its first viewpoint (eq. 7), the
/// moves inside it are added as the set's own cost. Tours minimise time (the guidance TSP's
/// objective, Sec. V-C). Score: G = -N(IG_d) + kappa_E(E_r) + kappa_T(T_r), N over every
/// enumerated sequence, IG_d the gamma-discounted mean IG of the viewpoint sequence
/// (Supp. eq. 3), E_r and T_r after the whole tour and the conservative return home.
class TspPlanner final : public Planner {
 public:
  TspPlanner(const PlannerCommonOptions& common, const TspOptions& options, double gamma_ig = 0.8);

  [[nodiscard]] std::string_view name() const override { return "tsp"; }
  [[nodiscard]] Decision decide(const ExplorationState& state, const Budget& remaining) override;

 private:
  PlannerCommonOptions common_;
  TspOptions options_;
  double gamma_ig_;
};

}  // namespace tabv::algorithms
