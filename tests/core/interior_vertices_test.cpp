// Interior geometry of quad layouts (thesis 3.2.2: eq. 3.1 and Coons u-isolines) and the
// boundary quadric that puts multi-patch interiors on the surface the boundary lies on
// (docs/design/quad_interior_geometry.md). Layouts are built from matchings directly.
#include "core/quad/interior_vertices.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "core/quad/polychord_layout.h"

namespace sketchlift::quad {
namespace {

constexpr double kPi = std::numbers::pi;

/// Circle angles of n segment midpoints, slightly perturbed so that no three chords of a
/// regular polygon meet in one point (topology only; geometry comes from the curves).
std::vector<double> angles(int n) {
  std::vector<double> a(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) a[k] = 2 * kPi * (k + 0.5) / n + 0.01 * std::sin(2.4 * k);
  return a;
}

/// Segment k: f along the straight parameter segment corners[k] -> corners[k+1], `m` + 1 points.
std::vector<Polyline3> mapped_sides(const std::vector<Vec2>& corners, const std::function<Vec3(Vec2)>& f,
                                    int m = 24) {
  std::vector<Polyline3> out;
  for (size_t k = 0; k < corners.size(); ++k) {
    const Vec2 a = corners[k], b = corners[(k + 1) % corners.size()];
    Polyline3 side;
    for (int i = 0; i <= m; ++i) side.push_back(f(a + (b - a) * (double(i) / m)));
    out.push_back(side);
  }
  return out;
}

std::vector<Vec3> starts(const std::vector<Polyline3>& sides) {
  std::vector<Vec3> c;
  for (const auto& s : sides) c.push_back(s.front());
  return c;
}

/// Regular hexagon on the unit sphere around the pole: corner k at polar angle `theta`,
/// azimuth 60k deg; sides are great-circle arcs.
std::vector<Polyline3> spherical_hexagon(double theta) {
  std::vector<Vec3> c;
  for (int k = 0; k < 6; ++k) {
    const double a = kPi / 3 * k;
    c.emplace_back(std::sin(theta) * std::cos(a), std::sin(theta) * std::sin(a), std::cos(theta));
  }
  std::vector<Polyline3> out;
  for (int k = 0; k < 6; ++k) {
    Polyline3 side;
    for (int i = 0; i <= 24; ++i) side.push_back(((24 - i) * c[k] + i * c[(k + 1) % 6]).normalized());
    out.push_back(side);
  }
  return out;
}

const std::vector<int> kHexagonPartner{3, 4, 5, 0, 1, 2};  // opposite sides: 3 patches, 1 vertex

TEST(BoundaryQuadric, FindsTheSphereAHexagonLiesOn) {
  const BoundaryQuadric q = boundary_quadric(spherical_hexagon(0.55), InteriorVertexOptions{});
  ASSERT_TRUE(q.found);
  EXPECT_LT(q.residual, 1e-12);
  // The unit sphere: every point at distance 1 from the origin is on it, others are not.
  EXPECT_NEAR(q.value(Vec3(0, 0, 1)), 0.0, 1e-12);
  EXPECT_NEAR(q.value(Vec3(0.6, -0.8, 0)), 0.0, 1e-12);
  EXPECT_GT(std::abs(q.value(Vec3(0, 0, 0.8))), 1e-3);
  const auto p = project_to_quadric(q, Vec3(0.01, 0.02, 0.8), 0.5);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->norm(), 1.0, 1e-12);
}

TEST(BoundaryQuadric, PlanarAndNonQuadricBoundariesHaveNone) {
  // A planar curve lies on many quadrics (the plane times any plane): none is chosen.
  std::vector<Vec2> hex;
  for (int k = 0; k < 6; ++k) hex.emplace_back(std::cos(kPi / 3 * k), std::sin(kPi / 3 * k));
  const auto flat = mapped_sides(hex, [](Vec2 p) { return Vec3(p.x(), p.y(), 0); });
  EXPECT_FALSE(boundary_quadric(flat, InteriorVertexOptions{}).found);
  // A square piece of a torus (R 2, r 0.7, 86 x 86 deg) lies on no quadric.
  const std::vector<Vec2> sq{{-0.75, -0.75}, {0.75, -0.75}, {0.75, 0.75}, {-0.75, 0.75}};
  const auto torus = mapped_sides(sq, [](Vec2 p) {
    return Vec3((2 + 0.7 * std::cos(p.y())) * std::cos(p.x()), (2 + 0.7 * std::cos(p.y())) * std::sin(p.x()),
                0.7 * std::sin(p.y()));
  });
  const BoundaryQuadric t = boundary_quadric(torus, InteriorVertexOptions{});
  EXPECT_FALSE(t.found);
  EXPECT_GT(t.residual, 1e-3);
}

TEST(InteriorGeometry, SphericalHexagonCentreIsThePole) {
  const double theta = 0.55;  // about the cap of the known-surface suite's sphere hexagon
  const auto sides = spherical_hexagon(theta);
  const PolychordLayout l = polychord_layout(kHexagonPartner, angles(6));
  ASSERT_EQ(l.quads.size(), 3u);
  ASSERT_EQ(l.vertices, 7);
  const std::vector<Vec3> eq31 = interior_vertex_positions(l, starts(sides), {}, Deadline::never());
  // Eq. 3.1 alone: parallelogram completion of the corners, on the corners' plane.
  EXPECT_NEAR(eq31[6].z(), std::cos(theta), 1e-6);
  const InteriorGeometry g = interior_geometry(l, eq31, sides, {}, 17);
  ASSERT_TRUE(g.on_quadric);
  EXPECT_LT((g.vertices[6] - Vec3(0, 0, 1)).norm(), 1e-8);
  for (int v = 0; v < 6; ++v) EXPECT_EQ(g.vertices[v], eq31[v]) << "corners never move";
  ASSERT_EQ(g.curves.size(), l.edges.size());
  for (size_t e = 0; e < l.edges.size(); ++e) {
    const Polyline3& c = g.curves[e];
    EXPECT_EQ(c.front(), g.vertices[l.edges[e].from]);
    EXPECT_EQ(c.back(), g.vertices[l.edges[e].to]);
    for (const Vec3& p : c) EXPECT_NEAR(p.norm(), 1.0, 1e-9) << "edge " << e;
  }
  // Without the quadric the thesis geometry is returned unchanged.
  InteriorVertexOptions off;
  off.follow_boundary_quadric = false;
  const InteriorGeometry t = interior_geometry(l, eq31, sides, off, 17);
  EXPECT_FALSE(t.on_quadric);
  EXPECT_EQ(t.vertices, eq31);
  EXPECT_EQ(t.curves, interior_edge_curves(l, eq31, sides, 17));
}

TEST(InteriorGeometry, DeepSphericalCapCentreIsThePole) {
  // Corners 69 deg from the pole: eq. 3.1's centre is 0.64 below it (0.7 boundary radii).
  const auto sides = spherical_hexagon(1.2);
  const PolychordLayout l = polychord_layout(kHexagonPartner, angles(6));
  const std::vector<Vec3> eq31 = interior_vertex_positions(l, starts(sides), {}, Deadline::never());
  EXPECT_NEAR(eq31[6].z(), std::cos(1.2), 1e-6);
  const InteriorGeometry g = interior_geometry(l, eq31, sides, {}, 17);
  ASSERT_TRUE(g.on_quadric);
  EXPECT_LT((g.vertices[6] - Vec3(0, 0, 1)).norm(), 1e-8);
  EXPECT_GT(layout_quality(l, g.vertices).min, 0.0);
}

TEST(InteriorGeometry, PlanarLayoutIsExactlyTheThesisGeometry) {
  // A planar hexagon with bulging (circular) sides: no quadric is used, every point has z = 0.
  std::vector<Polyline3> sides;
  for (int k = 0; k < 6; ++k) {
    const double a0 = kPi / 3 * k, a1 = kPi / 3 * (k + 1);
    Polyline3 s;
    for (int i = 0; i <= 20; ++i) {
      const double a = a0 + (a1 - a0) * i / 20.0, r = 1 + 0.1 * std::sin(kPi * i / 20.0);
      s.emplace_back(r * std::cos(a), r * std::sin(a), 0);
    }
    sides.push_back(s);
  }
  const PolychordLayout l = polychord_layout(kHexagonPartner, angles(6));
  const std::vector<Vec3> eq31 = interior_vertex_positions(l, starts(sides), {}, Deadline::never());
  const InteriorGeometry g = interior_geometry(l, eq31, sides, {}, 17);
  EXPECT_FALSE(g.on_quadric);
  EXPECT_EQ(g.vertices, eq31);
  EXPECT_EQ(g.curves, interior_edge_curves(l, eq31, sides, 17));
  for (const auto& c : g.curves)
    for (const Vec3& p : c) EXPECT_EQ(p.z(), 0.0);
  EXPECT_GT(layout_quality(l, g.vertices).min, 0.5);
}

TEST(InteriorGeometry, FourPatchCylinderPieceStaysOnTheCylinder) {
  // A diamond in (angle, axial) coordinates of the unit cylinder, tips at angle +-1: its
  // sides are helices, each halved, halves paired across: a 2 x 2 layout with one valence-4
  // vertex. Eq. 3.1 puts the centre 0.015 inside the cylinder; the layout's interior must lie on it.
  const auto cyl = [](Vec2 p) { return Vec3(std::sin(p.x()), p.y(), std::cos(p.x())); };
  const std::vector<Vec2> diamond{{0, -1}, {0.5, -0.5}, {1, 0}, {0.5, 0.5}, {0, 1}, {-0.5, 0.5}, {-1, 0}, {-0.5, -0.5}};
  const auto sides = mapped_sides(diamond, cyl);
  const PolychordLayout l = polychord_layout({5, 4, 7, 6, 1, 0, 3, 2}, angles(8));
  ASSERT_EQ(l.quads.size(), 4u);
  ASSERT_EQ(l.interior_valence, (std::vector<int>{4}));
  const std::vector<Vec3> eq31 = interior_vertex_positions(l, starts(sides), {}, Deadline::never());
  const double before = 1 - std::hypot(eq31[8].x(), eq31[8].z());
  EXPECT_GT(before, 0.01);
  const InteriorGeometry g = interior_geometry(l, eq31, sides, {}, 17);
  ASSERT_TRUE(g.on_quadric);
  EXPECT_LT((g.vertices[8] - cyl({0, 0})).norm(), 1e-8);
  double worst = 0;
  for (size_t e = 0; e < l.edges.size(); ++e)
    if (l.edges[e].segment < 0)
      for (const Vec3& p : g.curves[e]) worst = std::max(worst, std::abs(std::hypot(p.x(), p.z()) - 1));
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(layout_quality(l, g.vertices).min, 0.5);
}

}  // namespace
}  // namespace sketchlift::quad
