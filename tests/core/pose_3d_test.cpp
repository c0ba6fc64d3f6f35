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

/// A pelvis with two mirror legs (hip 0.5 to the side, thigh and shin of 1 down), no meshes.
rig::Rig two_legs() {
  rig::Rig rig;
  auto add = [&](int parent, const Vec3& t) {
    rig::Joint j;
    j.name = "j" + std::to_string(rig.joints.size());
    j.parent = parent;
    j.rest.translation = t;
    rig.joints.push_back(j);
    rig.inverse_bind.push_back(Eigen::Matrix4d::Identity());
  };
  add(-1, Vec3::Zero());
  for (double side : {1.0, -1.0}) {
    const int hip = static_cast<int>(rig.joints.size());
    add(0, Vec3(0.5 * side, 0, 0));
    add(hip, Vec3(0, -1, 0));
    add(hip + 1, Vec3(0, -1, 0));
  }
  return rig;
}

// Thesis 5.7 symmetry: two mirror legs drawn nearly symmetric (thighs foreshortened to 70%
// and 80% of their length) are nearly mirror images after the first solve, so the second
// solve makes them mirror images: equal depth changes along both thighs
// (Pose3dOptions::symmetry_weight 1; off by default).
TEST(Pose3d, SymmetryEqualisesMirrorLimbDepths) {
  const rig::Rig rig = two_legs();
  const GestureSkeleton s = gesture_skeleton(rig);
  ASSERT_EQ(s.nodes(), 7);
  ASSERT_EQ(s.symmetric_groups.size(), 1u);
  Pose3dInput in;
  in.rig = &rig;
  in.skeleton = &s;
  in.scale = 100.0;
  in.view = contour::view_rotation({0, 0, 0});
  // The drawing frame's y points down (view_rotation): legs hang toward +y.
  auto drawn = [&](int joint) {
    const Vec3 p = in.view * s.bind[joint] * in.scale;
    return Vec2(p.x(), p.y());
  };
  in.embedding.resize(s.nodes());
  for (int n = 0; n < s.nodes(); ++n) in.embedding[n] = drawn(s.node_joint[n]);
  // Foreshorten the thighs: knee at 70% (one leg) and 80% (the other) of the thigh's length.
  const auto& g = s.symmetric_groups[0];
  const int knee_a = g[1].first, knee_b = g[1].second, foot_a = g[2].first, foot_b = g[2].second;
  const int hip_a = g[0].first, hip_b = g[0].second;
  // Thighs splayed 30 degrees to each side (mirror images in 2D, not parallel) and drawn at
  // 35% and 45% of their length; shins straight down at full length.
  auto draw_leg = [&](int hip, int knee, int foot, double side, double f) {
    const double t = 30.0 * M_PI / 180.0;
    in.embedding[knee] = in.embedding[hip] + 100.0 * f * Vec2(side * std::sin(t), std::cos(t));
    in.embedding[foot] = in.embedding[knee] + Vec2(0, 100);
  };
  const double side_a = in.embedding[hip_a].x() > in.embedding[hip_b].x() ? 1.0 : -1.0;
  draw_leg(hip_a, knee_a, foot_a, side_a, 0.35);
  draw_leg(hip_b, knee_b, foot_b, -side_a, 0.45);
  auto thigh_dz = [&](const Pose3d& p, int hip, int knee) {
    return p.positions[s.node_joint[knee]].z() - p.positions[s.node_joint[hip]].z();
  };
  Pose3dOptions off, on;
  on.symmetry_weight = 1.0;
  const Pose3d a = solve_pose_3d(in, off), b = solve_pose_3d(in, on);
  const double off_a = thigh_dz(a, hip_a, knee_a), off_b = thigh_dz(a, hip_b, knee_b);
  const double on_a = thigh_dz(b, hip_a, knee_a), on_b = thigh_dz(b, hip_b, knee_b);
  // Measured: thigh depth changes -92.5 / -81.9 without the term, -89.5 / -86.9 with it.
  EXPECT_GT(std::abs(off_a - off_b), 8.0);
  EXPECT_LT(std::abs(on_a - on_b), 3.5);
  EXPECT_LT(on_a, -60.0);  // both thighs still point away from the viewer, as drawn
  EXPECT_LT(on_b, -60.0);
  EXPECT_EQ(a.symmetric, 0);
  EXPECT_EQ(b.symmetric, 2);  // thigh and shin pairs
}

