// tests/core/pose_3d_test.cpp — the 3D pose of thesis 5.7 on a three-joint chain.
#include "core/gesture/pose_3d.h"

#include <gtest/gtest.h>

#include "core/contour/view.h"
#include "core/gesture/gesture_skeleton.h"
#include "tests/core/rig_fixtures.h"

namespace sketchlift::gesture {
namespace {

struct Chain {
  rig::Rig rig = testing::unit_chain(3);
  GestureSkeleton skeleton = gesture_skeleton(rig);
  Pose3dInput input() const {
    Pose3dInput in;
    in.rig = &rig;
    in.skeleton = &skeleton;
    in.scale = 100.0;
    in.view = contour::view_rotation({0, 0, 0});
    return in;
  }
};

TEST(Pose3d, RecoversAnUnforeshortenedPlanarPose) {
  Chain c;
  Pose3dInput in = c.input();
  // Elbow bent 90 degrees in the image plane: root (0,0), elbow (100,0), tip (100,100).
  in.embedding = {Vec2(0, 0), Vec2(100, 0), Vec2(100, 100)};
  const Pose3d p = solve_pose_3d(in);
  const Vec3 elbow = p.positions[1] - p.positions[0], tip = p.positions[2] - p.positions[1];
  EXPECT_NEAR(elbow.x(), 100, 1.0);
  EXPECT_NEAR(elbow.y(), 0, 1.0);
  EXPECT_NEAR(tip.x(), 0, 1.0);
  EXPECT_NEAR(tip.y(), 100, 1.0);
  EXPECT_NEAR(std::abs(tip.z()), 0, 2.0);
  // Bone lengths are those of the rig (the pose only rotates).
  EXPECT_NEAR(elbow.norm(), 100, 1e-6);
  EXPECT_NEAR(tip.norm(), 100, 1e-6);
}

TEST(Pose3d, OcclusionConstraintsOrderDepths) {
  Chain c;
  // The first bone drawn at 60% of its length: its depth change is +-80 and only the
  // order tells which.
  for (double sign : {1.0, -1.0}) {
    Pose3dInput in = c.input();
    in.embedding = {Vec2(0, 0), Vec2(60, 0), Vec2(160, 0)};
    DepthOrder behind;  // sign * (z(elbow) - z(root)) >= 40
    behind.terms = {{1, sign}, {0, -sign}};
    behind.margin = 40.0;
    in.orders = {behind};
    const Pose3d p = solve_pose_3d(in);
    const double dz = p.positions[1].z() - p.positions[0].z();
    // The order holds (to the solver's tolerance) and decides the side; the foreshortening
    // term (eq. 5.6) keeps the depth change no larger than the order needs.
    EXPECT_GT(sign * dz, 40.0 - 0.5) << "sign " << sign;
    EXPECT_LT(sign * dz, 80.0 + 0.5) << "sign " << sign;
    EXPECT_EQ(p.orders_violated, 0);
  }
}

TEST(Pose3d, PlacesTheEmbeddedJointsOnTheirCentroid) {
  Chain c;
  Pose3dInput in = c.input();
  in.embedding = {Vec2(300, 200), Vec2(400, 200), Vec2(500, 200)};
  const Pose3d p = solve_pose_3d(in);
  Vec2 mean = Vec2::Zero();
  for (const Vec3& q : p.positions) mean += q.head<2>();
  EXPECT_NEAR(mean.x() / 3, 400, 1e-6);
  EXPECT_NEAR(mean.y() / 3, 200, 1e-6);
  double z_min = 1e9;
  for (const Vec3& q : p.positions) z_min = std::min(z_min, q.z());
  EXPECT_NEAR(z_min, 0.0, 1e-9);
  // view_from_model maps the posed world positions to the drawing frame.
  EXPECT_NEAR((p.view.to_drawing(Vec3(0, 0, 0)) - p.positions[0]).norm(), 0.0, 1e-6);
}

TEST(Pose3d, SparseInteriorPointGivesTheIpoptPose) {
  Chain c;
  // Two depth orders on the foreshortened chain: steps whose free minimiser violates a
  // linearised order go to the chosen solver, and both solvers must reach the same pose.
  for (double sign : {1.0, -1.0}) {
    Pose3dInput in = c.input();
    in.embedding = {Vec2(0, 0), Vec2(60, 0), Vec2(160, 30)};
    DepthOrder behind;  // sign * (z(elbow) - z(root)) >= 40
    behind.terms = {{1, sign}, {0, -sign}};
    behind.margin = 40.0;
    DepthOrder tip;  // sign * (z(tip) - z(elbow)) >= 10
    tip.terms = {{2, sign}, {1, -sign}};
    tip.margin = 10.0;
    in.orders = {behind, tip};
    Pose3dOptions ipopt;
    ipopt.interior_point = Pose3dOptions::InteriorPoint::kIpopt;
    Pose3dOptions sparse;
    sparse.interior_point = Pose3dOptions::InteriorPoint::kSparse;
    const Pose3d a = solve_pose_3d(in, ipopt), b = solve_pose_3d(in, sparse);
    ASSERT_EQ(a.positions.size(), b.positions.size());
    for (size_t j = 0; j < a.positions.size(); ++j)
      EXPECT_NEAR((a.positions[j] - b.positions[j]).norm(), 0.0, 1e-3) << "joint " << j;
    EXPECT_NEAR(a.energy, b.energy, 1e-6 * std::max(1.0, a.energy));
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_EQ(a.orders_violated, b.orders_violated);
    EXPECT_GT(sign * (b.positions[1].z() - b.positions[0].z()), 40.0 - 0.5);
  }
}

}  // namespace
}  // namespace sketchlift::gesture
