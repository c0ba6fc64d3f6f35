#include "core/eval/fair_hole_filling.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <map>
#include <numbers>

#include "core/errors.h"
#include "quad_test_shapes.h"

namespace sketchlift::eval {
namespace {

namespace test = quad::test;

double area(const TriangleMesh& m, const Eigen::Vector3i& t) {
  return 0.5 * (m.vertices[t[1]] - m.vertices[t[0]])
                   .cross(m.vertices[t[2]] - m.vertices[t[0]])
                   .norm();
}

/// Smallest interior angle of a triangle, in degrees.
double min_angle(const TriangleMesh& m, const Eigen::Vector3i& t) {
  double best = 180;
  for (int k = 0; k < 3; ++k) {
    const Vec3 a = m.vertices[t[(k + 1) % 3]] - m.vertices[t[k]];
    const Vec3 b = m.vertices[t[(k + 2) % 3]] - m.vertices[t[k]];
    best = std::min(best, std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) *
                              180 / std::numbers::pi);
  }
  return best;
}

/// Mesh invariants of every fill: the boundary points come first and unchanged, each
/// boundary edge is used by exactly one triangle in the input direction, every interior edge
/// by two opposite triangles (an oriented disc).
void expect_interpolating_disc(const FairHoleFilling& f, const Polyline3& loop) {
  const TriangleMesh& m = f.mesh;
  ASSERT_GE(m.vertices.size(), loop.size());
  for (size_t i = 0; i < loop.size(); ++i) EXPECT_EQ(m.vertices[i], loop[i]) << i;
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  const int n = static_cast<int>(loop.size());
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(directed.count({i, (i + 1) % n}), 1u) << "boundary edge " << i;
    EXPECT_EQ(directed.count({(i + 1) % n, i}), 0u) << "boundary edge " << i;
  }
  for (const auto& [e, count] : directed) {
    EXPECT_EQ(count, 1) << e.first << "-" << e.second;
    const bool on_boundary = e.first < n && e.second < n &&
                             (e.second == (e.first + 1) % n || e.first == (e.second + 1) % n);
    if (!on_boundary) EXPECT_EQ(directed.count({e.second, e.first}), 1u) << e.first << "-" << e.second;
  }
}

