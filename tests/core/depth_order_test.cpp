// tests/core/depth_order_test.cpp — depth orders from T-junctions (thesis 5.7 "Joint
// Ordering", eq. 5.8) on a four-joint chain drawn as a torso with an arm across it.
#include "core/gesture/depth_order.h"

#include <gtest/gtest.h>

#include "tests/core/rig_fixtures.h"

namespace sketchlift::gesture {
namespace {

double coefficient(const DepthOrder& o, int node) {
  for (auto [n, c] : o.terms)
    if (n == node) return c;
  return 0.0;
}

/// The "torso" bone 0-1 is vertical at x = 100 (radius 40: outlines at x = 60 and 140); the
/// "arm" bone 2-3 is horizontal at y = 100 (radius 15: top outline at y = 85). The torso's
/// right outline (the stem) ends on the arm's top outline (the bar): the arm is in front.
struct TorsoAndArm {
  rig::Rig rig = testing::unit_chain(4);
  GestureSkeleton skeleton = gesture_skeleton(rig);
  std::vector<Vec2> embedding{Vec2(100, 0), Vec2(100, 200), Vec2(20, 100), Vec2(180, 100)};
  std::vector<double> radius{40, 40, 15, 15};
  Drawing drawing;
  sketch::Junctions junctions;
  double epsilon = 4.0;
  TorsoAndArm() {
    drawing.strokes = {{Vec2(140, 0), Vec2(140, 85)}, {Vec2(20, 85), Vec2(180, 85)}};
    drawing.closed = {false, false};
    sketch::TJunction t;
    t.stem = {0, true};
    t.bar = 1;
    t.bar_s = 120;
    t.point = Vec2(140, 85);
    junctions.t_junctions.push_back(t);
  }
};

TEST(DepthOrder, TheStemsPartIsTheBoneWhoseOutlineIsTheStem) {
  TorsoAndArm f;
  ASSERT_EQ(f.skeleton.nodes(), 4);
  const auto orders = depth_orders(f.junctions, f.drawing, f.skeleton, f.embedding, f.radius, f.epsilon);
  ASSERT_EQ(orders.size(), 1u);
  // The arm's bone lies nearer the stem's end (23 units) than the torso's (40), but the
  // stem is the torso's outline: the order is torso (behind) over arm (in front), read at
  // the probe 2 epsilon back along the stem (t = 77 / 200) and just past the bar (t = 0.75).
  const DepthOrder& o = orders[0];
  EXPECT_EQ(o.terms.size(), 4u);
  EXPECT_NEAR(coefficient(o, 1), 77.0 / 200.0, 1e-9);
  EXPECT_NEAR(coefficient(o, 0), 1.0 - 77.0 / 200.0, 1e-9);
  EXPECT_NEAR(coefficient(o, 3), -0.75, 1e-9);
  EXPECT_NEAR(coefficient(o, 2), -0.25, 1e-9);
  // Disjoint bones are ordered at their bone points (DepthOrderOptions::disjoint_radii = 0).
  EXPECT_EQ(o.margin, 0.0);
  DepthOrderOptions thesis;
  thesis.disjoint_radii = 1.0;  // eq. 5.8 with the full radii: R_back + R_front at the probes
  const auto full = depth_orders(f.junctions, f.drawing, f.skeleton, f.embedding, f.radius, f.epsilon, thesis);
  ASSERT_EQ(full.size(), 1u);
  EXPECT_NEAR(full[0].margin, 40.0 + 15.0, 1e-9);
}

TEST(DepthOrder, AnAmbiguousStemGivesNoOrder) {
  TorsoAndArm f;
  // The arm moved up to y = 62: its lower outline (y = 77) runs through the stem's probe
  // (140, 77) as the torso's does, so the stem's part is not known.
  f.embedding[2] = Vec2(20, 62);
  f.embedding[3] = Vec2(180, 62);
  const auto orders = depth_orders(f.junctions, f.drawing, f.skeleton, f.embedding, f.radius, f.epsilon);
  EXPECT_TRUE(orders.empty());
  DepthOrderOptions keep;
  keep.ambiguity = 0.0;
  EXPECT_EQ(depth_orders(f.junctions, f.drawing, f.skeleton, f.embedding, f.radius, f.epsilon, keep).size(), 1u);
}

}  // namespace
}  // namespace sketchlift::gesture
