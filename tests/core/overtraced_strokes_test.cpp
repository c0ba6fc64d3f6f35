#include "core/quad/overtraced_strokes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/deadline.h"
#include "core/quad/find_cycles.h"

namespace sketchlift::quad {
namespace {

/// A straight stroke from a to b with samples every `step` (0.01: the sketch spacing here).
Curve stroke(const std::string& id, const Vec3& a, const Vec3& b, double step = 0.01) {
  const int n = std::max(1, static_cast<int>(std::lround((b - a).norm() / step)));
  Curve c{id, {}};
  for (int i = 0; i <= n; ++i) c.points.push_back(a + (b - a) * (static_cast<double>(i) / n));
  return c;
}

/// Two unit squares side by side, [0,2] x [0,1], as top, bottom, left and right strokes and a
/// middle stroke at x = 1; `twice` adds the middle stroke drawn again at x = 1 + offset.
CurveNetwork two_squares(bool twice, double offset) {
  CurveNetwork net;
  net.curves.push_back(stroke("bottom", {0, 0, 0}, {2, 0, 0}));
  net.curves.push_back(stroke("right", {2, 0, 0}, {2, 1, 0}));
  net.curves.push_back(stroke("top", {2, 1, 0}, {0, 1, 0}));
  net.curves.push_back(stroke("left", {0, 1, 0}, {0, 0, 0}));
  net.curves.push_back(stroke("middle", {1, 0, 0}, {1, 1, 0}));
  if (twice) net.curves.push_back(stroke("again", {1 + offset, 1, 0}, {1 + offset, 0, 0}, 0.0093));
  return net;
}

int thin_faces(const CycleSearch& s) {
  return static_cast<int>(std::count_if(s.left_out.begin(), s.left_out.end(),
                                        [](const LeftOutFace& f) { return f.reason == "thinner than min_width"; }));
}

TEST(OvertracedStrokes, AStrokeDrawnTwiceBecomesOneAtTheMidline) {
  // The middle stroke drawn again 0.6 spacings away, the other way and with other samples:
  // one run, the second stroke is gone, the first lies on the midline between the two.
  CurveNetwork net = two_squares(true, 0.006);
  const OvertraceResult r = consolidate_overtraced_strokes(net, {});
  EXPECT_EQ(r.merged_runs, 1);
  EXPECT_NEAR(r.distance, 0.006, 1e-9);
  ASSERT_EQ(net.curves.size(), 5u);
  const Curve& middle = net.curves[4];
  EXPECT_EQ(middle.id, "middle");
  for (std::size_t i = 1; i + 1 < middle.points.size(); ++i) EXPECT_NEAR(middle.points[i].x(), 1.003, 1e-9) << i;
  // The strokes that meet it at right angles are untouched.
  for (std::size_t c = 0; c < 4; ++c) EXPECT_EQ(net.curves[c].points, two_squares(false, 0).curves[c].points) << c;
}

TEST(OvertracedStrokes, FindCyclesKeepsTheTwoFacesAndNoSliver) {
  // Without consolidation the doubled stroke bounds a sliver face between its two copies;
  // with it, the network is the clean one: two faces, each with the middle stroke.
  const CurveNetwork net = two_squares(true, 0.006);
  FindCyclesOptions off;
  off.overtrace_spacings = 0;
  const CycleSearch before = find_cycles(net, off, Deadline(10));
  EXPECT_GE(thin_faces(before), 1);
  const CycleSearch after = find_cycles(net, {}, Deadline(10));
  EXPECT_EQ(after.consolidated_runs, 1);
  EXPECT_EQ(thin_faces(after), 0);
  ASSERT_EQ(after.network.cycles.size(), 2u);
  for (const Cycle& c : after.network.cycles) EXPECT_EQ(c.size(), 4u);
}

TEST(OvertracedStrokes, ARunAlongPartOfAStrokeKeepsTheRest) {
  // The top of a unit square drawn again from x = 0.3 by the stroke that then turns down as
  // the right side: the run goes, the right side stays and starts on the top stroke.
  CurveNetwork net;
  net.curves.push_back(stroke("top", {0, 1, 0}, {1, 1, 0}));
  Curve hook = stroke("hook", {0.3, 1.005, 0}, {1.005, 1.005, 0});
  const Curve down = stroke("down", {1.005, 1.005, 0}, {1.005, 0, 0});
  hook.points.insert(hook.points.end(), down.points.begin() + 1, down.points.end());
  net.curves.push_back(hook);
  net.curves.push_back(stroke("bottom", {1.005, 0, 0}, {0, 0, 0}));
  net.curves.push_back(stroke("left", {0, 0, 0}, {0, 1, 0}));
  CurveNetwork merged = net;
  const OvertraceResult r = consolidate_overtraced_strokes(merged, {});
  EXPECT_EQ(r.merged_runs, 1);
  ASSERT_EQ(merged.curves.size(), 4u);
  const Polyline3& rest = merged.curves[1].points;
  EXPECT_EQ(merged.curves[1].id, "hook");
  EXPECT_NEAR(rest.back().y(), 0, 1e-12);  // what is left runs down the right side
  const Polyline3& top = merged.curves[0].points;
  EXPECT_TRUE(std::find(top.begin(), top.end(), rest.front()) != top.end());  // from a top sample
  const CycleSearch s = find_cycles(net, {}, Deadline(10));
  EXPECT_EQ(s.network.cycles.size(), 1u);
  EXPECT_EQ(thin_faces(s), 0);
}

TEST(OvertracedStrokes, AHairpinStrokeBecomesOneStrokeToItsTip) {
  // The top of a unit square drawn out to the corner and back to x = 0.3, 0.6 spacings
  // above itself: one stroke from (0, 1) to the tip at the corner remains.
  CurveNetwork net;
  Curve top = stroke("top", {0, 1, 0}, {1, 1, 0});
  const Curve back = stroke("back", {1, 1.006, 0}, {0.3, 1.006, 0});
  top.points.insert(top.points.end(), back.points.begin(), back.points.end());
  net.curves.push_back(top);
  net.curves.push_back(stroke("right", {1, 1, 0}, {1, 0, 0}));
  net.curves.push_back(stroke("bottom", {1, 0, 0}, {0, 0, 0}));
  net.curves.push_back(stroke("left", {0, 0, 0}, {0, 1, 0}));
  CurveNetwork merged = net;
  EXPECT_EQ(consolidate_overtraced_strokes(merged, {}).merged_runs, 1);
  ASSERT_EQ(merged.curves.size(), 4u);
  const Polyline3& p = merged.curves[0].points;
  EXPECT_EQ(p.front(), Vec3(0, 1, 0));
  EXPECT_NEAR(p.back().x(), 1, 1e-9);  // the tip, where the stroke turned round
  for (std::size_t i = 1; i < p.size(); ++i) EXPECT_GT(p[i].x(), p[i - 1].x() - 1e-12) << i;  // never turns back
  const CycleSearch s = find_cycles(net, {}, Deadline(10));
  EXPECT_EQ(s.consolidated_runs, 1);
  EXPECT_EQ(s.network.cycles.size(), 1u);
  EXPECT_EQ(thin_faces(s), 0);
}

TEST(OvertracedStrokes, CrossingsAndDistinctStrokesAreLeftAlone) {
  // Strokes crossing at 30 degrees, and parallel strokes 3 spacings apart, are not over-traces.
  CurveNetwork cross;
  cross.curves.push_back(stroke("a", {0, 0, 0}, {1, 0, 0}));
  cross.curves.push_back(stroke("b", {0, -0.2887, 0}, {1, 0.2887, 0}));
  EXPECT_EQ(consolidate_overtraced_strokes(cross, {}).merged_runs, 0);
  CurveNetwork apart = two_squares(true, 0.03);
  EXPECT_EQ(consolidate_overtraced_strokes(apart, {}).merged_runs, 0);
  EXPECT_EQ(apart.curves.size(), 6u);
  OvertraceOptions off;
  off.spacings = 0;
  CurveNetwork doubled = two_squares(true, 0.006);
  EXPECT_EQ(consolidate_overtraced_strokes(doubled, off).merged_runs, 0);
}

}  // namespace
}  // namespace sketchlift::quad
