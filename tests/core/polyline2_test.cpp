#include "core/geometry/polyline2.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/geometry/segment_index2.h"

namespace sketchlift::geometry {
namespace {

const Polyline2 kSquare = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};

TEST(Polyline2, ArcLengthsOpenAndClosed) {
  EXPECT_EQ(arc_lengths(kSquare), (std::vector<double>{0, 1, 2, 3}));
  EXPECT_EQ(arc_lengths(kSquare, true), (std::vector<double>{0, 1, 2, 3, 4}));
  EXPECT_DOUBLE_EQ(length(kSquare, true), 4.0);
}

TEST(Polyline2, PointAtWrapsWhenClosedAndClampsWhenOpen) {
  const auto open = arc_lengths(kSquare), closed = arc_lengths(kSquare, true);
  EXPECT_TRUE(point_at(kSquare, open, 1.5).isApprox(Vec2(1, 0.5)));
  EXPECT_TRUE(point_at(kSquare, open, 10).isApprox(Vec2(0, 1)));
  EXPECT_TRUE(point_at(kSquare, closed, 3.5, true).isApprox(Vec2(0, 0.5)));
  EXPECT_TRUE(point_at(kSquare, closed, 4.25, true).isApprox(Vec2(0.25, 0)));
}

TEST(Polyline2, ResampleSpacingAndTangents) {
  const Sampled s = resample({{0, 0}, {10, 0}}, 1.0);
  ASSERT_EQ(s.points.size(), 11u);
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    EXPECT_NEAR(s.points[i].x(), static_cast<double>(i), 1e-12);
    EXPECT_TRUE(s.tangents[i].isApprox(Vec2(1, 0)));
  }
  const Sampled c = resample(kSquare, 0.5, true);
  EXPECT_EQ(c.points.size(), 8u);  // closed: never repeats the first sample
}

TEST(Polyline2, ClosestPointOnClosingSegment) {
  const auto arc = arc_lengths(kSquare, true);
  const ClosestPoint c = closest_point(kSquare, arc, Vec2(-1, 0.5), true);
  EXPECT_NEAR(c.distance, 1.0, 1e-12);
  EXPECT_NEAR(c.s, 3.5, 1e-12);
  EXPECT_EQ(c.segment, 3);
}

TEST(Polyline2, RayAndSegmentIntersections) {
  auto h = ray_segment({0, 0}, {1, 0}, {2, -1}, {2, 1});
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t, 2.0, 1e-12);
  EXPECT_NEAR(h->u, 0.5, 1e-12);
  EXPECT_FALSE(ray_segment({0, 0}, {-1, 0}, {2, -1}, {2, 1}));
  auto x = segment_segment({0, 0}, {2, 2}, {0, 2}, {2, 0});
  ASSERT_TRUE(x);
  EXPECT_NEAR(x->first, 0.5, 1e-12);
  EXPECT_FALSE(segment_segment({0, 0}, {1, 0}, {0, 1}, {1, 1}));
}

TEST(Polyline2, TurningAngleSign) {
  EXPECT_NEAR(turning_angle({1, 0}, {0, 1}), std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(turning_angle({1, 0}, {0, -1}), -std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(angle_between({1, 0}, {-1, 0}), std::numbers::pi, 1e-12);
}

TEST(SegmentIndex2, RayHitsEveryCrossedStrokeInOrder) {
  // Ten vertical strokes at x = 1..10; a ray along +x from the origin meets all of them.
  std::vector<Polyline2> lines;
  for (int i = 1; i <= 10; ++i) lines.push_back({{double(i), -1}, {double(i), 0.3}, {double(i), 1}});
  const SegmentIndex2 index(lines, std::vector<bool>(lines.size(), false));
  const auto hits = index.ray_hits({0, 0}, {1, 0}, 100);
  ASSERT_EQ(hits.size(), 10u);
  for (std::size_t i = 0; i < hits.size(); ++i) {
    EXPECT_EQ(hits[i].polyline, static_cast<int>(i));
    EXPECT_NEAR(hits[i].t, double(i + 1), 1e-12);
    EXPECT_NEAR(hits[i].s, 1.0, 1e-12);
  }
  EXPECT_EQ(index.ray_hits({0, 0}, {1, 0}, 5.5).size(), 5u);
  EXPECT_TRUE(index.ray_hits({0, 0}, {-1, 0}, 100).empty());
  // From far outside the grid.
  EXPECT_EQ(index.ray_hits({-1000, 0}, {1, 0}, 2000).size(), 10u);
}

/// Twenty open circles of 50 segments, growing and moving along a diagonal.
std::vector<Polyline2> twenty_circles() {
  std::vector<Polyline2> lines;
  for (int k = 0; k < 20; ++k) {
    Polyline2 l;
    for (int i = 0; i <= 50; ++i) {
      const double a = 2 * std::numbers::pi * i / 50;
      l.push_back(Vec2(k * 3.0, k * 1.0) + (1 + 0.1 * k) * Vec2(std::cos(a), std::sin(a)));
    }
    lines.push_back(l);
  }
  return lines;
}

TEST(SegmentIndex2, NearestMatchesBruteForce) {
  const std::vector<Polyline2> lines = twenty_circles();
  const SegmentIndex2 index(lines, std::vector<bool>(lines.size(), false));
  for (int q = 0; q < 50; ++q) {
    const Vec2 p(q * 1.3 - 5, std::sin(q) * 5 + 8);
    double best = 1e300;
    for (const auto& l : lines) best = std::min(best, closest_point(l, arc_lengths(l), p).distance);
    const PolylineHit h = index.nearest(p, 1e3);
    ASSERT_GE(h.polyline, 0);
    EXPECT_NEAR(h.t, best, 1e-9);
    EXPECT_NEAR((h.point - p).norm(), best, 1e-9);
  }
}

TEST(SegmentIndex2, RayCrossesExactlyWhenRayHitsFindsAHit) {
  // Twenty circles of 50 segments; 2000 rays of every direction and length, some starting
  // outside the grid: ray_crosses answers !ray_hits(...).empty() every time.
  const std::vector<Polyline2> lines = twenty_circles();
  const SegmentIndex2 index(lines, std::vector<bool>(lines.size(), false));
  int crossing = 0;
  for (int q = 0; q < 2000; ++q) {
    const Vec2 o(std::fmod(q * 0.37, 70.0) - 5, std::fmod(q * 0.71, 30.0) - 5);
    const double a = q * 2.399963;
    const Vec2 d(std::cos(a), std::sin(a));
    const double length = 0.2 + std::fmod(q * 0.53, 12.0);
    const bool hit = !index.ray_hits(o, d, length).empty();
    EXPECT_EQ(index.ray_crosses(o, d, length), hit) << "ray " << q;
    crossing += hit ? 1 : 0;
  }
  EXPECT_GT(crossing, 200);
  EXPECT_LT(crossing, 1800);
}

}  // namespace
}  // namespace sketchlift::geometry
