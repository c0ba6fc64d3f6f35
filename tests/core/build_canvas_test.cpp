// tests/core/build_canvas_test.cpp — invariants of a built canvas: closed rings, no inverted
// face, weights summing to 1, the input-view silhouette on the drawn outline, determinism.
#include "core/canvas/build_canvas.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/errors.h"
#include "core/eval/silhouette_iou.h"
#include "core/mesh/mesh_checks.h"
#include "tests/core/canvas_fixtures.h"

namespace sketchlift::canvas {
namespace {

Canvas build(const testing::Scene& scene, CanvasOptions options = {}) {
  return build_canvas(scene.drawing, make_skeleton(scene.joints), options, Deadline(600));
}

TEST(BuildCanvas, RingsAreClosedAndFacesPointOutward) {
  const testing::Scene scene = testing::straight_arm();
  const Canvas c = build(scene);
  const int ring = c.connectivity.ring_vertices;
  ASSERT_EQ(ring, 30);
  const auto& v = c.mesh.mesh.vertices;
  // Every ring: ring consecutive vertices, each edge (k, k+1 mod ring) used by a face.
  std::set<std::pair<int, int>> edges;
  for (const auto& f : c.mesh.mesh.faces)
    for (std::size_t k = 0; k < f.size(); ++k) edges.insert({f[k], f[(k + 1) % f.size()]});
  for (std::size_t t = 0; t < c.curve_skeleton.trajectories.size(); ++t)
    for (int k = 0; k < ring; ++k) {
      const int a = static_cast<int>(t) * ring + k, b = static_cast<int>(t) * ring + (k + 1) % ring;
      EXPECT_TRUE(edges.count({a, b}) || edges.count({b, a})) << "ring " << t << " open at " << k;
    }
  const MeshCheck check = check_mesh(c.mesh.mesh);
  EXPECT_EQ(check.misoriented_edges, 0);
  EXPECT_EQ(check.degenerate_faces, 0);
  EXPECT_EQ(check.boundary_edges, 0);  // one fused part, capped at both ends: closed
  // Outward: each face's normal points away from the bone axis (the line y = 100, z = 50).
  int inverted = 0;
  for (const auto& f : c.mesh.mesh.faces) {
    Vec3 n = Vec3::Zero(), centre = Vec3::Zero();
    for (std::size_t k = 0; k < f.size(); ++k) {
      n += v[f[k]].cross(v[f[(k + 1) % f.size()]]);
      centre += v[f[k]];
    }
    centre /= static_cast<double>(f.size());
    const Vec3 axis_point(std::clamp(centre.x(), 40.0, 200.0), 100, centre.z() > 1e9 ? 0 : 50);
    if (n.dot(centre - axis_point) <= 0) ++inverted;
  }
  EXPECT_EQ(inverted, 0);
}

TEST(BuildCanvas, SkinWeightsSumToOneAndBlendAtTheElbow) {
  const Canvas c = build(testing::straight_arm());
  ASSERT_EQ(c.skin.weights.size(), c.mesh.mesh.vertices.size());
  bool blended = false;
  for (std::size_t i = 0; i < c.skin.weights.size(); ++i) {
    EXPECT_NEAR(c.skin.weights[i].sum(), 1.0, 1e-12);
    EXPECT_GE(c.skin.weights[i].minCoeff(), 0.0);
    // Joint 1 (elbow) drives the forearm; near the elbow the upper arm follows it halfway.
    if (c.mesh.bone[i] == 0 && c.mesh.uv[i].y() > 0.95) {
      EXPECT_EQ(c.skin.joints[i][1], 1);
      EXPECT_GT(c.skin.weights[i][1], 0.35);
      blended = true;
    }
  }
  EXPECT_TRUE(blended);
}

TEST(BuildCanvas, InputViewSilhouetteFollowsTheDrawnOutline) {
  const testing::Scene scene = testing::straight_arm();
  const Canvas c = build(scene);
  TriangleMesh t;
  t.vertices = c.mesh.mesh.vertices;
  for (const auto& f : c.mesh.mesh.faces)
    for (std::size_t k = 1; k + 1 < f.size(); ++k) t.triangles.push_back({f[0], f[k], f[k + 1]});
  // One pixel per drawing unit; the view is the drawing frame itself.
  contour::OrthoView view;
  const int w = 260, h = 200;
  const eval::Mask m = eval::rasterize_silhouette(t, view, w, h);
  auto inside = [&](int x, int y) { return x >= 0 && y >= 0 && x < w && y < h && m.pixels[y * w + x]; };
  // Every drawn outline point has the silhouette's edge within 2 pixels.
  const Polyline2& outline = scene.drawing.strokes[0];
  double worst = 0;
  Vec2 worst_at = Vec2::Zero();
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const Vec2 p = 0.5 * (outline[i] + outline[(i + 1) % outline.size()]);
    double best = 1e9;
    for (int dy = -6; dy <= 6; ++dy)
      for (int dx = -6; dx <= 6; ++dx) {
        const int x = static_cast<int>(std::floor(p.x())) + dx, y = static_cast<int>(std::floor(p.y())) + dy;
        if (inside(x, y) != inside(x + 1, y) || inside(x, y) != inside(x, y + 1))
          best = std::min(best, Vec2(x + 1 - p.x(), y + 1 - p.y()).norm());
      }
    if (best > worst) worst = best, worst_at = p;
  }
  EXPECT_LE(worst, 2.0) << "at " << worst_at.transpose();
  // And the canvas is as deep as it is wide: the arm is a tube of radius 15.
  double zmin = 1e9, zmax = -1e9;
  for (const Vec3& p : c.mesh.mesh.vertices)
    if (p.x() > 80 && p.x() < 160) zmin = std::min(zmin, p.z()), zmax = std::max(zmax, p.z());
  EXPECT_NEAR(zmax - zmin, 30.0, 3.0);
}

TEST(BuildCanvas, SameInputSameCanvas) {
  const testing::Scene scene = testing::arm_across_body();
  const Canvas a = build(scene), b = build(scene);
  ASSERT_EQ(a.mesh.mesh.vertices.size(), b.mesh.mesh.vertices.size());
  for (std::size_t i = 0; i < a.mesh.mesh.vertices.size(); ++i)
    EXPECT_EQ(a.mesh.mesh.vertices[i], b.mesh.mesh.vertices[i]) << i;
  EXPECT_EQ(a.mesh.mesh.faces, b.mesh.mesh.faces);
}

TEST(BuildCanvas, SparseInteriorPointAndIpoptReachTheSameSurface) {
  // The surfacing QP (with slope ranges handed to the solver, rounds until none is violated)
  // solved both ways reaches the same surface. Ipopt relaxes every bound by 1e-8 of its size
  // (bound_relax_factor) and so ends about 2e-6 outside some of these nearly parallel
  // ranges, whose multipliers are large: its objective is lower by a few 1e-4 of itself,
  // while the sparse solver's answer violates nothing.
  const testing::Scene scene = testing::arm_across_body();
  CanvasOptions sparse, ipopt;
  sparse.surfacing.range_rounds = ipopt.surfacing.range_rounds = 8;
  ipopt.surfacing.solver = SurfacingOptions::Solver::ipopt;
  const Skeleton skeleton = make_skeleton(scene.joints);
  const Canvas a = build_canvas(scene.drawing, skeleton, sparse, Deadline(600));
  const Canvas b = build_canvas(scene.drawing, skeleton, ipopt, Deadline(600));
  ASSERT_GT(a.rings.active_ranges, 0);
  EXPECT_EQ(a.rings.active_ranges, b.rings.active_ranges);
  EXPECT_NEAR(a.rings.objective, b.rings.objective, 1e-3 * std::abs(b.rings.objective));
  EXPECT_LT(a.rings.max_range_violation, 1e-8);
  EXPECT_LT(b.rings.max_range_violation, 1e-5);
  ASSERT_EQ(a.rings.vertices.size(), b.rings.vertices.size());
  double worst = 0;
  for (std::size_t i = 0; i < a.rings.vertices.size(); ++i)
    worst = std::max(worst, (a.rings.vertices[i] - b.rings.vertices[i]).norm());
  EXPECT_LT(worst, 1e-2);  // pixels, on parts about 30 wide
}

TEST(BuildCanvas, BadOptionsAndDeadline) {
  const testing::Scene scene = testing::straight_arm();
  CanvasOptions o;
  o.ring_vertices = 4;
  EXPECT_THROW(build(scene, o), InvalidInput);
  EXPECT_THROW(build_canvas(scene.drawing, make_skeleton(scene.joints), {}, Deadline(1e-9)), DeadlineExceeded);
}

}  // namespace
}  // namespace sketchlift::canvas
