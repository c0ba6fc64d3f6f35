// Faces with holes (thesis 3.4): interior loops bridged into one cycle.
#include "core/quad/interior_loops.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/errors.h"
#include "core/quad/closed_curve.h"
#include "quad_test_shapes.h"

namespace sketchlift::quad {
namespace {

using test::polygon2;

double signed_area_z(const Polyline3& p) {
  double a = 0;
  for (size_t k = 0; k < p.size(); ++k) a += 0.5 * p[k].cross(p[(k + 1) % p.size()]).z();
  return a;
}

/// Every sample of the forward range (from, to) of `loop` lies on the straight segment a-b.
void expect_on_segment(const Polyline3& loop, std::array<int, 2> range, const Vec3& a, const Vec3& b) {
  const int n = static_cast<int>(loop.size());
  for (int k = range[0];; k = (k + 1) % n) {
    const Vec3& x = loop[static_cast<size_t>(k)];
    const double t = std::clamp((x - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    EXPECT_LT((a + t * (b - a) - x).norm(), 1e-12) << k;
    if (k == range[1]) break;
  }
}

TEST(InteriorLoops, BridgedLoopWalksOuterBridgeHoleBridge) {
  const Polyline3 outer = polygon2({{0, 0}, {3, 0}, {3, 3}, {0, 3}});
  const Polyline3 hole = polygon2({{1, 1}, {2, 1}, {2, 2}, {1, 2}});  // same orientation: reversed
  const BridgedLoop b = bridge_interior_loops(outer, {hole});
  ASSERT_EQ(b.bridges.size(), 1u);
  ASSERT_EQ(b.bridge_sides.size(), 2u);
  // Matched parallel sides 1 apart; the shortest bridge, centred on them, is 1 long.
  EXPECT_NEAR((b.bridges[0][0] - b.bridges[0][1]).norm(), 1.0, 1e-12);
  // Outer + hole samples, both bridge ends twice, the bridge's inner samples twice.
  const size_t inner = (b.loop.size() - outer.size() - hole.size() - 2) / 2;
  EXPECT_EQ(inner, 19u);  // 1 / 0.05 intervals
  EXPECT_EQ(b.loop.size(), outer.size() + hole.size() + 2 + 2 * inner);
  EXPECT_EQ(b.joins.size(), 4u);
  // The hole is walked against the outer loop: area = 9 - 1.
  EXPECT_NEAR(signed_area_z(b.loop), 8.0, 1e-9);
  // Both sides are the same straight segment, with the same samples in opposite order.
  expect_on_segment(b.loop, b.bridge_sides[0], b.bridges[0][0], b.bridges[0][1]);
  expect_on_segment(b.loop, b.bridge_sides[1], b.bridges[0][0], b.bridges[0][1]);
  const int n0 = b.bridge_sides[0][1] - b.bridge_sides[0][0];
  const int n1 = (b.bridge_sides[1][1] + static_cast<int>(b.loop.size()) - b.bridge_sides[1][0]) %
                 static_cast<int>(b.loop.size());
  ASSERT_EQ(n0, n1);
  for (int k = 0; k <= n0; ++k)
    EXPECT_EQ(b.loop[static_cast<size_t>(b.bridge_sides[0][0] + k)],
              b.loop[static_cast<size_t>((b.bridge_sides[1][1] - k + b.loop.size()) % b.loop.size())]);
}

TEST(InteriorLoops, TwoHolesBridgesCrossNoLoop) {
  const Polyline3 outer = polygon2({{0, 0}, {5, 0}, {5, 3}, {0, 3}});
  const Polyline3 h0 = polygon2({{1, 1}, {1, 2}, {2, 2}, {2, 1}});  // already opposite
  const Polyline3 h1 = polygon2({{3, 1}, {4, 1}, {4, 2}, {3, 2}});
  const BridgedLoop b = bridge_interior_loops(outer, {h0, h1});
  ASSERT_EQ(b.bridges.size(), 2u);
  EXPECT_EQ(b.bridge_sides.size(), 4u);
  EXPECT_EQ(b.joins.size(), 8u);
  EXPECT_NEAR(signed_area_z(b.loop), 15.0 - 2.0, 1e-9);
  // No bridge passes through a hole: every bridge sample is outside both squares' interiors.
  for (const auto& br : b.bridges)
    for (int k = 1; k < 20; ++k) {
      const Vec3 x = br[0] + (br[1] - br[0]) * (k / 20.0);
      for (double x0 : {1.0, 3.0})
        EXPECT_FALSE(x.x() > x0 + 1e-9 && x.x() < x0 + 1 - 1e-9 && x.y() > 1 + 1e-9 && x.y() < 2 - 1e-9)
            << x.transpose();
    }
}

TEST(InteriorLoops, LockedBridgeSidesStayOneSegmentEach) {
  const Polyline3 outer = polygon2({{0, 0}, {3, 0}, {3, 3}, {0, 3}});
  const Polyline3 hole = polygon2({{0.8, 1}, {1.8, 1}, {1.8, 2}, {0.8, 2}});
  const BridgedLoop b = bridge_interior_loops(outer, {hole});
  CycleLayoutOptions lo;
  lo.locked_segments = b.bridge_sides;
  const CycleLayout l = cycle_layout(b.loop, b.joins, lo, Deadline::never());
  const ClosedCurve c = make_closed_curve(b.loop);
  for (const auto& side : b.bridge_sides) {
    const double from = c.arc[static_cast<size_t>(side[0])];
    const double to = side[1] == 0 ? c.length() : c.arc[static_cast<size_t>(side[1])];
    int found = -1;
    for (int k = 0; k < l.segments(); ++k)
      if (std::abs(l.segmentation.start(k) - from) < 1e-9) found = k;
    ASSERT_GE(found, 0);
    EXPECT_EQ(l.segmentation.locked[static_cast<size_t>(found)], 1);
    EXPECT_NEAR(l.segmentation.end(found, c.length()), to, 1e-9);
  }
}

TEST(InteriorLoops, FoldedOrUnmatchedLayoutsAreRefusedNotReturned) {
  // Known limitation: these faces do not yet give a fold-free layout (docs/design/quad_holes.md);
  // the mesher says so instead of returning inverted quads.
  const Polyline3 outer = polygon2({{0, 0}, {3, 0}, {3, 3}, {0, 3}});
  EXPECT_THROW(quadrangulate_with_holes(outer, {polygon2({{0.8, 1}, {1.8, 1}, {1.8, 2}, {0.8, 2}})}, 0.1, {},
                                        Deadline::never()),
               Unsolvable);
  EXPECT_THROW(quadrangulate_with_holes(outer, {polygon2({{1, 1}, {2, 1}, {2, 2}, {1, 2}})}, 0.1, {},
                                        Deadline::never()),
               Unsolvable);
}

TEST(InteriorLoops, DegenerateHolesAreInvalidInput) {
  const Polyline3 outer = polygon2({{0, 0}, {3, 0}, {3, 3}, {0, 3}});
  EXPECT_THROW(bridge_interior_loops(outer, {Polyline3{{1, 1, 0}, {2, 1, 0}}}), InvalidInput);
  EXPECT_THROW(bridge_interior_loops(outer, {Polyline3{{1, 1, 0}, {2, 1, 0}, {3, 1, 0}}}), InvalidInput);
}

}  // namespace
}  // namespace sketchlift::quad
