// tests/api/pose_ranking_test.cpp — ranking the lifted readings (thesis 5.5.5: the least
// twisted, most front-facing one) on a ground-truth drawing where the view matters.
#include <gtest/gtest.h>

#include "api/gltf_reader.h"
#include "api/svg_reader.h"
#include "core/deadline.h"
#include "core/eval/joint_error.h"
#include "core/gesture/pose_from_gesture.h"
#include "tests/api/gesture_requests.h"

namespace sketchlift::gesture {
namespace {

// RiggedFigure reaching, seen three-quarter (45 degrees, pitch 10): the reading with a
// torso bent to fit another view has a lower 3D energy; the twist term (4 per radian)
// ranks the straighter one first. Measured 3D error 0.246 of the height (0.366 with 1 per
// radian; the bind pose 0.179).
TEST(PoseRanking, TwistOutweighsTheLiftsEnergy) {
  const rig::Rig rig = testing::shared_rig("RiggedFigure.glb");
  const testing::DrawnPose truth = testing::drawn_pose(rig, "reaching", 45, 10);
  const Drawing drawing = api::read_svg(truth.svg, {}, api::Limits{});
  PoseFromGestureOptions o;
  const PoseFromGesture r = pose_from_gesture(rig, drawing, o, Deadline(60));
  const double err = eval::joint_error(r.candidates.front().pose.positions, truth.joints, truth.height).mean;
  EXPECT_LT(err, 0.27);
  o.twist_weight = 1.0;
  const PoseFromGesture weak = pose_from_gesture(rig, drawing, o, Deadline(60));
  EXPECT_GT(eval::joint_error(weak.candidates.front().pose.positions, truth.joints, truth.height).mean, 0.33);
  EXPECT_LT(r.candidates.front().twist, weak.candidates.front().twist);
}

}  // namespace
}  // namespace sketchlift::gesture
