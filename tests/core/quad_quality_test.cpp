#include "core/mesh/quad_quality.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sketchlift {
namespace {

TEST(QuadQuality, RectangleIsOneEverywhere) {
  const auto sj = scaled_jacobians({0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0});
  for (double s : sj) EXPECT_NEAR(s, 1.0, 1e-15);
}

TEST(QuadQuality, RhombusIsTheSineOfItsAngle) {
  // 60-degree rhombus: every corner's scaled Jacobian is sin(60) = sin(120).
  const double c = std::cos(M_PI / 3), s = std::sin(M_PI / 3);
  const auto sj = scaled_jacobians({0, 0, 0}, {1, 0, 0}, {1 + c, s, 0}, {c, s, 0});
  for (double v : sj) EXPECT_NEAR(v, std::sqrt(3.0) / 2, 1e-12);
}

TEST(QuadQuality, ReflexCornerIsNegative) {
  // Dart (arrowhead): the corner at (1, 0.3) is reflex.
  const auto sj = scaled_jacobians({0, 0, 0}, {2, 0, 0}, {1, 0.3, 0}, {1, 2, 0});
  EXPECT_LT(sj[2], 0.0);
  EXPECT_GT(sj[0], 0.0);
}

TEST(QuadQuality, MeshMinimumAndDegenerate) {
  PolyMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}, {2, 1, 0}};
  m.faces = {{0, 1, 2, 3}, {1, 4, 5, 2}, {0, 1, 2}};
  QuadQuality q = quad_quality(m);
  EXPECT_EQ(q.quads, 2);
  EXPECT_NEAR(q.min, 1.0, 1e-15);
  EXPECT_TRUE(std::isnan(q.face_min[2]));
  m.vertices[5] = m.vertices[4];  // collapsed edge
  q = quad_quality(m);
  EXPECT_EQ(q.min, 0.0);
}

// Two unit quads sharing the edge (1,0)-(1,1); the second is either the flat continuation
// or folded back over the first (its far side at x = 0.5), both with positive Jacobians.
PolyMesh two_quads(double far_x) {
  PolyMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {far_x, 0, 0.01}, {far_x, 1, 0.01}};
  m.faces = {{0, 1, 2, 3}, {1, 4, 5, 2}};
  return m;
}

TEST(QuadQuality, FoldedNeighboursAreFoundEvenWithPositiveJacobians) {
  const PolyMesh flat = two_quads(2);
  EXPECT_EQ(folded_faces(flat, {0, 0}), (std::vector<char>{0, 0}));
  const PolyMesh folded = two_quads(0.5);
  EXPECT_GT(quad_quality(folded).min, 0.9);  // each quad alone looks fine
  EXPECT_EQ(folded_faces(folded, {0, 0}), (std::vector<char>{1, 1}));
  // Faces of different groups (two cycles meeting at a sharp crease) may face any way.
  EXPECT_EQ(folded_faces(folded, {0, 1}), (std::vector<char>{0, 0}));
}

TEST(QuadQuality, NonPositiveJacobianIsAFold) {
  PolyMesh m;
  m.vertices = {{0, 0, 0}, {2, 0, 0}, {1, 0.3, 0}, {1, 2, 0}};  // the dart above
  m.faces = {{0, 1, 2, 3}};
  EXPECT_EQ(folded_faces(m, {7}), (std::vector<char>{1}));
}

}  // namespace
}  // namespace sketchlift
