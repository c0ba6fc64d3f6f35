#include "core/quad/interval_assignment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include "core/errors.h"

namespace sketchlift::quad {
namespace {

TEST(IntervalAssignment, SingleSpanSidesTakeTheLargestMinimum) {
  // Two squares in a row: spans 0..6; patch A sides (0 | 1 | 2 | 3), patch B (4 | 5 | 6 | 1).
  const std::vector<int> minimum{10, 10, 10, 10, 16, 10, 16};
  const std::vector<double> length(7, 1.0);
  const std::vector<SumConstraint> c{{{{{0}, {2}}}}, {{{{1}, {3}}}}, {{{{4}, {6}}}}, {{{{5}, {1}}}}};
  const IntervalAssignment a = assign_intervals(minimum, length, c, {}, Deadline::never());
  EXPECT_EQ(a.count, (std::vector<int>{10, 10, 10, 10, 16, 10, 16}));
  EXPECT_TRUE(a.violated.empty());
  const std::vector<int> min2{10, 12, 10, 10, 16, 10, 16};  // a longer shared side raises all of 1, 3, 5
  const IntervalAssignment b = assign_intervals(min2, length, c, {}, Deadline::never());
  EXPECT_EQ(b.count[1], 12);
  EXPECT_EQ(b.count[3], 12);
  EXPECT_EQ(b.count[5], 12);
}

IntervalOptions greedy_only() {
  IntervalOptions o;
  o.use_solver = false;
  return o;
}

TEST(IntervalAssignment, GreedyDistributesAMultiSpanSideToTheCoarsestSpan) {
  // Side {0} opposite side {1, 2}: 0 needs 10; 1 and 2 start at 3 and 4; the longer per
  // interval is raised each time: span 2 (2/4 > 1/3) to 5, to 6 (2/6 = 1/3: tie, lower id
  // wins), then span 1 to 4: 4 + 6 = 10.
  const std::vector<int> minimum{10, 3, 4};
  const std::vector<double> length{3.0, 1.0, 2.0};
  const std::vector<SumConstraint> c{{{{{0}, {1, 2}}}}};
  const IntervalAssignment a = assign_intervals(minimum, length, c, greedy_only(), Deadline::never());
  EXPECT_EQ(a.method, IntervalMethod::greedy);
  EXPECT_TRUE(a.violated.empty());
  EXPECT_EQ(a.count[1] + a.count[2], 10);
  EXPECT_EQ(a.count[1], 4);
  EXPECT_EQ(a.count[2], 6);
}

TEST(IntervalAssignment, SolverRaisesTheSpanWithTheLargestTarget) {
  // The same system through CBC: raising span 2 costs 1/4 per interval, span 1 1/3, so all
  // three missing intervals go to span 2: 3 + 7 = 10, cost 3/4.
  const IntervalAssignment a = assign_intervals({10, 3, 4}, {3.0, 1.0, 2.0}, {{{{{0}, {1, 2}}}}}, {}, Deadline::never());
  EXPECT_EQ(a.method, IntervalMethod::optimal);
  EXPECT_EQ(a.count, (std::vector<int>{10, 3, 7}));
  EXPECT_TRUE(a.violated.empty());
  EXPECT_NEAR(a.cost, 0.75, 1e-9);
}

TEST(IntervalAssignment, RaisesTheSingleSideWhenTheChainIsLonger) {
  const std::vector<int> minimum{2, 3, 4};
  const std::vector<double> length{1, 1, 1};
  const IntervalAssignment a = assign_intervals(minimum, length, {{{{{0}, {1, 2}}}}}, {}, Deadline::never());
  EXPECT_EQ(a.count, (std::vector<int>{7, 3, 4}));
  EXPECT_TRUE(a.violated.empty());
}

TEST(IntervalAssignment, ConflictIsReportedNotLooped) {
  // a = a + b has no solution with b >= 1: reported at once.
  const IntervalAssignment a = assign_intervals({5, 1}, {1, 1}, {{{{{0}, {0, 1}}}}}, {}, Deadline::never());
  EXPECT_EQ(a.violated, (std::vector<int>{0}));
  EXPECT_EQ(a.count, (std::vector<int>{5, 1}));
  // a = b + c and b = a + c (infeasible: c = 0), next to an unrelated d = e + f: the greedy
  // runs out of budget, drops the unequal conflict constraints and restarts, so the counts
  // stay near their minimums instead of being inflated, and d = e + f still holds.
  const IntervalAssignment b = assign_intervals({4, 4, 1, 5, 2, 2}, {1, 1, 1, 1, 1, 1},
                                               {{{{{0}, {1, 2}}}}, {{{{1}, {0, 2}}}}, {{{{3}, {4, 5}}}}}, {},
                                               Deadline::never());
  EXPECT_FALSE(b.violated.empty());
  EXPECT_EQ(std::count(b.violated.begin(), b.violated.end(), 2), 0);
  EXPECT_LE(b.count[0] + b.count[1] + b.count[2], 4 + 4 + 1 + 4);
  EXPECT_EQ(b.count[3], b.count[4] + b.count[5]);
  EXPECT_EQ(b.count[3], 5);
}

TEST(IntervalAssignment, ConflictKeepsTheSmallestMismatch) {
  // a = b + c and b = a + c cannot both hold (c >= 1). Keeping one and the mismatch of the
  // other small: b = a + c with a = 5 (a raise of 1/4) leaves |a - b - c| = 2; a = b + c
  // would need a = 7 (3/4) for the same mismatch.
  const IntervalAssignment a =
      assign_intervals({4, 6, 1}, {1, 1, 1}, {{{{{0}, {1, 2}}}}, {{{{1}, {0, 2}}}}}, {}, Deadline::never());
  EXPECT_EQ(a.count, (std::vector<int>{5, 6, 1}));
  EXPECT_EQ(a.violated, (std::vector<int>{0}));
  EXPECT_NEAR(a.cost, 1000.0 + 2.0 + 1.0 / 4.0, 1e-9);
}

/// Side 0 minus side 1 of constraint `k` under `count`.
long long mismatch(const SumConstraint& k, const std::vector<int>& count) {
  long long d = 0;
  for (int s : k.sides[0]) d += count[static_cast<size_t>(s)];
  for (int s : k.sides[1]) d -= count[static_cast<size_t>(s)];
  return d;
}

/// Smallest interval_cost() over counts in [max(min, 1), max(min, 1) + reach] per span, among
/// those `admissible` accepts (every count when it is empty).
double brute_force_cost(const std::vector<int>& minimum, const std::vector<SumConstraint>& c, int reach,
                        const std::function<bool(const std::vector<int>&)>& admissible = {}) {
  const size_t n = minimum.size();
  std::vector<int> count(n);
  for (size_t s = 0; s < n; ++s) count[s] = std::max(minimum[s], 1);
  auto cost = [&] { return !admissible || admissible(count) ? interval_cost(minimum, c, count) : INFINITY; };
  double best = cost();
  for (;;) {
    size_t s = 0;
    while (s < n && count[s] == std::max(minimum[s], 1) + reach) {
      count[s] = std::max(minimum[s], 1);
      ++s;
    }
    if (s == n) return best;
    ++count[s];
    best = std::min(best, cost());
  }
}

/// brute_force_cost() among the counts whose constraints all differ by even amounts.
double brute_force_even_cost(const std::vector<int>& minimum, const std::vector<SumConstraint>& c, int reach) {
  return brute_force_cost(minimum, c, reach, [&](const std::vector<int>& count) {
    return std::all_of(c.begin(), c.end(), [&](const SumConstraint& k) { return mismatch(k, count) % 2 == 0; });
  });
}

/// A random system of 4 spans (minimums 1-6) and 3 constraints (sides of 1-3 spans, repeats
/// allowed).
struct SmallSystem {
  std::vector<int> minimum;
  std::vector<SumConstraint> constraints;
};
SmallSystem random_small_system(std::mt19937& rng) {
  std::uniform_int_distribution<int> min_dist(1, 6), span(0, 3), side_size(1, 3);
  SmallSystem sys{std::vector<int>(4), std::vector<SumConstraint>(3)};
  for (int& m : sys.minimum) m = min_dist(rng);
  for (SumConstraint& k : sys.constraints)
    for (auto& side : k.sides) {
      const int size = side_size(rng);
      for (int i = 0; i < size; ++i) side.push_back(span(rng));
    }
  return sys;
}

TEST(IntervalAssignment, CountsAreOptimalOnRandomSmallSystems) {
  // Random systems of 4 spans and 3 constraints (sides of 1-3 spans, repeats allowed), the
  // answer checked against enumeration of every count up to minimum + 24 (the optimum found
  // lies inside that box, so the enumeration's minimum is the true one).
  std::mt19937 rng(20261218);
  int greedy_worse = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const auto [minimum, c] = random_small_system(rng);
    const std::vector<double> length(minimum.begin(), minimum.end());
    const IntervalAssignment a = assign_intervals(minimum, length, c, {}, Deadline::never());
    constexpr int kReach = 24;
    for (size_t s = 0; s < 4; ++s) ASSERT_LE(a.count[s], std::max(minimum[s], 1) + kReach) << "trial " << trial;
    const double best = brute_force_cost(minimum, c, kReach);
    EXPECT_NEAR(a.cost, best, 1e-6) << "trial " << trial;
    EXPECT_EQ(a.method, IntervalMethod::optimal);
    const IntervalAssignment g = assign_intervals(minimum, length, c, greedy_only(), Deadline::never());
    EXPECT_GE(g.cost, best - 1e-6);
    if (g.cost > best + 1e-6) ++greedy_worse;
  }
  EXPECT_GT(greedy_worse, 0);  // the instances include ones the greedy gets wrong
}

TEST(IntervalAssignment, EvenMismatchMakesAnOddConflictEven) {
  // a = a + b: b >= 1 is the mismatch. With even mismatches b takes 2 (a raise of 1 over its
  // minimum of 1), the same constraint stays unequal, now by 2.
  IntervalOptions even;
  even.even_mismatch = true;
  const IntervalAssignment a = assign_intervals({5, 1}, {1, 1}, {{{{{0}, {0, 1}}}}}, even, Deadline::never());
  EXPECT_EQ(a.count, (std::vector<int>{5, 2}));
  EXPECT_EQ(a.violated, (std::vector<int>{0}));
  EXPECT_NEAR(a.cost, 1000.0 + 2.0 + 1.0, 1e-9);
  // A system whose mismatch is already even is solved as without the option.
  const IntervalAssignment b =
      assign_intervals({4, 6, 1}, {1, 1, 1}, {{{{{0}, {1, 2}}}}, {{{{1}, {0, 2}}}}}, even, Deadline::never());
  EXPECT_EQ(b.count, (std::vector<int>{5, 6, 1}));
}

TEST(IntervalAssignment, EvenMismatchCountsAreOptimalOnRandomSmallSystems) {
  // As CountsAreOptimalOnRandomSmallSystems, against enumeration restricted to even
  // mismatches; some instances have an odd mismatch at the unrestricted optimum.
  std::mt19937 rng(20261219);
  IntervalOptions even;
  even.even_mismatch = true;
  int odd_at_optimum = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const auto [minimum, c] = random_small_system(rng);
    const std::vector<double> length(minimum.begin(), minimum.end());
    constexpr int kReach = 16;
    const IntervalAssignment a = assign_intervals(minimum, length, c, even, Deadline::never());
    // Never worse than the best even assignment in the box; equal to it when inside the box.
    const double best = brute_force_even_cost(minimum, c, kReach);
    bool inside = true;
    for (size_t s = 0; s < 4; ++s) inside = inside && a.count[s] <= std::max(minimum[s], 1) + kReach;
    EXPECT_LE(a.cost, best + 1e-6) << "trial " << trial;
    if (inside) EXPECT_NEAR(a.cost, best, 1e-6) << "trial " << trial;
    for (const SumConstraint& k : c) EXPECT_EQ(mismatch(k, a.count) % 2, 0) << "trial " << trial;
    const IntervalAssignment free = assign_intervals(minimum, length, c, {}, Deadline::never());
    if (free.cost + 1e-6 < a.cost) ++odd_at_optimum;
  }
  EXPECT_GT(odd_at_optimum, 0);
}

