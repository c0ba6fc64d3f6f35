#include "core/quad/segmentation_refinement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "quad_test_shapes.h"

namespace sketchlift::quad {
namespace {

Refinement refine(const Polyline3& loop) {
  const ClosedCurve c = make_closed_curve(loop);
  return refine_segmentation(c, initial_segmentation(c, {}), {}, Deadline::never());
}

std::set<std::pair<int, int>> pairs(const std::vector<int>& partner) {
  std::set<std::pair<int, int>> out;
  for (int i = 0; i < static_cast<int>(partner.size()); ++i)
    if (partner[i] > i) out.insert({i, partner[i]});
  return out;
}

TEST(SegmentationRefinement, SquareStaysFourSegments) {
  const Refinement r = refine(test::polygon2({{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  EXPECT_EQ(r.result.size(), 4);
  EXPECT_EQ(pairs(r.result.partner), (std::set<std::pair<int, int>>{{0, 2}, {1, 3}}));
}

TEST(SegmentationRefinement, TriangleEndsWithSixSegments) {
  const Refinement r = refine(test::regular_polygon(3));
  ASSERT_EQ(r.result.size(), 6);
  for (int p : r.result.partner) EXPECT_GE(p, 0);
}

TEST(SegmentationRefinement, TriangleHalvesPairAroundTheCentre) {
  // Halves 0a 0b 1a 1b 2a 2b: each second half pairs with the first half two sides on,
  // the three-patch layout with one interior vertex (thesis Fig. 3.10).
  const Refinement r = refine(test::regular_polygon(3));
  EXPECT_EQ(pairs(r.result.partner), (std::set<std::pair<int, int>>{{0, 3}, {1, 4}, {2, 5}}));
}

TEST(SegmentationRefinement, PentagonGetsTheFivePatchPairs) {
  const Refinement r = refine(test::regular_polygon(5));
  ASSERT_EQ(r.result.size(), 10);
  EXPECT_EQ(pairs(r.result.partner),
            (std::set<std::pair<int, int>>{{0, 7}, {1, 4}, {2, 9}, {3, 6}, {5, 8}}));
}

TEST(SegmentationRefinement, LShapeGetsTheDesignersThreePatchPairs) {
  // The long sides are cut where the arms meet; the corner square is crossed by the
  // chords bottom-left -> top and left-bottom -> right (thesis Fig. 3.14 g/h).
  const Refinement r = refine(test::polygon2({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}));
  ASSERT_EQ(r.result.size(), 8);
  for (int k = 0; k < 8; ++k) EXPECT_NEAR(r.result.segmentation.start(k), k, 1e-9);
  EXPECT_EQ(pairs(r.result.partner),
            (std::set<std::pair<int, int>>{{0, 5}, {1, 3}, {2, 7}, {4, 6}}));
}

TEST(SegmentationRefinement, RectangularHexagonKeepsItsRegularSixSegments) {
  const Refinement r = refine(test::polygon2({{0, 0}, {3, 0}, {3.4, 0.5}, {3, 1}, {0, 1}, {-0.4, 0.5}}));
  ASSERT_EQ(r.result.size(), 6);
  EXPECT_EQ(pairs(r.result.partner), (std::set<std::pair<int, int>>{{0, 3}, {1, 5}, {2, 4}}));
}

TEST(SegmentationRefinement, RegularHexagonStopsWhenEveryPairIsDominant) {
  // Opposite sides pair at c = 0.1 x 0.866 (straight bridges, equal sides: only the distance
  // term), below dom = 0.15: refinement stops at 6. Without the rule the thesis' drop test
  // accepts the halves (c = 0.0625, cost ratio 1.9 > 1.25): 12 segments round one vertex.
  const ClosedCurve c = make_closed_curve(test::regular_polygon(6));
  const Segmentation initial = initial_segmentation(c, {});
  const Refinement r = refine_segmentation(c, initial, {}, Deadline::never());
  ASSERT_EQ(r.result.size(), 6);
  EXPECT_EQ(pairs(r.result.partner), (std::set<std::pair<int, int>>{{0, 3}, {1, 4}, {2, 5}}));
  EXPECT_NEAR(r.result.worst, 0.1 * std::sqrt(3) / 2, 1e-3);
  RefinementOptions thesis_only;
  thesis_only.stop_when_all_dominant = false;
  const Refinement halved = refine_segmentation(c, initial, thesis_only, Deadline::never());
  EXPECT_EQ(halved.result.size(), 12);
  EXPECT_NEAR(halved.result.worst, 0.0625, 2e-3);
}

TEST(SegmentationRefinement, EvenCountAlwaysFullyMatched) {
  for (const Polyline3& loop :
       {test::regular_polygon(5), test::polygon2({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}),
        test::polygon2({{0, 0}, {2, 0}, {1.6, 1}})}) {
    const Refinement r = refine(loop);
    EXPECT_EQ(r.result.size() % 2, 0);
    for (int p : r.result.partner) EXPECT_GE(p, 0);
  }
}

TEST(SegmentationRefinement, DeadlineIsChecked) {
  const ClosedCurve c = make_closed_curve(test::regular_polygon(5));
  std::atomic<bool> cancel{true};
  EXPECT_THROW(refine_segmentation(c, initial_segmentation(c, {}), {}, Deadline(100, &cancel)),
               DeadlineExceeded);
}

}  // namespace
}  // namespace sketchlift::quad
