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

/// A chain of 300 coupled squared differences (banded Hessian) pulled toward random targets,
/// with a narrow two-sided range on every neighbour difference and, if `with_equalities`, an
/// equality every 60 variables.
QuadraticProgram random_chain(std::mt19937& rng, bool with_equalities) {
  std::uniform_real_distribution<double> u(-1, 1);
  const int n = 300;
  QpBuilder b(n);
  for (int i = 0; i < n; ++i) b.add_squared({{i, 1.0}}, 10 * u(rng), 0.05);
  for (int i = 0; i + 2 < n; ++i) b.add_squared({{i, 1.0}, {i + 1, -2.0}, {i + 2, 1.0}}, 0.0, 3.0);
  if (with_equalities)
    for (int i = 0; i < n; i += 60) b.add_equality({{i, 1.0}, {i + 1, 0.5}}, u(rng));
  for (int i = 0; i + 1 < n; ++i) {
    const double mid = 0.3 * u(rng), half = 0.05 + 0.2 * std::abs(u(rng));
    b.add_inequality({{i, 1.0}, {i + 1, -1.0}}, mid - half, mid + half);
  }
  return b.build();
}

TEST(SparseInteriorPoint, AgreesWithIpoptOnRandomChains) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 3; ++trial) {
    const QuadraticProgram qp = random_chain(rng, true);
    const QpSolution mine = solve_qp_sparse_interior_point(qp);
    QpOptions tight;
    tight.tolerance = 1e-10;
    const QpSolution ipopt = solve_qp(qp, tight);
    EXPECT_LT(mine.max_violation, 1e-7);
    EXPECT_NEAR(mine.objective, ipopt.objective, 1e-6 * std::max(1.0, std::abs(ipopt.objective)));
    EXPECT_LT((mine.x - ipopt.x).lpNorm<Eigen::Infinity>(), 1e-4);
  }
}

TEST(SparseInteriorPoint, GapToleranceStopsEarlierWithinItsBound) {
  // Chain programs without equalities, stopped once the duality gap is below 1e-4 of the
  // objective: fewer iterations, an objective within that bound of the tight answer, and no
  // range violated (the iterates are interior).
  std::mt19937 rng(5);
  for (int trial = 0; trial < 3; ++trial) {
    const QuadraticProgram qp = random_chain(rng, false);
    const QpSolution tight = solve_qp_sparse_interior_point(qp);
    SparseInteriorPointOptions loose;
    loose.gap_tolerance = 1e-4;
    const QpSolution early = solve_qp_sparse_interior_point(qp, loose);
    ASSERT_TRUE(tight.used_interior_point && early.used_interior_point);
    EXPECT_LT(early.iterations, tight.iterations);
    EXPECT_GE(early.objective, tight.objective - 1e-9 * std::abs(tight.objective));
    EXPECT_LE(early.objective, tight.objective + 1e-4 * std::max(1.0, std::abs(tight.objective)));
    EXPECT_EQ(early.max_violation, 0.0);
  }
}

/// The equality pattern of the canvas surfacing QP (thesis 4.4.3): per ring (h, a0, b0, a1, b1),
/// conformity pins a0 and a1 and, across the view direction, c h + s b0 = 0 and c h + s b1 = 0,
/// where s is the ring axis' tilt out of the view plane (1e-2 .. 1e-5). For small s the two
/// rows are nearly dependent; every third ring repeats one exactly. Targets pull b0 and b1
/// apart, so the multipliers grow as 1 / s, and ranges between neighbouring rings bind.
struct TiltedRing {
  double target[5], pair_sum, pair_difference, a0, a1, s, c;
};

std::vector<TiltedRing> tilted_rings(int count, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<TiltedRing> rings(count);
  for (int r = 0; r < count; ++r) {
    TiltedRing& g = rings[r];
    for (double& t : g.target) t = 20 * u(rng);
    g.pair_sum = 10 * u(rng), g.pair_difference = 5 * u(rng);
    g.a0 = 30 * u(rng), g.a1 = 30 * u(rng);
    g.s = std::pow(10.0, -2.0 - (r % 4));
    g.c = std::sqrt(1 - g.s * g.s);
  }
  return rings;
}

