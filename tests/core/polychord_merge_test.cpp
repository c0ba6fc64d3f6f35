#include "core/quad/polychord_merge.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/quad/interior_vertices.h"
#include "core/quad/polychord_layout.h"
#include "quad_test_shapes.h"

namespace sketchlift::quad {
namespace {

Segmentation breaks_at(std::vector<double> b) {
  Segmentation s;
  s.breaks = std::move(b);
  s.locked.assign(s.breaks.size(), 0);
  return s;
}

std::vector<int> matching(int n, const std::vector<std::array<int, 2>>& pairs) {
  std::vector<int> p(static_cast<size_t>(n), -1);
  for (const auto& [a, b] : pairs) { p[static_cast<size_t>(a)] = b; p[static_cast<size_t>(b)] = a; }
  return p;
}

/// A 3 x 1 rectangle (length 8) with both long sides cut in two at their midpoints:
/// segments 0, 1 bottom, 2 right, 3, 4 top, 5 left; pairs (0,4), (1,3), (2,5).
struct SplitRectangle {
  ClosedCurve curve = make_closed_curve(test::polygon2({{0, 0}, {3, 0}, {3, 1}, {0, 1}}));
  Segmentation seg = breaks_at({0, 1.5, 3, 4, 5.5, 7});
  std::vector<int> partner = matching(6, {{0, 4}, {1, 3}, {2, 5}});
  std::vector<Vec3> corners{{0, 0, 0}, {3, 0, 0}, {3, 1, 0}, {0, 1, 0}};
};

TEST(PolychordMerge, SplitRectangleSidesMergeIntoOnePatch) {
  const SplitRectangle r;
  // Before: two patches side by side.
  const auto before = embed_polychords(r.curve, r.seg, r.partner, InteriorVertexOptions{}, Deadline::never());
  ASSERT_TRUE(before);
  EXPECT_EQ(before->layout.quads.size(), 2u);

  const PolychordMerge m = merge_smooth_polychords(r.curve, r.seg, r.partner, r.corners);
  EXPECT_EQ(m.merges, 1);
  ASSERT_EQ(m.segmentation.size(), 4);
  EXPECT_EQ(m.segmentation.breaks, (std::vector<double>{0, 3, 4, 7}));
  EXPECT_EQ(m.partner, (std::vector<int>{2, 3, 0, 1}));
  EXPECT_EQ(m.segment_of, (std::vector<int>{0, 0, 1, 2, 2, 3}));
  const auto after = embed_polychords(r.curve, m.segmentation, m.partner, InteriorVertexOptions{}, Deadline::never());
  ASSERT_TRUE(after);
  EXPECT_EQ(after->layout.quads.size(), 1u);
  EXPECT_NEAR(after->quality.min, 1.0, 1e-12);  // the rectangle itself
}

TEST(PolychordMerge, MergeAcrossTheLoopStartRenumbersSegments) {
  // The same rectangle started at the bottom midpoint: the left bottom half is the last
  // segment and merges with segment 0 across arc position 0.
  const ClosedCurve curve = make_closed_curve(test::polygon2({{1.5, 0}, {3, 0}, {3, 1}, {0, 1}, {0, 0}}));
  // Segments: 0 (1.5,0)-(3,0), 1 right, 2 top right half, 3 top left half, 4 left, 5 (0,0)-(1.5,0).
  const Segmentation seg = breaks_at({0, 1.5, 2.5, 4, 5.5, 6.5});
  const std::vector<int> partner = matching(6, {{0, 2}, {5, 3}, {1, 4}});
  const std::vector<Vec3> corners{{0, 0, 0}, {3, 0, 0}, {3, 1, 0}, {0, 1, 0}};
  const PolychordMerge m = merge_smooth_polychords(curve, seg, partner, corners);
  EXPECT_EQ(m.merges, 1);
  EXPECT_EQ(m.segmentation.breaks, (std::vector<double>{1.5, 2.5, 5.5, 6.5}));
  EXPECT_EQ(m.segment_of, (std::vector<int>{3, 0, 1, 1, 2, 3}));
  EXPECT_EQ(m.partner, (std::vector<int>{2, 3, 0, 1}));
}

TEST(PolychordMerge, CallerCornersAreNeverMerged) {
  SplitRectangle r;
  r.corners.push_back({1.5, 0, 0});  // the bottom join is a network corner
  const PolychordMerge m = merge_smooth_polychords(r.curve, r.seg, r.partner, r.corners);
  EXPECT_EQ(m.merges, 0);
  EXPECT_EQ(m.segmentation.size(), 6);
  EXPECT_EQ(m.partner, r.partner);
}

TEST(PolychordMerge, LockedSegmentsAreNeverMerged) {
  SplitRectangle r;
  r.seg.locked[3] = 1;
  EXPECT_EQ(merge_smooth_polychords(r.curve, r.seg, r.partner, r.corners).merges, 0);
}

TEST(PolychordMerge, AThirtyDegreeKinkIsNotSmooth) {
  // Long sides bent by 29.9 deg at their midpoints: below the corner finder's 35 deg, so
  // no corner there, but above the 20 deg smoothness limit.
  const ClosedCurve curve =
      make_closed_curve(test::polygon2({{0, 0}, {1.5, -0.4}, {3, 0}, {3, 1}, {1.5, 1.4}, {0, 1}}));
  const double side = std::hypot(1.5, 0.4);
  const Segmentation seg = breaks_at({0, side, 2 * side, 2 * side + 1, 3 * side + 1, 4 * side + 1});
  const std::vector<int> partner = matching(6, {{0, 4}, {1, 3}, {2, 5}});
  const std::vector<Vec3> corners{{0, 0, 0}, {3, 0, 0}, {3, 1, 0}, {0, 1, 0}};
  EXPECT_EQ(merge_smooth_polychords(curve, seg, partner, corners).merges, 0);
  PolychordMergeOptions loose;
  loose.max_turn_deg = 40;
  EXPECT_EQ(merge_smooth_polychords(curve, seg, partner, corners, loose).merges, 1);
}

TEST(PolychordMerge, MergedSegmentsStayNearLinear) {
  // A circle in six 60 deg arcs, pairs (0,3), (1,5), (2,4): (1,5) and (2,4) are adjacent and
  // every join is smooth, but two arcs make a 120 deg arc (chord deviation 0.289 > 0.25).
  const ClosedCurve curve = make_closed_curve(test::circle(180));
  const double l = curve.length() / 6;
  const Segmentation seg = breaks_at({0, l, 2 * l, 3 * l, 4 * l, 5 * l});
  const std::vector<int> partner = matching(6, {{0, 3}, {1, 5}, {2, 4}});
  EXPECT_EQ(merge_smooth_polychords(curve, seg, partner, {}).merges, 0);
  PolychordMergeOptions loose;
  loose.max_chord_deviation = 0.3;
  const PolychordMerge m = merge_smooth_polychords(curve, seg, partner, {}, loose);
  EXPECT_EQ(m.merges, 1);
  EXPECT_EQ(m.segmentation.size(), 4);
}

TEST(PolychordMerge, ChainsOfParallelChordsMergeRepeatedly) {
  // A 4 x 1 rectangle with both long sides cut in three: (0,6), (1,5), (2,4) are parallel
  // neighbours, (3,7) the short sides; two merges leave the rectangle's four sides.
  const ClosedCurve curve = make_closed_curve(test::polygon2({{0, 0}, {4, 0}, {4, 1}, {0, 1}}));
  const Segmentation seg = breaks_at({0, 1, 3, 4, 5, 6, 8, 9});
  const std::vector<int> partner = matching(8, {{0, 6}, {1, 5}, {2, 4}, {3, 7}});
  const std::vector<Vec3> corners{{0, 0, 0}, {4, 0, 0}, {4, 1, 0}, {0, 1, 0}};
  const PolychordMerge m = merge_smooth_polychords(curve, seg, partner, corners);
  EXPECT_EQ(m.merges, 2);
  EXPECT_EQ(m.segmentation.breaks, (std::vector<double>{0, 4, 5, 9}));
  EXPECT_EQ(m.partner, (std::vector<int>{2, 3, 0, 1}));
}

TEST(PolychordMerge, DisabledChangesNothing) {
  const SplitRectangle r;
  PolychordMergeOptions off;
  off.enabled = false;
  const PolychordMerge m = merge_smooth_polychords(r.curve, r.seg, r.partner, r.corners, off);
  EXPECT_EQ(m.merges, 0);
  EXPECT_EQ(m.segmentation.breaks, r.seg.breaks);
}

}  // namespace
}  // namespace sketchlift::quad
