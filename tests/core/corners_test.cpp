#include "core/quad/corners.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace sketchlift::quad {
namespace {

/// Closed polygon through `corners`, each edge sampled with `per_edge` points, with uniform
/// noise of amplitude `noise` (fixed seed) added off the corners.
Polyline3 polygon(const std::vector<Vec3>& corners, int per_edge, double noise, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-noise, noise);
  Polyline3 out;
  for (size_t c = 0; c < corners.size(); ++c) {
    const Vec3& a = corners[c];
    const Vec3& b = corners[(c + 1) % corners.size()];
    for (int k = 0; k < per_edge; ++k) {
      Vec3 p = a + (b - a) * (static_cast<double>(k) / per_edge);
      if (k > 0) p += Vec3(d(rng), d(rng), d(rng));
      out.push_back(p);
    }
  }
  return out;
}

TEST(Corners, NoisyDenseSquareHasFourCornersAtItsCorners) {
  const std::vector<Vec3> sq{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const Polyline3 loop = polygon(sq, 500, 1e-3);
  const Corners c = find_corners(loop, {}, CornerOptions{});
  ASSERT_EQ(c.samples.size(), 4u);
  for (size_t k = 0; k < 4; ++k) {
    // Sample k*500 is corner k exactly; found corners are within 2% of a side of it.
    EXPECT_LT((loop[static_cast<size_t>(c.samples[k])] - sq[k]).norm(), 0.02) << k;
    EXPECT_GT(c.turn_deg[k], 70.0);
  }
}

TEST(Corners, CircleHasNone) {
  Polyline3 loop;
  for (int k = 0; k < 2000; ++k) {
    const double t = 2 * std::numbers::pi * k / 2000;
    loop.emplace_back(std::cos(t), std::sin(t), 0.0);
  }
  EXPECT_TRUE(find_corners(loop, {}, CornerOptions{}).samples.empty());
  // A coarse circle too (64 points: 5.6 deg per vertex).
  Polyline3 coarse;
  for (int k = 0; k < 64; ++k) coarse.emplace_back(std::cos(k * std::numbers::pi / 32), std::sin(k * std::numbers::pi / 32), 0.0);
  EXPECT_TRUE(find_corners(coarse, {}, CornerOptions{}).samples.empty());
}

TEST(Corners, LShapeHasSixIncludingTheReflexOne) {
  const std::vector<Vec3> l{{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
  const Polyline3 loop = polygon(l, 200, 5e-4);
  const Corners c = find_corners(loop, {}, CornerOptions{});
  ASSERT_EQ(c.samples.size(), 6u);
  for (size_t k = 0; k < 6; ++k) EXPECT_LT((loop[static_cast<size_t>(c.samples[k])] - l[k]).norm(), 0.03) << k;
}

TEST(Corners, SmoothJoinIsNotACornerButATurningJoinIs) {
  // A circle split into 4 curves at smooth joins: still no corner.
  Polyline3 circle;
  for (int k = 0; k < 400; ++k) circle.emplace_back(std::cos(k * std::numbers::pi / 200), std::sin(k * std::numbers::pi / 200), 0.0);
  EXPECT_TRUE(find_corners(circle, {0, 100, 200, 300}, CornerOptions{}).samples.empty());
  // A half-disc: the two joins where the diameter meets the arc turn by 90 degrees.
  Polyline3 half;
  for (int k = 0; k < 200; ++k) half.emplace_back(std::cos(k * std::numbers::pi / 200), std::sin(k * std::numbers::pi / 200), 0.0);
  for (int k = 0; k < 100; ++k) half.emplace_back(-1.0 + 2.0 * k / 100, 0.0, 0.0);
  const Corners c = find_corners(half, {0, 200}, CornerOptions{});
  ASSERT_EQ(c.samples.size(), 2u);
  EXPECT_EQ(c.samples[0], 0);
  EXPECT_EQ(c.samples[1], 200);
}

TEST(Corners, ThinRectangleOfFourCurvesKeepsAllFourCorners) {
  // 100 x 1: the loop-relative window (4.04) is longer than the short sides; the joins
  // still give the four corners.
  const Polyline3 loop = polygon({{0, 0, 0}, {100, 0, 0}, {100, 1, 0}, {0, 1, 0}}, 50, 0);
  const Corners c = find_corners(loop, {0, 50, 100, 150}, CornerOptions{});
  EXPECT_EQ(c.samples, (std::vector<int>{0, 50, 100, 150}));
}

TEST(Corners, CoarselySampledLoopGetsOneCornerPerCorner) {
  // A unit square with 4 samples per side (16 samples; the size of a small face of a
  // densely sketched network), the sample after each corner kinked outward by 0.1 so it
  // also turns by > 35 deg (as sketched strokes do next to a junction). 2% of the loop
  // (0.08) is below one sample spacing (0.25): without the spacing floor the kinks escape
  // the suppression and become corners too (segments one sample long).
  const std::vector<Vec3> sq{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  Polyline3 loop;
  for (size_t c = 0; c < 4; ++c) {
    const Vec3 a = sq[c], b = sq[(c + 1) % 4];
    const Vec3 out = (a + b - sq[(c + 2) % 4] - sq[(c + 3) % 4]).normalized();
    for (int k = 0; k < 4; ++k) loop.push_back(a + (b - a) * (0.25 * k) + Vec3((k == 1 ? 0.1 : 0.0) * out));
  }
  const Corners c = find_corners(loop, {}, CornerOptions{});
  EXPECT_EQ(c.samples, (std::vector<int>{0, 4, 8, 12}));
  CornerOptions no_floor;
  no_floor.min_window_spacings = 0;
  EXPECT_GT(find_corners(loop, {}, no_floor).samples.size(), 4u);
}

TEST(Corners, FourPointSquareKeepsItsFourCorners) {
  // The spacing floor is capped at a tenth of the loop: a bare square polygon's corners are
  // its vertices.
  const Polyline3 square{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  EXPECT_EQ(find_corners(square, {}, CornerOptions{}).samples, (std::vector<int>{0, 1, 2, 3}));
}

TEST(Corners, TurningAngleOfASquareCornerIsNinety) {
  const Polyline3 loop = polygon({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, 10, 0);
  const std::vector<double> t = turning_angles(loop, 0.05);
  EXPECT_NEAR(t[0], 90.0, 1e-9);
  EXPECT_NEAR(t[5], 0.0, 1e-9);
}

}  // namespace
}  // namespace sketchlift::quad
