// tests/core/canvas_skeleton_test.cpp — make_skeleton: a tree of named joints or a located error.
#include "core/canvas/skeleton.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/errors.h"
#include "tests/core/canvas_fixtures.h"

namespace sketchlift::canvas {
namespace {

using testing::joint;

std::string pointer_of(const std::vector<JointInput>& joints) {
  try {
    make_skeleton(joints);
  } catch (const InvalidInput& e) {
    return e.where().empty() ? "(none)" : e.where()[0].pointer;
  }
  return "(accepted)";
}

TEST(CanvasSkeleton, BonesFollowTheChildJointOrder) {
  const Skeleton s = make_skeleton({joint("knee", "hip", 0, 10, 0), joint("hip", "", 0, 0, 0),
                                    joint("foot", "knee", 0, 20, 1)});
  ASSERT_EQ(s.bone_count(), 2);
  EXPECT_EQ(s.bones[0].parent, 1);  // hip -> knee, listed at the knee (joint 0)
  EXPECT_EQ(s.bones[0].child, 0);
  EXPECT_EQ(s.bones[1].parent, 0);
  EXPECT_EQ(s.bones[1].child, 2);
  EXPECT_EQ(s.bone_of_child[1], -1);
  EXPECT_DOUBLE_EQ(s.length(1), std::sqrt(101.0));
}

TEST(CanvasSkeleton, EveryNonTreeIsInvalidInputAtTheJoint) {
  EXPECT_EQ(pointer_of({joint("a", "", 0, 0, 0), joint("b", "c", 1, 0, 0), joint("c", "b", 2, 0, 0)}),
            "/skeleton/joints/1/parent");  // cycle b <-> c below no root
  EXPECT_EQ(pointer_of({joint("a", "", 0, 0, 0), joint("b", "", 1, 0, 0)}), "/skeleton/joints/1/parent");
  EXPECT_EQ(pointer_of({joint("a", "", 0, 0, 0), joint("b", "zz", 1, 0, 0)}), "/skeleton/joints/1/parent");
  EXPECT_EQ(pointer_of({joint("a", "", 0, 0, 0), joint("a", "a", 1, 0, 0)}), "/skeleton/joints/1/name");
  EXPECT_EQ(pointer_of({joint("a", "", 0, 0, 0), joint("b", "a", 0, 0, 0)}), "/skeleton/joints/1/position");
  EXPECT_EQ(pointer_of({joint("a", "", 0, 0, 0), joint("b", "a", std::nan(""), 0, 0)}),
            "/skeleton/joints/1/position");
  EXPECT_EQ(pointer_of({joint("a", "b", 0, 0, 0), joint("b", "a", 1, 0, 0)}), "/skeleton/joints");  // no root
  EXPECT_EQ(pointer_of({joint("a", "", 0, 0, 0)}), "/skeleton/joints");  // no bone
  EXPECT_EQ(pointer_of({joint("a", "", 0, 0, 0), joint("b", "b", 1, 0, 0)}), "/skeleton/joints/1/parent");
}

TEST(CanvasSkeleton, JointsOffTheDrawingAreNamed) {
  testing::Scene scene = testing::straight_arm();
  scene.joints[2].position = Vec3(900, 100, 50);
  const Skeleton s = make_skeleton(scene.joints);
  try {
    check_skeleton_over_drawing(s, scene.drawing);
    FAIL() << "accepted a hand 700 units off the drawing";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.where()[0].pointer, "/skeleton/joints/2/position");
  }
  check_skeleton_over_drawing(make_skeleton(testing::straight_arm().joints), scene.drawing);
}

}  // namespace
}  // namespace sketchlift::canvas
