#include "core/rig/pose.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/rig/forward_kinematics.h"
#include "tests/core/rig_fixtures.h"

namespace sketchlift::rig {
namespace {

// Tube rig whose root is turned so that world and local axes differ.
Rig turned_tube() {
  Rig rig = testing::two_bone_tube();
  rig.joints[0].rest.rotation = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX());  // +y -> +z
  return rig;
}

TEST(Pose, EmptyPoseIsTheBindPose) {
  const Rig rig = turned_tube();
  const PosedRig p = bind_pose(rig);
  EXPECT_NEAR((p.joint_positions[1] - Vec3(0, 0, 1)).norm(), 0, 1e-12);
}

TEST(Pose, LocalRotationTurnsAboutTheJointsOwnAxes) {
  const Rig rig = turned_tube();
  Pose pose;
  // The tube's tip (local +y of joint 0, world +z) turned about local z by 90: local -x.
  pose.rotations.push_back({0, RotationFrame::Local, axis_angle(Vec3::UnitZ(), M_PI / 2)});
  const PosedRig p = apply_pose(rig, pose);
  EXPECT_NEAR((p.joint_positions[1] - Vec3(-1, 0, 0)).norm(), 0, 1e-12);
}

TEST(Pose, WorldRotationTurnsAboutAWorldAxis) {
  const Rig rig = turned_tube();
  Pose pose;
  // World z is the tube's axis now; a world-x rotation of +90 sends +z to -y.
  pose.rotations.push_back({0, RotationFrame::World, axis_angle(Vec3::UnitX(), M_PI / 2)});
  const PosedRig p = apply_pose(rig, pose);
  EXPECT_NEAR((p.joint_positions[1] - Vec3(0, -1, 0)).norm(), 0, 1e-12);
  // Same answer from the mesh: the tip vertex (0,2,0) in mesh space ends at (0,-2,0).
  const TriangleMesh m = posed_mesh(rig, p);
  const int top = static_cast<int>(m.vertices.size()) - 1;
  EXPECT_NEAR((m.vertices[top] - Vec3(0, -2, 0)).norm(), 0, 1e-12);
}

TEST(Pose, WorldRotationsComposeDownTheChain) {
  // Child world rotation is about the world axis through the child, after the parent's.
  const Rig rig = testing::two_bone_tube();
  Pose pose;
  pose.rotations.push_back({0, RotationFrame::World, axis_angle(Vec3::UnitZ(), M_PI / 2)});
  pose.rotations.push_back({1, RotationFrame::World, axis_angle(Vec3::UnitZ(), M_PI / 2)});
  const PosedRig p = apply_pose(rig, pose);
  const TriangleMesh m = posed_mesh(rig, p);
  // joint 1 at (-1,0,0); tip (0,2,0): subtree turned 180 deg about z then -> (-1,-1,0)
  EXPECT_NEAR((p.joint_positions[1] - Vec3(-1, 0, 0)).norm(), 0, 1e-12);
  const int top = static_cast<int>(m.vertices.size()) - 1;
  EXPECT_NEAR((m.vertices[top] - Vec3(-1, -1, 0)).norm(), 0, 1e-12);
}

TEST(Pose, NodeRotationReplacesTheRestRotationAndRootMoves) {
  const Rig rig = turned_tube();
  Pose pose;
  pose.rotations.push_back({0, RotationFrame::Node, Eigen::Quaterniond::Identity()});
  pose.root_translation = Vec3(1, 2, 3);
  const PosedRig p = apply_pose(rig, pose);
  EXPECT_NEAR((p.joint_positions[0] - Vec3(1, 2, 3)).norm(), 0, 1e-12);
  EXPECT_NEAR((p.joint_positions[1] - Vec3(1, 3, 3)).norm(), 0, 1e-12);
}

TEST(Pose, RoundTripsThroughLocalTransforms) {
  Rig rig = turned_tube();
  rig.joints[0].parent_world.topLeftCorner<3, 3>() =
      Eigen::AngleAxisd(0.3, Vec3::UnitY()).toRotationMatrix();
  Pose pose;
  pose.rotations.push_back({1, RotationFrame::World, axis_angle(Vec3(1, 1, 0), 0.7)});
  pose.root_translation = Vec3(0.5, -1, 2);
  const PosedRig a = apply_pose(rig, pose);
  const PosedRig b = apply_pose(rig, pose_from_local_transforms(rig, a.local));
  for (size_t j = 0; j < a.joint_positions.size(); ++j)
    EXPECT_NEAR((a.world[j] - b.world[j]).norm(), 0, 1e-12);
}

TEST(Pose, RejectsRepeatedOrUnknownJointsAndBadQuaternions) {
  const Rig rig = turned_tube();
  Pose pose;
  pose.rotations.push_back({1, RotationFrame::Local, Eigen::Quaterniond::Identity()});
  pose.rotations.push_back({1, RotationFrame::World, Eigen::Quaterniond::Identity()});
  try {
    apply_pose(rig, pose);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.where().at(0).pointer, "/joints/1/joint");
  }
  pose.rotations = {{5, RotationFrame::Local, Eigen::Quaterniond::Identity()}};
  EXPECT_THROW(apply_pose(rig, pose), InvalidInput);
  pose.rotations = {{0, RotationFrame::Local, Eigen::Quaterniond(0, 0, 0, 0)}};
  EXPECT_THROW(apply_pose(rig, pose), InvalidInput);
  EXPECT_THROW(axis_angle(Vec3::Zero(), 1.0), InvalidInput);
  EXPECT_EQ(find_joint(rig, "upper"), 1);
  EXPECT_EQ(find_joint(rig, "nope"), -1);
}

}  // namespace
}  // namespace sketchlift::rig
