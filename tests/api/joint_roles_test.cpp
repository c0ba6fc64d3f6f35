// Structural joint roles and the pose library on the shared 19-joint rigs.
#include "core/rig/joint_roles.h"

#include <gtest/gtest.h>

#include "core/contour/view.h"
#include "core/errors.h"
#include "core/rig/forward_kinematics.h"
#include "core/rig/pose_library.h"
#include "tests/api/rig_files.h"
#include "tests/core/rig_fixtures.h"

namespace sketchlift::rig {
namespace {

TEST(JointRoles, RiggedFigureFacesPlusZ) {
  const JointRoles r = find_joint_roles(testing::shared_rig("RiggedFigure.glb"));
  EXPECT_EQ(r.pelvis, 0);
  EXPECT_EQ(r.chest, 2);
  EXPECT_EQ(r.spine, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(r.neck, (std::vector<int>{3, 4}));
  EXPECT_EQ(r.left_arm.joints, (std::vector<int>{5, 7, 9}));    // +X side
  EXPECT_EQ(r.right_arm.joints, (std::vector<int>{6, 8, 10}));
  EXPECT_EQ(r.left_leg.joints, (std::vector<int>{11, 13, 15, 17}));
  EXPECT_EQ(r.right_leg.joints, (std::vector<int>{12, 14, 16, 18}));
  EXPECT_EQ(r.left_leg.upper, 0);
  EXPECT_EQ(r.left_leg.lower, 1);
  EXPECT_EQ(r.left_leg.end, 2);
  EXPECT_GT(r.forward.dot(Vec3::UnitZ()), 0.9);
  EXPECT_GT(r.up.dot(Vec3::UnitY()), 0.99);
  EXPECT_GT(r.left.dot(Vec3::UnitX()), 0.9);
}

TEST(JointRoles, CesiumManFacesPlusX) {
  const JointRoles r = find_joint_roles(testing::shared_rig("CesiumMan.glb"));
  EXPECT_GT(r.forward.dot(Vec3::UnitX()), 0.9);
  EXPECT_GT(r.left.dot(-Vec3::UnitZ()), 0.9);  // up x forward = Y x X = -Z
  EXPECT_EQ(r.left_arm.joints, (std::vector<int>{5, 7, 9}));
  EXPECT_EQ(r.left_leg.joints, (std::vector<int>{11, 13, 15, 17}));
}

// RobotExpressive (43 joints, fingers): the root "Bone" has five children, but only "Body"
// has children of its own; the feet and knee pole targets are IK leaves under the root. The
// legs are hip -> knee; the shin is the knee's rigidly bound mesh, whose far end is the tip.
TEST(JointRoles, RobotExpressiveIkFeetAndKneeEndedLegs) {
  const Rig rig = testing::shared_rig("RobotExpressive.glb");
  const JointRoles r = find_joint_roles(rig);
  EXPECT_EQ(rig.joints[r.pelvis].name, "Body");
  EXPECT_EQ(rig.joints[r.chest].name, "Torso");
  EXPECT_EQ(r.spine, (std::vector<int>{2, 3, 4, 5}));
  EXPECT_EQ(r.neck, (std::vector<int>{6, 7}));
  // Arms: shoulder, upper arm, forearm, palm, two finger joints; the hand is the end bone.
  EXPECT_EQ(r.left_arm.joints, (std::vector<int>{8, 9, 10, 19, 20, 21}));
  EXPECT_EQ(r.right_arm.joints, (std::vector<int>{22, 23, 24, 33, 34, 35}));
  EXPECT_EQ(r.left_arm.upper, 1);
  EXPECT_EQ(r.left_arm.lower, 2);
  EXPECT_EQ(r.left_arm.end, 3);
  EXPECT_EQ(r.left_leg.joints, (std::vector<int>{36, 37}));
  EXPECT_EQ(r.right_leg.joints, (std::vector<int>{38, 39}));
  EXPECT_EQ(r.left_leg.upper, 0);
  EXPECT_EQ(r.left_leg.lower, 1);
  EXPECT_EQ(r.left_leg.end, -1);
  // The tip is the bottom of the shin: within 0.13 of the IK foot joint "Foot.L" (the ankle,
  // 1.44 below the hip).
  const std::vector<Vec3> bind = joint_positions(bind_world_transforms(rig));
  EXPECT_LT((r.left_leg.tip - bind[1]).norm(), 0.13);
  EXPECT_LT((r.right_leg.tip - bind[41]).norm(), 0.13);
  EXPECT_NEAR((r.left_leg.bone_end(bind, 1) - r.left_leg.tip).norm(), 0.0, 1e-12);
  // Faces +Z (the knees bend forward); its torso leans back 15 degrees.
  EXPECT_GT(r.forward.dot(Vec3::UnitZ()), 0.95);
  EXPECT_GT(r.up.dot(Vec3::UnitY()), 0.95);
  EXPECT_GT(r.left.dot(Vec3::UnitX()), 0.99);
}

// Fox: the hip branches into spine, tail and two hind legs; the chest into neck and two
// front legs. The legs are the alike pair (the tail has 3 joints, the legs 4); the legs
// hang across the spine, so it is a quadruped facing its head (+Z), up away from its feet.
TEST(JointRoles, FoxIsAQuadrupedFacingItsHead) {
  const Rig rig = testing::shared_rig("Fox.glb");
  const JointRoles r = find_joint_roles(rig);
  EXPECT_TRUE(r.quadruped);
  EXPECT_EQ(rig.joints[r.pelvis].name, "b_Hip_01");
  EXPECT_EQ(rig.joints[r.chest].name, "b_Spine02_03");
  EXPECT_EQ(r.neck, (std::vector<int>{5, 6}));
  EXPECT_EQ(r.left_leg.joints, (std::vector<int>{16, 17, 18, 19}));   // b_LeftLeg01_015 ...
  EXPECT_EQ(r.right_leg.joints, (std::vector<int>{20, 21, 22, 23}));
  EXPECT_EQ(r.left_arm.joints, (std::vector<int>{10, 11, 12}));       // b_LeftUpperArm_09 ...
  EXPECT_EQ(r.right_arm.joints, (std::vector<int>{7, 8, 9}));
  EXPECT_GT(r.forward.dot(Vec3::UnitZ()), 0.98);
  EXPECT_GT(r.up.dot(Vec3::UnitY()), 0.98);
  EXPECT_GT(r.left.dot(Vec3::UnitX()), 0.99);
  EXPECT_NEAR(r.forward.dot(r.up), 0.0, 1e-12);
  for (const char* file : {"RiggedFigure.glb", "CesiumMan.glb", "RobotExpressive.glb"})
    EXPECT_FALSE(find_joint_roles(testing::shared_rig(file)).quadruped) << file;
}

TEST(JointRoles, NonHumanoidIsUnsolvable) {
  EXPECT_THROW(find_joint_roles(testing::two_bone_tube()), Unsolvable);
}

Vec3 bone(const PosedRig& p, const Limb& l, int b) {
  return (p.joint_positions[l.joints[b + 1]] - p.joint_positions[l.joints[b]]).normalized();
}

TEST(PoseLibrary, BonesPointWhereThePoseSaysAndFeetStayDown) {
  for (const char* file : {"RiggedFigure.glb", "CesiumMan.glb", "RobotExpressive.glb"}) {
    const Rig rig = testing::shared_rig(file);
    const JointRoles r = find_joint_roles(rig);
    const std::vector<Vec3> bind = joint_positions(bind_world_transforms(rig));
    auto body = [&](double l, double u, double f) {
      return (l * r.left + u * r.up + f * r.forward).normalized();
    };
    for (const std::string& name : pose_library_names()) {
      const PosedRig p = apply_pose(rig, library_pose(rig, name));
      double low_bind = 1e9, low_posed = 1e9;
      for (const Limb* l : {&r.left_leg, &r.right_leg}) {
        for (int j : l->joints) {
          low_bind = std::min(low_bind, bind[j].dot(r.up));
          low_posed = std::min(low_posed, p.joint_positions[j].dot(r.up));
        }
        if (l->end < 0) {  // the shin ends at the tip, which moves with the last joint
          const int last = l->joints.back();
          const Vec3 tip = p.joint_positions[last] +
                           p.world[last].topLeftCorner<3, 3>() *
                               (bind_world_transforms(rig)[last].topLeftCorner<3, 3>().inverse() *
                                (l->tip - bind[last]));
          low_bind = std::min(low_bind, l->tip.dot(r.up));
          low_posed = std::min(low_posed, tip.dot(r.up));
        }
      }
      EXPECT_NEAR(low_posed, low_bind, 1e-9) << file << " " << name;
      if (name == "standing")
        EXPECT_GT(bone(p, r.left_arm, r.left_arm.upper).dot(body(0.2, -1, 0)), 1 - 1e-9);
      if (name == "crouching")  // thighs nearly horizontal, pointing forward
        EXPECT_GT(bone(p, r.right_leg, r.right_leg.upper).dot(body(-0.25, -0.35, 1)), 1 - 1e-9);
      if (name == "arms_crossed") {
        // the forearms cross in the front view: the left one ends right of the right one's end
        const Vec3 lh = p.joint_positions[r.left_arm.joints.back()];
        const Vec3 rh = p.joint_positions[r.right_arm.joints.back()];
        EXPECT_LT((lh - rh).dot(r.left), 0) << file;
        EXPECT_GT(bone(p, r.left_arm, r.left_arm.lower).dot(body(-1, 0.12, 0.35)), 1 - 1e-9);
      }
    }
  }
  EXPECT_THROW(library_pose(testing::shared_rig("RiggedFigure.glb"), "flying"), InvalidInput);
}

}  // namespace
}  // namespace sketchlift::rig
