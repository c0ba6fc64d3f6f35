// render-contours output on the shared rigs: bends, skeleton JSON, SVG bytes.
#include "api/contour_render.h"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "api/skeleton_json.h"
#include "core/rig/skinning.h"
#include "tests/api/rig_files.h"

namespace sketchlift::api {
namespace {

double distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * d)).norm();
}

TEST(ContourRender, RiggedSimpleBendsWhereItsSkinSays) {
  const rig::Rig rig = testing::shared_rig("RiggedSimple.glb");
  ASSERT_EQ(rig.joints.size(), 2u);
  rig::Pose pose;  // bend the upper bone 90 deg about the view axis (world z)
  pose.rotations.push_back({1, rig::RotationFrame::World, rig::axis_angle(Vec3::UnitZ(), M_PI / 2)});
  contour::CharacterDrawingOptions o;
  o.fit.height_px = 400;
  const contour::CharacterDrawing d = contour::draw_character(rig, pose, o);
  const Vec3 j0 = d.posed.joint_positions[0], j1 = d.posed.joint_positions[1];
  // Skin: vertices bound only to joint 1 move rigidly about it; only to joint 0 stay.
  const TriangleMesh bind = rig::skin_rig(rig, rig::bind_pose(rig).world);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()).toRotationMatrix();
  int rigid1 = 0;
  double tip = 0;
  for (size_t v = 0; v < bind.vertices.size(); ++v) {
    const auto& w = rig.meshes[0].weights[v];
    const auto& j = rig.meshes[0].joints[v];
    const double w1 = (j[0] == 1 ? w[0] : 0) + (j[1] == 1 ? w[1] : 0) + (j[2] == 1 ? w[2] : 0) +
                      (j[3] == 1 ? w[3] : 0);
    if (w1 > 1 - 1e-6) {
      EXPECT_NEAR((d.mesh.vertices[v] - (j1 + R * (bind.vertices[v] - j1))).norm(), 0, 1e-5);
      ++rigid1;
    } else if (w1 < 1e-6) {
      EXPECT_NEAR((d.mesh.vertices[v] - bind.vertices[v]).norm(), 0, 1e-5);
    }
    tip = std::max(tip, bind.vertices[v].y() - j1.y());
  }
  EXPECT_GT(rigid1, 10);
  // The drawn contours follow the bent axis j0 -> j1 -> j1 + tip * (-x), within the tube's
  // radius (1), and reach the turned tip.
  const Eigen::Matrix4d inv = d.fit.view.matrix().inverse();
  const Vec3 end = j1 + tip * Vec3(-1, 0, 0);
  double min_x = 1e9;
  ASSERT_FALSE(d.drawing.polylines.empty());
  for (const auto& l : d.drawing.polylines)
    for (const Vec3& q : l.points) {
      const Vec3 p = (inv * q.homogeneous()).head<3>();
      const double dist = std::min(distance_to_segment(p, j0 - Vec3(0, 0.4, 0), j1),
                                   distance_to_segment(p, j1, end));
      EXPECT_LT(dist, 1.0 + 0.05) << p.transpose();
      min_x = std::min(min_x, p.x());
    }
  EXPECT_NEAR(min_x, end.x(), 0.05);
}

TEST(ContourRender, RiggedFigureSkeletonAndSvgAreDeterministic) {
  const rig::Rig rig = testing::shared_rig("RiggedFigure.glb");
  contour::CharacterDrawingOptions o;
  o.fit.height_px = 500;
  o.contours.chains.min_length = 2.0;
  const ContourRender a = render_contours(rig, rig::Pose{}, o);
  const ContourRender b = render_contours(rig, rig::Pose{}, o);
  EXPECT_EQ(a.svg, b.svg);
  EXPECT_EQ(a.json.dump(), b.json.dump());
  EXPECT_NE(a.svg.find("viewBox=\"0 0 "), std::string::npos);
  EXPECT_NE(a.svg.find("<path d=\"M"), std::string::npos);
  const auto& joints = a.json["joints"];
  ASSERT_EQ(joints.size(), 19u);
  int roots = 0;
  for (const auto& j : joints) {
    roots += j["parent"].is_null();
    const double x = j["position"][0], y = j["position"][1];
    EXPECT_GT(x, 0);
    EXPECT_LT(x, a.json["page"]["width"].get<double>());
    EXPECT_GT(y, 0);
    EXPECT_LT(y, 500);
  }
  EXPECT_EQ(roots, 1);
  EXPECT_EQ(joints[1]["parent"], "joint_0");
  // head joint (joint_4) above the toes (joint_17) on the page
  EXPECT_LT(joints[4]["position"][1].get<double>(), joints[17]["position"][1].get<double>() - 300);
  // view_from_model maps the bind joint to its drawn position
  Eigen::Matrix4d m;
  for (int k = 0; k < 16; ++k) m(k % 4, k / 4) = a.json["view_from_model"][k];
  const Vec3 p0 = rig::bind_pose(rig).joint_positions[4];
  const Vec3 q = (m * p0.homogeneous()).head<3>();
  EXPECT_NEAR(q.x(), joints[4]["position"][0].get<double>(), 1e-9);
  EXPECT_NEAR(q.y(), joints[4]["position"][1].get<double>(), 1e-9);
}

}  // namespace
}  // namespace sketchlift::api
