// tests/core/tree_mrf_test.cpp — the dynamic program of thesis 5.5.5 against brute force.
#include "core/gesture/tree_mrf.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <random>

namespace sketchlift::gesture {
namespace {

/// A random tree MRF: parents first, labels per node in [2, 4], costs in [0, 1), some
/// pairwise costs infinite (the hard orientation constraint).
TreeMrf random_mrf(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  TreeMrf mrf;
  mrf.parent.push_back(-1);
  for (int i = 1; i < n; ++i) mrf.parent.push_back(static_cast<int>(rng() % i));
  std::vector<int> k(n);
  for (int i = 0; i < n; ++i) {
    k[i] = 2 + static_cast<int>(rng() % 3);
  }
  mrf.unary.assign(n, {});
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < k[i]; ++a) mrf.unary[i].push_back(u(rng));
  mrf.pairwise.resize(n);
  for (int i = 1; i < n; ++i) {
    mrf.pairwise[i] = Eigen::MatrixXd(k[mrf.parent[i]], k[i]);
    for (int a = 0; a < k[mrf.parent[i]]; ++a)
      for (int b = 0; b < k[i]; ++b)
        mrf.pairwise[i](a, b) = u(rng) < 0.15 ? std::numeric_limits<double>::infinity() : u(rng);
  }
  // A ternary table per node, looked up by (grandparent, parent, label).
  auto table = std::make_shared<std::vector<std::vector<double>>>(n);
  for (int i = 0; i < n; ++i) (*table)[i].resize(64);
  for (auto& t : *table)
    for (double& v : t) v = u(rng);
  mrf.ternary = [table](int i, int g, int p, int a) { return (*table)[i][(g * 4 + p) * 4 + a]; };
  return mrf;
}

double brute_force(const TreeMrf& mrf, std::vector<int>& labels, int i) {
  if (i == static_cast<int>(mrf.parent.size())) return mrf_energy(mrf, labels);
  double best = std::numeric_limits<double>::infinity();
  for (int a = 0; a < static_cast<int>(mrf.unary[i].size()); ++a) {
    labels[i] = a;
    best = std::min(best, brute_force(mrf, labels, i + 1));
  }
  return best;
}

/// The dynamic program's minimum equals brute force's, and its labelling has that energy.
void expect_dp_equals_brute_force(const TreeMrf& mrf, int trial) {
  std::vector<int> labels(mrf.parent.size(), 0);
  const double expected = brute_force(mrf, labels, 0);
  const MrfSolution s = solve_tree_mrf(mrf);
  if (std::isinf(expected)) {
    EXPECT_TRUE(std::isinf(s.energy)) << "trial " << trial;
    return;
  }
  EXPECT_NEAR(s.energy, expected, 1e-12) << "trial " << trial;
  EXPECT_NEAR(mrf_energy(mrf, s.labels), s.energy, 1e-12) << "trial " << trial;
}

/// A random MRF whose triplet costs are AngleTriplets data (random directions, contours
/// among 3, bind angles), with `ternary` the same costs through AngleTriplets::operator().
/// K labels per node, 10% of the pairwise costs infinite.
TreeMrf random_angle_mrf(std::mt19937& rng, int n, int k) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  TreeMrf mrf;
  mrf.parent.push_back(-1);
  for (int i = 1; i < n; ++i) mrf.parent.push_back(static_cast<int>(rng() % i));
  auto angles = std::make_shared<AngleTriplets>();
  angles->direction.resize(n);
  angles->contour.resize(n);
  angles->bind.resize(n);
  angles->sigma_shared = M_PI / 3;
  angles->sigma_other = M_PI / 6;
  mrf.unary.assign(n, {});
  mrf.pairwise.resize(n);
  for (int i = 0; i < n; ++i) {
    for (int a = 0; a < k; ++a) {
      mrf.unary[i].push_back(u(rng));
      angles->contour[i].push_back(static_cast<int>(rng() % 4) - 1);
    }
    angles->bind[i] = M_PI * u(rng);
    if (i == 0) continue;
    mrf.pairwise[i] = Eigen::MatrixXd(k, k);
    angles->direction[i] = Eigen::MatrixXd(k, k);
    for (int a = 0; a < k; ++a)
      for (int b = 0; b < k; ++b) {
        mrf.pairwise[i](a, b) = u(rng) < 0.1 ? std::numeric_limits<double>::infinity() : 2 * u(rng);
        angles->direction[i](a, b) = M_PI * (2 * u(rng) - 1);
      }
  }
  const std::vector<int> parent = mrf.parent;
  mrf.ternary = [angles, parent](int i, int g, int p, int a) { return (*angles)(parent, i, g, p, a); };
  mrf.angles = angles;
  return mrf;
}

TEST(TreeMrf, AngleTripletDataEqualsBruteForceOnSmallTrees) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 100; ++trial) {
    const int n = 2 + trial % 5;
    const TreeMrf mrf = random_angle_mrf(rng, n, 3);
    expect_dp_equals_brute_force(mrf, trial);
  }
}