TEST(IntervalAssignment, SolverEqualisesWhatTheGreedyLeavesUnequal) {
  // {2} = {0, 3}, {1, 0} = {2}, {3} = {0}, minimums 5, 3, 6, 5: span 2 must be 2 x span 0 and
  // span 1 + span 0. The greedy raises span 0 on the short side of the second constraint
  // (a tie with span 1, lower id first), which the first constraint doubles, and ends with a
  // mismatch; the program keeps 0 = 3 = 5 and raises span 1 to 5 and span 2 to 10.
  const std::vector<int> minimum{5, 3, 6, 5};
  const std::vector<SumConstraint> c{{{{{2}, {0, 3}}}}, {{{{1, 0}, {2}}}}, {{{{3}, {0}}}}};
  const std::vector<double> length{5, 3, 6, 5};
  const IntervalAssignment g = assign_intervals(minimum, length, c, greedy_only(), Deadline::never());
  EXPECT_FALSE(g.violated.empty());
  const IntervalAssignment a = assign_intervals(minimum, length, c, {}, Deadline::never());
  EXPECT_TRUE(a.violated.empty());
  EXPECT_EQ(a.count, (std::vector<int>{5, 5, 10, 5}));
  EXPECT_NEAR(a.cost, 2.0 / 3.0 + 4.0 / 6.0, 1e-9);
}

