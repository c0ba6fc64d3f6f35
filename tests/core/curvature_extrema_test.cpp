#include "core/sketch/curvature_extrema.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace sketchlift::sketch {
namespace {

Polyline2 dense(const Polyline2& corners, int per_edge, bool closed) {
  Polyline2 out;
  const std::size_t n = corners.size(), edges = closed ? n : n - 1;
  for (std::size_t i = 0; i < edges; ++i)
    for (int k = 0; k < per_edge; ++k)
      out.push_back(corners[i] + (corners[(i + 1) % n] - corners[i]) * (double(k) / per_edge));
  if (!closed) out.push_back(corners.back());
  return out;
}

TEST(CurvatureExtrema, SquareHasFourRightAngledExtremaAtItsCorners) {
  const Polyline2 sq = dense({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, 20, true);
  const auto ex = curvature_extrema(sq, true, {.window = 1.0});
  ASSERT_EQ(ex.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(ex[static_cast<std::size_t>(k)].vertex, 20 * k);
    EXPECT_NEAR(std::abs(ex[static_cast<std::size_t>(k)].turn), std::numbers::pi / 2, 1e-9);
  }
  // Same orientation: all turn the same way.
  for (const auto& e : ex) EXPECT_GT(e.turn * ex[0].turn, 0.0);
}

TEST(CurvatureExtrema, ReflexCornerTurnsTheOtherWay) {
  // An L-shaped outline has one reflex corner among six.
  const Polyline2 l = dense({{0, 0}, {20, 0}, {20, 10}, {10, 10}, {10, 20}, {0, 20}}, 20, true);
  const auto ex = curvature_extrema(l, true, {.window = 1.0});
  ASSERT_EQ(ex.size(), 6u);
  int negative = 0;
  for (const auto& e : ex) negative += e.turn < 0;
  EXPECT_EQ(std::min(negative, 6 - negative), 1);
}

TEST(CurvatureExtrema, StraightLineAndCircleHaveNone) {
  EXPECT_TRUE(curvature_extrema(dense({{0, 0}, {100, 0}}, 100, false), false).empty());
  Polyline2 c;
  for (int i = 0; i < 400; ++i) {
    const double a = 2 * std::numbers::pi * i / 400;
    c.push_back(Vec2(std::cos(a), std::sin(a)) * 50);
  }
  // A circle turns evenly: far under 10 degrees over a 1%-of-diagonal window.
  EXPECT_TRUE(curvature_extrema(c, true).empty());
}

}  // namespace
}  // namespace sketchlift::sketch