constexpr double kAnchor = 1e-2, kPair = 25.0;

QuadraticProgram nearly_dependent_program(const std::vector<TiltedRing>& rings) {
  const int per = 5;
  QpBuilder b(static_cast<int>(rings.size()) * per);
  for (int r = 0; r < static_cast<int>(rings.size()); ++r) {
    const TiltedRing& g = rings[r];
    const int h = r * per, a0 = h + 1, b0 = h + 2, a1 = h + 3, b1 = h + 4;
    for (int j = 0; j < per; ++j) b.add_squared({{h + j, 1.0}}, g.target[j], kAnchor);
    b.add_squared({{b0, 1.0}, {b1, 1.0}}, g.pair_sum, kPair);
    b.add_squared({{b0, 1.0}, {b1, -1.0}}, g.pair_difference, kPair);
    if (r > 0) b.add_squared({{h, 1.0}, {h - per, -1.0}});
    b.add_equality({{a0, 1.0}}, g.a0);
    b.add_equality({{a1, 1.0}}, g.a1);
    b.add_equality({{h, g.c}, {b0, g.s}}, 0.0);
    b.add_equality({{h, g.c}, {b1, g.s}}, 0.0);
    if (r % 3 == 0) b.add_equality({{h, g.c}, {b1, g.s}}, 0.0);  // an exact duplicate
    if (r > 0) b.add_inequality({{b0, 1.0}, {b0 - per, -1.0}}, -0.5, 0.5);
  }
  return b.build();
}

/// The same program with the equalities substituted by hand: one variable b = b0 = b1 per
/// ring, h = -(s / c) b, a0 and a1 fixed.
QuadraticProgram substituted_program(const std::vector<TiltedRing>& rings) {
  QpBuilder b(static_cast<int>(rings.size()));
  for (int r = 0; r < static_cast<int>(rings.size()); ++r) {
    const TiltedRing& g = rings[r];
    const double hb = -g.s / g.c;
    b.add_squared({{r, hb}}, g.target[0], kAnchor);
    b.add_squared({}, g.target[1] - g.a0, kAnchor);
    b.add_squared({{r, 1.0}}, g.target[2], kAnchor);
    b.add_squared({}, g.target[3] - g.a1, kAnchor);
    b.add_squared({{r, 1.0}}, g.target[4], kAnchor);
    b.add_squared({{r, 2.0}}, g.pair_sum, kPair);
    b.add_squared({}, g.pair_difference, kPair);
    if (r > 0) b.add_squared({{r, hb}, {r - 1, rings[r - 1].s / rings[r - 1].c}});  // (h_r - h_{r-1})^2
    if (r > 0) b.add_inequality({{r, 1.0}, {r - 1, -1.0}}, -0.5, 0.5);
  }
  return b.build();
}

TEST(SparseInteriorPoint, NearlyDependentEqualitiesConvergeWithoutIpopt) {
  std::mt19937 rng(17);
  const std::vector<TiltedRing> rings = tilted_rings(60, rng);
  const QuadraticProgram qp = nearly_dependent_program(rings);
  const QpSolution mine = solve_qp_sparse_interior_point(qp);
  QpOptions tight;
  tight.tolerance = 1e-12;
  const QpSolution exact = solve_qp(substituted_program(rings), tight);
  EXPECT_TRUE(mine.used_interior_point);  // not handed to Ipopt
  EXPECT_LE(mine.iterations, 30);
  EXPECT_LT(mine.max_violation, 1e-9);
  EXPECT_NEAR(mine.objective, exact.objective, 1e-7 * std::abs(exact.objective));
  for (int r = 0; r < static_cast<int>(rings.size()); ++r) {
    EXPECT_NEAR(mine.x[5 * r + 2], exact.x[r], 1e-5) << "ring " << r;
    EXPECT_NEAR(mine.x[5 * r + 4], exact.x[r], 1e-5) << "ring " << r;
    EXPECT_NEAR(mine.x[5 * r], -rings[r].s / rings[r].c * exact.x[r], 1e-7) << "ring " << r;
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
