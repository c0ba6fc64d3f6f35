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

// CesiumMan crouching, seen three-quarter (45 degrees, pitch 10): a reading whose torso is
// twisted 5.4 rad in all has the lower 3D energy; the twist term (4 per radian) ranks the
// straighter one (0.26 rad) first. Measured 3D error 0.167 of the height, 0.216 with 1 per
// radian. Over the ground-truth bench the weight is a wash (docs/design/gesture.md), so
// this case pins what the term does, not that it always helps.
TEST(PoseRanking, TwistOutweighsTheLiftsEnergy) {
  const rig::Rig rig = testing::shared_rig("CesiumMan.glb");
  const testing::DrawnPose truth = testing::drawn_pose(rig, "crouching", 45, 10);
  const Drawing drawing = api::read_svg(truth.svg, {}, api::Limits{});
  PoseFromGestureOptions o;
  const PoseFromGesture r = pose_from_gesture(rig, drawing, o, Deadline(60));
  const double err = eval::joint_error(r.candidates.front().pose.positions, truth.joints, truth.height).mean;
  EXPECT_LT(err, 0.19);
  EXPECT_LT(r.candidates.front().twist, 1.0);
  o.twist_weight = 1.0;
  const PoseFromGesture weak = pose_from_gesture(rig, drawing, o, Deadline(60));
  EXPECT_GT(eval::joint_error(weak.candidates.front().pose.positions, truth.joints, truth.height).mean, 0.2);
  EXPECT_GT(weak.candidates.front().twist, 3.0);
}

}  // namespace
}  // namespace sketchlift::gesture
