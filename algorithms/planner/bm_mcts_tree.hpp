#pragma once
// The search tree of BM-MCTS (Sec. V, Alg. 1-2): selection by eq. (6), random expansion with
// eq. (7), simulation by the guidance path of eq. (8), backpropagation of Alg. 2, prune of
// Sec. V-E. Nodes live in a vector arena addressed by index.

#include <cstdint>
#include <optional>
#include <random>
#include <span>
#include <vector>

#include "algorithms/cost/normalization.hpp"
#include "algorithms/planner/decision_context.hpp"
#include "algorithms/planner/guidance_path.hpp"

namespace tabv::algorithms {

/// How IG climbs the tree (Alg. 2). The paper's line is IG(v) += gamma * IG(v_k) with v_k the
/// child on the path; whether IG(v_k) is the child's accumulated IG or only what it just
/// received is not spelled out.
enum class BackpropagationRule : std::uint8_t {
  kAlgorithm2,      ///< literal: IG(v) += gamma * IG(v_k), v_k's accumulated IG (default)
  kDiscountedLeaf,  ///< IG(v) += gamma^d * IG(new leaf), d = levels above the new leaf
  /// The text's "discounted average IG across the subtree" (Sec. V-A): IG(v) += gamma^d IG(new
  /// leaf) and n_IG(v) += gamma^d, so R_p(v) = sum of gamma^depth IG / sum of gamma^depth over
  /// v's subtree (v itself at depth 0): an average, whatever the subtree's size.
  kDiscountedAverage,
};

/// BM-MCTS parameters. Defaults: PARAMETERS.md "BM-MCTS", ../shared/notes/paper-gaps.md.
struct BmMctsOptions {
  /// Iteration budget (anytime, Supp. 5; CLI `--iterations`). The paper gives none for its
  /// episodes: 10 is its compute-time comparisons' setting (Supp. 8.1, 8.3), Fig. 8(c) sweeps
  /// it. Chosen: 100. Measured on the synthetic Supp. 8.3 corridor
  /// (tests/algorithms/supp83_decision_test.cpp, 40 seeds): 10 iterations finish 28/40 runs
  /// (the root's 20 potential children are only partly sampled), 30 finish 33/40, 100 and
  /// 1000 finish 40/40; 100 iterations cost under 20 ms at 100 clusters (bench_planner).
  int iterations = 100;
  double gamma_ig = 0.8;          ///< gamma_IG (Sec. V-A, Alg. 2)
  double child_distance_m = 6.0;  ///< potential-children threshold (paper-gaps), m
  BackpropagationRule backpropagation = BackpropagationRule::kAlgorithm2;
  /// Goal hysteresis (not in the paper; issue 12): at the decision, a root child that continues
  /// the robot's current goal (ExplorationState::current_goal: same modality, viewpoint within
  /// goal_keep_radius_m) has its G of eq. (6b) lowered by this margin, so the robot turns away
  /// only for a goal better by more than the margin. 0: the paper's literal choice. Chosen in
  /// units of N(R_p), whose range is [0.05, 1]: 0.5, measured with
  /// ReplanOptions::goal_covered_min_s in the README's chosen parameters.
  double goal_keep_margin = 0.5;
  /// A viewpoint this close to the current goal continues it, m (the goal's cluster is regrown
  /// under new ids as its cells are seen, and its viewpoints move with it; chosen).
  double goal_keep_radius_m = 1.5;
  /// Whether any viewpoint of the goal's frontier (the same FrontierCluster::track, and the
  /// same modality) continues the goal, wherever it lies, rather than one within
  /// goal_keep_radius_m of it (issue 12 item 3: clusters tracked so that goals survive their
  /// cluster's regrowing). An experiment: false.
  bool goal_keep_track = false;
  /// Whether the guidance path over every group (the warm start of the tree's heuristic
  /// queries, beyond GuidanceOptions::exact_max_groups groups) starts from the previous
  /// decision's order, its groups matched by FrontierCluster::track and new ones after, instead
  /// of afresh from a nearest-neighbour order (issue 12 item 3: the guidance path's order
  /// carried from one decision to the next). An experiment: false.
  bool carry_guidance_order = false;
  /// Whether an expansion's E_R, T_R (eq. 7) also pay a take-off or landing where the child's
  /// modality differs from its parent's (DecisionContext::switch_cost). Eq. (7) prices the move
  /// alone, in the child's modality; the switch makes the modality the vehicle is in the cheaper
  /// one for the next step, and a branch is only a viewpoint or two deep, so the tree's choice of
  /// modality follows the vehicle's (issue 12). The return rule and the exact home check price
  /// every switch either way.
  bool price_switches = true;
  /// Whether the prune also rejects a child whose T_R cannot pay the conservative way home:
  /// T_R(v_i) - T(G_i, p_H) < 0. Eq. (9) names energy only; Supp. 4 (i) says a node is pruned
  /// when no cluster "can be visited while still preserving sufficient energy and time to
  /// return", so the time half is the paper's too. false: eq. (9) literally (the time budget is
  /// then enforced only by the explorer's return check, Supp. 4 ii).
  bool prune_time = true;
  /// While the energy left cannot pay for flying all of the time left (E_R < P_A T_R at the
  /// decision: DecisionContext::energy_can_bind), a terrestrial node's potential children are
  /// terrestrial ones only; the root's children and an aerial node's are as Sec. V-A has them.
  /// Chosen (issue 12; false: Sec. V-A's tree): over every built-in scene's 13 cells at 10 seeds
  /// +0.014 (+0.005 .. +0.024; README "Decision-layer variants"). Why: Alg. 2's kappas are a
  /// node's mean over its children, so one aerial grandchild, expanded at random, brings its
  /// costly leaves into a rolling child's price, and the choice between rolling children follows
  /// the expansion (office_partition E300/T400, rolling the whole episode: goal_abandon_rate 0.22
  /// against ugv-only's 0.08, the same tree over terrestrial candidates alone). Where energy
  /// cannot bind, those aerial leaves are what send a time-tight robot into the air, so the rule
  /// stays off there.
  bool terrestrial_subtrees_when_energy_binds = true;
  /// Where energy cannot bind (E_R >= P_max T_R: whatever the robot does, time runs out
  /// first), rolling only costs time: a bimodal tree's nodes are aerial viewpoints alone, a
  /// rolling one only where no aerial one is left (Table 2's case 2: "our system anticipates the
  /// time constraint and proactively switches to aerial modality"). Experiment (issue 12): in
  /// the large house's case 2 bm-mcts rolled 34 s of its 100 (seed 4, 16-50 s). Off: alone,
  /// over every scene's cells at 10 seeds, +0.002 (-0.007 .. +0.011); with
  /// fly_to_ground_out_of_reach +0.009 (-0.002 .. +0.020) but level on the unseen buildings
  /// (README "Decision-layer variants"), and more contacts with walls either way.
  bool aerial_when_energy_cannot_bind = false;
  /// Where time cannot bind (T_R >= E_R / P_T: even rolling every second left, energy runs out
  /// first), a second flown buys what rolling does at 7x the energy and 2x the speed: a bimodal
  /// tree's nodes are terrestrial viewpoints alone, aerial ones where no rolling one is left
  /// (upstairs, a raised floor). Experiment (issue 12): the large house's case 1 bm-mcts runs
  /// that fly 9-17 s cover 0.06-0.20 less than ugv-only with the same seed. Off: over every
  /// scene's cells at 10 seeds -0.013 (-0.022 .. -0.003); it gains in the large house's case 1
  /// and loses where flying pays (the Fig. 7 house 0.426 -> 0.309).
  bool terrestrial_when_time_cannot_bind = false;
  /// Which average R_t(v) of eq. (5b) is. false: Alg. 2's lines, the mean of v's children's
  /// kappas (each child weighs the same, however often it was visited). true: Sec. V-A's text,
  /// "the average terminal energy and time cost computed over all leaf nodes in the subtree
  /// rooted at v": every current leaf weighs the same, so a child that UCB visits often (and
  /// whose subtree has more leaves) counts for more than one expanded once at random.
  bool terminal_cost_over_leaves = false;
  /// R_t(v) as the kappas of the average remainders, kappa_E(mean E_r) + kappa_T(mean T_r),
  /// instead of the average of the kappas (false: the paper's "average terminal energy and time
  /// cost"). Where every tour is unaffordable (E_r < 0, most decisions near the end) kappa_E is
  /// exponential and the mean of kappas follows the worst leaf: a child whose subtree drew one
  /// expensive grandchild at random (a hop by air) scores worse than a child expanded once,
  /// whatever their own remainders (large house case 1, seed 4: a terrestrial child with E_r
  /// -88 scored kappa_E 101 against an aerial one's 47 at E_r -124). Averaged by the same rule
  /// (children or leaves). Experiment (issue 12).
  bool terminal_cost_of_mean_remainder = false;
  /// Eq. (7) prices a move in the child's modality. From an aerial node a terrestrial child
  /// often has no rolling path at all (the map's floor under a vehicle flying 1.8 m above the
  /// second-floor platform is beyond the terrestrial estimate's drop, or lies on another ground
  /// segment): its move is then kInfeasibleLength and the child is always pruned, so a flying
  /// robot never chooses to land there. true: such a move is priced as the motion planner makes
  /// it, a flight on the aerial path estimate (and the landing, price_switches). false: eq. (7)'s
  /// terrestrial estimate alone. Experiment (issue 12), found on the Fig. 7 house
  /// (two_story_house E1000/T600, seed 1): from 29 s on every rolling viewpoint on the platform
  /// (13-21 within child_distance_m) was pruned for this and the robot flew 135 s of its 148.
  /// Off: alone it lands where time binds too (every scene at 10 seeds -0.006, the time-tight
  /// cells lose); with aerial_when_energy_cannot_bind +0.009 on the built-in scenes but level
  /// on the unseen ones (energy-tight -0.003, time-tight +0.003; 2 more claims fail).
  bool fly_to_ground_out_of_reach = false;

