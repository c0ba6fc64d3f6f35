#include "core/solve/quadratic_program.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "core/deadline.h"
#include "core/errors.h"

namespace sketchlift::solve {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(QuadraticProgram, BuilderAccumulatesSquaredResiduals) {
  // (x0 - 1)^2 + 2 (x0 + x1 - 3)^2 at (1, 2) is 0; at (0, 0) it is 1 + 18.
  QpBuilder b(2);
  b.add_squared({{0, 1.0}}, 1.0);
  b.add_squared({{0, 1.0}, {1, 1.0}}, 3.0, 2.0);
  const QuadraticProgram qp = b.build();
  EXPECT_NEAR(qp.objective(Eigen::Vector2d(1, 2)), 0.0, 1e-12);
  EXPECT_NEAR(qp.objective(Eigen::Vector2d(0, 0)), 19.0, 1e-12);
}

TEST(QuadraticProgram, BuilderHessianIsTwiceTheWeightedOuterProducts) {
  // 3 (x0 - 2 x2 - 1)^2 + 0.5 (x1 + x1 + x2)^2: a repeated index adds its coefficients, so
  // the second residual is (2 x1 + x2). H = 2 * 3 a a' + 2 * 0.5 b b' with a = (1, 0, -2),
  // b = (0, 2, 1); g = -2 * 3 * 1 * a; constant 3.
  QpBuilder b(3);
  b.add_squared({{0, 1.0}, {2, -2.0}}, 1.0, 3.0);
  b.add_squared({{1, 1.0}, {1, 1.0}, {2, 1.0}}, 0.0, 0.5);
  b.add_squared({{0, 1.0}}, 5.0, 0.0);  // weight 0 adds nothing
  const QuadraticProgram qp = b.build();
  Eigen::Matrix3d expected;
  expected << 6, 0, -12,  //
      0, 4, 2,            //
      -12, 2, 25;
  EXPECT_LT((Eigen::MatrixXd(qp.hessian) - expected).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((qp.gradient - Eigen::Vector3d(-6, 0, 12)).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_DOUBLE_EQ(qp.constant, 3.0);
}

TEST(QuadraticProgram, UnconstrainedLeastSquaresIsExact) {
  QpBuilder b(2);
  b.add_squared({{0, 1.0}}, 1.0);
  b.add_squared({{0, 1.0}, {1, 1.0}}, 3.0, 2.0);
  const QpSolution s = solve_qp(b.build());
  EXPECT_FALSE(s.used_interior_point);
  EXPECT_NEAR(s.x[0], 1.0, 1e-10);
  EXPECT_NEAR(s.x[1], 2.0, 1e-10);
  EXPECT_NEAR(s.objective, 0.0, 1e-10);
}

TEST(QuadraticProgram, EqualityConstrainedMinimumNormPoint) {
  // min x0^2 + x1^2 + x2^2 s.t. x0 + x1 + x2 = 3 -> (1, 1, 1).
  QpBuilder b(3);
  for (int i = 0; i < 3; ++i) b.add_squared({{i, 1.0}});
  b.add_equality({{0, 1.0}, {1, 1.0}, {2, 1.0}}, 3.0);
  const QpSolution s = solve_qp(b.build());
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.x[i], 1.0, 1e-10);
  EXPECT_LT(s.max_violation, 1e-10);
}

TEST(QuadraticProgram, ActiveInequalityHoldsAtTheBoundary) {
  // min (x0 - 2)^2 + (x1 - 2)^2 s.t. x0 + x1 <= 2 -> (1, 1), objective 2.
  QpBuilder b(2);
  b.add_squared({{0, 1.0}}, 2.0);
  b.add_squared({{1, 1.0}}, 2.0);
  b.add_inequality({{0, 1.0}, {1, 1.0}}, -kInf, 2.0);
  const QpSolution s = solve_qp(b.build());
  EXPECT_TRUE(s.used_interior_point);
  EXPECT_NEAR(s.x[0], 1.0, 1e-6);
  EXPECT_NEAR(s.x[1], 1.0, 1e-6);
  EXPECT_NEAR(s.objective, 2.0, 1e-6);
  EXPECT_LT(s.max_violation, 1e-7);
}

TEST(QuadraticProgram, BoundsClampAndInactiveConstraintsDoNot) {
  // min (x0 - 5)^2 + (x1 + 1)^2, 0 <= x0 <= 3, x1 >= -10, x0 - x1 >= -100 (inactive).
  QpBuilder b(2);
  b.add_squared({{0, 1.0}}, 5.0);
  b.add_squared({{1, 1.0}}, -1.0);
  b.set_bounds(0, 0.0, 3.0);
  b.set_bounds(1, -10.0, kInf);
  b.add_inequality({{0, 1.0}, {1, -1.0}}, -100.0);
  const QpSolution s = solve_qp(b.build());
  EXPECT_NEAR(s.x[0], 3.0, 1e-6);
  EXPECT_NEAR(s.x[1], -1.0, 1e-6);
}

TEST(QuadraticProgram, InfeasibleProgramIsUnsolvable) {
  QpBuilder b(1);
  b.add_squared({{0, 1.0}});
  b.add_inequality({{0, 1.0}}, 2.0, kInf);
  b.add_inequality({{0, 1.0}}, -kInf, 1.0);
  EXPECT_THROW(solve_qp(b.build()), Unsolvable);
}

TEST(QuadraticProgram, SingularEqualityProgramFallsBackToInteriorPoint) {
  // x1 is free in the objective and unconstrained but for a redundant pair of equalities:
  // the KKT matrix is singular, so the direct solve must not return garbage.
  QpBuilder b(2);
  b.add_squared({{0, 1.0}}, 1.0);
  b.add_equality({{1, 1.0}}, 4.0);
  b.add_equality({{1, 2.0}}, 8.0);
  const QpSolution s = solve_qp(b.build());
  EXPECT_NEAR(s.x[0], 1.0, 1e-6);
  EXPECT_NEAR(s.x[1], 4.0, 1e-6);
}

TEST(QuadraticProgram, ExpiredDeadlineStopsTheSolve) {
  QpBuilder b(2);
  b.add_squared({{0, 1.0}}, 2.0);
  b.add_inequality({{0, 1.0}}, -kInf, 1.0);
  std::atomic<bool> cancel{true};
  const Deadline deadline(10.0, &cancel);
  EXPECT_THROW(solve_qp(b.build(), {}, &deadline), DeadlineExceeded);
}

TEST(QuadraticProgram, RandomBoxQpsMatchProjectedDiagonalSolution) {
  // A separable objective with box bounds has the closed-form answer clamp(target).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int trial = 0; trial < 5; ++trial) {
    const int n = 30;
    QpBuilder b(n);
    Eigen::VectorXd expected(n);
    for (int i = 0; i < n; ++i) {
      const double target = u(rng), lo = -1.0, hi = 1.0;
      b.add_squared({{i, 1.0}}, target, 0.5 + (i % 3));
      b.set_bounds(i, lo, hi);
      expected[i] = std::clamp(target, lo, hi);
    }
    const QpSolution s = solve_qp(b.build());
    EXPECT_LT((s.x - expected).lpNorm<Eigen::Infinity>(), 1e-6);
  }
}

}  // namespace
}  // namespace sketchlift::solve
