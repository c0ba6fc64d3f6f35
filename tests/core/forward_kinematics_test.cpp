#include "core/rig/forward_kinematics.h"

#include <gtest/gtest.h>

#include "core/errors.h"

namespace sketchlift::rig {
namespace {

// Three joints listed child-first (as glTF skins may): 2 -> 0 -> 1 in the hierarchy.
Rig chain_child_first() {
  Rig rig;
  rig.joints.resize(3);
  rig.joints[2].parent = -1;
  rig.joints[2].rest.translation = Vec3(1, 0, 0);
  rig.joints[2].rest.rotation = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ());
  rig.joints[0].parent = 2;
  rig.joints[0].rest.translation = Vec3(2, 0, 0);
  rig.joints[1].parent = 0;
  rig.joints[1].rest.translation = Vec3(0, 3, 0);
  rig.joints[1].rest.scale = Vec3(2, 2, 2);
  rig.inverse_bind.assign(3, Eigen::Matrix4d::Identity());
  return rig;
}

TEST(ForwardKinematics, ParentsComeFirst) {
  const auto order = parents_first_order(chain_child_first());
  ASSERT_EQ(order, (std::vector<int>{2, 0, 1}));
}

TEST(ForwardKinematics, ComposesLocalTransformsDownTheChain) {
  const auto pos = joint_positions(bind_world_transforms(chain_child_first()));
  // root at (1,0,0) turned 90 deg about z: child x-offset 2 becomes +y 2.
  EXPECT_NEAR((pos[2] - Vec3(1, 0, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((pos[0] - Vec3(1, 2, 0)).norm(), 0, 1e-12);
  // grandchild offset (0,3,0) in the root's turned frame is -x 3.
  EXPECT_NEAR((pos[1] - Vec3(-2, 2, 0)).norm(), 0, 1e-12);
}

TEST(ForwardKinematics, RootParentWorldAndMatrixInputs) {
  Rig rig = chain_child_first();
  // Z-up -> Y-up matrix as the Khronos rigs carry on their root's ancestor.
  Eigen::Matrix4d zup = Eigen::Matrix4d::Identity();
  zup.topLeftCorner<3, 3>() = Eigen::AngleAxisd(-M_PI / 2, Vec3::UnitX()).toRotationMatrix();
  rig.joints[2].parent_world = zup;
  const auto pos = joint_positions(bind_world_transforms(rig));
  // (x,y,z) -> (x, z, -y)
  EXPECT_NEAR((pos[0] - Vec3(1, 0, -2)).norm(), 0, 1e-12);
  EXPECT_NEAR((pos[1] - Vec3(-2, 0, -2)).norm(), 0, 1e-12);
}

TEST(ForwardKinematics, RejectsCyclesAndBadParents) {
  Rig rig = chain_child_first();
  rig.joints[2].parent = 1;  // 2 -> 0 -> 1 -> 2
  try {
    parents_first_order(rig);
    FAIL() << "cycle accepted";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.where().at(0).pointer, "/joints/0/parent");
  }
  rig.joints[2].parent = 7;
  EXPECT_THROW(parents_first_order(rig), InvalidInput);
  EXPECT_THROW(joint_world_transforms(chain_child_first(), {}), InvalidInput);
}

}  // namespace
}  // namespace sketchlift::rig