  /// Throws std::invalid_argument naming a value out of range.
  void validate() const;

  template <class Visitor>
  void visit(Visitor&& v) {
    v("iterations", iterations, "iteration budget (Supp. 5, Fig. 8(c); chosen 100; CLI --iterations)");
    v("gamma_ig", gamma_ig, "gamma_IG (Sec. V-A, Alg. 2)");
    v("child_distance_m", child_distance_m, "potential-children threshold (paper-gaps), m");
    v("backpropagation", backpropagation, "Alg. 2 (algorithm2: literal; discounted_leaf; discounted_average)");
    v("goal_keep_margin", goal_keep_margin, "chosen (issue 12): G margin that keeps the current goal");
    v("goal_keep_radius_m", goal_keep_radius_m, "chosen (issue 12): a viewpoint this close continues the goal, m");
    v("carry_guidance_order", carry_guidance_order, "experiment (issue 12): the guidance order warm-started from the previous decision's (by track)");
    v("goal_keep_track", goal_keep_track, "experiment (issue 12): the goal's whole frontier (its track) continues it");
    v("price_switches", price_switches, "eq. (7) plus a take-off/landing where the modality changes (chosen)");
    v("prune_time", prune_time, "Supp. 4 (i): the prune of eq. (9) also on time, T_R - T(G_i, p_H) < 0");
    v("terrestrial_subtrees_when_energy_binds", terrestrial_subtrees_when_energy_binds,
      "chosen (issue 12): while E_R < P_A T_R, a terrestrial node's children are terrestrial");
    v("aerial_when_energy_cannot_bind", aerial_when_energy_cannot_bind,
      "experiment (issue 12): while E_R >= P_max T_R, a bimodal tree's nodes are aerial");
    v("terrestrial_when_time_cannot_bind", terrestrial_when_time_cannot_bind,
      "experiment (issue 12): while T_R >= E_R / P_T, a bimodal tree's nodes are terrestrial");
    v("terminal_cost_of_mean_remainder", terminal_cost_of_mean_remainder,
      "experiment (issue 12): R_t as the kappas of the average E_r, T_r, not the average kappas");
    v("fly_to_ground_out_of_reach", fly_to_ground_out_of_reach,
      "experiment (issue 12): from an aerial node, a rolling viewpoint with no rolling path is priced as a flight there");
    v("terminal_cost_over_leaves", terminal_cost_over_leaves,
      "R_t (eq. 5b) averaged over the subtree's leaves (Sec. V-A's text) instead of over the children (Alg. 2)");
  }
};

/// One viewpoint node (Sec. V-A). The root stands for the robot's pose.
struct TreeNode {
  int parent = -1;
  int candidate = -1;  ///< index into DecisionContext::candidates(); -1 at the root
  int depth = 0;
  ViewPose pose;
  std::vector<int> children;
  std::vector<int> unexpanded;  ///< potential children (candidate ids) not tried yet
  bool potentials_ready = false;
  bool exhausted = false;            ///< nothing left to expand anywhere below
  double energy_at_arrival = 0.0;    ///< E_R (eq. 7)
  double time_at_arrival_s = 0.0;    ///< T_R (eq. 7)
  double energy_after_return = 0.0;  ///< E_r of this node's own simulation (eq. 8)
  double time_after_return_s = 0.0;  ///< T_r of this node's own simulation (eq. 8)
  double ig = 0.0;                   ///< IG(v), accumulated by Alg. 2
  double n_ig = 0.0;                 ///< n_IG(v), the discounted visit count
  int visits = 0;                    ///< n(v)
  double kappa_energy = 0.0;         ///< leaf: kappa_E(E_r); inner: mean over children (Alg. 2)
  double kappa_time = 0.0;           ///< leaf: kappa_T(T_r); inner: mean over children (Alg. 2)
  /// With terminal_cost_over_leaves: the subtree's current leaves, their kappas' sums.
  int leaf_count = 0;
  double leaf_kappa_energy_sum = 0.0;
  double leaf_kappa_time_sum = 0.0;
  /// With terminal_cost_of_mean_remainder: E_r, T_r averaged as the kappas are (leaf: its own),
  /// and the subtree's leaves' sums of them.
  double energy_mean = 0.0;
  double time_mean_s = 0.0;
  double leaf_energy_sum = 0.0;
  double leaf_time_sum_s = 0.0;

