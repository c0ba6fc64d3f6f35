// Contour drawings of known shapes: circle, cylinder outline, T-junctions, a bent skin.
#include "core/contour/contour_drawing.h"

#include <gtest/gtest.h>

#include "core/contour/view.h"
#include "core/rig/pose.h"
#include "tests/core/rig_fixtures.h"

namespace sketchlift::contour {
namespace {

TriangleMesh viewed(const TriangleMesh& m, const ViewAngles& a, double scale, Vec3 offset) {
  OrthoView v;
  v.rotation = view_rotation(a);
  v.scale = scale;
  v.offset = offset;
  return to_drawing(m, v);
}

TEST(ContourDrawing, SphereIsOneCircleOfTheRightRadius) {
  const double R = 100.0;
  const Vec2 c(200, 150);
  const TriangleMesh d =
      viewed(testing::icosphere(4), {20, 30, 0}, R, Vec3(c.x(), c.y(), 500));
  const ContourDrawing out = draw_contours(d);
  ASSERT_EQ(out.polylines.size(), 1u);
  EXPECT_TRUE(out.polylines[0].closed);
  EXPECT_EQ(out.boundary_edges, 0);
  for (const Vec3& p : out.polylines[0].points) {
    const double r = (p.head<2>() - c).norm();
    EXPECT_LE(r, R + 1e-9);
    EXPECT_GE(r, 0.995 * R);  // subdivision 4: edge angle ~4 deg
  }
  EXPECT_NEAR(length_2d(out.polylines[0]), 2 * M_PI * R, 0.03 * 2 * M_PI * R);
}

TEST(ContourDrawing, CappedCylinderIsTwoLinesAndTwoArcs) {
  // Capped (fan caps), seen from 30 deg above: the outline is the two side lines, the far
  // half of the top rim and the near half of the bottom rim; the near top rim is a crease
  // between two front faces, not a contour. Axis projects to the page's vertical.
  const double r = 50, h = 200, p = 30 * M_PI / 180;
  const TriangleMesh d = viewed(testing::cylinder(96, 4, 1.0, 4.0, true), {7, 30, 0}, 50.0,
                                Vec3(100, 300, 400));
  const ContourDrawing out = draw_contours(d);
  ASSERT_EQ(out.polylines.size(), 1u);
  ASSERT_TRUE(out.polylines[0].closed);
  const double y_bottom = 300, y_top = 300 - h * std::cos(p), b = r * std::sin(p);
  int on_lines = 0, on_top = 0, on_bottom = 0;
  for (const Vec3& q : out.polylines[0].points) {
    const double x = q.x() - 100, y = q.y();
    const double e_top = std::hypot(x / r, (y - y_top) / b) - 1.0;
    const double e_bot = std::hypot(x / r, (y - y_bottom) / b) - 1.0;
    if (std::abs(e_top) < 2e-3 && y <= y_top + 1e-6) {
      ++on_top;
    } else if (std::abs(e_bot) < 2e-3 && y >= y_bottom - 1e-6) {
      ++on_bottom;
    } else {
      EXPECT_NEAR(std::abs(x), r, 0.03) << "point off the outline: " << q.transpose();
      EXPECT_GT(y, y_top - 1e-6);
      EXPECT_LT(y, y_bottom + 1e-6);
      ++on_lines;
    }
  }
  EXPECT_GE(on_top, 40);
  EXPECT_GE(on_bottom, 40);
  const double half_ellipse = M_PI * (3 * (r + b) - std::sqrt((3 * r + b) * (r + 3 * b))) / 2;
  EXPECT_NEAR(length_2d(out.polylines[0]), 2 * h * std::cos(p) + 2 * half_ellipse, 2.0);
}

TEST(ContourDrawing, OpenCylinderShowsTheWholeTopRimAndHalfTheBottom) {
  // Open (no caps): both rims are boundary contours. The far half of the bottom rim is
  // hidden behind the near wall, so it ends exactly where the side lines meet it.
  const double r = 50, h = 200, p = 30 * M_PI / 180;
  const TriangleMesh d = viewed(testing::cylinder(96, 4, 1.0, 4.0, false), {7, 30, 0}, 50.0,
                                Vec3(100, 300, 400));
  const ContourDrawing out = draw_contours(d);
  EXPECT_GT(out.boundary_edges, 0);
  const double b = r * std::sin(p);
  const double ellipse = M_PI * (3 * (r + b) - std::sqrt((3 * r + b) * (r + 3 * b)));
  double sum = 0;
  int near_bottom = 0;
  for (const auto& l : out.polylines) {
    sum += length_2d(l);
    for (const Vec3& q : l.points) {
      const double x = q.x() - 100, y = q.y();
      if (std::abs(std::hypot(x / r, (y - 300) / b) - 1.0) > 2e-3) continue;
      // on the bottom rim: only the near half (y >= 300), to within a pixel at its ends
      EXPECT_GT(y, 300 - 1.0) << "far bottom rim drawn at " << q.transpose();
      ++near_bottom;
    }
  }
  EXPECT_GE(near_bottom, 40);
  EXPECT_NEAR(sum, 2 * h * std::cos(p) + ellipse + ellipse / 2, 3.0);
}

TEST(ContourDrawing, SmallSphereInFrontMakesTJunctionsOnTheBigOne) {
  const double R = 100, r = 30;
  TriangleMesh big = viewed(testing::icosphere(4), {10, 20, 0}, R, Vec3(0, 0, 0));
  const TriangleMesh small = viewed(testing::icosphere(4), {10, 20, 0}, r, Vec3(90, 0, -150));
  const int off = static_cast<int>(big.vertices.size());
  big.vertices.insert(big.vertices.end(), small.vertices.begin(), small.vertices.end());
  for (const auto& t : small.triangles) big.triangles.push_back(t + Eigen::Vector3i::Constant(off));
  const ContourDrawing out = draw_contours(big);
  // circles |p| = 100 and |p - (90,0)| = 30 cross at x = 17200/180, y = +-sqrt(100^2 - x^2)
  const double xj = 17200.0 / 180.0, yj = std::sqrt(R * R - xj * xj);
  int closed_small = 0, open_big = 0;
  for (const auto& l : out.polylines) {
    if (l.points[0].z() < -100) {  // the small sphere: whole circle, nothing hides it
      EXPECT_TRUE(l.closed);
      ++closed_small;
      continue;
    }
    ASSERT_FALSE(l.closed);
    ++open_big;
    const Vec2 a = l.points.front().head<2>(), b = l.points.back().head<2>();
    const Vec2 upper(xj, -yj), lower(xj, yj);
    const double d1 = std::min((a - upper).norm(), (a - lower).norm());
    const double d2 = std::min((b - upper).norm(), (b - lower).norm());
    EXPECT_LT(d1, 1.0) << a.transpose();
    EXPECT_LT(d2, 1.0) << b.transpose();
    EXPECT_GT((a - b).norm(), 2 * yj - 2.0);  // one end at each junction
  }
  EXPECT_EQ(closed_small, 1);
  EXPECT_EQ(open_big, 1);
}

TEST(ContourDrawing, BentTubeBendsWhereItsSkinSays) {
  // Tube along +y, joint 1 at y=1 turned 90 deg about the view axis (model +z) so the upper
  // half points to model -x. Skin: rigid below y=0.75 and above y=1.25 (bind), blend between.
  const rig::Rig tube = testing::two_bone_tube(32, 0.2);
  rig::Pose pose;
  pose.rotations.push_back({1, rig::RotationFrame::World, rig::axis_angle(Vec3::UnitZ(), M_PI / 2)});
  const TriangleMesh m = rig::posed_mesh(tube, rig::apply_pose(tube, pose));
  const double s = 100;
  const TriangleMesh d = viewed(m, {}, s, Vec3(300, 300, 100));  // model (x,y) -> (300+100x, 300-100y)
  const ContourDrawing out = draw_contours(d);
  int lower = 0, upper = 0, bend = 0;
  for (const auto& l : out.polylines)
    for (const Vec3& q : l.points) {
      const double x = (q.x() - 300) / s, y = (300 - q.y()) / s;
      if (x < -1.0 + 1e-6 || y < 1e-6) {
        // the end caps, seen edge-on: their rims lie on the tube's cross-sections
        EXPECT_LE(x < -0.5 ? std::abs(y - 1.0) : std::abs(x), 0.2 + 1e-6);
      } else if (y < 0.75 - 1e-9 && x > -0.21) {
        EXPECT_NEAR(std::abs(x), 0.2, 0.01) << x << "," << y;  // vertical lower sides
        ++lower;
      } else if (x < -0.25 - 1e-9 && y > 0.5) {
        EXPECT_NEAR(std::abs(y - 1.0), 0.2, 0.01) << x << "," << y;  // horizontal upper sides
        ++upper;
      } else {
        // the blend region around the joint: within the skin's blend band
        EXPECT_LT((Vec2(x, y) - Vec2(0, 1)).norm(), 0.25 * std::sqrt(2.0) + 0.2 + 1e-6);
        ++bend;
      }
    }
  EXPECT_GT(lower, 4);
  EXPECT_GT(upper, 4);
  EXPECT_GT(bend, 2);
}

}  // namespace
}  // namespace sketchlift::contour
