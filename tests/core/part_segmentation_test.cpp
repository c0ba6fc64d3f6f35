// tests/core/part_segmentation_test.cpp — which stroke pieces outline which bone (thesis
// 4.3), on drawings with inter-part occlusion.
#include "core/canvas/part_segmentation.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/geometry/polyline2.h"
#include "tests/core/canvas_fixtures.h"

namespace sketchlift::canvas {
namespace {

/// The bone outlined at the point of stroke i nearest to p.
int bone_near(const PartSegmentation& seg, const Drawing& d, int i, const Vec2& p) {
  const std::vector<double> arc = geometry::arc_lengths(d.strokes[i], d.closed[i]);
  return bone_at(seg, i, geometry::closest_point(d.strokes[i], arc, p, d.closed[i]).s);
}

TEST(PartSegmentation, ArmAcrossTheBodyKeepsItsOutlineAndTheTorsoKeepsItsSides) {
  const testing::Scene scene = testing::arm_across_body();
  const Skeleton s = make_skeleton(scene.joints);
  const PartSegmentation seg = segment_parts(scene.drawing, s);
  const int lower = 0, upper = 1, arm = 3;
  // The band's edges over the torso (x 70..130) are the arm's: it is nearer the viewer.
  for (double x : {80.0, 100.0, 120.0}) {
    EXPECT_EQ(bone_near(seg, scene.drawing, 6, {x, 110}), arm) << x;
    EXPECT_EQ(bone_near(seg, scene.drawing, 6, {x, 130}), arm) << x;
  }
  // ... and so is the hand end of the band.
  EXPECT_EQ(bone_near(seg, scene.drawing, 6, {170, 120}), arm);
  // The torso's sides, above and below the arm, are the torso's.
  for (int stroke : {0, 1, 2, 3}) {
    const Polyline2& line = scene.drawing.strokes[stroke];
    EXPECT_EQ(bone_near(seg, scene.drawing, stroke, 0.5 * (line.front() + line.back())),
              stroke % 2 == 0 ? upper : lower)
        << stroke;
  }
  EXPECT_EQ(bone_near(seg, scene.drawing, 4, {100, 40}), upper);
  EXPECT_EQ(bone_near(seg, scene.drawing, 5, {100, 200}), lower);
  // Every sample is mapped, and pieces tile each stroke.
  for (const StrokeLabels& st : seg.strokes)
    for (int b : st.bone) EXPECT_GE(b, 0);
  for (const ContourPiece& p : seg.pieces) EXPECT_LT(p.from, p.to);
}

TEST(PartSegmentation, LegBehindAnotherGetsOnlyItsVisibleOutline) {
  const testing::Scene scene = testing::leg_behind_leg();
  const Skeleton s = make_skeleton(scene.joints);
  const PartSegmentation seg = segment_parts(scene.drawing, s);
  const int front = 0, back = 1;
  // The front leg's right side (x = 105) is nearer in 2D to the back leg's bone (x 109..116)
  // than to its own (x 90..102) at the bottom, yet it outlines the front leg: depth wins.
  for (double y : {60.0, 120.0, 180.0}) {
    EXPECT_EQ(bone_near(seg, scene.drawing, 0, {105, y}), front) << y;
    EXPECT_EQ(bone_near(seg, scene.drawing, 0, {75, y}), front) << y;
    EXPECT_EQ(bone_near(seg, scene.drawing, 1, {130, y}), back) << y;
  }
  EXPECT_EQ(bone_near(seg, scene.drawing, 1, {120, 210}), back);
  EXPECT_EQ(bone_near(seg, scene.drawing, 0, {90, 210}), front);
}

TEST(PartSegmentation, SidesAreSeenWalkingTheBone) {
  const testing::Scene scene = testing::straight_arm();
  const Skeleton s = make_skeleton(scene.joints);
  const PartSegmentation seg = segment_parts(scene.drawing, s);
  // Walking +x on the page (y down), the walker's left hand is -y (the top edge).
  for (const ContourPiece& p : seg.pieces) {
    if (p.side == Side::tip) continue;
    const std::vector<double> arc = geometry::arc_lengths(scene.drawing.strokes[0], true);
    const Vec2 mid = geometry::point_at(scene.drawing.strokes[0], arc, 0.5 * (p.from + p.to) * arc.back(), true);
    EXPECT_EQ(p.side, mid.y() < 100 ? Side::left : Side::right) << mid.transpose();
  }
  // The hand end is the tip of the terminal bone.
  EXPECT_EQ(bone_near(seg, scene.drawing, 0, {215, 100}), 1);
  EXPECT_EQ(bone_near(seg, scene.drawing, 0, {60, 85}), 0);
  EXPECT_EQ(bone_near(seg, scene.drawing, 0, {180, 115}), 1);
}

TEST(PartSegmentation, TerminalBoneKeepsItsTipAcrossAChainBreak) {
  // The head bone's tip ray hits the top arc (stroke 0) and its last side rays hit the
  // chin stroke (1): the two strokes meet end to end and the arc through the join is
  // scenario A's, so the whole top arc is the head's, not the deeper shoulders'.
  const testing::Scene scene = testing::two_stroke_head();
  const Skeleton s = make_skeleton(scene.joints);
  const PartSegmentation seg = segment_parts(scene.drawing, s);
  const int head = 0;
  EXPECT_EQ(bone_near(seg, scene.drawing, 0, {100, 20}), head);
  EXPECT_EQ(bone_near(seg, scene.drawing, 0, {72, 32}), head);
  EXPECT_EQ(bone_near(seg, scene.drawing, 0, {128, 32}), head);
  EXPECT_EQ(bone_near(seg, scene.drawing, 1, {60, 60}), head);
  EXPECT_EQ(bone_near(seg, scene.drawing, 1, {140, 60}), head);
}

/// Trousers: one closed outline, legs x 50..88 and 112..150 below a crotch at (100, 75).
/// Bones: 0 right hip pelvis -> (130, 60), 1 right thigh down to (130, 200), nearest the
/// viewer; 2 left hip pelvis -> (70, 60), 3 left thigh down to (70, 200), deepest.
testing::Scene trousers() {
  testing::Scene s;
  testing::add(s.drawing,
               {{50, 40}, {150, 40}, {150, 210}, {112, 210}, {112, 85}, {100, 75}, {88, 85},
                {88, 210}, {50, 210}},
               true);
  s.joints = {testing::joint("pelvis", "", 100, 50, 50), testing::joint("hip_r", "pelvis", 130, 60, 40),
              testing::joint("knee_r", "hip_r", 130, 200, 30), testing::joint("hip_l", "pelvis", 70, 60, 60),
              testing::joint("knee_l", "hip_l", 70, 200, 70)};
  return s;
}

TEST(PartSegmentation, CrossingRaysAreRotatedOffTheOtherLeg) {
  // The right hip's rays near its hip joint skip the right leg's inner outline (the nearer
  // right thigh's) and, unrotated, reach the left leg's inner outline across the pelvis
  // bisector. Rotated off that crossing, they leave it to the left leg.
  const testing::Scene scene = trousers();
  const Skeleton s = make_skeleton(scene.joints);
  const int hip_r = 0, thigh_r = 1, hip_l = 2, thigh_l = 3;
  SegmentationOptions unrotated;
  unrotated.max_rotation_degrees = 0;
  const PartSegmentation before = segment_parts(scene.drawing, s, unrotated);
  EXPECT_EQ(before.rotated_rays, 0);
  EXPECT_EQ(bone_near(before, scene.drawing, 0, {88, 95}), hip_r);
  const PartSegmentation seg = segment_parts(scene.drawing, s);
  EXPECT_GT(seg.rotated_rays, 0);
  // Left leg's inner outline, bottom to the crotch, and its outer side: the left thigh's.
  for (double y : {88.0, 95.0, 100.0, 150.0, 200.0})
    EXPECT_EQ(bone_near(seg, scene.drawing, 0, {88, y}), thigh_l) << y;
  EXPECT_EQ(bone_near(seg, scene.drawing, 0, {50, 120}), thigh_l);
  // The right leg's outlines are the right thigh's; each half of the crotch is its hip's.
  for (double y : {100.0, 150.0, 200.0}) {
    EXPECT_EQ(bone_near(seg, scene.drawing, 0, {112, y}), thigh_r) << y;
    EXPECT_EQ(bone_near(seg, scene.drawing, 0, {150, y}), thigh_r) << y;
  }
  EXPECT_EQ(bone_near(seg, scene.drawing, 0, {94, 80}), hip_l);
  EXPECT_EQ(bone_near(seg, scene.drawing, 0, {120, 40}), hip_r);
  EXPECT_EQ(bone_near(seg, scene.drawing, 0, {80, 40}), hip_l);
}

/// A torso (x 70..130, y 40..200) with an arm hanging against its right side, as a
/// renderer outlines it (CesiumMan standing): one closed stroke whose right side is the
/// arm's outer outline (x 162..166, y 50..180); the arm's inner side and the torso's right
/// side touch and are not drawn down to y 135, where a gap opens between forearm and hip.
/// Bones: 0 lower torso (hip -> chest), 1 chest (chest -> neck), 2 clavicle, 3 upper arm,
/// 4 forearm. The chest is nearer the viewer than the arm, so its rays come first.
testing::Scene arm_against_torso() {
  testing::Scene s;
  testing::add(s.drawing,
               {{70, 40}, {135, 40}, {162, 50}, {166, 180}, {140, 180}, {135, 135}, {130, 135},
                {130, 200}, {70, 200}},
               true);
  s.joints = {testing::joint("hip", "", 100, 195, 72), testing::joint("chest", "hip", 100, 120, 63),
              testing::joint("neck", "chest", 100, 50, 61), testing::joint("shoulder", "neck", 135, 50, 61),
              testing::joint("elbow", "shoulder", 145, 120, 67), testing::joint("hand", "elbow", 152, 175, 66)};
  return s;
}

TEST(PartSegmentation, ArmHangingAgainstTheTorsoKeepsItsOuterOutline) {
  // The chest's rays to the right cross the arm's bones before they reach the arm's outer
  // outline: that outline lies beyond the deeper arm bone and is the arm's, though the
  // chest is nearer the viewer and traversed first.
  const testing::Scene scene = arm_against_torso();
  const Skeleton s = make_skeleton(scene.joints);
  const PartSegmentation seg = segment_parts(scene.drawing, s);
  const int lower = 0, chest = 1, upper_arm = 3, forearm = 4;
  for (double y : {70.0, 90.0, 110.0})
    EXPECT_EQ(bone_near(seg, scene.drawing, 0, {165, y}), upper_arm) << y;
  for (double y : {140.0, 160.0})
    EXPECT_EQ(bone_near(seg, scene.drawing, 0, {166, y}), forearm) << y;
  EXPECT_EQ(bone_near(seg, scene.drawing, 0, {150, 180}), forearm);
  // The torso keeps its left side and its right side below the gap.
  for (double y : {60.0, 100.0})
    EXPECT_EQ(bone_near(seg, scene.drawing, 0, {70, y}), chest) << y;
  for (double y : {150.0, 180.0}) {
    EXPECT_EQ(bone_near(seg, scene.drawing, 0, {70, y}), lower) << y;
    EXPECT_EQ(bone_near(seg, scene.drawing, 0, {130, y}), lower) << y;
  }
}

TEST(PartSegmentation, StrokeFarFromEveryBoneIsNamed) {
  testing::Scene scene = testing::straight_arm();
  testing::add(scene.drawing, {{40, 400}, {200, 400}}, false);
  const Skeleton s = make_skeleton(scene.joints);
  try {
    segment_parts(scene.drawing, s);
    FAIL() << "a stroke 300 units below the arm was claimed";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.where()[0].pointer, "/drawing/strokes/1");
  }
}

}  // namespace
}  // namespace sketchlift::canvas
