// tests/core/sparse_interior_point_test.cpp — Mehrotra's method over a fixed LDLT pattern:
// textbook answers, closed-form box QPs, and agreement with Ipopt (solve_qp) on random
// programs with many ranges of which some bind.
#include "core/solve/sparse_interior_point.h"

#include <gtest/gtest.h>

#include <random>

#include "core/deadline.h"
#include "core/errors.h"

namespace sketchlift::solve {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(SparseInteriorPoint, ActiveInequalityHoldsAtTheBoundary) {
  // min (x0 - 2)^2 + (x1 - 2)^2 s.t. x0 + x1 <= 2 -> (1, 1), objective 2.
  QpBuilder b(2);
  b.add_squared({{0, 1.0}}, 2.0);
  b.add_squared({{1, 1.0}}, 2.0);
  b.add_inequality({{0, 1.0}, {1, 1.0}}, -kInf, 2.0);
  const QpSolution s = solve_qp_sparse_interior_point(b.build());
  EXPECT_NEAR(s.x[0], 1.0, 1e-7);
  EXPECT_NEAR(s.x[1], 1.0, 1e-7);
  EXPECT_NEAR(s.objective, 2.0, 1e-7);
  EXPECT_LT(s.max_violation, 1e-8);
}

TEST(SparseInteriorPoint, EqualitiesRangesAndBoundsTogether) {
  // min x0^2 + x1^2 + x2^2 s.t. x0 + x1 + x2 = 3, 1.5 <= x0 - x1 <= 4, x2 <= 0.5.
  // Without the range and bound: (1, 1, 1). With them, the answer is on x0 - x1 = 1.5 and
  // x2 = 0.5: x0 + x1 = 2.5 -> x0 = 2, x1 = 0.5; the multipliers have the right signs.
  QpBuilder b(3);
  for (int i = 0; i < 3; ++i) b.add_squared({{i, 1.0}});
  b.add_equality({{0, 1.0}, {1, 1.0}, {2, 1.0}}, 3.0);
  b.add_inequality({{0, 1.0}, {1, -1.0}}, 1.5, 4.0);
  b.set_bounds(2, -kInf, 0.5);
  const QpSolution s = solve_qp_sparse_interior_point(b.build());
  EXPECT_NEAR(s.x[0], 2.0, 1e-7);
  EXPECT_NEAR(s.x[1], 0.5, 1e-7);
  EXPECT_NEAR(s.x[2], 0.5, 1e-7);
  EXPECT_LT(s.max_violation, 1e-8);
}

TEST(SparseInteriorPoint, RandomBoxQpsMatchProjectedDiagonalSolution) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int trial = 0; trial < 5; ++trial) {
    const int n = 40;
    QpBuilder b(n);
    Eigen::VectorXd expected(n);
    for (int i = 0; i < n; ++i) {
      const double target = u(rng);
      b.add_squared({{i, 1.0}}, target, 0.5 + (i % 3));
      b.set_bounds(i, -1.0, 1.0);
      expected[i] = std::clamp(target, -1.0, 1.0);
    }
    const QpSolution s = solve_qp_sparse_interior_point(b.build());
    // Where a target lies just outside its bound the multiplier z is small, and the
    // converged complementarity s z <= 1e-9 leaves x up to 1e-9 / z inside the bound.
    EXPECT_LT((s.x - expected).lpNorm<Eigen::Infinity>(), 1e-5);
    EXPECT_EQ(s.max_violation, 0.0);
  }
}

TEST(SparseInteriorPoint, AgreesWithIpoptOnRandomChains) {
  // A chain of coupled squared differences (banded Hessian) pulled toward random targets,
  // a few equalities, and a narrow two-sided range on every neighbour difference.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 3; ++trial) {
    const int n = 300;
    QpBuilder b(n);
    for (int i = 0; i < n; ++i) b.add_squared({{i, 1.0}}, 10 * u(rng), 0.05);
    for (int i = 0; i + 2 < n; ++i) b.add_squared({{i, 1.0}, {i + 1, -2.0}, {i + 2, 1.0}}, 0.0, 3.0);
    for (int i = 0; i < n; i += 60) b.add_equality({{i, 1.0}, {i + 1, 0.5}}, u(rng));
    for (int i = 0; i + 1 < n; ++i) {
      const double mid = 0.3 * u(rng), half = 0.05 + 0.2 * std::abs(u(rng));
      b.add_inequality({{i, 1.0}, {i + 1, -1.0}}, mid - half, mid + half);
    }
    const QuadraticProgram qp = b.build();
    const QpSolution mine = solve_qp_sparse_interior_point(qp);
    QpOptions tight;
    tight.tolerance = 1e-10;
    const QpSolution ipopt = solve_qp(qp, tight);
    EXPECT_LT(mine.max_violation, 1e-7);
    EXPECT_NEAR(mine.objective, ipopt.objective, 1e-6 * std::max(1.0, std::abs(ipopt.objective)));
    EXPECT_LT((mine.x - ipopt.x).lpNorm<Eigen::Infinity>(), 1e-4);
  }
}

TEST(SparseInteriorPoint, InfeasibleProgramIsUnsolvable) {
  QpBuilder b(1);
  b.add_squared({{0, 1.0}});
  b.add_inequality({{0, 1.0}}, 2.0, kInf);
  b.add_inequality({{0, 1.0}}, -kInf, 1.0);
  EXPECT_THROW(solve_qp_sparse_interior_point(b.build()), Unsolvable);
}

TEST(SparseInteriorPoint, ExpiredDeadlineStopsTheSolve) {
  QpBuilder b(2);
  b.add_squared({{0, 1.0}}, 2.0);
  b.add_inequality({{0, 1.0}}, -kInf, 1.0);
  std::atomic<bool> cancel{true};
  const Deadline deadline(10.0, &cancel);
  EXPECT_THROW(solve_qp_sparse_interior_point(b.build(), {}, &deadline), DeadlineExceeded);
}

}  // namespace
}  // namespace sketchlift::solve
