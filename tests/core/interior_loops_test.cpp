// Faces with holes (thesis 3.4): interior loops bridged into one cycle.
#include "core/quad/interior_loops.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "core/errors.h"
#include "core/mesh/mesh_checks.h"
#include "core/mesh/quad_quality.h"
#include "core/quad/closed_curve.h"
#include "core/quad/quadrangulate.h"
#include "quad_test_shapes.h"

namespace sketchlift::quad {
namespace {

using test::polygon2;

double signed_area_z(const Polyline3& p) {
  double a = 0;
  for (size_t k = 0; k < p.size(); ++k) a += 0.5 * p[k].cross(p[(k + 1) % p.size()]).z();
  return a;
}

/// Every sample of the forward range (from, to) of `loop` lies on the straight segment a-b.
void expect_on_segment(const Polyline3& loop, std::array<int, 2> range, const Vec3& a, const Vec3& b) {
  const int n = static_cast<int>(loop.size());
  for (int k = range[0];; k = (k + 1) % n) {
    const Vec3& x = loop[static_cast<size_t>(k)];
    const double t = std::clamp((x - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    EXPECT_LT((a + t * (b - a) - x).norm(), 1e-12) << k;
    if (k == range[1]) break;
  }
}

TEST(InteriorLoops, BridgedLoopWalksOuterBridgeHoleBridge) {
  const Polyline3 outer = polygon2({{0, 0}, {3, 0}, {3, 3}, {0, 3}});
  const Polyline3 hole = polygon2({{1, 1}, {2, 1}, {2, 2}, {1, 2}});  // same orientation: reversed
  const BridgedLoop b = bridge_interior_loops(outer, {hole});
  ASSERT_EQ(b.bridges.size(), 1u);
  ASSERT_EQ(b.bridge_sides.size(), 2u);
  // Matched parallel sides 1 apart; the shortest bridge, centred on them, is 1 long.
  EXPECT_NEAR((b.bridges[0][0] - b.bridges[0][1]).norm(), 1.0, 1e-12);
  // Outer + hole samples, both bridge ends twice, the bridge's inner samples twice.
  const size_t inner = (b.loop.size() - outer.size() - hole.size() - 2) / 2;
  EXPECT_EQ(inner, 19u);  // 1 / 0.05 intervals
  EXPECT_EQ(b.loop.size(), outer.size() + hole.size() + 2 + 2 * inner);
  EXPECT_EQ(b.joins.size(), 4u);
  // The hole is walked against the outer loop: area = 9 - 1.
  EXPECT_NEAR(signed_area_z(b.loop), 8.0, 1e-9);
  // Both sides are the same straight segment, with the same samples in opposite order.
  expect_on_segment(b.loop, b.bridge_sides[0], b.bridges[0][0], b.bridges[0][1]);
  expect_on_segment(b.loop, b.bridge_sides[1], b.bridges[0][0], b.bridges[0][1]);
  const int n0 = b.bridge_sides[0][1] - b.bridge_sides[0][0];
  const int n1 = (b.bridge_sides[1][1] + static_cast<int>(b.loop.size()) - b.bridge_sides[1][0]) %
                 static_cast<int>(b.loop.size());
  ASSERT_EQ(n0, n1);
  for (int k = 0; k <= n0; ++k)
    EXPECT_EQ(b.loop[static_cast<size_t>(b.bridge_sides[0][0] + k)],
              b.loop[static_cast<size_t>((b.bridge_sides[1][1] - k + b.loop.size()) % b.loop.size())]);
}

TEST(InteriorLoops, TwoHolesBridgesCrossNoLoop) {
  const Polyline3 outer = polygon2({{0, 0}, {5, 0}, {5, 3}, {0, 3}});
  const Polyline3 h0 = polygon2({{1, 1}, {1, 2}, {2, 2}, {2, 1}});  // already opposite
  const Polyline3 h1 = polygon2({{3, 1}, {4, 1}, {4, 2}, {3, 2}});
  const BridgedLoop b = bridge_interior_loops(outer, {h0, h1});
  ASSERT_EQ(b.bridges.size(), 2u);
  EXPECT_EQ(b.bridge_sides.size(), 4u);
  EXPECT_EQ(b.joins.size(), 8u);
  EXPECT_NEAR(signed_area_z(b.loop), 15.0 - 2.0, 1e-9);
  // No bridge passes through a hole: every bridge sample is outside both squares' interiors.
  for (const auto& br : b.bridges)
    for (int k = 1; k < 20; ++k) {
      const Vec3 x = br[0] + (br[1] - br[0]) * (k / 20.0);
      for (double x0 : {1.0, 3.0})
        EXPECT_FALSE(x.x() > x0 + 1e-9 && x.x() < x0 + 1 - 1e-9 && x.y() > 1 + 1e-9 && x.y() < 2 - 1e-9)
            << x.transpose();
    }
}

TEST(InteriorLoops, LockedBridgeSidesStayOneSegmentEach) {
  const Polyline3 outer = polygon2({{0, 0}, {3, 0}, {3, 3}, {0, 3}});
  const Polyline3 hole = polygon2({{1, 1}, {2, 1}, {2, 2}, {1, 2}});
  const HoledMesh r = quadrangulate_with_holes(outer, {hole}, 0.1, {}, Deadline::never());
  const BridgedLoop& b = r.bridged;
  const CycleLayout& l = r.layout;
  const ClosedCurve c = make_closed_curve(b.loop);
  for (const auto& side : b.bridge_sides) {
    const double from = c.arc[static_cast<size_t>(side[0])];
    const double to = side[1] == 0 ? c.length() : c.arc[static_cast<size_t>(side[1])];
    int found = -1;
    for (int k = 0; k < l.segments(); ++k)
      if (std::abs(l.segmentation.start(k) - from) < 1e-9) found = k;
    ASSERT_GE(found, 0);
    EXPECT_EQ(l.segmentation.locked[static_cast<size_t>(found)], 1);
    EXPECT_NEAR(l.segmentation.end(found, c.length()), to, 1e-9);
  }
}

// ---- meshing faces with holes -----------------------------------------------------------

/// A planar face: outer loop and holes in the z = 0 plane, then moved rigidly into a tilted
/// plane (so "planar" is not just "z = 0").
struct Face {
  Polyline3 outer;
  std::vector<Polyline3> holes;
  double area = 0;  ///< outer area minus the holes' areas
};

const Eigen::Isometry3d& tilt() {
  static const Eigen::Isometry3d t = [] {
    Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
    m.rotate(Eigen::AngleAxisd(0.6, Vec3(1, 2, 0.5).normalized()));
    m.pretranslate(Vec3(0.3, -1.2, 2.0));
    return m;
  }();
  return t;
}

Face tilted(const Polyline3& outer, const std::vector<Polyline3>& holes) {
  Face f;
  f.area = std::abs(signed_area_z(outer));
  for (const Polyline3& h : holes) f.area -= std::abs(signed_area_z(h));
  auto move = [](Polyline3 p) {
    for (Vec3& x : p) x = tilt() * x;
    return p;
  };
  f.outer = move(outer);
  for (const Polyline3& h : holes) f.holes.push_back(move(h));
  return f;
}

Polyline3 ellipse(double cx, double cy, double rx, double ry, int n) {
  Polyline3 out;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * k / n;
    out.emplace_back(cx + rx * std::cos(a), cy + ry * std::sin(a), 0);
  }
  return out;
}

/// A "D": a straight stem at x = x0 from y0 - ry to y0 + ry and a half ellipse bowing right.
Polyline3 letter_d(double x0, double y0, double rx, double ry, double step) {
  Polyline3 out;
  const int stem = static_cast<int>(std::ceil(2 * ry / step));
  for (int k = 0; k < stem; ++k) out.emplace_back(x0, y0 + ry - 2 * ry * k / stem, 0);
  const int bow = static_cast<int>(std::ceil(std::numbers::pi * 0.5 * (rx + ry) / step));
  for (int k = 0; k < bow; ++k) {
    const double a = -std::numbers::pi / 2 + std::numbers::pi * k / bow;
    out.emplace_back(x0 + rx * std::cos(a), y0 + ry * std::sin(a), 0);
  }
  return out;
}

std::map<std::string, Face> faces() {
  std::map<std::string, Face> f;
  const Polyline3 square = polygon2({{0, 0}, {3, 0}, {3, 3}, {0, 3}});
  f["centred_square"] = tilted(square, {polygon2({{1, 1}, {2, 1}, {2, 2}, {1, 2}})});
  f["off_centre_square"] = tilted(square, {polygon2({{0.8, 1}, {1.8, 1}, {1.8, 2}, {0.8, 2}})});
  f["circle_in_square"] = tilted(square, {ellipse(1.5, 1.5, 0.7, 0.7, 96)});
  f["annulus"] = tilted(ellipse(0, 0, 1.5, 1.5, 160), {ellipse(0, 0, 0.7, 0.7, 96)});
  f["two_holes"] = tilted(polygon2({{0, 0}, {5, 0}, {5, 3}, {0, 3}}),
                          {polygon2({{1, 1}, {2, 1}, {2, 2}, {1, 2}}), polygon2({{3, 1}, {4, 1}, {4, 2}, {3, 2}})});
  f["letter_o"] = tilted(ellipse(0, 0, 1.1, 1.6, 160), {ellipse(0, 0, 0.55, 1.0, 100)});
  f["letter_d"] = tilted(letter_d(0, 1.5, 2.0, 1.5, 0.05), {letter_d(0.6, 1.5, 0.9, 0.8, 0.05)});
  f["letter_a"] = tilted(polygon2({{0, 0}, {0.9, 0}, {1.15, 0.9}, {1.85, 0.9}, {2.1, 0}, {3, 0}, {1.9, 4}, {1.1, 4}}),
                         {polygon2({{1.3, 1.6}, {1.7, 1.6}, {1.5, 2.8}})});
  f["circle_in_rectangle"] = tilted(polygon2({{0, 0}, {4, 0}, {4, 2}, {0, 2}}), {ellipse(2, 1, 0.6, 0.6, 80)});
  f["ellipse_in_circle"] = tilted(ellipse(0, 0, 2, 2, 160), {ellipse(0.3, 0, 0.8, 0.5, 80)});
  f["two_circles"] = tilted(polygon2({{0, 0}, {5, 0}, {5, 3}, {0, 3}}),
                            {ellipse(1.5, 1.5, 0.6, 0.6, 80), ellipse(3.5, 1.5, 0.6, 0.6, 80)});
  f["three_holes"] = tilted(polygon2({{0, 0}, {7, 0}, {7, 3}, {0, 3}}),
                            {polygon2({{1, 1}, {2, 1}, {2, 2}, {1, 2}}), polygon2({{3, 1}, {4, 1}, {4, 2}, {3, 2}}),
                             polygon2({{5, 1}, {6, 1}, {6, 2}, {5, 2}})});
  f["three_circles"] = tilted(polygon2({{0, 0}, {7, 0}, {7, 3}, {0, 3}}), {ellipse(1.5, 1.5, 0.5, 0.5, 80),
                                                                         ellipse(3.5, 1.5, 0.5, 0.5, 80),
                                                                         ellipse(5.5, 1.5, 0.5, 0.5, 80)});
  f["circle_and_square"] = tilted(polygon2({{0, 0}, {5, 0}, {5, 3}, {0, 3}}),
                                  {ellipse(1.5, 1.5, 0.5, 0.5, 80), polygon2({{3, 1}, {4, 1}, {4, 2}, {3, 2}})});
  f["two_holes_diagonal"] = tilted(polygon2({{0, 0}, {5, 0}, {5, 4}, {0, 4}}),
                                   {polygon2({{1, 1}, {2, 1}, {2, 2}, {1, 2}}), polygon2({{3, 2}, {4, 2}, {4, 3}, {3, 3}})});
  return f;
}

double distance_to_polyline(const Vec3& x, const Polyline3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < p.size(); ++k) {
    const Vec3& a = p[k];
    const Vec3& b = p[(k + 1) % p.size()];
    const double t = std::clamp((x - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * (b - a) - x).norm());
  }
  return best;
}

/// The layout a designer draws for each face, from its shape (docs/design/quad_holes.md):
/// one hole makes the face an annulus, laid out as a ring of patches, each joining an outer
/// segment to the hole piece facing it; the bridge's two sides are the ring's poly-chord and
/// both bridge ends split a segment. So: segments = 2 (bridge sides) + (outer segments + 1)
/// + (hole segments + 1), patches = outer segments + 1 (the ring crosses every radial
/// chord), no interior vertex, every other pair outer-hole.
struct Designed {
  int segments, patches, irregular, outer_hole, hole_hole;
  double min_sj;  ///< floor under the measured scaled Jacobian (edge_length 0.1)
  double max_quads = 3;  ///< ceiling on quads, in face area / h^2
};
const std::map<std::string, Designed>& designed() {
  static const std::map<std::string, Designed> d = {
      // 4 sides facing 4 sides.
      {"centred_square", {12, 5, 0, 5, 0, 0.70}},
      {"off_centre_square", {12, 5, 0, 5, 0, 0.62}},
      // The square's 4 corners carried onto the circle: 4 quarter arcs, each facing a side.
      {"circle_in_square", {12, 5, 0, 5, 0, 0.70}},
      {"circle_in_rectangle", {12, 5, 0, 5, 0, 0.47}},
      // A cornerless outer loop gets thesis 3.2.1's cuts (curvature maximum, half-way round,
      // halves split until near linear: 4 quarter arcs), the hole their images.
      {"annulus", {12, 5, 0, 5, 0, 0.99}},
      {"letter_o", {12, 5, 0, 5, 0, 0.84}},
      {"ellipse_in_circle", {12, 5, 0, 5, 0, 0.65}},
      // The D: stem and bow (split once by the near-linear test: 3 segments) round a D-shaped
      // counter (3 likewise) whose corners face the outer ones: (3 + 1) + (3 + 1) + 2.
      {"letter_d", {10, 4, 0, 4, 0, 0.61}},
      // Two holes: each bridged to the outer loop, each its own ring. The face parts half-way
      // between them: the long sides are cut there (outer: 2 short sides split by the bridge
      // ends + 2 halved long sides = 8; holes 5 + 5; bridge sides 4). The sides facing each
      // other are one chord crossing both rings; ring 1 crosses hole 1's 5 chords, ring 2
      // hole 2's: 10 patches, no interior vertex, pairs: 8 outer-hole, 1 hole-hole.
      // The cut points are locked (through the gap between the holes, radial_hole_segments).
      {"two_holes", {22, 10, 0, 8, 1, 0.43}},
      // Two circles: the same rings, the long sides cut where the nearest hole changes (the
      // cells' common points) and each circle cut at the images of its cell's 4 corners.
      {"two_circles", {22, 10, 0, 8, 1, 0.64}},
      // A circle and a square side by side: the same two rings (the circle cut at its
      // cell's corners, the square by its own).
      {"circle_and_square", {22, 10, 0, 8, 1, 0.31}},
      // Three circles in a row, three rings: outer 4 corners + 2 x 2 cell-change points
      // + 3 bridge ends = 11; circles 3 x (4 + 1) = 15; bridge sides 6: 32. Patches 3 x 5;
      // 13 chords, 2 between neighbouring circles, 11 outer-hole.
      {"three_circles", {32, 15, 0, 11, 2, 0.58}},
      // Three squares in a row: the same three rings. Outer 4 corners + the 4 points where
      // the nearest square changes (x = 2.5, 4.5 on both long sides) + 3 bridge ends = 11;
      // squares 3 x (4 sides + 1 split by the bridge end, never at a corner) = 15; bridge
      // sides 6: 32. Patches 3 x 5; pairs 11 outer-square, 2 between neighbouring squares.
      {"three_holes", {32, 15, 0, 11, 2, 0.43}},
      // Two squares on a diagonal of a 5x4 rectangle: the same two rings as two_holes. The
      // face parts through the gap between the squares (x = 2.5, from the middle of their
      // closest corners (2, 2) and (3, 2)), on the top and bottom sides: outer 4 corners + 2
      // cuts + 2 bridge ends = 8, squares 5 + 5, bridge sides 4: 22. Each square's left or
      // right side faces the outer side of its cell, its top and bottom the outer pieces of
      // its cell; the first square's right side faces the second's left: 8 outer-hole, 1
      // hole-hole, 10 patches.
      // Measured min SJ 0.090 and 5980 quads (3.3 x area / h^2): the strip between the
      // facing sides is sheared (its sides run from (2, 1) down to (2.5, 0) and from (3, 3) up
      // to (2.5, 4)), and every chord takes the longest curve it crosses.
      {"two_holes_diagonal", {22, 10, 0, 8, 1, 0.08, 3.5}},
  };
  return d;
}

class HoledFace : public ::testing::TestWithParam<const char*> {};

TEST_P(HoledFace, MeshesWatertightUnfoldedAndWelded) {
  const Face face = faces().at(GetParam());
  const HoledMesh r = quadrangulate_with_holes(face.outer, face.holes, 0.1, {}, Deadline::never());
  const PolyMesh& m = r.mesh;
  const MeshCheck check = check_mesh(m);
  const QuadQuality q = quad_quality(m);
  // Pair kinds: a segment is on the outer loop, on a hole, or a bridge side.
  auto kind = [&](int k) {
    const Vec3 x = r.layout.boundary.at(r.layout.segmentation.start(k) +
                                        0.5 * r.layout.segmentation.length_of(k, r.layout.boundary.length()));
    if (distance_to_polyline(x, face.outer) < 1e-9) return 0;
    for (const Polyline3& h : face.holes)
      if (distance_to_polyline(x, h) < 1e-9) return 1;
    return 2;
  };
  int outer_outer = 0, outer_hole = 0, hole_hole = 0;
  for (const auto& pr : r.layout.pairs) {
    const int a = kind(pr[0]), b = kind(pr[1]);
    if (a == 2 || b == 2) continue;
    outer_outer += a == 0 && b == 0;
    outer_hole += a != b;
    hole_hole += a == 1 && b == 1;
  }
  std::cout << GetParam() << ": segments " << r.layout.segments() << " patches " << r.layout.patches.size()
            << " irregular " << r.layout.irregular_vertices << " pairs outer-outer " << outer_outer
            << " outer-hole " << outer_hole << " hole-hole " << hole_hole
            << " quads " << m.faces.size() << " min SJ " << q.min << " mean " << q.mean
            << " loops " << check.boundary_loops << "\n";
  const Designed& want = designed().at(GetParam());
  EXPECT_EQ(r.layout.segments(), want.segments);
  EXPECT_EQ(static_cast<int>(r.layout.patches.size()), want.patches);
  EXPECT_EQ(r.layout.irregular_vertices, want.irregular);
  EXPECT_EQ(outer_hole, want.outer_hole);
  EXPECT_EQ(hole_hole, want.hole_hole);
  EXPECT_EQ(outer_outer, 0);
  EXPECT_TRUE(check.watertight);
  EXPECT_EQ(check.boundary_loops, 1 + static_cast<int>(face.holes.size()));
  EXPECT_GT(q.min, want.min_sj);
  const std::vector<char> folded = folded_faces(m, std::vector<int>(m.faces.size(), 0));
  EXPECT_EQ(std::count(folded.begin(), folded.end(), 1), 0);
  EXPECT_EQ(q.quads, static_cast<int>(m.faces.size()));
  // Quad count: between the face's area over h^2 and three times that (the chords take the
  // longest curve they cross; measured for h = 0.1: 1800, 1920, 1800, 864, 860, 616, 3300, 3520, 3552, 5154, 4500, 5980,
  // 2040, 2193).
  EXPECT_GE(static_cast<double>(m.faces.size()), face.area / 0.01);
  EXPECT_LE(static_cast<double>(m.faces.size()), want.max_quads * face.area / 0.01);
  // The bridge is a ring of the layout: its two sides are one pair.
  for (const auto& br : r.bridged.bridges) {
    int pairs = 0;
    for (const auto& pr : r.layout.pairs) {
      auto at = [&](int k, const Vec3& x) {
        return (r.layout.boundary.at(r.layout.segmentation.start(k)) - x).norm() < 1e-9;
      };
      pairs += (at(pr[0], br[0]) && at(pr[1], br[1])) || (at(pr[0], br[1]) && at(pr[1], br[0]));
    }
    EXPECT_EQ(pairs, 1);
  }
  // Planar input: every vertex on the plane; every quad faces the same way; the quads tile
  // the face exactly once (their area is the face's: no overlap, nothing filled in the holes).
  const Vec3 n = tilt().linear() * Vec3::UnitZ(), o = tilt().translation();
  double area = 0, off_plane = 0;
  int backwards = 0;
  for (const Vec3& x : m.vertices) off_plane = std::max(off_plane, std::abs((x - o).dot(n)));
  for (const auto& f : m.faces) {
    const Vec3 fa = 0.5 * (m.vertices[f[2]] - m.vertices[f[0]]).cross(m.vertices[f[3]] - m.vertices[f[1]]);
    backwards += fa.dot(n) <= 0;
    area += fa.dot(n);
  }
  EXPECT_LT(off_plane, 1e-9);
  EXPECT_EQ(backwards, 0) << "quads facing against the plane's normal (a fold)";
  EXPECT_NEAR(area, face.area, 1e-3 * face.area);
  // Boundary interpolated: every vertex of a boundary edge lies on the outer loop or a hole;
  // and none lies inside a bridge (both sides welded into interior vertices).
  std::map<std::pair<int, int>, int> uses;
  for (const auto& f : m.faces)
    for (size_t k = 0; k < f.size(); ++k) {
      const int a = f[k], b = f[(k + 1) % f.size()];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  int boundary_vertices = 0;
  for (const auto& [e, count] : uses) {
    if (count != 1) continue;
    for (int v : {e.first, e.second}) {
      const Vec3& x = m.vertices[static_cast<size_t>(v)];
      double d = distance_to_polyline(x, face.outer);
      for (const Polyline3& h : face.holes) d = std::min(d, distance_to_polyline(x, h));
      EXPECT_LT(d, 1e-9);
      for (const auto& br : r.bridged.bridges) {
        const double t = (x - br[0]).dot(br[1] - br[0]) / (br[1] - br[0]).squaredNorm();
        if (t > 1e-6 && t < 1 - 1e-6) {
          EXPECT_GT((br[0] + t * (br[1] - br[0]) - x).norm(), 1e-7);
        }
      }
      ++boundary_vertices;
    }
  }
  EXPECT_GT(boundary_vertices, 0);
}

INSTANTIATE_TEST_SUITE_P(Shapes, HoledFace,
                         ::testing::Values("centred_square", "off_centre_square", "circle_in_square", "annulus", "letter_d",
                                           "letter_o", "two_holes", "two_circles", "circle_and_square", "three_circles",
                                           "three_holes", "two_holes_diagonal", "circle_in_rectangle",
                                           "ellipse_in_circle"),
                         [](const auto& info) { return std::string(info.param); });

class RefusedHoledFace : public ::testing::TestWithParam<const char*> {};

// Known limitation (docs/design/quad_holes.md): the "A" folds; the mesher says so
// (Unsolvable at /holes) instead of returning overlapping quads.
TEST_P(RefusedHoledFace, IsUnsolvableNotFolded) {
  const Face face = faces().at(GetParam());
  try {
    quadrangulate_with_holes(face.outer, face.holes, 0.1, {}, Deadline::never());
    ADD_FAILURE() << "expected Unsolvable";
  } catch (const Unsolvable& e) {
    std::cout << GetParam() << ": " << e.what() << "\n";
    EXPECT_EQ(e.where().front().pointer, "/holes");
  }
}

INSTANTIATE_TEST_SUITE_P(Shapes, RefusedHoledFace,
                         ::testing::Values("letter_a"),
                         [](const auto& info) { return std::string(info.param); });

// ---- faces with holes inside a curve network (CurveNetwork::holes, quadrangulate) --------

/// A square [x0, x1] x [y0, y1] as four curves (bottom, right, top, left: counter-clockwise)
/// appended to `net`; returns the cycle over them.
Cycle square_curves(CurveNetwork& net, const std::string& name, double x0, double y0, double x1, double y1) {
  const std::array<Vec3, 4> c = {Vec3(x0, y0, 0), Vec3(x1, y0, 0), Vec3(x1, y1, 0), Vec3(x0, y1, 0)};
  Cycle cycle;
  for (int k = 0; k < 4; ++k) {
    const int samples = 1 + static_cast<int>(std::ceil((c[(k + 1) % 4] - c[k]).norm() / 0.05));
    cycle.push_back({static_cast<int>(net.curves.size()), false});
    net.curves.push_back({name + std::to_string(k), test::line(c[k], c[(k + 1) % 4], samples)});
  }
  return cycle;
}

TEST(InteriorLoopsNetwork, SquareWithHoleMeshesAsOneFace) {
  CurveNetwork net;
  net.cycles.push_back(square_curves(net, "o", 0, 0, 3, 3));
  net.cycles.push_back(square_curves(net, "h", 1, 1, 2, 2));
  net.holes = {{0, 1}};
  QuadrangulateOptions o;
  o.edge_length = 0.1;
  const Quadrangulation q = quadrangulate(net, o, Deadline::never());
  const MeshCheck check = check_mesh(q.mesh);
  EXPECT_TRUE(q.watertight);
  EXPECT_EQ(check.boundary_loops, 2);
  EXPECT_GT(q.min_scaled_jacobian, 0.5);
  double area = 0;
  for (const auto& f : q.mesh.faces)
    area += 0.5 * (q.mesh.vertices[f[2]] - q.mesh.vertices[f[0]]).cross(q.mesh.vertices[f[3]] - q.mesh.vertices[f[1]]).z();
  EXPECT_NEAR(area, 8.0, 1e-9);  // straight sides: the quads tile the face exactly
  ASSERT_EQ(q.cycles.size(), 2u);
  EXPECT_EQ(q.cycles[0].patches, 5);  // a ring of patches round the hole
  EXPECT_EQ(q.cycles[0].segments, 12);
  EXPECT_EQ(q.cycles[1].patches, 0);  // the hole is a boundary only
  EXPECT_EQ(q.cycles[1].segments, 0);
  // Reported as given: four curves each, the network as given.
  EXPECT_EQ(q.cycles[0].curves.size(), 4u);
  EXPECT_EQ(q.network.curves.size(), 8u);
  int patches0 = 0;
  for (const Patch& p : q.patches) patches0 += p.cycle == 0;
  EXPECT_EQ(patches0, 5);
}

TEST(InteriorLoopsNetwork, AHoleOffItsFacesPlaneIsInvalidInput) {
  // The square hole of SquareWithHoleMeshesAsOneFace, lifted 5 units off the face.
  CurveNetwork net;
  net.cycles.push_back(square_curves(net, "o", 0, 0, 3, 3));
  net.cycles.push_back(square_curves(net, "h", 1, 1, 2, 2));
  for (std::size_t c = 4; c < 8; ++c)
    for (Vec3& p : net.curves[c].points) p.z() += 5.0;
  net.holes = {{0, 1}};
  try {
    quadrangulate(net, {}, Deadline::never());
    FAIL() << "a floating hole was meshed";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.where().front().pointer, "/holes/0/1");
    EXPECT_NE(std::string(e.what()).find("must lie on its face"), std::string::npos) << e.what();
  }
  // Lifted by a tenth of the face's size (a gently domed face), it still meshes.
  for (std::size_t c = 4; c < 8; ++c)
    for (Vec3& p : net.curves[c].points) p.z() -= 5.0 - 0.3;
  QuadrangulateOptions o;
  o.edge_length = 0.1;
  EXPECT_NO_THROW(quadrangulate(net, o, Deadline::never()));
}

TEST(InteriorLoopsNetwork, FilledHoleWeldsWithItsFace) {
  CurveNetwork net;
  net.cycles.push_back(square_curves(net, "o", 0, 0, 3, 3));
  net.cycles.push_back(square_curves(net, "h", 1, 1, 2, 2));
  net.cycles.push_back(net.cycles[1]);  // the same curves again: a face filling the hole
  net.holes = {{0, 1}};
  QuadrangulateOptions o;
  o.edge_length = 0.1;
  const Quadrangulation q = quadrangulate(net, o, Deadline::never());
  const MeshCheck check = check_mesh(q.mesh);
  EXPECT_TRUE(q.watertight);
  EXPECT_EQ(check.boundary_loops, 1);  // welded along the hole's curves
  EXPECT_EQ(check.t_junctions, 0);
  EXPECT_GT(q.min_scaled_jacobian, 0.5);
  EXPECT_EQ(q.cycles[2].patches, 1);
}

/// A circle of `samples` points round (cx, cy) as one closed curve appended to `net`; returns
/// the cycle over it.
Cycle circle_curve(CurveNetwork& net, double cx, double cy, double r, int samples) {
  Polyline3 circle;
  for (int k = 0; k <= samples; ++k) {
    const double t = 2 * std::numbers::pi * (k % samples) / samples;
    circle.push_back(Vec3(cx + r * std::cos(t), cy + r * std::sin(t), 0));
  }
  net.curves.push_back({"hole", circle});
  return {{static_cast<int>(net.curves.size()) - 1, false}};
}

/// Area of the quads projected on the z = 0 plane.
double projected_area(const PolyMesh& mesh) {
  double area = 0;
  for (const auto& f : mesh.faces)
    area += 0.5 * (mesh.vertices[f[2]] - mesh.vertices[f[0]]).cross(mesh.vertices[f[3]] - mesh.vertices[f[1]]).z();
  return area;
}

/// `net` (cycle 0 the outer face, the others its holes) meshed at edge 0.1, expecting what a
/// holed face over the network path must be: no folded quad, watertight, one boundary loop
/// more than holes, cycle 0 with `segments` / `patches` and the holes without patches, and
/// the quads' area within `area_tol` of `area`.
Quadrangulation expect_network_face(const CurveNetwork& net, int segments, int patches, double area, double area_tol) {
  QuadrangulateOptions o;
  o.edge_length = 0.1;
  const Quadrangulation q = quadrangulate(net, o, Deadline::never());
  const std::vector<char> folded = folded_faces(q.mesh, std::vector<int>(q.mesh.faces.size(), 0));
  EXPECT_EQ(std::count(folded.begin(), folded.end(), 1), 0);
  EXPECT_TRUE(q.watertight);
  EXPECT_EQ(check_mesh(q.mesh).boundary_loops, static_cast<int>(net.holes.size()) + 1);
  EXPECT_EQ(q.cycles.size(), net.cycles.size());
  EXPECT_EQ(q.cycles[0].segments, segments);
  EXPECT_EQ(q.cycles[0].patches, patches);
  for (size_t c = 1; c < q.cycles.size(); ++c) EXPECT_EQ(q.cycles[c].patches, 0) << c;
  EXPECT_NEAR(projected_area(q.mesh), area, area_tol);
  std::cout << "network face: quads " << q.mesh.faces.size() << " min SJ " << q.min_scaled_jacobian << "\n";
  return q;
}

// The circle hole over the network path (one closed curve as the hole's cycle): the square's
// corners carried onto the circle, a ring of 5 patches as in HoledFace/circle_in_square.
TEST(InteriorLoopsNetwork, CircleHoleMeshesAsARing) {
  CurveNetwork net;
  net.cycles.push_back(square_curves(net, "o", 0, 0, 3, 3));
  net.cycles.push_back(circle_curve(net, 1.5, 1.5, 0.7, 96));
  net.holes = {{0, 1}};
  const double polygon = 0.5 * 96 * 0.49 * std::sin(2 * std::numbers::pi / 96);  // the 96-gon hole
  const Quadrangulation q = expect_network_face(net, 12, 5, 9.0 - polygon, 1e-3);
  EXPECT_GT(q.min_scaled_jacobian, 0.5);
}

// Two holes over the network path: the double ring of HoledFace/two_holes, welded across
// both bridges.
TEST(InteriorLoopsNetwork, TwoHolesMeshAsTwoRings) {
  CurveNetwork net;
  net.cycles.push_back(square_curves(net, "o", 0, 0, 5, 3));
  net.cycles.push_back(square_curves(net, "a", 1, 1, 2, 2));
  net.cycles.push_back(square_curves(net, "b", 3, 1, 4, 2));
  net.holes = {{0, 1}, {0, 2}};
  expect_network_face(net, 22, 10, 13.0, 1e-9);  // straight sides: exact
}

// Two circle holes over the network path, each one closed curve: two rings as in
// HoledFace/two_circles.
TEST(InteriorLoopsNetwork, TwoCircleHolesMeshAsTwoRings) {
  CurveNetwork net;
  net.cycles.push_back(square_curves(net, "o", 0, 0, 5, 3));
  for (double cx : {1.5, 3.5}) net.cycles.push_back(circle_curve(net, cx, 1.5, 0.6, 80));
  net.holes = {{0, 1}, {0, 2}};
  const double polygon = 0.5 * 80 * 0.36 * std::sin(2 * std::numbers::pi / 80);  // each 80-gon hole
  expect_network_face(net, 22, 10, 15.0 - 2 * polygon, 1e-3 * (15.0 - 2 * polygon));  // holes resampled
}

TEST(InteriorLoopsNetwork, BadHolesAreInvalidInputAtTheirPointer) {
  CurveNetwork net;
  net.cycles.push_back(square_curves(net, "o", 0, 0, 3, 3));
  net.cycles.push_back(square_curves(net, "h", 1, 1, 2, 2));
  net.cycles.push_back(square_curves(net, "x", 5, 5, 6, 6));  // outside the face
  net.cycles.push_back(square_curves(net, "t", 0, 1, 1, 2));  // touching the outer loop
  auto pointer_of = [&](std::vector<std::array<int, 2>> holes) -> std::string {
    CurveNetwork n = net;
    n.holes = std::move(holes);
    try {
      quadrangulate(n, {}, Deadline::never());
    } catch (const InvalidInput& e) {
      return e.where().front().pointer;
    }
    return "no error";
  };
  EXPECT_EQ(pointer_of({{0, 7}}), "/holes/0/1");
  EXPECT_EQ(pointer_of({{-1, 1}}), "/holes/0/0");
  EXPECT_EQ(pointer_of({{0, 0}}), "/holes/0/1");
  EXPECT_EQ(pointer_of({{0, 1}, {2, 1}}), "/holes/1/1");   // a hole twice
  EXPECT_EQ(pointer_of({{0, 1}, {1, 2}}), "/holes/1/0");   // a hole with a hole
  EXPECT_EQ(pointer_of({{0, 2}}), "/holes/0/1");           // not inside
  EXPECT_EQ(pointer_of({{0, 3}}), "/holes/0/1");           // touching the outer loop
  CurveNetwork found = net;
  found.cycles.clear();
  found.holes = {{0, 1}};
  EXPECT_THROW(quadrangulate(found, {}, Deadline::never()), InvalidInput);
}

TEST(InteriorLoops, DegenerateHolesAreInvalidInput) {
  const Polyline3 outer = polygon2({{0, 0}, {3, 0}, {3, 3}, {0, 3}});
  EXPECT_THROW(bridge_interior_loops(outer, {Polyline3{{1, 1, 0}, {2, 1, 0}}}), InvalidInput);
  EXPECT_THROW(bridge_interior_loops(outer, {Polyline3{{1, 1, 0}, {2, 1, 0}, {3, 1, 0}}}), InvalidInput);
}

}  // namespace
}  // namespace sketchlift::quad
