// tests/core/gesture_skeleton_test.cpp — the embedded skeleton tree (thesis 5.4–5.5).
#include "core/gesture/gesture_skeleton.h"

#include <gtest/gtest.h>

#include "core/errors.h"

namespace sketchlift::gesture {
namespace {

rig::Joint joint(const std::string& name, int parent, const Vec3& t) {
  rig::Joint j;
  j.name = name;
  j.parent = parent;
  j.rest.translation = t;
  return j;
}

/// A Y: hips with a spine and two mirror legs of two bones each, plus a tiny toe on one leg.
rig::Rig y_rig() {
  rig::Rig r;
  r.joints = {joint("hips", -1, Vec3(0, 1, 0)),      joint("spine", 0, Vec3(0, 0.5, 0)),
              joint("knee_a", 0, Vec3(0.2, -0.5, 0)), joint("foot_a", 2, Vec3(0, -0.5, 0)),
              joint("knee_b", 0, Vec3(-0.2, -0.5, 0)), joint("foot_b", 4, Vec3(0, -0.5, 0)),
              joint("toe_b", 5, Vec3(0, 0, 0.01))};
  r.inverse_bind.assign(r.joints.size(), Eigen::Matrix4d::Identity());
  return r;
}

TEST(GestureSkeleton, ShortBonesRideWithTheirParent) {
  const GestureSkeleton s = gesture_skeleton(y_rig());
  EXPECT_EQ(s.nodes(), 6);
  EXPECT_EQ(s.joint_node[6], -1);
  EXPECT_EQ(s.rides_with[6], 5);
  EXPECT_EQ(s.node_joint[0], 0);
  EXPECT_NEAR(s.node_length[s.joint_node[3]], 0.5, 1e-12);
}

/// An arm ending in three coincident palm joints (one per finger, as RobotExpressive), each
/// with a finger of two short bones, and a pole-target leaf under the root.
rig::Rig hand_rig(bool pole_moves_skin) {
  rig::Rig r;
  r.joints = {joint("root", -1, Vec3(0, 0, 0)),      joint("elbow", 0, Vec3(0, 1, 0)),
              joint("palm_a", 1, Vec3(0, 0.5, 0)),   joint("palm_b", 1, Vec3(0, 0.5, 0)),
              joint("palm_c", 1, Vec3(0, 0.5, 0)),   joint("a1", 2, Vec3(0.05, 0.1, 0)),
              joint("a2", 5, Vec3(0, 0.1, 0)),       joint("b1", 3, Vec3(0, 0.1, 0)),
              joint("b2", 7, Vec3(0, 0.1, 0)),       joint("c1", 4, Vec3(-0.05, 0.1, 0)),
              joint("c2", 9, Vec3(0, 0.1, 0)),       joint("pole", 0, Vec3(0, 0.5, 1))};
  r.inverse_bind.assign(r.joints.size(), Eigen::Matrix4d::Identity());
  rig::SkinnedMesh m;
  const int moving = pole_moves_skin ? 12 : 11;
  for (int j = 0; j < moving; ++j) {
    m.positions.push_back(Vec3(0, 0.1 * j, 0));
    m.joints.push_back(Eigen::Vector4i(j, 0, 0, 0));
    m.weights.push_back(Eigen::Vector4d(1, 0, 0, 0));
  }
  r.meshes.push_back(m);
  return r;
}

TEST(GestureSkeleton, FingersCoincidentPalmsAndPoleTargetsRide) {
  const GestureSkeleton s = gesture_skeleton(hand_rig(false));
  // Embedded: root, elbow, the first palm. The other palms lie at its place, the fingers
  // (0.21 and 0.2 long, at most half the 0.5 forearm) are digits, the pole moves no skin.
  ASSERT_EQ(s.nodes(), 3);
  EXPECT_EQ(s.node_joint, (std::vector<int>{0, 1, 2}));
  for (int j = 3; j <= 11; ++j) EXPECT_EQ(s.joint_node[j], -1) << j;
  EXPECT_EQ(s.rides_with[3], 1);   // a coincident palm rides with the elbow
  EXPECT_EQ(s.rides_with[6], 2);   // a finger with its palm
  EXPECT_EQ(s.rides_with[11], 0);  // the pole with the root
  EXPECT_TRUE(s.terminal(2));
  // A leaf that moves skin is embedded.
  const GestureSkeleton t = gesture_skeleton(hand_rig(true));
  EXPECT_EQ(t.nodes(), 4);
  EXPECT_EQ(t.joint_node[11], 2);
  // Asking for four digits: the three fingers are embedded (their 0.1 bones exceed 4% of the
  // 1.7 height).
  SkeletonOptions o;
  o.min_digits = 4;
  EXPECT_EQ(gesture_skeleton(hand_rig(false), o).nodes(), 3 + 6);
}

TEST(GestureSkeleton, MirrorLegsAreOneSymmetricGroup) {
  const GestureSkeleton s = gesture_skeleton(y_rig());
  ASSERT_EQ(s.symmetric_groups.size(), 1u);
  const auto& g = s.symmetric_groups[0];
  ASSERT_EQ(g.size(), 2u);  // knee_a <-> knee_b, foot_a <-> foot_b
  auto joint_of = [&](int node) { return s.node_joint[node]; };
  EXPECT_EQ(joint_of(g[0].first) + joint_of(g[0].second), 2 + 4);
  EXPECT_EQ(joint_of(g[1].first) + joint_of(g[1].second), 3 + 5);
}

TEST(GestureSkeleton, SkinJointsThatAreNotOneTreeAreInvalid) {
  rig::Rig r = y_rig();
  r.joints[4].parent = -1;  // the second leg becomes its own tree
  try {
    gesture_skeleton(r);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    ASSERT_FALSE(e.where().empty());
    EXPECT_EQ(e.where()[0].pointer, "/rig");
    EXPECT_NE(std::string(e.what()).find("2 separate trees"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sketchlift::gesture
