#include "core/solve/integer_program.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "core/deadline.h"
#include "core/errors.h"

namespace sketchlift::solve {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(IntegerProgram, KnapsackMatchesBruteForce) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> weight(1, 20), value(1, 30);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 12;
    std::vector<int> w(n), v(n);
    for (int i = 0; i < n; ++i) {
      w[i] = weight(rng);
      v[i] = value(rng);
    }
    const int capacity = std::accumulate(w.begin(), w.end(), 0) / 3;
    int best = 0;
    for (int mask = 0; mask < (1 << n); ++mask) {
      int tw = 0, tv = 0;
      for (int i = 0; i < n; ++i)
        if (mask >> i & 1) tw += w[i], tv += v[i];
      if (tw <= capacity) best = std::max(best, tv);
    }
    IpBuilder b;
    LinearTerms row;
    for (int i = 0; i < n; ++i) row.push_back({b.add_variable(0, 1, -v[i], true), w[i]});
    b.add_row(row, -kInf, capacity);
    const IntegerProgram ip = b.build();
    const IpSolution s = solve_ip(ip);
    EXPECT_EQ(s.status, IpStatus::optimal);
    EXPECT_DOUBLE_EQ(s.objective, -best) << "trial " << trial;
    EXPECT_EQ(s.max_violation, 0.0);
    double used = 0;
    for (int i = 0; i < n; ++i) {
      EXPECT_TRUE(s.x[i] == 0.0 || s.x[i] == 1.0);
      used += s.x[i] * w[i];
    }
    EXPECT_LE(used, capacity);
  }
}

TEST(IntegerProgram, AssignmentMatchesBruteForce) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> cost(0, 50);
  for (int trial = 0; trial < 10; ++trial) {
    const int n = 6;
    std::vector<std::vector<int>> c(n, std::vector<int>(n));
    for (auto& r : c)
      for (int& x : r) x = cost(rng);
    std::vector<int> perm(n);
    std::iota(perm.begin(), perm.end(), 0);
    int best = std::numeric_limits<int>::max();
    do {
      int t = 0;
      for (int i = 0; i < n; ++i) t += c[i][perm[i]];
      best = std::min(best, t);
    } while (std::next_permutation(perm.begin(), perm.end()));
    IpBuilder b;
    std::vector<std::vector<int>> x(n, std::vector<int>(n));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) x[i][j] = b.add_variable(0, 1, c[i][j], true);
    for (int i = 0; i < n; ++i) {
      LinearTerms row, col;
      for (int j = 0; j < n; ++j) {
        row.push_back({x[i][j], 1});
        col.push_back({x[j][i], 1});
      }
      b.add_equality(row, 1);
      b.add_equality(col, 1);
    }
    const IpSolution s = solve_ip(b.build());
    EXPECT_DOUBLE_EQ(s.objective, best) << "trial " << trial;
    EXPECT_EQ(s.max_violation, 0.0);
  }
}

TEST(IntegerProgram, GeneralIntegersWithCoveringRowsMatchBruteForce) {
  // minimise c.x subject to A x >= b, x in {0..5}^4: LP optimum is fractional in general.
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> coef(1, 9), rhs(10, 30);
  for (int trial = 0; trial < 10; ++trial) {
    const int n = 4, m = 3;
    std::vector<int> c(n), r(m);
    std::vector<std::vector<int>> a(m, std::vector<int>(n));
    for (int& x : c) x = coef(rng);
    for (auto& row : a)
      for (int& x : row) x = coef(rng);
    for (int& x : r) x = rhs(rng);
    int best = std::numeric_limits<int>::max();
    for (int code = 0; code < 6 * 6 * 6 * 6; ++code) {
      int x[4] = {code % 6, code / 6 % 6, code / 36 % 6, code / 216};
      bool ok = true;
      for (int i = 0; i < m && ok; ++i) {
        int t = 0;
        for (int j = 0; j < n; ++j) t += a[i][j] * x[j];
        ok = t >= r[i];
      }
      if (ok) best = std::min(best, c[0] * x[0] + c[1] * x[1] + c[2] * x[2] + c[3] * x[3]);
    }
    ASSERT_LT(best, std::numeric_limits<int>::max());
    IpBuilder b;
    for (int j = 0; j < n; ++j) b.add_variable(0, 5, c[j], true);
    for (int i = 0; i < m; ++i) {
      LinearTerms row;
      for (int j = 0; j < n; ++j) row.push_back({j, a[i][j]});
      b.add_row(row, r[i], kInf);
    }
    const IpSolution s = solve_ip(b.build());
    EXPECT_DOUBLE_EQ(s.objective, best) << "trial " << trial;
  }
}

