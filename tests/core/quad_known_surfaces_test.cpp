// Issue 3: closed curves whose intended surface is known, each laid out by cycle_layout()
// (thesis 3.2) and meshed. For every curve: no inverted or degenerate quad (min scaled
// Jacobian > 0 over the dense mesh), the boundary is interpolated, every mesh vertex lies
// within a stated distance of the surface the curve was cut from, and the segmentation,
// pairs, patch count and irregular-vertex count are the ones a designer would pick. The
// expected answers are written from the shapes (with a one-line reason each), not from the
// solver's output. Faces with holes are covered by tests/core/interior_loops_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/mesh/mesh_checks.h"
#include "core/mesh/quad_quality.h"
#include "core/quad/cycle_layout.h"
#include "cycle_mesh_checks.h"
#include "quad_test_shapes.h"

namespace sketchlift::quad {
namespace {

using Surface = std::function<Vec3(double, double)>;
using UV = std::array<double, 2>;
constexpr double kPi = std::numbers::pi;

/// A curve cut from surface f over the parameter polygon `domain` (counter-clockwise).
struct Shape {
  std::string name;
  Surface f;
  std::vector<UV> domain;
  double step = 0.025;  ///< boundary sample spacing in the parameter domain
  /// Curved boundaries: sample these closed parameter loops instead of the polygon.
  std::vector<UV> dense_domain;
};

/// What a designer expects.
struct Expect {
  int segments = -1;
  int patches = -1;
  int irregular = -1;
  /// Matched segments, each named by its midpoint in the parameter domain (empty: not checked).
  std::vector<std::array<UV, 2>> pairs;
  double bound = 0;       ///< max distance of any mesh vertex from the surface (< 0: not here)
  double pair_tol = 0.08; ///< how close a segment midpoint must be to the named point (uv)
  /// The same design turned by a symmetry of the shape, for shapes where both cost the same
  /// and rounding decides (empty: `pairs` only).
  std::vector<std::array<UV, 2>> symmetric_pairs = {};
};

Polyline3 boundary_of(const Shape& s) {
  if (!s.dense_domain.empty()) {
    Polyline3 out;
    for (const UV& p : s.dense_domain) out.push_back(s.f(p[0], p[1]));
    return out;
  }
  return test::mapped_polygon(s.domain, s.f, s.step);
}

/// The uv point (in the domain) nearest to the 3D point x among the boundary's uv samples.
UV uv_of(const Vec3& x, const Shape& s) {
  std::vector<UV> uv = s.dense_domain;
  if (uv.empty()) {
    const Polyline3 flat = test::polygon2(s.domain, s.step / 4);
    for (const Vec3& p : flat) uv.push_back({p.x(), p.y()});
  }
  UV best{0, 0};
  double bd = 1e300;
  for (const UV& q : uv) {
    const double d = (s.f(q[0], q[1]) - x).squaredNorm();
    if (d < bd) { bd = d; best = q; }
  }
  return best;
}

std::string describe(const CycleLayout& l, const Shape& s) {
  std::ostringstream o;
  o.precision(3);
  o << s.name << ": " << l.segments() << " segments, " << l.patches.size() << " patches, "
    << l.irregular_vertices << " irregular; pairs (segment midpoints in uv):";
  const double len = l.boundary.length();
  for (const auto& [i, j] : l.pairs) {
    const UV a = uv_of(l.boundary.at(0.5 * (l.segmentation.start(i) + l.segmentation.end(i, len))), s);
    const UV b = uv_of(l.boundary.at(0.5 * (l.segmentation.start(j) + l.segmentation.end(j, len))), s);
    o << " (" << a[0] << "," << a[1] << ")-(" << b[0] << "," << b[1] << ")";
  }
  return o.str();
}

CycleLayout check(const Shape& s, const Expect& e) {
  const Polyline3 loop = boundary_of(s);
  const CycleLayout l = cycle_layout(loop, {}, {}, Deadline::never());
  const std::string what = describe(l, s);
  SCOPED_TRACE(what);
  if (e.segments >= 0) EXPECT_EQ(l.segments(), e.segments);
  if (e.patches >= 0) EXPECT_EQ(static_cast<int>(l.patches.size()), e.patches);
  if (e.irregular >= 0) EXPECT_EQ(l.irregular_vertices, e.irregular);
  if (!e.pairs.empty()) {
    const double len = l.boundary.length();
    // Whether the layout's pairs are `pairs`, every segment named by the expected midpoint it
    // is closest to (in uv).
    auto pairs_are = [&](const std::vector<std::array<UV, 2>>& pairs) {
      std::vector<UV> names;
      for (const auto& pr : pairs) names.insert(names.end(), pr.begin(), pr.end());
      std::vector<int> seg_name(static_cast<size_t>(l.segments()), -1);
      for (int k = 0; k < l.segments(); ++k) {
        const UV m = uv_of(l.boundary.at(0.5 * (l.segmentation.start(k) + l.segmentation.end(k, len))), s);
        for (size_t n = 0; n < names.size(); ++n)
          if (std::hypot(m[0] - names[n][0], m[1] - names[n][1]) < e.pair_tol) seg_name[k] = static_cast<int>(n);
      }
      std::set<std::pair<int, int>> got, want;
      for (const auto& [i, j] : l.pairs) {
        const int a = seg_name[i], b = seg_name[j];
        got.insert({std::min(a, b), std::max(a, b)});
      }
      for (size_t n = 0; n < names.size(); n += 2) want.insert({static_cast<int>(n), static_cast<int>(n + 1)});
      return got == want;
    };
    const bool designed = pairs_are(e.pairs);
    const bool turned = !e.symmetric_pairs.empty() && pairs_are(e.symmetric_pairs);
    EXPECT_TRUE(designed || turned) << "pairs differ from the designer's";
  }

  // Dense mesh: ~40 quads across the shape's diameter.
  const double size = l.boundary.diameter();
  const PolyMesh mesh = mesh_cycle_layout(l, chord_intervals(l, size / 40));
  const test::CycleMeshBoundary boundary = test::expect_valid_cycle_mesh(mesh, loop, size);
  const std::set<int>& on_boundary = boundary.vertices;
  const double boundary_length = boundary.length;
  for (double b : l.segmentation.breaks) {
    const Vec3 c = l.boundary.at(b);
    double nearest = 1e300;
    for (int v : on_boundary) nearest = std::min(nearest, (mesh.vertices[v] - c).norm());
    EXPECT_LT(nearest, 1e-9 * size) << "corner at arc " << b << " is not a mesh vertex";
  }
  EXPECT_NEAR(boundary_length / l.boundary.length(), 1.0, 0.01);

  double worst = 0;
  for (const Vec3& v : mesh.vertices) worst = std::max(worst, test::distance_to_surface(v, s.f, s.domain));
  if (e.bound >= 0) EXPECT_LT(worst, e.bound) << "mesh leaves the known surface";
  std::printf("[ shape    ] %s | min SJ %.3f | max distance %.2e | diameter %.2f\n", what.c_str(),
              boundary.min_scaled_jacobian, worst, size);
  return l;
}

// ---- Surfaces -------------------------------------------------------------------------

Vec3 plane(double u, double v) { return Vec3(u, v, 0); }
Vec3 bilinear(double u, double v) {
  const Vec3 a(0, 0, 0), b(2, 0, 0.5), c(2.2, 1.5, 0), d(0, 1.2, 0.8);
  return (1 - u) * (1 - v) * a + u * (1 - v) * b + u * v * c + (1 - u) * v * d;
}
Vec3 bicubic(double u, double v) {
  return Vec3(2 * u, 2 * v, 0.3 * u * u * u - 0.4 * v * v * u + 0.2 * v * v * v);
}
Vec3 saddle(double u, double v) { return Vec3(u, v, 0.6 * (u - 0.5) * (v - 0.5)); }
Vec3 cylinder(double u, double v) {  // unit radius, u = angle-ish, v along the axis
  const double a = (u - 0.5) * 2.0;
  return Vec3(std::sin(a), 1.5 * v, std::cos(a));
}
Vec3 sphere(double u, double v) {  // unit sphere
  const double th = (u - 0.5) * 1.2, ph = (v - 0.5) * 1.2;
  return Vec3(std::sin(th) * std::cos(ph), std::sin(ph), std::cos(th) * std::cos(ph));
}
Vec3 torus(double u, double v) {
  const double a = (u - 0.5) * 1.5, b = (v - 0.5) * 1.5, R = 2, r = 0.7;
  return Vec3((R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a), r * std::sin(b));
}
/// A gentle cylinder for the letters (radius 4 about the y axis, u along the arc).
Vec3 wide_cylinder(double u, double v) {
  const double r = 4, a = u / r;
  return Vec3(r * std::sin(a), v, r * (std::cos(a) - 1));
}

std::vector<UV> regular(int sides, double cx = 0.5, double cy = 0.5, double r = 0.45) {
  std::vector<UV> out;
  for (int k = 0; k < sides; ++k) {
    const double a = 2 * kPi * k / sides - kPi / 2 + kPi / sides;
    out.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
  return out;
}

const std::vector<UV> kSquare{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
/// The four sides of the unit square by their midpoints: bottom-top and left-right pair.
const std::vector<std::array<UV, 2>> kSquarePairs{{{{0.5, 0}, {0.5, 1}}}, {{{1, 0.5}, {0, 0.5}}}};

// ---- Four sides: one patch, opposite sides paired (the Coons case) --------------------

TEST(QuadKnownSurfaces, FourSidedPiecesAreOnePatch) {
  // A four-sided boundary is one patch with its opposite sides paired; no interior vertex.
  const std::vector<std::pair<Shape, double>> cases{
      {{"bilinear", bilinear, kSquare}, 1e-5},  // Coons reproduces a bilinear patch
      {{"saddle", saddle, kSquare}, 1e-5},      // a hyperbolic paraboloid is bilinear
      {{"cylinder", cylinder, kSquare}, 2e-3},  // Coons error of a 115 deg cylinder arc
      {{"sphere", sphere, kSquare}, 0.04},      // radius 1, 69 deg x 69 deg cap
      {{"torus", torus, kSquare}, 0.06},        // R 2, r 0.7, 86 deg x 86 deg
  };
  for (const auto& [shape, bound] : cases) {
    SCOPED_TRACE(shape.name);
    check(shape, {4, 1, 0, kSquarePairs, bound});
  }
}

// ---- Convex n-sided pieces ------------------------------------------------------------

TEST(QuadKnownSurfaces, TriangleOnABicubicIsThreePatchesAroundOneVertex) {
  // Thesis Fig. 3.14 c/d: three sides, no two parallel: every side is halved and the
  // halves pair across the centre (midpoint subdivision), one valence-3 vertex.
  const Shape s{"bicubic triangle", bicubic, {{0, 0}, {1, 0}, {0, 1}}, 0.01};
  // Each half pairs with the half two sides on: a chord runs through the patch at one
  // corner and on through the next (thesis Fig. 3.10).
  check(s, {6, 3, 1,
            {{{{0.25, 0}, {0.25, 0.75}}}, {{{0.75, 0}, {0, 0.75}}}, {{{0.75, 0.25}, {0, 0.25}}}},
            0.12,
            0.1});
}

TEST(QuadKnownSurfaces, PentagonOnASaddleIsFivePatchesAroundOneVertex) {
  // A regular pentagon has no parallel sides: midpoint subdivision, one valence-5 vertex.
  const Shape s{"saddle pentagon", saddle, regular(5), 0.01};
  check(s, {10, 5, 1, {}, 0.01});
}

/// The sides of hexagon `h` paired with the opposite ones, by their midpoints.
std::vector<std::array<UV, 2>> opposite_sides(const std::vector<UV>& h) {
  auto mid = [&](int k) { return UV{0.5 * (h[k][0] + h[(k + 1) % 6][0]), 0.5 * (h[k][1] + h[(k + 1) % 6][1])}; };
  return {{mid(0), mid(3)}, {mid(1), mid(4)}, {mid(2), mid(5)}};
}

TEST(QuadKnownSurfaces, HeptagonOnASaddleIsSevenPatchesAroundOneVertex) {
  // Like the pentagon: no two sides parallel, midpoint subdivision, one valence-7 vertex.
  check({"saddle heptagon", saddle, regular(7), 0.01}, {14, 7, 1, {}, 0.01});
}

TEST(QuadKnownSurfaces, OctagonIsABandBetweenTwoCaps) {
  // A regular octagon is a square with its corners cut: the two diagonal sides at each end
  // pair across that end (a cap), E-W and N-S pair straight across; the caps and the band
  // between are three patches without an interior vertex (four crossing chords would make
  // six patches round three). Sides k = 0..7 face -45 + 45 k deg (SE, E, NE, N, NW, W, SW, S).
  // Both surfaces look the same turned by 90 deg (the saddle mirrored), so caps at the E and W
  // ends cost exactly what caps at N and S cost, and either is the design.
  const std::vector<UV> h = regular(8);
  auto side = [&](int k) { return UV{0.5 * (h[k][0] + h[(k + 1) % 8][0]), 0.5 * (h[k][1] + h[(k + 1) % 8][1])}; };
  const std::vector<std::array<UV, 2>> east_west{{side(0), side(2)}, {side(1), side(5)}, {side(3), side(7)}, {side(4), side(6)}};
  const std::vector<std::array<UV, 2>> north_south{{side(2), side(4)}, {side(1), side(5)}, {side(3), side(7)}, {side(6), side(0)}};
  check({"saddle octagon", saddle, h, 0.01}, {8, 3, 0, east_west, 0.01, 0.08, north_south});
  check({"sphere octagon", sphere, h, 0.01}, {8, 3, 0, east_west, 0.04, 0.08, north_south});
}

TEST(QuadKnownSurfaces, HexagonOnASphereIsThreePatchesAroundOneVertex) {
  // A regular hexagon's opposite sides are parallel: three chords pair them and cross
  // pairwise, three patches round one valence-3 vertex.
  const std::vector<UV> h = regular(6);
  check({"sphere hexagon", sphere, h, 0.01}, {6, 3, 1, opposite_sides(h), -1});
}

TEST(QuadKnownSurfaces, PlanarHexagonIsThreePatchesAroundOneVertex) {
  // As on the sphere. Every opposite pair is dominant (c = 0.087 < dom), so refinement
  // stops: halving every side would pair the halves two sides on, 6 patches round a
  // valence-6 vertex, cheaper only by the distance term. At three boundary spacings.
  const std::vector<UV> h = regular(6);
  for (const double step : {0.01, 0.025, 0.05}) {
    SCOPED_TRACE(step);
    check({"plane hexagon", plane, h, step}, {6, 3, 1, opposite_sides(h), 1e-12});
    check({"bilinear hexagon", bilinear, h, step}, {6, 3, 1, opposite_sides(h), 0.01});
  }
}

TEST(QuadKnownSurfaces, HexagonOnASphereStaysNearTheSphere) {
  // The boundary lies on the sphere only, so the centre vertex and the three interior
  // curves are put on it (interior_geometry); what is left is each kite's Coons error with
  // on-sphere sides. The four-sided piece's (measured 0.031) scaled by the squared patch
  // size (kite 0.54 rad, the square's half-diagonal 0.85 rad): 0.0125. Eq. 3.1 alone: 0.14.
  check({"sphere hexagon", sphere, regular(6), 0.01}, {6, 3, 1, {}, 0.015});
}

TEST(QuadKnownSurfaces, ElongatedHexagonOnACylinderIsTwoRegularPatches) {
  // Thesis Fig. 3.14 e/f: two long parallel sides and a shallow chevron at each end; the
  // long sides pair, the chevron halves pair lower-lower and upper-upper: two patches, no
  // interior vertex.
  const Shape s{"cylinder hexagon", cylinder,
                {{0.1, 0.3}, {0.9, 0.3}, {1.0, 0.5}, {0.9, 0.7}, {0.1, 0.7}, {0.0, 0.5}}, 0.01};
  check(s, {6, 2, 0,
            {{{{0.5, 0.3}, {0.5, 0.7}}}, {{{0.95, 0.4}, {0.05, 0.4}}}, {{{0.95, 0.6}, {0.05, 0.6}}}},
            -1});
}

TEST(QuadKnownSurfaces, ElongatedHexagonOnACylinderStaysNearTheCylinder) {
  // The curve between the chevron tips is put on the cylinder the boundary lies on. Each
  // patch's Coons then blends the long side (arc of +-0.8 rad) with the tip-to-tip arc
  // (+-1 rad) at equal arc fractions: chords across up to 0.2 rad, sagitta 0.2^2 / 8 =
  // 5e-3 (the four-sided piece, a rectangle, has no such mismatch: 2e-3). The thesis'
  // isoline, a Coons u-isoline of the two-patch strip whose rails are already the boundary's
  // chevrons, puts that curve 0.157 inside.
  const Shape s{"cylinder hexagon", cylinder,
                {{0.1, 0.3}, {0.9, 0.3}, {1.0, 0.5}, {0.9, 0.7}, {0.1, 0.7}, {0.0, 0.5}}, 0.01};
  check(s, {6, 2, 0, {}, 5e-3});
}

TEST(QuadKnownSurfaces, BentStripOnABicubicIsAChainOfThreePatches) {
  // Eight sides: a strip of constant width bent twice (40 deg each way). The flow runs along
  // the strip: its two ends pair, each bottom piece pairs with the top piece across from it.
  // Three patches in a chain, no interior vertex. 40 deg, not more: the thesis' bridge
  // directions (3.2.1) treat a join of less than 135 deg as a corner whose neighbour's flow
  // runs orthogonally, so a bend sharper than 45 deg is a corner by its constant
  // (docs/design/quad_matching.md).
  const double w = 0.2;
  auto off = [&](double x, double y, double nx, double ny) { return UV{x + w * nx, y + w * ny}; };
  // Bottom polyline A-B-C-D, top polyline offset by w along the mitre normals.
  const UV A{0.05, 0.2}, B{0.35, 0.2};
  const double a1 = 40 * kPi / 180;  // each bend; interior angles 140 and 220 deg
  const UV C{B[0] + 0.3 * std::cos(a1), B[1] + 0.3 * std::sin(a1)};
  const UV D{C[0] + 0.3, C[1]};
  const double m = std::tan(a1 / 2) * w;  // mitre offset along the direction of travel
  const UV Dt = off(D[0], D[1], 0, 1), At = off(A[0], A[1], 0, 1);
  const UV Ct{C[0] - m, C[1] + w};
  const UV Bt{B[0] - m, B[1] + w};
  const Shape s{"bicubic strip", bicubic, {A, B, C, D, Dt, Ct, Bt, At}, 0.01};
  auto mid = [](const UV& p, const UV& q) { return UV{0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1])}; };
  check(s, {8, 3, 0,
            {{mid(A, At), mid(D, Dt)}, {mid(A, B), mid(Bt, At)}, {mid(B, C), mid(Ct, Bt)},
             {mid(C, D), mid(Dt, Ct)}},
            0.03, 0.03});
}

TEST(QuadKnownSurfaces, LensIsOnePatch) {
  // Thesis Fig. 3.14 b, a two-sided region: each arc is halved and the halves pair across,
  // one patch whose other two corners sit at the tips.
  // Two circular arcs of 90 deg (radius 0.707) from (0, 0.5) to (1, 0.5): 90 deg tips.
  std::vector<UV> lens;
  const int n = 80;
  const double R = std::sqrt(0.5);
  for (int k = 0; k < n; ++k) {  // lower arc, left to right
    const double t = -0.75 * kPi + 0.5 * kPi * k / n;
    lens.push_back({0.5 + R * std::cos(t), 1.0 + R * std::sin(t)});
  }
  for (int k = 0; k < n; ++k) {  // upper arc, right to left
    const double t = 0.25 * kPi + 0.5 * kPi * k / n;
    lens.push_back({0.5 + R * std::cos(t), R * std::sin(t)});
  }
  const Shape s{"saddle lens", saddle, {{0, 0.25}, {1, 0.25}, {1, 0.75}, {0, 0.75}}, 0.01, lens};
  const UV lo_l{0.5 + R * std::cos(-0.625 * kPi), 1 + R * std::sin(-0.625 * kPi)};
  const UV lo_r{0.5 + R * std::cos(-0.375 * kPi), 1 + R * std::sin(-0.375 * kPi)};
  const UV up_r{0.5 + R * std::cos(0.375 * kPi), R * std::sin(0.375 * kPi)};
  const UV up_l{0.5 + R * std::cos(0.625 * kPi), R * std::sin(0.625 * kPi)};
  check(s, {4, 1, 0, {{lo_l, up_r}, {lo_r, up_l}}, 0.01});
}

// ---- Concave and letter-shaped regions (planar and on a gentle cylinder) ---------------

TEST(QuadKnownSurfaces, LShapeIsThreeSquares) {
  // Thesis Fig. 3.14 g/h: the long sides are cut where the arms meet; the corner square is
  // crossed by one chord from each arm's end.
  const Shape s{"L", wide_cylinder, {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}};
  check(s, {8, 3, 0,
            {{{{0.5, 0}, {0.5, 2}}}, {{{1.5, 0}, {1.5, 1}}}, {{{2, 0.5}, {0, 0.5}}}, {{{1, 1.5}, {0, 1.5}}}},
            0.01});
}

TEST(QuadKnownSurfaces, UShapeIsFiveSquaresWithoutInteriorVertex) {
  // As the L, twice: the base is cut under both inner walls and the outer walls where the
  // base meets the arms; each arm's end chord runs down its column, the base's chord runs
  // across it. Five squares, no interior vertex.
  const Shape s{"U", wide_cylinder, {{0, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}};
  check(s, {12, 5, 0,
            {{{{0.5, 0}, {0.5, 2}}}, {{{1.5, 0}, {1.5, 1}}}, {{{2.5, 0}, {2.5, 2}}}, {{{0, 0.5}, {3, 0.5}}},
             {{{0, 1.5}, {1, 1.5}}}, {{{2, 1.5}, {3, 1.5}}}},
            0.01});
}

TEST(QuadKnownSurfaces, CShapeIsFiveSquaresWithoutInteriorVertex) {
  // The U turned on its side with longer arms: the same five-patch answer.
  const Shape s{"C", plane, {{0, 0}, {2, 0}, {2, 0.5}, {0.5, 0.5}, {0.5, 1.5}, {2, 1.5}, {2, 2}, {0, 2}}};
  check(s, {12, 5, 0,
            {{{{0, 0.25}, {2, 0.25}}}, {{{0, 1.75}, {2, 1.75}}}, {{{0, 1}, {0.5, 1}}}, {{{0.25, 0}, {0.25, 2}}},
             {{{1.25, 0}, {1.25, 0.5}}}, {{{1.25, 1.5}, {1.25, 2}}}},
            1e-9});
}

TEST(QuadKnownSurfaces, TShapeIsFourPatches) {
  // The bar is cut above the stem's walls: one chord runs along the bar, one down each of
  // its three columns (the middle one on down the stem), one across the stem.
  const Shape s{"T", wide_cylinder,
                {{0, 2}, {0, 1.5}, {0.75, 1.5}, {0.75, 0}, {1.25, 0}, {1.25, 1.5}, {2, 1.5}, {2, 2}}};
  check(s, {10, 4, 0,
            {{{{0, 1.75}, {2, 1.75}}}, {{{0.375, 1.5}, {0.375, 2}}}, {{{1, 0}, {1, 2}}},
             {{{1.625, 1.5}, {1.625, 2}}}, {{{0.75, 0.75}, {1.25, 0.75}}}},
            0.01});
}

TEST(QuadKnownSurfaces, LetterHIsSevenPatches) {
  // Each post is cut where the crossbar meets it: one chord down each post, one across
  // the posts and the bar, one across each post above and below the bar, one through
  // the bar's thickness. Seven rectangles, no interior vertex.
  const Shape s{"H", plane,
                {{0, 0}, {0.5, 0}, {0.5, 1.25}, {1.5, 1.25}, {1.5, 0}, {2, 0}, {2, 3}, {1.5, 3},
                 {1.5, 1.75}, {0.5, 1.75}, {0.5, 3}, {0, 3}}};
  check(s, {16, 7, 0,
            {{{{0.25, 0}, {0.25, 3}}}, {{{1.75, 0}, {1.75, 3}}}, {{{1, 1.25}, {1, 1.75}}}, {{{0, 1.5}, {2, 1.5}}},
             {{{0, 0.625}, {0.5, 0.625}}}, {{{0, 2.375}, {0.5, 2.375}}}, {{{2, 0.625}, {1.5, 0.625}}},
             {{{2, 2.375}, {1.5, 2.375}}}},
            1e-9});
}

TEST(QuadKnownSurfaces, LetterEIsEightPatches) {
  // The spine is cut at every arm's walls: one chord down the spine, one along each arm
  // (through the spine to its outer side), one across the spine between arms, one
  // through each arm's thickness. Eight rectangles, no interior vertex.
  const Shape s{"E", plane,
                {{0, 0}, {2, 0}, {2, 0.5}, {0.5, 0.5}, {0.5, 1.25}, {1.5, 1.25}, {1.5, 1.75},
                 {0.5, 1.75}, {0.5, 2.5}, {2, 2.5}, {2, 3}, {0, 3}}};
  check(s, {18, 8, 0,
            {{{{0.25, 0}, {0.25, 3}}}, {{{1.25, 0}, {1.25, 0.5}}}, {{{1, 1.25}, {1, 1.75}}},
             {{{1.25, 2.5}, {1.25, 3}}}, {{{0, 0.25}, {2, 0.25}}}, {{{0, 0.875}, {0.5, 0.875}}},
             {{{0, 1.5}, {1.5, 1.5}}}, {{{0, 2.125}, {0.5, 2.125}}}, {{{0, 2.75}, {2, 2.75}}}},
            1e-9});
}

TEST(QuadKnownSurfaces, LetterSIsAChainAlongTheStroke) {
  // A smooth S-shaped stroke of constant width (two half circles) has four corners, its
  // ends; its long sides are cut where they bend. The flow runs along the stroke: the ends
  // pair with each other, every other pair joins the two long sides (a chain of patches),
  // and there is no interior vertex.
  const double w = 0.15, r = 0.5;
  const int n = 90;
  // Centre line: about (1, 0.5) counter-clockwise from (1, 0) to (1, 1), then about
  // (1, 1.5) clockwise from (1, 1) to (1, 2). side > 0: to the right of the travel.
  auto at = [&](int k, double side) -> UV {
    if (k <= n) {
      const double a = -kPi / 2 + kPi * k / n, rr = r + side;
      return {1 + rr * std::cos(a), 0.5 + rr * std::sin(a)};
    }
    const double a = -kPi / 2 - kPi * (k - n) / n, rr = r - side;
    return {1 + rr * std::cos(a), 1.5 + rr * std::sin(a)};
  };
  std::vector<UV> loop, right, left;
  for (int k = 0; k <= 2 * n; ++k) right.push_back(at(k, w / 2));
  for (int k = 2 * n; k >= 0; --k) left.push_back(at(k, -w / 2));
  const int cap = 6;
  loop = right;
  for (int c = 1; c < cap; ++c) {  // end cap, right to left
    const double t = double(c) / cap;
    loop.push_back({(1 - t) * right.back()[0] + t * left.front()[0], (1 - t) * right.back()[1] + t * left.front()[1]});
  }
  loop.insert(loop.end(), left.begin(), left.end());
  for (int c = 1; c < cap; ++c) {  // start cap, left to right
    const double t = double(c) / cap;
    loop.push_back({(1 - t) * left.back()[0] + t * right.front()[0], (1 - t) * left.back()[1] + t * right.front()[1]});
  }
  Shape s{"S", wide_cylinder, {{0.4, -0.1}, {1.6, -0.1}, {1.6, 2.1}, {0.4, 2.1}}, 0.01, loop};
  const CycleLayout l = check(s, {-1, -1, 0, {}, 0.01});
  const double len = l.boundary.length();
  auto near = [](const UV& p, const std::vector<UV>& line) {
    double d = 1e300;
    for (const UV& q : line) d = std::min(d, std::hypot(p[0] - q[0], p[1] - q[1]));
    return d;
  };
  // 0: start cap, 1: end cap, 2: right side, 3: left side.
  auto kind = [&](int k) {
    const UV m = uv_of(l.boundary.at(0.5 * (l.segmentation.start(k) + l.segmentation.end(k, len))), s);
    if (std::hypot(m[0] - 1, m[1] - 0) < w) return 0;
    if (std::hypot(m[0] - 1, m[1] - 2) < w) return 1;
    return near(m, right) < near(m, left) ? 2 : 3;
  };
  int ends = 0, across = 0;
  for (const auto& [i, j] : l.pairs) {
    const int a = std::min(kind(i), kind(j)), b = std::max(kind(i), kind(j));
    ends += a == 0 && b == 1;
    across += a == 2 && b == 3;
  }
  EXPECT_EQ(ends, 1) << "the stroke's two ends should pair";
  EXPECT_EQ(across, static_cast<int>(l.pairs.size()) - 1) << "all other pairs cross the stroke";
  EXPECT_EQ(static_cast<int>(l.patches.size()), across) << "a chain: one patch per crossing pair";
}

}  // namespace
}  // namespace sketchlift::quad
