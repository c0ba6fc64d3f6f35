#include "core/eval/mesh_distance.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "tests/core/rig_fixtures.h"

namespace sketchlift::eval {
namespace {

TEST(MeshDistance, IdenticalMeshesAreZeroApart) {
  const TriangleMesh s = testing::icosphere(3);
  const MeshDistance d = mesh_distance(s, s, {2000, 7});
  EXPECT_NEAR(d.chamfer, 0.0, 1e-9);
  EXPECT_NEAR(d.hausdorff, 0.0, 1e-9);
}

TEST(MeshDistance, ConcentricSpheres) {
  // Radius 1.2 vs 1.0 (same tessellation): every point of the outer sphere is 0.2 (plus at
  // most the inner sphere's sagitta) from the inner one; reference is the inner sphere.
  const TriangleMesh inner = testing::icosphere(4, 1.0);
  const TriangleMesh outer = testing::icosphere(4, 1.2);
  const MeshDistance d = mesh_distance(outer, inner, {5000, 3});
  const double diag = 2.0 * std::sqrt(3.0);
  EXPECT_NEAR(d.diagonal, diag, 0.01);
  EXPECT_NEAR(d.mean_a_to_b * d.diagonal, 0.2, 0.006);
  EXPECT_NEAR(d.mean_b_to_a * d.diagonal, 0.2, 0.006);
  EXPECT_NEAR(d.hausdorff * d.diagonal, 0.2, 0.01);
  EXPECT_NEAR(d.chamfer, 0.2 / d.diagonal, 0.006 / d.diagonal);
}

TEST(MeshDistance, OneSidedFeaturesShowInHausdorff) {
  // Reference: a sphere; estimate: the same sphere plus a far-away small blob.
  const TriangleMesh s = testing::icosphere(3);
  TriangleMesh est = s;
  const TriangleMesh blob = testing::icosphere(1, 0.1, Vec3(3, 0, 0));
  const int off = static_cast<int>(est.vertices.size());
  est.vertices.insert(est.vertices.end(), blob.vertices.begin(), blob.vertices.end());
  for (const auto& t : blob.triangles) est.triangles.push_back(t + Eigen::Vector3i::Constant(off));
  const MeshDistance d = mesh_distance(est, s, {3000, 5});
  EXPECT_NEAR(d.max_a_to_b * d.diagonal, 3.1 - 1.0, 0.01);
  EXPECT_NEAR(d.max_b_to_a, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(d.hausdorff, d.max_a_to_b);
  EXPECT_THROW(mesh_distance(TriangleMesh{}, s), InvalidInput);
  // same seed, same numbers
  EXPECT_DOUBLE_EQ(mesh_distance(est, s, {3000, 5}).chamfer, d.chamfer);
}

}  // namespace
}  // namespace sketchlift::eval
