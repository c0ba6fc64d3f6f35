// tests/core/tree_mrf_test.cpp — the dynamic program of thesis 5.5.5 against brute force.
#include "core/gesture/tree_mrf.h"

#include <gtest/gtest.h>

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

TEST(TreeMrf, DynamicProgramEqualsBruteForceOnSmallTrees) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 2 + trial % 6;
    const TreeMrf mrf = random_mrf(rng, n);
    std::vector<int> labels(n, 0);
    const double expected = brute_force(mrf, labels, 0);
    const MrfSolution s = solve_tree_mrf(mrf);
    if (std::isinf(expected)) {
      EXPECT_TRUE(std::isinf(s.energy)) << "trial " << trial;
      continue;
    }
    EXPECT_NEAR(s.energy, expected, 1e-12) << "trial " << trial;
    EXPECT_NEAR(mrf_energy(mrf, s.labels), s.energy, 1e-12) << "trial " << trial;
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