TEST(IntegerProgram, ContinuousVariablesStayFractional) {
  // min x + y, x integer, y continuous, x + y >= 2.5, x <= 1.7: x = 1, y = 1.5.
  IpBuilder b;
  const int x = b.add_variable(0, 1.7, 1.0, true);
  const int y = b.add_variable(0, kInf, 1.0, false);
  b.add_row({{x, 1}, {y, 1}}, 2.5, kInf);
  b.add_row({{x, 1}, {y, -1}}, -kInf, 0.0);  // x <= y
  const IpSolution s = solve_ip(b.build());
  EXPECT_DOUBLE_EQ(s.objective, 2.5);
  EXPECT_LE(s.x[x], 1.0);
  EXPECT_NEAR(s.x[x] + s.x[y], 2.5, 1e-7);
}

TEST(IntegerProgram, IntegerInfeasibleIsUnsolvable) {
  // 2x = 1 has the LP solution 0.5 and no integer one.
  IpBuilder b;
  const int x = b.add_variable(-10, 10, 0.0, true);
  b.add_equality({{x, 2}}, 1);
  EXPECT_THROW(solve_ip(b.build()), Unsolvable);
  IpBuilder c;  // x >= 3 and x <= 2: LP-infeasible
  const int y = c.add_variable(0, 10, 1.0, true);
  c.add_row({{y, 1}}, 3, kInf);
  c.add_row({{y, 1}}, -kInf, 2);
  EXPECT_THROW(solve_ip(c.build()), Unsolvable);
}

TEST(IntegerProgram, UnboundedIsUnsolvable) {
  IpBuilder b;
  b.add_variable(-kInf, kInf, -1.0, true);
  EXPECT_THROW(solve_ip(b.build()), Unsolvable);
}

TEST(IntegerProgram, StartIsNeverBeaten) {
  // A feasible start is the first incumbent: with a node limit of 0 the result is at least
  // as good as the start, and it is the optimum when there is no search budget left to spend.
  IpBuilder b;
  for (int j = 0; j < 5; ++j) b.add_variable(0, 10, 1.0 + j, true);
  b.add_row({{0, 3}, {1, 5}, {2, 7}, {3, 9}, {4, 11}}, 37, kInf);
  const IntegerProgram ip = b.build();
  Eigen::VectorXd start = Eigen::VectorXd::Zero(5);
  start[4] = 4;  // 44 >= 37, cost 20
  IpOptions o;
  o.max_nodes = 0;
  const IpSolution s = solve_ip(ip, o, nullptr, &start);
  EXPECT_LE(s.objective, 20.0);
  EXPECT_EQ(s.max_violation, 0.0);
  const IpSolution full = solve_ip(ip);
  EXPECT_DOUBLE_EQ(full.objective, 13.0);  // LP bound 37/3: >= 13; x0 = 10, x2 = 1 reaches it
}

TEST(IntegerProgram, ExpiredDeadlineThrows) {
  IpBuilder b;
  b.add_variable(0, 1, 1.0, true);
  const Deadline d(1e-9);
  while (!d.expired()) {
  }
  EXPECT_THROW(solve_ip(b.build(), {}, &d), DeadlineExceeded);
}

TEST(IntegerProgram, EmptyProgramAndBadSizes) {
  const IpSolution s = solve_ip(IpBuilder().build());
  EXPECT_EQ(s.x.size(), 0);
  EXPECT_EQ(s.objective, 0.0);
  IntegerProgram bad = IpBuilder().build();
  bad.cost = Eigen::VectorXd::Zero(2);
  EXPECT_THROW(solve_ip(bad), std::invalid_argument);
  IpBuilder b;
  EXPECT_THROW(b.add_row({{3, 1.0}}, 0, 1), std::invalid_argument);
}

}  // namespace
}  // namespace sketchlift::solve
