// BM-MCTS's backpropagation (Alg. 2, Sec. V-A): the bookkeeping of a leaf, the readings of how
// IG climbs the tree, and the two averages of the terminal cost, by hand and by brute force.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "algorithms/cost/euclidean_path_estimator.hpp"
#include "algorithms/cost/penalty.hpp"
#include "algorithms/planner/bm_mcts_tree.hpp"
#include "algorithms/planner/decision_context.hpp"
#include "planner_fixtures.hpp"

namespace tabv::algorithms {
namespace {

using test::aerial;
using test::ground;
using test::group;

// Five groups, each with an aerial and a rolled viewpoint, spread so that partial searches
// grow irregular trees.
std::vector<ViewpointGroup> five_groups() {
  std::vector<ViewpointGroup> groups;
  for (int i = 0; i < 5; ++i)
    groups.push_back(group(i + 1, {aerial(2.0 * i - 4, 2.0, 1.0, 30.0 + 7 * i)},
                           {ground(4.0 - 2.0 * i, -1.5, 25.0 + 3 * i)}));
  return groups;
}

TEST(BmMctsTest, LeafBookkeepingFollowsAlgorithm2) {
  // One group with one viewpoint: the root's only child is a leaf with n = 1, n_IG = 1,
  // IG = its IG; the root received n += 1, n_IG += gamma, IG += gamma IG.
  const std::vector<ViewpointGroup> groups = {group(1, {aerial(3, 0, 1.0, 50)}, {})};
  const EuclideanPathEstimator paths;
  const ExplorationState state = test::state_of(groups, paths, ViewPose{}, {700, 300});
  const DecisionContext ctx(state, {700, 300}, PlannerCommonOptions{}, ModalitySet::kBimodal,
                            ReturnModel::kRecorded);
  std::mt19937_64 rng(1);
  BmMctsTree tree(ctx, BmMctsOptions{}, rng);
  tree.search(10);
  ASSERT_EQ(tree.size(), 2);
  const TreeNode& leaf = tree.node(1);
  EXPECT_EQ(leaf.visits, 1);
  EXPECT_DOUBLE_EQ(leaf.n_ig, 1.0);
  EXPECT_DOUBLE_EQ(leaf.ig, 50.0);
  EXPECT_EQ(tree.node(0).visits, 2);
  EXPECT_DOUBLE_EQ(tree.node(0).n_ig, 1.8);
  EXPECT_DOUBLE_EQ(tree.node(0).ig, 40.0);
  // Eq. (7) and (8) by hand: the aerial move costs 3.1623 s and 7 * 3.1623 energy; no group
  // remains, so the guidance path is just the flight home from the viewpoint's group, 3.1623 m
  // rolled (no blocked region): 6.3246 s, 6.3246 energy.
  const double d = std::sqrt(10.0);
  EXPECT_NEAR(leaf.energy_at_arrival, 700 - 7 * d, 1e-9);
  EXPECT_NEAR(leaf.time_at_arrival_s, 300 - d, 1e-9);
  EXPECT_NEAR(leaf.energy_after_return, 700 - 7 * d - 2 * d, 1e-9);
  EXPECT_NEAR(leaf.time_after_return_s, 300 - d - 2 * d, 1e-9);
  EXPECT_NEAR(tree.node(0).kappa_energy, kappa_energy(700 - 9 * d, 700), 1e-12);
}

TEST(BmMctsTest, TerminalCostIsTheMeanOverTheChildrenOrOverTheSubtreesLeaves) {
  // Alg. 2's R_t(v) is the mean of v's children's kappas; Sec. V-A's text averages over every
  // leaf of v's subtree. Both checked by brute force on irregular trees (partial searches over
  // five groups, aerial and rolled, so subtrees differ in shape), at every inner node.
  const std::vector<ViewpointGroup> groups = five_groups();
  const EuclideanPathEstimator paths;
  const Budget budget{150, 200};  // tight: the kappas differ a lot between branches
  const ExplorationState state = test::state_of(groups, paths, ViewPose{}, budget);
  const DecisionContext ctx(state, budget, PlannerCommonOptions{}, ModalitySet::kBimodal,
                            ReturnModel::kRecorded);
  for (const bool over_leaves : {false, true}) {
    for (const int iterations : {14, 30, 60}) {
      BmMctsOptions o;
      o.terminal_cost_over_leaves = over_leaves;
      std::mt19937_64 rng(11);
      BmMctsTree tree(ctx, o, rng);
      tree.search(iterations);
      ASSERT_GT(tree.size(), 4);
      // A leaf's kappas are those of its own simulation (its E_r, T_r).
      const auto own = [&](int v) {
        return std::pair{ctx.kappa_energy(tree.node(v).energy_after_return),
                         ctx.kappa_time(tree.node(v).time_after_return_s)};
      };
      std::function<void(int, double&, double&, int&)> leaves = [&](int v, double& e, double& t,
                                                                     int& n) {
        if (tree.node(v).children.empty()) {
          e += own(v).first;
          t += own(v).second;
          ++n;
          return;
        }
        for (int c : tree.node(v).children) leaves(c, e, t, n);
      };
      int inner = 0;
      for (int v = 0; v < tree.size(); ++v) {
        const TreeNode& n = tree.node(v);
        if (n.children.empty()) {
          EXPECT_NEAR(n.kappa_energy, own(v).first, 1e-9);
          continue;
        }
        ++inner;
        double e = 0.0, t = 0.0;
        int count = 0;
        if (over_leaves) {
          leaves(v, e, t, count);
        } else {
          for (int c : n.children) {
            e += tree.node(c).kappa_energy;
            t += tree.node(c).kappa_time;
            ++count;
          }
        }
        EXPECT_NEAR(n.kappa_energy, e / count, 1e-9 * std::max(1.0, e / count))
            << "node " << v << " over_leaves " << over_leaves << " iterations " << iterations;
        EXPECT_NEAR(n.kappa_time, t / count, 1e-9 * std::max(1.0, t / count));
      }
      EXPECT_GT(inner, 1);  // the root and at least one deeper inner node
    }
  }
  // The two readings differ on an irregular tree: the root of the 60-iteration search.
  BmMctsOptions lit, text;
  text.terminal_cost_over_leaves = true;
  std::mt19937_64 r1(11), r2(11);
  BmMctsTree a(ctx, lit, r1), b(ctx, text, r2);
  a.search(60);
  b.search(60);
  EXPECT_GT(std::fabs(a.node(0).kappa_energy - b.node(0).kappa_energy), 1e-6);
}

// BmMctsOptions::terminal_cost_of_mean_remainder: R_t(v) = kappa_E(mean E_r) + kappa_T(mean T_r),
// the remainders averaged by the same rule (children or leaves), checked by brute force at
// every node below the root; and it differs from the mean of the kappas.
TEST(BmMctsTest, TerminalCostOfTheMeanRemainderIsTheKappaOfTheAveragedRemainders) {
  const std::vector<ViewpointGroup> groups = five_groups();
  const EuclideanPathEstimator paths;
  const Budget budget{150, 200};
  const ExplorationState state = test::state_of(groups, paths, ViewPose{}, budget);
  const DecisionContext ctx(state, budget, PlannerCommonOptions{}, ModalitySet::kBimodal,
                            ReturnModel::kRecorded);
  for (const bool over_leaves : {false, true}) {
    BmMctsOptions o;
    o.terminal_cost_over_leaves = over_leaves;
    o.terminal_cost_of_mean_remainder = true;
    std::mt19937_64 rng(11);
    BmMctsTree tree(ctx, o, rng);
    tree.search(60);
    // (sum of E_r, sum of T_r, count) over v's leaves, or v's mean over its children.
    std::function<std::pair<double, double>(int)> mean = [&](int v) -> std::pair<double, double> {
      const TreeNode& n = tree.node(v);
      if (n.children.empty()) return {n.energy_after_return, n.time_after_return_s};
      double e = 0.0, t = 0.0;
      int count = 0;
      std::function<void(int)> leaves = [&](int u) {
        if (tree.node(u).children.empty()) {
          e += tree.node(u).energy_after_return;
          t += tree.node(u).time_after_return_s;
          ++count;
          return;
        }
        for (int c : tree.node(u).children) leaves(c);
      };
      if (over_leaves) {
        leaves(v);
      } else {
        for (int c : n.children) {
          const auto [ce, ct] = mean(c);
          e += ce;
          t += ct;
          ++count;
        }
      }
      return {e / count, t / count};
    };
    int inner = 0;
    for (int v = 1; v < tree.size(); ++v) {
      const auto [e, t] = mean(v);
      inner += !tree.node(v).children.empty();
      EXPECT_NEAR(tree.node(v).kappa_energy, ctx.kappa_energy(e),
                  1e-9 * std::max(1.0, ctx.kappa_energy(e)))
          << "node " << v << " over_leaves " << over_leaves;
      EXPECT_NEAR(tree.node(v).kappa_time, ctx.kappa_time(t), 1e-9 * std::max(1.0, ctx.kappa_time(t)));
    }
    EXPECT_GT(inner, 0);
    // Against the average of the kappas (the default): some child of the root differs.
    BmMctsOptions plain;
    plain.terminal_cost_over_leaves = over_leaves;
    std::mt19937_64 r2(11);
    BmMctsTree base(ctx, plain, r2);
    base.search(60);
    double largest = 0.0;
    for (int v = 1; v < std::min(tree.size(), base.size()); ++v)
      if (!tree.node(v).children.empty())
        largest = std::max(largest, std::fabs(tree.node(v).kappa_energy - base.node(v).kappa_energy));
    EXPECT_GT(largest, 1e-6);
  }
}

TEST(BmMctsTest, BackpropagationRulesByHand) {
  // Two groups of one viewpoint each, IG a = 50 and b = 20: the full tree is root -> {A, B},
  // A -> B', B -> A'. Alg. 2 literally: IG(A) = a + gamma b, and the root receives
  // gamma IG(child) per backpropagation with the child's accumulated IG:
  //   gamma a + gamma b + gamma (a + gamma b) + gamma (b + gamma a).
  // Discounted-leaf reading: the root receives gamma a, gamma b, gamma^2 b, gamma^2 a.
  // Discounted average: the same IG, and n_IG the same weights: 1 + 2 gamma + 2 gamma^2 at the
  // root, so R_p(root) = (a + b)(gamma + gamma^2) / (1 + 2 gamma + 2 gamma^2) (the root's own
  // IG is 0), an average of its subtree's IG by depth.
  const double a = 50, b = 20, gm = 0.8;
  const std::vector<ViewpointGroup> groups = {group(1, {aerial(1, 0, 1, 50)}, {}),
                                              group(2, {aerial(0, 1, 1, 20)}, {})};
  const EuclideanPathEstimator paths;
  const ExplorationState state = test::state_of(groups, paths, ViewPose{}, {700, 300});
  const DecisionContext ctx(state, {700, 300}, PlannerCommonOptions{}, ModalitySet::kBimodal,
                            ReturnModel::kRecorded);
  for (BackpropagationRule rule :
       {BackpropagationRule::kAlgorithm2, BackpropagationRule::kDiscountedLeaf,
        BackpropagationRule::kDiscountedAverage}) {
    BmMctsOptions o;
    o.backpropagation = rule;
    std::mt19937_64 rng(1);
    BmMctsTree tree(ctx, o, rng);
    tree.search(100);
    ASSERT_TRUE(tree.fully_expanded());
    ASSERT_EQ(tree.size(), 5);
    const bool literal = rule == BackpropagationRule::kAlgorithm2;
    const double root = literal ? gm * a + gm * b + gm * (a + gm * b) + gm * (b + gm * a)
                                : gm * a + gm * b + gm * gm * b + gm * gm * a;
    const bool average = rule == BackpropagationRule::kDiscountedAverage;
    EXPECT_NEAR(tree.node(0).ig, root, 1e-9);
    EXPECT_NEAR(tree.node(0).n_ig, average ? 1.0 + 2 * gm + 2 * gm * gm : 1.0 + 4 * gm, 1e-12);
    if (average)
      EXPECT_NEAR(tree.node(0).process_gain(),
                  (a + b) * (gm + gm * gm) / (1.0 + 2 * gm + 2 * gm * gm), 1e-9);
    for (int c : tree.node(0).children) {
      const double own = ctx.candidates()[tree.node(c).candidate].ig;
      EXPECT_NEAR(tree.node(c).ig, own + gm * (a + b - own), 1e-9);
      EXPECT_NEAR(tree.node(c).n_ig, 1.0 + gm, 1e-12);
      EXPECT_EQ(tree.node(c).visits, 2);
    }
  }
}

}  // namespace
}  // namespace tabv::algorithms
