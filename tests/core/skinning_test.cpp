#include "core/rig/skinning.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/rig/forward_kinematics.h"
#include "tests/core/rig_fixtures.h"

namespace sketchlift::rig {
namespace {

TEST(Skinning, BindPoseReproducesTheMesh) {
  const Rig rig = testing::two_bone_tube();
  const TriangleMesh m = skin_rig(rig, bind_world_transforms(rig));
  ASSERT_EQ(m.vertices.size(), rig.meshes[0].positions.size());
  for (size_t v = 0; v < m.vertices.size(); ++v)
    EXPECT_NEAR((m.vertices[v] - rig.meshes[0].positions[v]).norm(), 0, 1e-12);
  EXPECT_EQ(m.triangles, rig.meshes[0].triangles);
}

TEST(Skinning, BentUpperBoneMovesItsVerticesRigidly) {
  const Rig rig = testing::two_bone_tube();
  std::vector<Transform> local = {rig.joints[0].rest, rig.joints[1].rest};
  local[1].rotation = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ());  // +y turns to -x
  const auto world = joint_world_transforms(rig, local);
  const TriangleMesh m = skin_rig(rig, world);
  const auto& p0 = rig.meshes[0].positions;
  const auto& w = rig.meshes[0].weights;
  for (size_t v = 0; v < p0.size(); ++v) {
    const Vec3 rigid(-(p0[v].y() - 1.0), 1.0 + p0[v].x(), p0[v].z());
    if (w[v][1] == 1.0) {
      EXPECT_NEAR((m.vertices[v] - rigid).norm(), 0, 1e-12) << v;
    } else if (w[v][0] == 1.0) {
      EXPECT_NEAR((m.vertices[v] - p0[v]).norm(), 0, 1e-12) << v;
    } else {  // linear blend of the two rigid images
      const Vec3 blend = w[v][0] * p0[v] + w[v][1] * rigid;
      EXPECT_NEAR((m.vertices[v] - blend).norm(), 0, 1e-12) << v;
    }
  }
}

TEST(Skinning, MeshNodeTransformIsIgnoredOnlyJointsCount) {
  // Moving the whole skeleton by a root parent_world moves the skin the same way.
  Rig rig = testing::two_bone_tube();
  rig.joints[0].parent_world(0, 3) = 5.0;
  const TriangleMesh m = skin_rig(rig, bind_world_transforms(rig));
  for (size_t v = 0; v < m.vertices.size(); ++v)
    EXPECT_NEAR((m.vertices[v] - rig.meshes[0].positions[v] - Vec3(5, 0, 0)).norm(), 0, 1e-12);
}

TEST(Skinning, RejectsBadInfluences) {
  Rig rig = testing::two_bone_tube();
  rig.meshes[0].joints[3] = Eigen::Vector4i(9, 0, 0, 0);
  rig.meshes[0].weights[3] = Eigen::Vector4d(1, 0, 0, 0);
  try {
    skin_rig(rig, bind_world_transforms(rig));
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.where().at(0).pointer, "/meshes/0/joints/3");
  }
  rig = testing::two_bone_tube();
  rig.meshes[0].weights[4] = Eigen::Vector4d::Zero();
  EXPECT_THROW(skin_rig(rig, bind_world_transforms(rig)), InvalidInput);
}

}  // namespace
}  // namespace sketchlift::rig