  [[nodiscard]] double process_gain() const { return ig / n_ig; }  ///< R_p (eq. 5a)
  [[nodiscard]] double terminal_cost() const { return kappa_energy + kappa_time; }  ///< R_t
};

class BmMctsTree {
 public:
  /// The root at the robot's pose with the remaining budget. `rng` must outlive the tree.
  /// `previous_order`: the tracks (FrontierCluster::track) of the previous decision's guidance
  /// order over every group (BmMctsOptions::carry_guidance_order); empty: none.
  BmMctsTree(const DecisionContext& ctx, const BmMctsOptions& options, std::mt19937_64& rng,
             std::span<const int> previous_order = {});

  /// Alg. 1: up to `iterations` rounds of select, expand, simulate, backpropagate; stops
  /// early once the tree is fully expanded. Returns the number of rounds run.
  int search(int iterations);

  [[nodiscard]] const TreeNode& node(int i) const { return nodes_[i]; }
  [[nodiscard]] int size() const { return static_cast<int>(nodes_.size()); }
  [[nodiscard]] int pruned() const { return pruned_; }
  [[nodiscard]] bool fully_expanded() const { return nodes_[0].exhausted; }

  /// G of each child of `parent` (eq. 6b), N taken over those children (Supp. 9.2).
  [[nodiscard]] std::vector<double> child_scores(int parent) const;
  /// The child with the smallest G, ties broken by more visits; -1 without children.
  [[nodiscard]] int best_child(int parent) const;
  /// True when the node's viewpoint continues ExplorationState::current_goal (BmMctsOptions).
  [[nodiscard]] bool continues_goal(int node) const;
  /// Best children from the root down (the bimodal path of Sec. V).
  [[nodiscard]] std::vector<int> best_branch() const;
  /// The tracks of the guidance order over every group, in order (empty when the guidance
  /// path was exact or never built): the next decision's previous_order.
  [[nodiscard]] std::vector<int> guidance_track_order() const;
  /// Fig. 7(e): mean -G of the root's aerial children minus that of its terrestrial ones.
  [[nodiscard]] double aerial_minus_terrestrial_reward() const;