// The inline triplet data and the subtree cache are the plain dynamic program's arithmetic:
// identical labellings and bitwise-identical energies over a terminal-search-like sequence
// of restrictions (one leaf freed at a time, the other leaves held).
TEST(TreeMrf, FastPathGivesThePlainPathsLabellingsAndEnergies) {
  std::mt19937 rng(2026);
  const int n = 14;
  const TreeMrf fast = random_angle_mrf(rng, n, 24);
  TreeMrf plain = fast;
  plain.angles.reset();
  std::vector<int> leaves;
  for (int i = 1; i < n; ++i)
    if (std::find(fast.parent.begin(), fast.parent.end(), i) == fast.parent.end()) leaves.push_back(i);
  ASSERT_GE(leaves.size(), 3u);
  const MrfSolution a = solve_tree_mrf(plain);
  MrfCache cache;
  const MrfSolution b = solve_tree_mrf(fast, {}, nullptr, &cache);
  ASSERT_TRUE(std::isfinite(a.energy));
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.energy, b.energy);
  std::vector<int> held = a.labels;
  for (int sweep = 0; sweep < 2; ++sweep)
    for (int t : leaves) {
      std::vector<std::vector<int>> allowed(n);
      for (int v : leaves)
        if (v != t) allowed[v] = {held[v]};
      const NodeMarginals ma = node_min_marginals(plain, t, allowed);
      const NodeMarginals mb = node_min_marginals(fast, t, allowed, nullptr, &cache);
      ASSERT_EQ(ma.labels, mb.labels);
      ASSERT_EQ(ma.energy, mb.energy) << "leaf " << t;
      // Hold the leaf at its second-best label so the next restriction differs.
      std::vector<int> order(ma.energy.size());
      for (size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
      std::stable_sort(order.begin(), order.end(),
                       [&](int x, int y) { return ma.energy[x] < ma.energy[y]; });
      for (int k : {order[0], order[1]}) {
        if (!std::isfinite(ma.energy[k])) continue;
        EXPECT_EQ(ma.labelling(k), mb.labelling(k)) << "leaf " << t;
        EXPECT_NEAR(mrf_energy(plain, ma.labelling(k)), ma.energy[k], 1e-12);
      }
      held = ma.labelling(order[1]);
      const MrfSolution sa = solve_tree_mrf(plain, allowed);
      const MrfSolution sb = solve_tree_mrf(fast, allowed, nullptr, &cache);
      EXPECT_EQ(sa.labels, sb.labels);
      EXPECT_EQ(sa.energy, sb.energy);
    }
  EXPECT_GT(cache.hits, 0);
}

TEST(TreeMrf, DynamicProgramEqualsBruteForceOnSmallTrees) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 2 + trial % 6;
    const TreeMrf mrf = random_mrf(rng, n);
    expect_dp_equals_brute_force(mrf, trial);
  }
}

TEST(TreeMrf, AllowedLabelsRestrictTheMinimum) {
  std::mt19937 rng(11);
  const TreeMrf mrf = random_mrf(rng, 5);
  std::vector<std::vector<int>> allowed(5);
  allowed[3] = {1};
  const MrfSolution s = solve_tree_mrf(mrf, allowed);
  EXPECT_EQ(s.labels[3], 1);
  // Brute force with node 3 fixed.
  double best = std::numeric_limits<double>::infinity();
  std::vector<int> l(5, 0);
  std::function<void(int)> go = [&](int i) {
    if (i == 5) { best = std::min(best, mrf_energy(mrf, l)); return; }
    for (int a = 0; a < static_cast<int>(mrf.unary[i].size()); ++a) {
      if (i == 3 && a != 1) continue;
      l[i] = a;
      go(i + 1);
    }
  };
  go(0);
  EXPECT_NEAR(s.energy, best, 1e-12);
}

TEST(TreeMrf, MinMarginalsOfEveryNodeEqualBruteForceWithThatNodeFixed) {
  std::mt19937 rng(23);
  for (int trial = 0; trial < 120; ++trial) {
    const int n = 2 + trial % 7;
    const TreeMrf mrf = random_mrf(rng, n);
    std::vector<std::vector<int>> allowed(n);
    if (trial % 3 == 0) allowed[n - 1] = {0};  // a restriction elsewhere in the tree
    for (int node = 0; node < n; ++node) {
      const NodeMarginals m = node_min_marginals(mrf, node, allowed);
      ASSERT_EQ(m.labels.size(), m.energy.size());
      for (size_t k = 0; k < m.labels.size(); ++k) {
        double best = std::numeric_limits<double>::infinity();
        std::vector<int> l(n, 0);
        std::function<void(int)> go = [&](int i) {
          if (i == n) { best = std::min(best, mrf_energy(mrf, l)); return; }
          for (int a = 0; a < static_cast<int>(mrf.unary[i].size()); ++a) {
            if (i == node && a != m.labels[k]) continue;
            if (!allowed[i].empty() && a != allowed[i][0]) continue;
            l[i] = a;
            go(i + 1);
          }
        };
        go(0);
        if (std::isinf(best)) {
          EXPECT_TRUE(std::isinf(m.energy[k])) << "trial " << trial << " node " << node;
          continue;
        }
        EXPECT_NEAR(m.energy[k], best, 1e-12) << "trial " << trial << " node " << node;
        const std::vector<int> labels = m.labelling(static_cast<int>(k));
        EXPECT_EQ(labels[node], m.labels[k]);
        EXPECT_NEAR(mrf_energy(mrf, labels), best, 1e-12) << "trial " << trial << " node " << node;
      }
    }
  }
}

}  // namespace
}  // namespace sketchlift::gesture
