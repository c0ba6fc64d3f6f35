#include "core/eval/curve_coverage.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sketchlift::eval {
namespace {

/// The unit square in z = 0 as 2 x 2 quads.
PolyMesh square_mesh() {
  PolyMesh m;
  for (int j = 0; j <= 2; ++j)
    for (int i = 0; i <= 2; ++i) m.vertices.push_back(Vec3(0.5 * i, 0.5 * j, 0));
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) m.faces.push_back({j * 3 + i, j * 3 + i + 1, (j + 1) * 3 + i + 1, (j + 1) * 3 + i});
  return m;
}

TEST(CurveCoverage, CountsPointsWithinTheToleranceOfTheSurface) {
  // Curves: the square's boundary (4 corners + 4 midpoints, all on the mesh) and a vertical
  // curve above its centre from z = 0 to z = 1 in steps of 0.1 (diagonal sqrt(3); tolerance
  // 0.005 sqrt(3) = 0.0087: only z = 0 is covered).
  std::vector<Polyline3> curves;
  curves.push_back({Vec3(0, 0, 0), Vec3(0.5, 0, 0), Vec3(1, 0, 0), Vec3(1, 0.5, 0), Vec3(1, 1, 0),
                    Vec3(0.5, 1, 0), Vec3(0, 1, 0), Vec3(0, 0.5, 0)});
  Polyline3 up;
  for (int k = 0; k <= 10; ++k) up.push_back(Vec3(0.5, 0.5, 0.1 * k));
  curves.push_back(up);
  const CurveCoverage c = curve_coverage(curves, square_mesh());
  EXPECT_EQ(c.samples, 19);
  EXPECT_EQ(c.covered, 9);
  EXPECT_NEAR(c.share, 9.0 / 19.0, 1e-12);
  EXPECT_NEAR(c.diagonal, std::sqrt(3.0), 1e-12);
}

TEST(CurveCoverage, ToleranceIsRelativeToTheCurvesDiagonal) {
  // The curves span about the unit cube's diagonal d; a point 0.4 % of d above the square is
  // covered, one 0.6 % of d beside its edge is not (the box grows by that 0.6 %, the
  // tolerance by 0.003 %).
  const double d = std::sqrt(3.0);
  std::vector<Polyline3> curves{{Vec3(0, 0, 0), Vec3(1, 1, 1)},
                                {Vec3(0.5, 0.5, 0.004 * d), Vec3(1 + 0.006 * d, 0.5, 0)}};
  const CurveCoverage c = curve_coverage(curves, square_mesh());
  EXPECT_EQ(c.covered, 2);  // (0,0,0) and the point 0.4 % above
  CurveCoverageOptions wide;
  wide.tolerance = 0.01;
  EXPECT_EQ(curve_coverage(curves, square_mesh(), wide).covered, 3);
}

TEST(CurveCoverage, EmptyMeshCoversNothing) {
  const CurveCoverage c = curve_coverage({{Vec3(0, 0, 0), Vec3(1, 0, 0)}}, PolyMesh{});
  EXPECT_EQ(c.samples, 2);
  EXPECT_EQ(c.covered, 0);
  EXPECT_EQ(c.share, 0.0);
}

}  // namespace
}  // namespace sketchlift::eval
