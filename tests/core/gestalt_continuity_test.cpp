#include "core/sketch/gestalt_continuity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace sketchlift::sketch {
namespace {

Vec2 dir(double degrees) {
  const double a = degrees * std::numbers::pi / 180.0;
  return {std::cos(a), std::sin(a)};
}

TEST(GestaltContinuity, CollinearEndsAreContinuous) {
  const ContinuityAngles a = continuity_angles({0, 0}, {1, 0}, {5, 0}, {-1, 0});
  EXPECT_NEAR(a.at_a, 0.0, 1e-9);
  EXPECT_NEAR(a.at_b, 0.0, 1e-9);
  EXPECT_TRUE(gestalt_continuous({0, 0}, {1, 0}, {5, 0}, {-1, 0}));
}

TEST(GestaltContinuity, EighteenDegreesIsTheThresholdOnEachAngle) {
  // End a leaves at 17 / 19 degrees off the chord; end b arrives along it.
  EXPECT_TRUE(gestalt_continuous({0, 0}, dir(17), {5, 0}, {-1, 0}));
  EXPECT_FALSE(gestalt_continuous({0, 0}, dir(19), {5, 0}, {-1, 0}));
  EXPECT_FALSE(gestalt_continuous({0, 0}, {1, 0}, {5, 0}, -dir(19)));
  // Both 15 degrees, on opposite sides (an S): each angle passes.
  const ContinuityAngles s = continuity_angles({0, 0}, dir(15), {5, 0}, -dir(-15));
  EXPECT_NEAR(s.at_a, 15.0, 1e-9);
  EXPECT_NEAR(s.at_b, 15.0, 1e-9);
}

TEST(GestaltContinuity, EndsPointingAwayAreNot) {
  EXPECT_FALSE(gestalt_continuous({0, 0}, {-1, 0}, {5, 0}, {-1, 0}));
}

TEST(GestaltContinuity, EndFrameLooksOutOfTheStroke) {
  const Polyline2 stroke = {{0, 0}, {1, 0}, {2, 0}, {3, 1}};
  const EndFrame start = end_frame(stroke, false, 1.0);
  EXPECT_TRUE(start.point.isApprox(Vec2(0, 0)));
  EXPECT_TRUE(start.outward.isApprox(Vec2(-1, 0)));
  const EndFrame end = end_frame(stroke, true, 0.5);
  EXPECT_TRUE(end.outward.isApprox(Vec2(1, 1).normalized()));
}

TEST(GestaltContinuity, BridgesCoverAllFourEndConfigurations) {
  // Four strokes of one horizontal line broken by three gaps, drawn with alternating
  // directions, so the gaps join end-start, end-end and start-start.
  Drawing d;
  d.strokes = {{{0, 0}, {10, 0}}, {{12, 0}, {20, 0}}, {{30, 0}, {22, 0}}, {{32, 0}, {40, 0}}};
  d.closed = {false, false, false, false};
  const auto bridges = gestalt_bridges(d);
  ASSERT_EQ(bridges.size(), 3u);
  std::vector<std::tuple<int, bool, int, bool>> got;
  for (const auto& b : bridges) got.emplace_back(b.a.stroke, b.a.at_end, b.b.stroke, b.b.at_end);
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, (std::vector<std::tuple<int, bool, int, bool>>{
                     {0, true, 1, false}, {1, true, 2, true}, {2, false, 3, false}}));
  for (const auto& b : bridges) EXPECT_NEAR(b.gap, 2.0, 1e-9);
}

TEST(GestaltContinuity, PerpendicularStrokesGetNoBridge) {
  Drawing d;
  d.strokes = {{{0, 0}, {10, 0}}, {{11, 1}, {11, 10}}};
  d.closed = {false, false};
  EXPECT_TRUE(gestalt_bridges(d).empty());
}

}  // namespace
}  // namespace sketchlift::sketch
