#include "core/sketch/junctions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace sketchlift::sketch {
namespace {

Drawing drawing(std::vector<Polyline2> strokes, std::vector<bool> closed = {}) {
  Drawing d;
  d.strokes = std::move(strokes);
  d.closed = closed.empty() ? std::vector<bool>(d.strokes.size(), false) : closed;
  return d;
}

Polyline2 circle(Vec2 c, double r, int n = 64) {
  Polyline2 p;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    p.push_back(c + r * Vec2(std::cos(a), std::sin(a)));
  }
  return p;
}

TEST(Junctions, StemEndingOnABarIsATJunction) {
  // An arm's outline (stem) ends on the body's outline (bar, a closed circle): occluded there.
  const Drawing d = drawing({circle({0, 0}, 10), {{30, 0.0}, {20, 0.0}, {10.05, 0.0}}}, {true, false});
  const Junctions j = find_junctions(d, {.tolerance = 0.5});
  ASSERT_EQ(j.t_junctions.size(), 1u);
  const TJunction& t = j.t_junctions[0];
  EXPECT_EQ(t.stem.stroke, 1);
  EXPECT_TRUE(t.stem.at_end);
  EXPECT_EQ(t.bar, 0);
  EXPECT_NEAR(t.point.x(), 10.0, 0.01);
  EXPECT_NEAR(t.distance, 0.05, 0.01);
  EXPECT_TRUE(j.end_joins.empty());
  EXPECT_TRUE(j.crossings.empty());
}

TEST(Junctions, EndsMeetingAreAJoinNotATJunction) {
  const Drawing d = drawing({{{0, 0}, {10, 0}}, {{10.1, 0.1}, {10, 10}}});
  const Junctions j = find_junctions(d, {.tolerance = 0.5});
  ASSERT_EQ(j.end_joins.size(), 1u);
  EXPECT_EQ(j.end_joins[0].a.stroke, 0);
  EXPECT_TRUE(j.end_joins[0].a.at_end);
  EXPECT_EQ(j.end_joins[0].b.stroke, 1);
  EXPECT_FALSE(j.end_joins[0].b.at_end);
  EXPECT_TRUE(j.t_junctions.empty());
}

TEST(Junctions, CrossingStrokesAreAnXJunction) {
  const Drawing d = drawing({{{0, 0}, {5, 5}, {10, 10}}, {{0, 10}, {10, 0}}});
  const Junctions j = find_junctions(d, {.tolerance = 0.2});
  ASSERT_EQ(j.crossings.size(), 1u);
  EXPECT_TRUE(j.crossings[0].point.isApprox(Vec2(5, 5), 1e-9));
  EXPECT_NEAR(j.crossings[0].a_s, std::hypot(5, 5), 1e-9);
  EXPECT_TRUE(j.t_junctions.empty());
}

TEST(Junctions, AStrokeAloneHasNoJunctions) {
  const Junctions j = find_junctions(drawing({{{0, 0}, {1, 0}, {2, 0.1}, {3, 0}}}));
  EXPECT_TRUE(j.t_junctions.empty());
  EXPECT_TRUE(j.end_joins.empty());
  EXPECT_TRUE(j.crossings.empty());
  EXPECT_GT(j.tolerance, 0.0);
}

TEST(Junctions, ManyTJunctionsScaleLinearly) {
  // A comb: 2000 teeth ending on one long bar; every tooth is one T-junction.
  std::vector<Polyline2> strokes = {{{0, 0}, {2000, 0}}};
  for (int i = 0; i < 2000; ++i) strokes.push_back({{i + 0.5, 5.0}, {i + 0.5, 0.01}});
  const Junctions j = find_junctions(drawing(strokes), {.tolerance = 0.1});
  EXPECT_EQ(j.t_junctions.size(), 2000u);
  for (const TJunction& t : j.t_junctions) EXPECT_EQ(t.bar, 0);
}

}  // namespace
}  // namespace sketchlift::sketch