// Thesis 5.7 contact: a chain folded so that its tip is drawn touching its root (circles of
// radius 25, 41 apart) keeps the tip within touching depth of the root:
// |dz| <= sqrt(50^2 - 41^2) = 28.6 (Pose3dOptions::contact_weight 1; off by default).
TEST(Pose3d, ContactKeepsTouchingJointsTogether) {
  const rig::Rig rig = testing::unit_chain(5);
  const GestureSkeleton s = gesture_skeleton(rig);
  ASSERT_EQ(s.nodes(), 5);
  Pose3dInput in;
  in.rig = &rig;
  in.skeleton = &s;
  in.scale = 100.0;
  in.view = contour::view_rotation({0, 0, 0});
  in.embedding = {Vec2(0, 0), Vec2(100, 0), Vec2(100, 100), Vec2(0, 100), Vec2(10, 40)};
  in.radius.assign(5, 25.0);
  Pose3dOptions off, on;
  on.contact_weight = 1.0;
  const Pose3d a = solve_pose_3d(in, off), b = solve_pose_3d(in, on);
  const double dz_off = std::abs(a.positions[4].z() - a.positions[0].z());
  const double dz_on = std::abs(b.positions[4].z() - b.positions[0].z());
  // Measured: 38.8 without the term (E_v keeps it below the 79 of the drawn length), 28.9
  // with it.
  EXPECT_EQ(a.contacts, 0);
  EXPECT_EQ(b.contacts, 1);  // only the root and the tip are more than two bones apart
  EXPECT_GT(dz_off, 35.0);
  EXPECT_LT(dz_on, std::sqrt(50.0 * 50.0 - 41.0 * 41.0) + 1.0);
}

// Thesis 5.7 smoothness: a limb whose drawn joints lie within half a radius of a quadratic
// (a straight arm with the elbow drawn 8 off the line) is pulled toward it
// (Pose3dOptions::smooth_weight 1).
TEST(Pose3d, SmoothnessPullsJointsTowardTheLimbSpline) {
  const rig::Rig rig = testing::unit_chain(4);
  const GestureSkeleton s = gesture_skeleton(rig);
  Pose3dInput in;
  in.rig = &rig;
  in.skeleton = &s;
  in.scale = 100.0;
  in.view = contour::view_rotation({0, 0, 0});
  in.embedding = {Vec2(0, 0), Vec2(100, 8), Vec2(200, 0), Vec2(300, 0)};
  in.radius.assign(4, 20.0);
  Pose3dOptions off, on;
  on.smooth_weight = 1.0;
  const Pose3d a = solve_pose_3d(in, off), b = solve_pose_3d(in, on);
  auto bend = [](const Pose3d& p) {  // elbow's distance from the line root-tip
    const Vec2 r = p.positions[0].head<2>(), t = p.positions[3].head<2>(), e = p.positions[1].head<2>();
    const Vec2 d = (t - r).normalized();
    return std::abs(d.x() * (e - r).y() - d.y() * (e - r).x());
  };
  // Measured: 5.32 without the term, 4.80 with it (the least-squares quadratic through the
  // four drawn joints bends less than the drawn elbow).
  EXPECT_EQ(a.smoothed, 0);
  EXPECT_EQ(b.smoothed, 3);  // the three joints after the chain's root
  EXPECT_GT(bend(a), 5.0);
  EXPECT_LT(bend(b), bend(a) - 0.4);
}

}  // namespace
}  // namespace sketchlift::gesture
