#include "core/solve/supernodal_cholesky.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <random>
#include <vector>

namespace sketchlift::solve {
namespace {

using Sparse = Eigen::SparseMatrix<double>;

/// The lower triangle of a weighted Laplacian of a w x h grid wrapped into a cylinder
/// (like the rings of a canvas part) plus `shift` on the diagonal: positive definite.
Sparse cylinder(int w, int h, double shift, std::mt19937& rng) {
  std::uniform_real_distribution<double> weight(0.5, 2.0);
  const int n = w * h;
  std::vector<Eigen::Triplet<double>> t;
  std::vector<double> diagonal(n, shift);
  auto edge = [&](int a, int b) {
    const double c = weight(rng);
    t.emplace_back(std::max(a, b), std::min(a, b), -c);
    diagonal[a] += c, diagonal[b] += c;
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      edge(y * w + x, y * w + (x + 1) % w);
      if (y + 1 < h) edge(y * w + x, (y + 1) * w + x), edge(y * w + x, (y + 1) * w + (x + 1) % w);
    }
  for (int i = 0; i < n; ++i) t.emplace_back(i, i, diagonal[i]);
  Sparse a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  a.makeCompressed();
  return a;
}

TEST(SupernodalCholesky, SolvesATridiagonalSystemExactly) {
  // tridiag(-1, 2, -1) x = b with x_i = i: b is 0 inside, -1 at the start... known answer.
  const int n = 50;
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 2.0);
    if (i + 1 < n) t.emplace_back(i + 1, i, -1.0);
  }
  Sparse a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  Eigen::VectorXd x(n), b = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i) x[i] = i + 1;
  b[n - 1] = n + 1;  // (A x)_i = 0 except the last row: 2n - (n - 1) = n + 1
  SupernodalCholesky c;
  c.analyze(a);
  ASSERT_TRUE(c.factorize(a));
  EXPECT_LT((c.solve(b) - x).lpNorm<Eigen::Infinity>(), 1e-10);
  EXPECT_EQ(c.structural_nonzeros(), 2 * n - 1);  // a path has no fill
  EXPECT_GE(c.factor_nonzeros(), c.structural_nonzeros());  // merged supernodes store zeros
}

TEST(SupernodalCholesky, MatchesDenseCholeskyAndSimplicialFillOnACylinder) {
  std::mt19937 rng(7);
  const Sparse a = cylinder(30, 12, 1e-2, rng);
  SupernodalCholesky c;
  c.analyze(a);
  ASSERT_TRUE(c.factorize(a));
  const Eigen::MatrixXd dense = Eigen::MatrixXd(Sparse(a.selfadjointView<Eigen::Lower>()));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd b(a.rows());
  for (Eigen::Index i = 0; i < b.size(); ++i) b[i] = u(rng);
  const Eigen::VectorXd expected = dense.llt().solve(b);
  EXPECT_LT((c.solve(b) - expected).lpNorm<Eigen::Infinity>(), 1e-9 * expected.lpNorm<Eigen::Infinity>());
  // The same ordering (AMD) gives the same structure of L as Eigen's simplicial Cholesky;
  // relaxed supernodes add explicit zeros, at most 80% of a supernode of up to 16 columns.
  Eigen::SimplicialLLT<Sparse, Eigen::Lower, Eigen::AMDOrdering<int>> simplicial(a);
  EXPECT_EQ(c.structural_nonzeros(), simplicial.matrixL().nestedExpression().nonZeros());
  EXPECT_GE(c.factor_nonzeros(), c.structural_nonzeros());
  EXPECT_LT(c.factor_nonzeros(), 5 * c.structural_nonzeros());
  EXPECT_LT(c.supernodes(), a.rows() / 2);  // columns were grouped
}

TEST(SupernodalCholesky, RefactorsNewValuesOnTheAnalysedPattern) {
  std::mt19937 rng(11);
  Sparse a = cylinder(16, 9, 1.0, rng);
  SupernodalCholesky c;
  c.analyze(a);
  for (int round = 0; round < 3; ++round) {
    for (Eigen::Index k = 0; k < a.nonZeros(); ++k) a.valuePtr()[k] *= 1.0 + 0.3 * round;
    ASSERT_TRUE(c.factorize(a));
    const Sparse full = a.selfadjointView<Eigen::Lower>();
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(a.rows(), -1.0, 2.0);
    EXPECT_LT((full * c.solve(b) - b).lpNorm<Eigen::Infinity>(), 1e-11) << round;
  }
}

TEST(SupernodalCholesky, RejectsAnIndefiniteMatrix) {
  std::mt19937 rng(3);
  Sparse a = cylinder(8, 4, 0.0, rng);  // a Laplacian: singular
  SupernodalCholesky c;
  c.analyze(a);
  a.coeffRef(5, 5) = -1.0;
  EXPECT_FALSE(c.factorize(a));
}

}  // namespace
}  // namespace sketchlift::solve
