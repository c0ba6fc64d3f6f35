#include "core/quad/cycle_layout.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <numbers>
#include <optional>

#include "core/errors.h"
#include "core/mesh/mesh_checks.h"
#include "core/mesh/quad_quality.h"
#include "cycle_mesh_checks.h"
#include "quad_test_shapes.h"

namespace sketchlift::quad {
namespace {

using test::polygon2;
using Surface = std::function<Vec3(double, double)>;

struct Expect {
  int patches = -1;
  int irregular = -1;
  int segments = -1;
  bool fallback = false;  ///< the layout is a fallback (CycleLayoutOptions::fallback)
};

/// Lays out and meshes `loop`, asserting the invariants every cycle must meet; returns the
/// layout. `surface`/`bound`: the known surface the loop was cut from and the allowed
/// distance of every mesh vertex from it.
CycleLayout check(const Polyline3& loop, const Expect& e, const Surface* surface = nullptr,
                  double bound = 0) {
  const CycleLayout l = cycle_layout(loop, {}, {}, Deadline::never());
  if (e.patches >= 0) {
    EXPECT_EQ(static_cast<int>(l.patches.size()), e.patches);
  }
  if (e.irregular >= 0) {
    EXPECT_EQ(l.irregular_vertices, e.irregular);
  }
  if (e.segments >= 0) {
    EXPECT_EQ(l.segments(), e.segments);
  }
  EXPECT_EQ(l.fallback, e.fallback);
  double size = 0;
  for (const Vec3& p : loop) size = std::max(size, p.norm());
  const PolyMesh mesh = mesh_cycle_layout(l, chord_intervals(l, 0.05 * size));
  test::expect_valid_cycle_mesh(mesh, loop, size);
  if (surface) {
    double worst = 0;
    for (const Vec3& v : mesh.vertices) worst = std::max(worst, test::distance_to_surface(v, *surface, {{0, 0}, {1, 1}}));
    EXPECT_LT(worst, bound);
  }
  return l;
}

TEST(CycleLayout, SquareIsOnePatch) {
  const CycleLayout l = check(polygon2({{0, 0}, {1, 0}, {1, 1}, {0, 1}}), {1, 0, 4});
  EXPECT_EQ(l.pairs, (std::vector<std::array<int, 2>>{{0, 2}, {1, 3}}));
}

TEST(CycleLayout, TriangleIsThreePatchesAroundOneVertex) {
  check(test::regular_polygon(3), {3, 1, 6});
}

TEST(CycleLayout, PentagonIsFivePatchesAroundOneVertex) {
  check(test::regular_polygon(5), {5, 1, 10});
}

TEST(CycleLayout, RectangularHexagonIsTwoRegularPatches) {
  check(polygon2({{0, 0}, {3, 0}, {3.4, 0.5}, {3, 1}, {0, 1}, {-0.4, 0.5}}), {2, 0, 6});
}

TEST(CycleLayout, LShapeIsThreePatches) {
  check(polygon2({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}), {3, 0, 8});
}

TEST(CycleLayout, CircleIsOnePatch) { check(test::circle(160), {1, 0, 4}); }

TEST(CycleLayout, BilinearPatchBoundaryReproducesTheSurface) {
  const Surface f = [](double u, double v) {
    const Vec3 a(0, 0, 0), b(2, 0, 0.5), c(2.2, 1.5, 0), d(0, 1.2, 0.8);
    return Vec3((1 - u) * (1 - v) * a + u * (1 - v) * b + u * v * c + (1 - u) * v * d);
  };
  check(test::mapped_square(f), {1, 0, 4}, &f, 1e-5);  // Coons reproduces it (search error)
}

TEST(CycleLayout, SaddleBoundaryStaysNearTheSaddle) {
  const Surface f = [](double u, double v) { return Vec3(u, v, (u - 0.5) * (v - 0.5)); };
  check(test::mapped_square(f), {1, 0, 4}, &f, 1e-5);  // a saddle is bilinear
}

TEST(CycleLayout, CylinderPieceStaysNearTheCylinder) {
  const Surface f = [](double u, double v) {
    const double a = (u - 0.5) * 2.0;
    return Vec3(std::sin(a), 1.5 * v, std::cos(a));
  };
  check(test::mapped_square(f), {1, 0, 4}, &f, 2e-3);  // measured 1.25e-3
}

TEST(CycleLayout, SpherePieceStaysNearTheSphere) {
  const Surface f = [](double u, double v) {
    const double th = (u - 0.5) * 1.2, ph = (v - 0.5) * 1.2;
    return Vec3(std::sin(th) * std::cos(ph), std::sin(ph), std::cos(th) * std::cos(ph));
  };
  check(test::mapped_square(f), {1, 0, 4}, &f, 0.04);  // measured 0.031 (radius 1)
}

TEST(CycleLayout, TorusPieceStaysNearTheTorus) {
  const Surface f = [](double u, double v) {
    const double a = (u - 0.5) * 1.5, b = (v - 0.5) * 1.5;
    const double R = 2, r = 0.7;
    return Vec3((R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a), r * std::sin(b));
  };
  check(test::mapped_square(f), {1, 0, 4}, &f, 0.06);  // measured 0.052
}

TEST(CycleLayout, TrianglePieceOfABicubicStaysNearIt) {
  const Surface f = [](double u, double v) {
    return Vec3(2 * u, 2 * v, 0.3 * u * u * u - 0.4 * v * v * u + 0.2 * v * v * v);
  };
  // Eq. 3.1 places the centre by parallelogram completion, off the cubic: measured 0.098
  // over a diameter of 2.9.
  check(test::mapped_polygon({{0, 0}, {1, 0}, {0, 1}}, f, 0.02), {3, 1, 6}, &f, 0.12);
}

TEST(CycleLayout, PentagonOnASaddleStaysNearIt) {
  const Surface f = [](double u, double v) { return Vec3(u, v, 0.6 * (u - 0.5) * (v - 0.5)); };
  std::vector<std::array<double, 2>> uv;
  for (int k = 0; k < 5; ++k) {
    const double a = 2 * std::numbers::pi * k / 5 - std::numbers::pi / 2 + std::numbers::pi / 5;
    uv.push_back({0.5 + 0.45 * std::cos(a), 0.5 + 0.45 * std::sin(a)});
  }
  check(test::mapped_polygon(uv, f, 0.02), {5, 1, 10}, &f, 0.01);
}

TEST(CycleLayout, UShapeIsSplitIntoConnectedSubCycles) {
  const CycleLayout l = check(polygon2({{0, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}), {});
  EXPECT_GE(l.patches.size(), 3u);
}

TEST(CycleLayout, LetterTIsMeshed) {
  check(polygon2({{0, 2}, {0, 1.5}, {0.75, 1.5}, {0.75, 0}, {1.25, 0}, {1.25, 1.5}, {2, 1.5}, {2, 2}}), {});
}

TEST(CycleLayout, LetterCIsMeshed) {
  check(polygon2({{0, 0}, {2, 0}, {2, 0.5}, {0.5, 0.5}, {0.5, 1.5}, {2, 1.5}, {2, 2}, {0, 2}}), {});
}

TEST(CycleLayout, HalfDiskSmoothSplitsMergeIntoOnePatch) {
  // Refinement cuts the arc and the diameter at smooth points into 6 segments whose
  // (i, j), (i+1, j-1) chords are parallel neighbours; merging them (thesis 3.2.2) leaves
  // one patch, and a better one (min scaled Jacobian 0.71 -> 0.92).
  Polyline3 loop;
  for (int k = 0; k < 60; ++k) loop.emplace_back(-1 + 2.0 * k / 60, 0, 0);
  for (int k = 0; k < 100; ++k) loop.emplace_back(std::cos(std::numbers::pi * k / 100), std::sin(std::numbers::pi * k / 100), 0);
  const CycleLayout merged = check(loop, {1, 0, 4});
  EXPECT_EQ(merged.merged_polychords, 1);
  CycleLayoutOptions off;
  off.merge.enabled = false;
  const CycleLayout plain = cycle_layout(loop, {}, off, Deadline::never());
  EXPECT_EQ(plain.patches.size(), 2u);
  EXPECT_EQ(plain.segments(), 6);
  EXPECT_GT(merged.min_scaled_jacobian, plain.min_scaled_jacobian + 0.1);
}

/// Quads of the thesis' own layout of `loop` (fallback off) that fold, or -1 when it finds none.
int thesis_layout_folds(const Polyline3& loop) {
  CycleLayoutOptions o;
  o.fallback = false;
  try {
    const CycleLayout l = cycle_layout(loop, {}, o, Deadline::never());
    const PolyMesh mesh = mesh_cycle_layout(l, chord_intervals(l, l.boundary.diameter() / 40));
    const std::vector<char> f = folded_faces(mesh, std::vector<int>(mesh.faces.size(), 0));
    return static_cast<int>(std::count(f.begin(), f.end(), 1));
  } catch (const Unsolvable&) {
    return -1;
  }
}

TEST(CycleLayout, FallbackMeshesWhatTheThesisLayoutFolds) {
  // Where the thesis' matching folds, the fallback takes one patch on the four sharpest
  // corners, or midpoint subdivision, whichever does not fold (docs/design/quad_fallback.md).
  // A thin kite: the designer's single patch.
  const Polyline3 kite = polygon2({{0, 0}, {3, 0.2}, {0, 0.4}, {-0.3, 0.2}});
  EXPECT_GT(thesis_layout_folds(kite), 0);
  check(kite, {1, 0, 4, true});
  // A narrow right triangle (12:1): the thesis pairs it as one patch with a 180 deg corner
  // (scaled Jacobian 0); the fallback halves its sides like the thesis' regular triangle.
  const Polyline3 narrow = polygon2({{0, 0}, {6, 0}, {0, 0.5}});
  EXPECT_GT(thesis_layout_folds(narrow), 0);
  check(narrow, {3, 1, 6, true});
  // A four-pointed star: its tips are the sharpest corners, one patch with concave sides.
  const Polyline3 star = polygon2({{0, -1}, {0.3, -0.3}, {1, 0}, {0.3, 0.3}, {0, 1}, {-0.3, 0.3}, {-1, 0}, {-0.3, -0.3}});
  EXPECT_GT(thesis_layout_folds(star), 0);
  const CycleLayout l = check(star, {1, 0, 4, true});
  EXPECT_NEAR(l.min_scaled_jacobian, 1.0, 1e-9);  // the tips form a square
}

TEST(CycleLayout, SnappedBreaksLieOnInputSamples) {
  const Polyline3 loop = test::regular_polygon(5, 0.03);
  CycleLayoutOptions o;
  o.snap_to_samples = true;
  const CycleLayout l = cycle_layout(loop, {}, o, Deadline::never());
  EXPECT_EQ(l.patches.size(), 5u);
  for (double b : l.segmentation.breaks) {
    bool on_sample = false;
    for (double a : l.boundary.arc) on_sample |= a == b;
    EXPECT_TRUE(on_sample) << b;
  }
}

TEST(CycleLayout, IsDeterministic) {
  const Polyline3 loop = test::regular_polygon(5);
  const CycleLayout a = cycle_layout(loop, {}, {}, Deadline::never());
  const CycleLayout b = cycle_layout(loop, {}, {}, Deadline::never());
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  for (size_t k = 0; k < a.vertices.size(); ++k) EXPECT_EQ(a.vertices[k], b.vertices[k]);
}

}  // namespace
}  // namespace sketchlift::quad