TEST(FairHoleFilling, PlanarSquareStaysInItsPlaneWithUnitArea) {
  // A tilted unit square (plane through the origin with normal n), 20 samples a side.
  const Vec3 ex = Vec3(1, 0, 1).normalized(), ey = Vec3(0, 1, 0);
  const Vec3 n = ex.cross(ey);
  Polyline3 loop = test::polygon2({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  for (Vec3& p : loop) p = p.x() * ex + p.y() * ey;
  const FairHoleFilling f = fair_hole_filling(loop);
  EXPECT_TRUE(f.faired);
  EXPECT_EQ(f.triangulation, HoleTriangulation::planar_cdt);
  expect_interpolating_disc(f, loop);
  EXPECT_GT(f.mesh.vertices.size(), loop.size() + 20) << "refinement added interior vertices";
  double total = 0;
  for (const Vec3& v : f.mesh.vertices) EXPECT_LT(std::abs(v.dot(n)), 1e-9);
  for (const auto& t : f.mesh.triangles) total += area(f.mesh, t);
  EXPECT_NEAR(total, 1.0, 0.01);
}

TEST(FairHoleFilling, PlanarSquareWithoutTheCdtUsesThe3dSearchAndStaysFlat) {
  const Polyline3 loop = test::polygon2({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 0.1);
  FairHoleFillingOptions o;
  o.try_planar_cdt = false;
  const FairHoleFilling f = fair_hole_filling(loop, o);
  EXPECT_TRUE(f.faired);
  EXPECT_NE(f.triangulation, HoleTriangulation::planar_cdt);
  expect_interpolating_disc(f, loop);
  double total = 0;
  for (const Vec3& v : f.mesh.vertices) EXPECT_LT(std::abs(v.z()), 1e-9);
  for (const auto& t : f.mesh.triangles) total += area(f.mesh, t);
  EXPECT_NEAR(total, 1.0, 0.01);  // no fold-over: the flat triangles tile the square once
}

TEST(FairHoleFilling, SphereCapCircleIsFilledByTheFlatDiscNotTheCap) {
  // Circle of latitude 60 degrees from the pole on the unit sphere: a planar boundary, so
  // every fairing order gives the flat disc; its centre is the sagitta 1 - cos(60°) = 0.5
  // away from the sphere cap the circle was cut from (the thesis' point about fairing).
  const double polar = std::numbers::pi / 3, r = std::sin(polar), h = std::cos(polar);
  Polyline3 loop = test::circle(64, r);
  for (Vec3& p : loop) p.z() = h;
  const FairHoleFilling f = fair_hole_filling(loop);
  EXPECT_TRUE(f.faired);
  expect_interpolating_disc(f, loop);
  double deepest = 0, total = 0;
  for (const Vec3& v : f.mesh.vertices) {
    EXPECT_LT(std::abs(v.z() - h), 1e-9);
    EXPECT_LT(std::hypot(v.x(), v.y()), r + 1e-9);
    deepest = std::max(deepest, 1.0 - v.norm());  // distance below the sphere
  }
  EXPECT_NEAR(deepest, 1.0 - h, 0.02);  // an interior vertex lies near the centre
  double sharpest = 180;
  for (const auto& t : f.mesh.triangles) {
    total += area(f.mesh, t);
    sharpest = std::min(sharpest, min_angle(f.mesh, t));
  }
  // No needle: CGAL keeps the thin fan triangles the CDT puts along a finely sampled
  // convex boundary (refinement never splits boundary edges); measured 0.091 degrees.
  EXPECT_GT(sharpest, 0.05) << "degenerate triangle";
  // The 64-gon's area is (n/2) r^2 sin(2 pi/n).
  EXPECT_NEAR(total, 32 * r * r * std::sin(2 * std::numbers::pi / 64), 1e-9);
}

TEST(FairHoleFilling, SaddleBoundaryIsFilledCloseToTheSaddle) {
  // z = (u-1/2)(v-1/2) over the unit square: harmonic, so the Laplace fill (order 0)
  // nearly reproduces it; the bi-Laplace fill (order 1) stays close. Bounds on the largest
  // |z - saddle(x, y)| over the vertices.
  const auto f = [](double u, double v) { return Vec3(u, v, (u - 0.5) * (v - 0.5)); };
  const Polyline3 loop = test::mapped_square(f, 20);
  for (unsigned order : {0u, 1u}) {
    FairHoleFillingOptions o;
    o.fairing_continuity = order;
    const FairHoleFilling fill = fair_hole_filling(loop, o);
    EXPECT_TRUE(fill.faired);
    EXPECT_LT(fill.excursion, 1e-9);  // the saddle lies inside its boundary's box
    EXPECT_EQ(fill.triangulation, HoleTriangulation::cubic);  // not planar (z range 0.5)
    expect_interpolating_disc(fill, loop);
    double worst = 0;
    for (const Vec3& v : fill.mesh.vertices) {
      EXPECT_GT(v.x(), -1e-9);
      EXPECT_LT(v.x(), 1 + 1e-9);
      worst = std::max(worst, std::abs(v.z() - (v.x() - 0.5) * (v.y() - 0.5)));
    }
    // Measured 0.0032 (Laplace: the saddle is harmonic) and 0.0175 (bi-Laplace).
    EXPECT_LT(worst, order == 0 ? 0.005 : 0.025) << "order " << order;
    double sharpest = 180;
    for (const auto& t : fill.mesh.triangles) sharpest = std::min(sharpest, min_angle(fill.mesh, t));
    EXPECT_GT(sharpest, 0.05) << "degenerate triangle, order " << order;  // measured 0.12, 2.1
  }
}

TEST(FairHoleFilling, BiLaplaceStaysOnTheSaddleAtEverySampling) {
  // With the 3D Delaunay search space, CGAL's order-1 fill of this boundary at 50 samples a
  // side ended 16 units away; with the cubic search (our default) it is stable.
  const auto f = [](double u, double v) { return Vec3(u, v, (u - 0.5) * (v - 0.5)); };
  for (int per_side : {25, 50, 80}) {
    const Polyline3 loop = test::mapped_square(f, per_side);
    const FairHoleFilling fill = fair_hole_filling(loop);
    EXPECT_EQ(fill.triangulation, HoleTriangulation::cubic);
    EXPECT_LT(fill.excursion, 1e-9) << per_side;
    double worst = 0;
    for (const Vec3& v : fill.mesh.vertices)
      worst = std::max(worst, std::abs(v.z() - (v.x() - 0.5) * (v.y() - 0.5)));
    EXPECT_LT(worst, 0.025) << per_side;  // measured 0.0176..0.0181 for 25..100 a side
  }
}

TEST(FairHoleFilling, RepeatedClosingPointIsDropped) {
  Polyline3 loop = test::polygon2({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 0.25);
  const size_t n = loop.size();
  loop.push_back(loop.front());
  const FairHoleFilling f = fair_hole_filling(loop);
  loop.pop_back();
  expect_interpolating_disc(f, loop);
  EXPECT_GE(f.mesh.vertices.size(), n);
}

TEST(FairHoleFilling, BadInputIsInvalidInput) {
  EXPECT_THROW(fair_hole_filling({}), InvalidInput);
  EXPECT_THROW(fair_hole_filling({Vec3(0, 0, 0), Vec3(1, 0, 0)}), InvalidInput);
  // Three points where the last repeats the first: two distinct points.
  EXPECT_THROW(fair_hole_filling({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 0)}), InvalidInput);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  try {
    fair_hole_filling({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, nan, 0), Vec3(0, 1, 0)});
    ADD_FAILURE() << "NaN accepted";
  } catch (const InvalidInput& e) {
    ASSERT_EQ(e.where().size(), 1u);
    EXPECT_EQ(e.where()[0].pointer, "/boundary/2");
  }
  EXPECT_THROW(fair_hole_filling({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}),
               InvalidInput);
  const Polyline3 square = test::polygon2({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 0.25);
  FairHoleFillingOptions o;
  o.fairing_continuity = 3;
  EXPECT_THROW(fair_hole_filling(square, o), InvalidInput);
  o = {};
  o.density_control_factor = 0;
  EXPECT_THROW(fair_hole_filling(square, o), InvalidInput);
  o = {};
  o.planar_tolerance = nan;
  EXPECT_THROW(fair_hole_filling(square, o), InvalidInput);
}

TEST(FairHoleFilling, CollinearBoundaryIsUnsolvable) {
  EXPECT_THROW(fair_hole_filling({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)}), Unsolvable);
}

TEST(FairHoleFilling, SameInputSameMesh) {
  const auto f = [](double u, double v) { return Vec3(u, v, 0.3 * u * u - 0.2 * v); };
  const Polyline3 loop = test::mapped_square(f, 12);
  const FairHoleFilling a = fair_hole_filling(loop);
  // An unrelated fill in between changes the heap layout (which CGAL's 3D Delaunay search
  // space is sensitive to; it is off by default).
  fair_hole_filling(test::mapped_square([](double u, double v) { return Vec3(u, v, u * v); }, 30));
  const FairHoleFilling b = fair_hole_filling(loop);
  EXPECT_EQ(a.mesh.vertices, b.mesh.vertices);
  ASSERT_EQ(a.mesh.triangles.size(), b.mesh.triangles.size());
  for (size_t t = 0; t < a.mesh.triangles.size(); ++t)
    EXPECT_EQ(a.mesh.triangles[t], b.mesh.triangles[t]);
}

}  // namespace
}  // namespace sketchlift::eval
