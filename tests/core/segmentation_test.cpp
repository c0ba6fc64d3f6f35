#include "core/quad/segmentation.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "quad_test_shapes.h"

namespace sketchlift::quad {
namespace {

using test::polygon2;

TEST(Segmentation, SquareHasFourSegmentsAtItsCorners) {
  const ClosedCurve c = make_closed_curve(polygon2({{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  const Segmentation s = initial_segmentation(c, {});
  ASSERT_EQ(s.size(), 4);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(s.start(k), k * 1.0, 1e-9);
}

TEST(Segmentation, LShapeHasSixSegments) {
  const ClosedCurve c =
      make_closed_curve(polygon2({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}));
  EXPECT_EQ(initial_segmentation(c, {}).size(), 6);
}

TEST(Segmentation, TriangleHasThree) {
  const ClosedCurve c = make_closed_curve(test::regular_polygon(3));
  EXPECT_EQ(initial_segmentation(c, {}).size(), 3);
}

TEST(Segmentation, CircleWithoutCornersGetsFourNearLinearArcs) {
  const ClosedCurve c = make_closed_curve(test::circle(160));
  const Segmentation s = initial_segmentation(c, {});
  ASSERT_EQ(s.size(), 4);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(s.length_of(k, c.length()), c.length() / 4, 0.05);
}

TEST(Segmentation, SemicircleArcIsSplitToBeNearItsChord) {
  // A "D": a straight side plus a half circle; the half circle is cut once (into quarters).
  Polyline3 d;
  for (int k = 0; k <= 40; ++k) d.emplace_back(0, -1 + 2.0 * k / 40, 0);
  for (int k = 1; k < 80; ++k) {
    const double a = std::numbers::pi / 2 - std::numbers::pi * k / 80;
    d.emplace_back(std::cos(a), std::sin(a), 0);
  }
  std::reverse(d.begin(), d.end());
  const ClosedCurve c = make_closed_curve(d);
  const Segmentation s = initial_segmentation(c, {});
  EXPECT_EQ(s.size(), 3);
}

TEST(Segmentation, SplitKeepsOrderAndLocks) {
  Segmentation s;
  s.breaks = {0, 1, 2, 3};
  s.locked = {0, 1, 0, 0};
  const Segmentation t = split_segment(s, 1, 1.5, 4);
  EXPECT_EQ(t.breaks, (std::vector<double>{0, 1, 1.5, 2, 3}));
  EXPECT_EQ(t.locked, (std::vector<char>{0, 1, 1, 0, 0}));
  const Segmentation w = split_segment(s, 3, 3.5, 4);
  EXPECT_EQ(w.size(), 5);
  EXPECT_NEAR(w.end(4, 4), 4, 1e-12);
}

TEST(ClosedCurve, RejectsTooFewPoints) {
  EXPECT_THROW(make_closed_curve({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 0)}), InvalidInput);
}

TEST(ClosedCurve, PiecesLieOnTheInput) {
  const ClosedCurve c = make_closed_curve(polygon2({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 0.5));
  const Polyline3 p = c.piece(0.75, 2.25);
  ASSERT_EQ(p.size(), 5u);  // 0.75, 1.0 (corner), 1.5, 2.0 (corner), 2.25
  EXPECT_NEAR((p[1] - Vec3(1, 0, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((p.back() - Vec3(0.75, 1, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR(c.diameter(), std::sqrt(2.0), 1e-9);
}

}  // namespace
}  // namespace sketchlift::quad