 private:
  int select() const;
  int expand(int node);
  void simulate(int node);
  void backpropagate(int parent, int leaf);
  void mark_exhausted(int node);
  void load_branch(int node);
  /// Eq. (7)'s move from `from` (in modality `here`) into `cand`.
  [[nodiscard]] Cost move_cost(const ViewPose& from, CostModality here,
                               const CandidateViewpoint& cand) const;
  void compute_potentials(int node);
  void build_guidance();

  const DecisionContext& ctx_;
  BmMctsOptions options_;
  std::mt19937_64& rng_;
  std::vector<TreeNode> nodes_;
  int pruned_ = 0;
  /// BmMctsOptions::terrestrial_subtrees_when_energy_binds, and energy can bind this decision.
  bool terrestrial_subtrees_ = false;
  /// BmMctsOptions::aerial_when_energy_cannot_bind (terrestrial_when_time_cannot_bind),
  /// bimodal, and energy (time) cannot bind: the one modality nodes are of while one is left.
  std::optional<CostModality> only_;
  // Branch scratch: marks valid while equal to stamp_.
  int stamp_ = 0;
  std::vector<int> candidate_mark_;
  std::vector<int> group_mark_;
  std::vector<Strategy> group_strategy_;
  // Guidance path over the active groups (local ids), built on the first simulation.
  std::vector<int> local_of_group_;
  std::optional<GuidanceSolver> guidance_;
  std::vector<int> root_order_;  ///< warm start of heuristic queries
  std::vector<int> previous_order_;  ///< tracks, see the constructor
  std::vector<int> remaining_scratch_;
};

}  // namespace tabv::algorithms
