#include "core/quad/cycle_boundary.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "tests/core/quad_test_shapes.h"

namespace sketchlift::quad {
namespace {

using test::line;

CurveNetwork square() {
  CurveNetwork n;
  n.curves = {{"b", line({0, 0, 0}, {1, 0, 0}, 3)}, {"r", line({1, 0, 0}, {1, 1, 0}, 4)},
              {"t", line({0, 1, 0}, {1, 1, 0}, 5)}, {"l", line({0, 0, 0}, {0, 1, 0}, 2)}};
  n.cycles = {{{0, false}, {1, false}, {2, true}, {3, true}}};
  return n;
}

TEST(CycleBoundary, ConcatenatesCurvesWithProvenance) {
  const CurveNetwork n = square();
  const CycleBoundary b = cycle_boundary(n, 0, {1e-9});
  // Each curve contributes all but its last point: 2 + 3 + 4 + 1.
  ASSERT_EQ(b.points.size(), 10u);
  EXPECT_EQ(b.step_start, (std::vector<int>{0, 2, 5, 9}));
  EXPECT_DOUBLE_EQ(b.length, 4.0);
  // Sample 5 is the first of the reversed top: curve 2, its last point (1, 1, 0).
  EXPECT_EQ(b.curve[5], 2);
  EXPECT_EQ(b.curve_point[5], 4);
  EXPECT_EQ(b.points[5], Vec3(1, 1, 0));
  EXPECT_EQ(b.step[9], 3);
  EXPECT_EQ(b.curve_point[9], 1);  // reversed left starts at its point 1 = (0, 1, 0)
  EXPECT_DOUBLE_EQ(b.arc[5], 2.0);
  for (size_t k = 0; k < b.points.size(); ++k) {
    EXPECT_EQ(b.points[k], n.curves[static_cast<size_t>(b.curve[k])].points[static_cast<size_t>(b.curve_point[k])]);
  }
}

TEST(CycleBoundary, GapNamesTheCurvesAndTheStep) {
  CurveNetwork n = square();
  n.curves[1].points.back() = Vec3(1, 0.5, 0);
  try {
    cycle_boundary(n, 0, {1e-6});
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.where().at(0).pointer, "/cycles/0/2");
    EXPECT_STREQ(e.what(), "curve \"r\" does not meet curve \"t\" (gap 0.5)");
  }
}

TEST(CycleBoundary, ValidatesCurves) {
  CurveNetwork n = square();
  EXPECT_DOUBLE_EQ(validate_curves(n), std::sqrt(2.0));
  n.curves[2].points[3].z() = std::numeric_limits<double>::infinity();
  try {
    validate_curves(n);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.where().at(0).pointer, "/curves/2/points/3");
  }
  EXPECT_THROW(validate_curves(CurveNetwork{}), InvalidInput);
}

}  // namespace
}  // namespace sketchlift::quad
