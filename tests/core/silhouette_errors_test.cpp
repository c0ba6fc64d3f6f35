#include "core/eval/silhouette_errors.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "tests/core/rig_fixtures.h"

namespace sketchlift::eval {
namespace {

/// Two meshes in one, the second's triangles labelled 1 and the first's 0.
TriangleMesh joined(const TriangleMesh& m0, const TriangleMesh& m1, std::vector<int>& labels) {
  TriangleMesh out = m0;
  const int base = static_cast<int>(out.vertices.size());
  out.vertices.insert(out.vertices.end(), m1.vertices.begin(), m1.vertices.end());
  for (auto t : m1.triangles) out.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  labels.assign(m0.triangles.size(), 0);
  labels.resize(out.triangles.size(), 1);
  return out;
}

TriangleMesh moved(TriangleMesh m, const Vec3& d) {
  for (Vec3& v : m.vertices) v += d;
  return m;
}

TEST(SilhouetteErrors, ASphereMissingFromOneMeshIsCreditedToItsLabel) {
  // a: unit spheres at x = 0 (label 0) and x = 3 (label 1); b: the first only. Front view:
  // the second sphere's disc is a's alone, IoU 1/2, and 1 without label 1's errors.
  const TriangleMesh s = testing::icosphere(4);
  std::vector<int> la;
  const TriangleMesh a = joined(s, moved(s, Vec3(3, 0, 0)), la);
  const std::vector<int> lb(s.triangles.size(), 0);
  SilhouetteOptions o;
  o.resolution = 400;
  o.views = {{0, 0, 0}, {90, 0, 0}};
  const std::vector<SilhouetteErrors> e = silhouette_errors(a, la, s, lb, 2, o);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_NEAR(e[0].iou(), 0.5, 0.01);
  EXPECT_EQ(e[0].only_a[0], 0);
  EXPECT_EQ(e[0].only_b[0] + e[0].only_b[1], 0);
  EXPECT_NEAR(static_cast<double>(e[0].only_a[1]) / e[0].union_pixels, 0.5, 0.01);
  EXPECT_DOUBLE_EQ(e[0].iou_without_errors_of({1}), 1.0);
  EXPECT_DOUBLE_EQ(e[0].iou_without_errors_of({0}), e[0].iou());
  // Seen along x (90 degrees) the second sphere hides behind the first: no disagreement.
  EXPECT_NEAR(e[1].iou(), 1.0, 1e-12);
  // The IoU is silhouette_iou's.
  EXPECT_NEAR(e[0].iou(), silhouette_iou(a, s, o).per_view[0], 1e-12);
}

TEST(SilhouetteErrors, PixelsGoToTheFrontMostTriangle) {
  // a: a unit sphere (label 0) with a sphere of radius 0.5 in front of it (label 1, nearer
  // in the drawing frame: smaller z after the view's flip, so placed at +z in the model);
  // b: a sphere of radius 0.25. What a covers alone inside the small sphere's disc is label
  // 1's: (0.25 - 0.0625) of the big disc's pi, the rest label 0's.
  const TriangleMesh big = testing::icosphere(4, 1.0);
  std::vector<int> la;
  const TriangleMesh a = joined(big, testing::icosphere(4, 0.5, Vec3(0, 0, 2)), la);
  const TriangleMesh b = testing::icosphere(4, 0.25, Vec3(0, 0, 3));
  const std::vector<int> lb(b.triangles.size(), 1);
  SilhouetteOptions o;
  o.resolution = 400;
  o.views = {{0, 0, 0}};
  const SilhouetteErrors e = silhouette_errors(a, la, b, lb, 2, o)[0];
  const double u = static_cast<double>(e.union_pixels);
  EXPECT_NEAR(e.only_a[1] / u, 0.25 - 0.0625, 0.01);
  EXPECT_NEAR(e.only_a[0] / u, 0.75, 0.01);
  EXPECT_EQ(e.only_b[1], 0);
  EXPECT_THROW(silhouette_errors(a, {0}, b, lb, 2, o), InvalidInput);
  EXPECT_THROW(silhouette_errors(a, la, b, std::vector<int>(b.triangles.size(), 2), 2, o), InvalidInput);
}

}  // namespace
}  // namespace sketchlift::eval