TEST(IntervalAssignment, TimeLimitBeforeTheNodeLimitIsADeadlineEvent) {
  // Counts never depend on how fast the machine is: a wall-clock budget that runs out before
  // CBC's node limit throws, it does not hand back the greedy's or an incumbent's counts.
  const std::vector<SumConstraint> c{{{{{0}, {1, 2}}}}};
  IntervalOptions o;
  o.solver_seconds = 0.0;
  EXPECT_THROW(assign_intervals({10, 3, 4}, {3.0, 1.0, 2.0}, c, o, Deadline::never()), DeadlineExceeded);
  o.use_solver = false;  // the greedy alone takes no budget
  EXPECT_EQ(assign_intervals({10, 3, 4}, {3.0, 1.0, 2.0}, c, o, Deadline::never()).count, (std::vector<int>{10, 4, 6}));
  const IntervalAssignment a = assign_intervals({10, 3, 4}, {3.0, 1.0, 2.0}, c, {}, Deadline::never());
  EXPECT_EQ(a.method, IntervalMethod::optimal);
  EXPECT_TRUE(a.violated.empty());
}

TEST(IntervalAssignment, RejectsBadIndices) {
  EXPECT_THROW(assign_intervals({1}, {1}, {{{{{0}, {3}}}}}, {}, Deadline::never()), std::invalid_argument);
}

}  // namespace
}  // namespace sketchlift::quad
