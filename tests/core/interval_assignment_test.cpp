#include "core/quad/interval_assignment.h"

#include <gtest/gtest.h>

#include <algorithm>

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

TEST(IntervalAssignment, MultiSpanSideIsDistributedToTheCoarsestSpan) {
  // Side {0} opposite side {1, 2}: 0 needs 10; 1 and 2 start at 3 and 4; the longer per
  // interval is raised each time: span 2 (2/4 > 1/3) to 5, to 6 (2/6 = 1/3: tie, lower id
  // wins), then span 1 to 4: 4 + 6 = 10.
  const std::vector<int> minimum{10, 3, 4};
  const std::vector<double> length{3.0, 1.0, 2.0};
  const std::vector<SumConstraint> c{{{{{0}, {1, 2}}}}};
  const IntervalAssignment a = assign_intervals(minimum, length, c, {}, Deadline::never());
  EXPECT_TRUE(a.violated.empty());
  EXPECT_EQ(a.count[1] + a.count[2], 10);
  EXPECT_EQ(a.count[1], 4);
  EXPECT_EQ(a.count[2], 6);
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

TEST(IntervalAssignment, RejectsBadIndices) {
  EXPECT_THROW(assign_intervals({1}, {1}, {{{{{0}, {3}}}}}, {}, Deadline::never()), std::invalid_argument);
}

}  // namespace
}  // namespace sketchlift::quad
