// tests/core/equality_elimination_test.cpp — block elimination of equality rows: the lifted
// points satisfy the equalities, the reduced program agrees with the original, dependent
// rows are dropped, contradicting ones rejected.
#include "core/solve/equality_elimination.h"

#include <gtest/gtest.h>

#include <random>

#include "core/errors.h"

namespace sketchlift::solve {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(EqualityElimination, LiftedPointsSatisfyTheEqualitiesAndKeepTheObjective) {
  // Two blocks: {x0, x1, x2} with x0 + x1 = 1 and x1 - x2 = 2 (and their sum repeated, a
  // dependent row) and {x4} with 2 x4 = 3; x3, x5 and x6 are free. A range on x0 - x3.
  QpBuilder b(7);
  for (int i = 0; i < 7; ++i) b.add_squared({{i, 1.0}}, 0.5 * i, 1.0 + i);
  b.add_squared({{0, 1.0}, {6, -1.0}}, 0.0, 2.0);
  b.add_equality({{0, 1.0}, {1, 1.0}}, 1.0);
  b.add_equality({{1, 1.0}, {2, -1.0}}, 2.0);
  b.add_equality({{0, 1.0}, {1, 2.0}, {2, -1.0}}, 3.0);
  b.add_equality({{4, 2.0}}, 3.0);
  b.add_inequality({{0, 1.0}, {3, -1.0}}, -1.0, 1.0);
  b.set_bounds(5, -2.0, 2.0);
  b.set_bounds(3, 0.0, kInf);
  b.set_bounds(1, -5.0, 5.0);  // on an eliminated variable: becomes a range row
  const QuadraticProgram qp = b.build();
  const EliminatedProgram e = eliminate_equalities(qp);
  EXPECT_EQ(e.eliminated_rows, 4);
  EXPECT_EQ(e.dependent_rows, 1);
  // Unit columns for x3, x5, x6, one null-space column for {x0, x1, x2}; x4 is fixed.
  ASSERT_EQ(e.reduced.variables(), 4);
  EXPECT_EQ(e.reduced.equality.rows(), 0);
  EXPECT_EQ(e.reduced.inequality.rows(), 2);
  const Eigen::MatrixXd ztz = Eigen::MatrixXd(e.basis.transpose() * e.basis);
  EXPECT_LT((ztz - Eigen::MatrixXd::Identity(4, 4)).lpNorm<Eigen::Infinity>(), 1e-12);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd y(4);
    for (int i = 0; i < 4; ++i) y[i] = u(rng);
    const Eigen::VectorXd x = e.lift(y);
    EXPECT_LT((qp.equality * x - qp.equality_rhs).lpNorm<Eigen::Infinity>(), 1e-12);
    EXPECT_NEAR(e.reduced.objective(y), qp.objective(x), 1e-9 * std::max(1.0, std::abs(qp.objective(x))));
    EXPECT_NEAR(e.reduced.max_violation(y), qp.max_violation(x), 1e-12);
    EXPECT_LT((e.project(x) - y).lpNorm<Eigen::Infinity>(), 1e-12);
  }
}

// A coefficient stored as zero (written so, or cancelled by a repeated term) names no
// variable of the row's block: x1 stays free and x0 is fixed at 1 (found by the sanitizer
// pass, which caught a write one column past the block's matrix).
TEST(EqualityElimination, StoredZeroCoefficientsAreNotVariablesOfTheBlock) {
  QpBuilder b(3);
  for (int i = 0; i < 3; ++i) b.add_squared({{i, 1.0}});
  b.add_equality({{0, 1.0}, {1, 0.0}}, 1.0);
  b.add_equality({{2, 1.0}, {1, 1.0}, {1, -1.0}}, 2.0);
  const EliminatedProgram e = eliminate_equalities(b.build());
  EXPECT_EQ(e.eliminated_rows, 2);
  EXPECT_EQ(e.dependent_rows, 0);
  ASSERT_EQ(e.reduced.variables(), 1);
  const Eigen::VectorXd x = e.lift(Eigen::VectorXd::Constant(1, 0.5));
  EXPECT_NEAR(x[0], 1.0, 1e-12);
  EXPECT_NEAR(std::abs(x[1]), 0.5, 1e-12);
  EXPECT_NEAR(x[2], 2.0, 1e-12);
}

TEST(EqualityElimination, ContradictingEqualitiesAreUnsolvable) {
  QpBuilder b(2);
  b.add_squared({{0, 1.0}});
  b.add_equality({{0, 1.0}, {1, 1.0}}, 1.0);
  b.add_equality({{0, 2.0}, {1, 2.0}}, 3.0);
  EXPECT_THROW(eliminate_equalities(b.build()), Unsolvable);
}

TEST(EqualityElimination, FixedVariableOutsideItsBoundsIsUnsolvable) {
  QpBuilder b(2);
  b.add_squared({{1, 1.0}});
  b.add_equality({{0, 1.0}}, 5.0);
  b.set_bounds(0, 0.0, 1.0);
  EXPECT_THROW(eliminate_equalities(b.build()), Unsolvable);
}

TEST(EqualityElimination, LargeBlocksStayEqualities) {
  // One chain of equalities over 10 variables: with blocks of at most 4 it stays in the program.
  QpBuilder b(10);
  for (int i = 0; i < 10; ++i) b.add_squared({{i, 1.0}}, i);
  for (int i = 0; i + 1 < 10; i += 1) b.add_equality({{i, 1.0}, {i + 1, -1.0}}, 0.0);
  EqualityEliminationOptions o;
  o.max_block_variables = 4;
  const EliminatedProgram e = eliminate_equalities(b.build(), o);
  EXPECT_EQ(e.eliminated_rows, 0);
  EXPECT_EQ(e.reduced.variables(), 10);
  EXPECT_EQ(e.reduced.equality.rows(), 9);
}

}  // namespace
}  // namespace sketchlift::solve
