#include "core/quad/matching_cost.h"

#include <gtest/gtest.h>

#include <vector>

#include "core/quad/stable_matching.h"
#include "quad_test_shapes.h"

namespace sketchlift::quad {
namespace {

struct Matched {
  Eigen::MatrixXd cost;
  StableMatching matching;
};

/// Initial directions, match, one dominant-pair update, match again (as the refinement does).
Matched match(const Polyline3& loop) {
  const ClosedCurve c = make_closed_curve(loop);
  const Segmentation seg = initial_segmentation(c, {});
  const auto shapes = segment_shapes(c, seg);
  auto t = initial_bridge_directions(shapes);
  Eigen::MatrixXd cost = matching_costs(shapes, t, c.diameter());
  StableMatching m = stable_matching(cost);
  t = update_bridge_directions(shapes, t, m.partner, cost);
  cost = matching_costs(shapes, t, c.diameter());
  return {cost, stable_matching(cost)};
}

TEST(MatchingCost, SquarePairsOppositeSides) {
  const Matched m = match(test::polygon2({{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  EXPECT_EQ(m.matching.partner, (std::vector<int>{2, 3, 0, 1}));
  EXPECT_LT(m.cost(0, 2), 0.15);                 // dominant
  EXPECT_GT(m.cost(0, 1), 2 * m.cost(0, 2));     // adjacent sides are poor matches
  EXPECT_NEAR((m.cost - m.cost.transpose()).norm(), 0, 1e-12);
}

TEST(MatchingCost, SquareTermsHaveTheirKnownValues) {
  const ClosedCurve c = make_closed_curve(test::polygon2({{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  const auto shapes = segment_shapes(c, initial_segmentation(c, {}));
  const auto t = initial_bridge_directions(shapes);
  // Bottom's neighbours both run up from its ends: t_0 = +y; its inside normal too.
  EXPECT_NEAR((t[0] - Vec3(0, 1, 0)).norm(), 0, 1e-9);
  EXPECT_NEAR((shapes[0].normal - Vec3(0, 1, 0)).norm(), 0, 1e-9);
  EXPECT_NEAR(interior_angle(shapes[0], shapes[1]), std::numbers::pi / 2, 1e-9);
  EXPECT_NEAR(bridge_curvature(shapes[0], t[0], shapes[2], t[2]), 0, 1e-9);
  EXPECT_NEAR(segment_similarity(shapes[0], shapes[2], c.diameter()), 0, 1e-9);
  const Eigen::MatrixXd cost = matching_costs(shapes, t, c.diameter());
  EXPECT_NEAR(cost(0, 2), 0.1 * 1 / std::sqrt(2.0), 1e-6);  // only the distance term remains
}

TEST(MatchingCost, SimilarityGrowsWithLengthDifference) {
  const ClosedCurve c = make_closed_curve(test::polygon2({{0, 0}, {3, 0}, {3, 1}, {0, 1}}));
  const auto s = segment_shapes(c, initial_segmentation(c, {}));
  const double d = c.diameter();
  EXPECT_NEAR(segment_similarity(s[0], s[1], d), 0.5 * 2 / d, 1e-6);  // both straight
}

TEST(MatchingCost, RectangularHexagonGetsTheRegularLayoutPairs) {
  // Two long parallel sides and a shallow chevron at each end (Fig. 3.14 e/f): the long
  // sides pair, and the chevron halves pair across (lower with lower, upper with upper).
  const Matched m = match(test::polygon2({{0, 0}, {3, 0}, {3.4, 0.5}, {3, 1}, {0, 1}, {-0.4, 0.5}}));
  EXPECT_EQ(m.matching.partner, (std::vector<int>{3, 5, 4, 0, 2, 1}));
}

TEST(MatchingCost, SaddleBoundaryPairsOppositeSides) {
  const Matched m = match(test::mapped_square([](double u, double v) {
    return Vec3(u, v, 0.5 * (u - 0.5) * (v - 0.5) * 4);
  }));
  EXPECT_EQ(m.matching.partner, (std::vector<int>{2, 3, 0, 1}));
}

TEST(MatchingCost, CylinderPieceBoundaryPairsOppositeSides) {
  const Matched m = match(test::mapped_square([](double u, double v) {
    const double a = (u - 0.5) * 2.0;  // 115 degrees of a unit cylinder
    return Vec3(std::sin(a), 1.5 * v, std::cos(a));
  }));
  EXPECT_EQ(m.matching.partner, (std::vector<int>{2, 3, 0, 1}));
}

/// An L on a saddle split into eight segments, then one segment split again (a refinement
/// candidate), then the eight again: what the refinement's cache sees.
struct SaddleLSegmentations {
  ClosedCurve curve;
  std::vector<Segmentation> in_turn;
  SaddleLSegmentations() {
    Polyline3 loop = test::polygon2({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
    for (Vec3& p : loop) p.z() = 0.2 * (p.x() * p.x() - p.y() * p.y());
    curve = make_closed_curve(loop);
    Segmentation seg;
    for (int k = 0; k < 8; ++k) seg.breaks.push_back(curve.length() * k / 8.0);
    seg.locked.assign(8, 0);
    in_turn = {seg, split_segment(seg, 3, curve.length() * 3.5 / 8, curve.length()), seg};
  }
};

TEST(MatchingCost, CachedCostsEqualFreshOnesAndHandBuiltShapesTheirOwn) {
  // The cache serves the unchanged pairs, bit for bit.
  const SaddleLSegmentations l;
  const ClosedCurve& c = l.curve;
  PairTermCache cache;
  for (const Segmentation& s : l.in_turn) {
    const auto shapes = segment_shapes(c, s);
    const auto t = initial_bridge_directions(shapes);
    const Eigen::MatrixXd fresh = matching_costs(shapes, t, c.diameter());
    const Eigen::MatrixXd cached = matching_costs(shapes, t, c.diameter(), {}, &cache);
    EXPECT_TRUE(cached == fresh);
    // Shapes without their columns and ball runs (built by hand) compute them on the fly.
    auto bare = shapes;
    for (SegmentShape& b : bare) {
      b.columns = {};
      b.runs = {};
    }
    EXPECT_TRUE(matching_costs(bare, t, c.diameter()) == fresh);
  }
  EXPECT_EQ(cache.rest.size(), 28u + 15u);  // 8 choose 2, then the 2 x 7 + 1 pairs of the two halves
}

TEST(MatchingCost, CachedShapesEqualFreshOnes) {
  // Shapes served from the cache are the fresh ones bit for bit.
  const SaddleLSegmentations l;
  const ClosedCurve& c = l.curve;
  PairTermCache cache;
  for (const Segmentation& s : l.in_turn) {
    const auto fresh = segment_shapes(c, s);
    const auto cached = segment_shapes(c, s, {}, &cache);
    ASSERT_EQ(cached.size(), fresh.size());
    for (size_t k = 0; k < fresh.size(); ++k) {
      EXPECT_TRUE(cached[k].samples == fresh[k].samples);
      EXPECT_TRUE(cached[k].plane_normal == fresh[k].plane_normal);
      EXPECT_TRUE(cached[k].normal == fresh[k].normal);
      EXPECT_TRUE(cached[k].centre == fresh[k].centre);
      EXPECT_EQ(cached[k].length, fresh[k].length);
    }
  }
  EXPECT_EQ(cache.shape.size(), 8u + 2u);  // the 8 segments, then the two halves of segment 3
  EXPECT_EQ(cache.plane.size(), 8u + 4u);  // then the planes of 2, both halves and 4
}

TEST(MatchingCost, OneWayDeviationsAreReusedWhenOneDirectionTurns) {
  Polyline3 loop = test::polygon2({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  for (Vec3& p : loop) p.z() = 0.2 * (p.x() * p.x() - p.y() * p.y());
  const ClosedCurve c = make_closed_curve(loop);
  Segmentation seg;
  for (int k = 0; k < 8; ++k) seg.breaks.push_back(c.length() * k / 8.0);
  seg.locked.assign(8, 0);
  PairTermCache cache;
  const auto shapes = segment_shapes(c, seg);
  auto t = initial_bridge_directions(shapes);
  const Eigen::MatrixXd first = matching_costs(shapes, t, c.diameter(), {}, &cache);
  EXPECT_EQ(cache.one_way.size(), 56u);  // both ways of the 28 pairs
  t[0] = Vec3(t[0] + 0.3 * shapes[0].normal).normalized();
  const Eigen::MatrixXd turned = matching_costs(shapes, t, c.diameter(), {}, &cache);
  EXPECT_EQ(cache.one_way.size(), 56u + 7u);  // only segment 0's own deviations are new
  EXPECT_TRUE(turned == matching_costs(shapes, t, c.diameter()));
  EXPECT_FALSE(turned == first);
}

}  // namespace
}  // namespace sketchlift::quad
