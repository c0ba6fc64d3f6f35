#include "core/contour/occluding_contours.h"

#include <gtest/gtest.h>

#include "core/contour/view.h"
#include "tests/core/rig_fixtures.h"

namespace sketchlift::contour {
namespace {

TEST(Weld, MergesSeamDuplicatesAndDropsCollapsedTriangles) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 1e-12}};
  m.triangles = {{0, 1, 2}, {3, 4, 5}, {0, 3, 1}};
  const WeldedMesh w = weld_by_position(m);
  EXPECT_EQ(w.mesh.vertices.size(), 4u);
  EXPECT_EQ(w.welded, (std::vector<int>{0, 1, 2, 1, 3, 2}));
  ASSERT_EQ(w.mesh.triangles.size(), 2u);  // {0,3,1} collapsed to {0,1,1}
  EXPECT_EQ(w.mesh.triangles[1], Eigen::Vector3i(1, 3, 2));
}

TEST(OccludingContours, OpenSquareHasOnlyBoundaryEdges) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  const auto e = occluding_contours(m);
  ASSERT_EQ(e.size(), 4u);
  for (const auto& c : e) EXPECT_EQ(c.kind, ContourKind::Boundary);
}

TEST(OccludingContours, FoldBetweenFrontAndBackFaces) {
  // Two triangles on edge (0,1): one faces the viewer (-z), one faces away.
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, 1, 1}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}};
  // {0,2,1}: (0.5,1)x(1,0) z = 0.5*0 - 1*1 = -1 -> front. {0,1,3}: z = 1*1 - 0 = 1 -> back.
  const auto e = occluding_contours(m);
  int occluding = 0;
  for (const auto& c : e)
    if (c.kind == ContourKind::Occluding) {
      ++occluding;
      EXPECT_EQ(c.a, 0);
      EXPECT_EQ(c.b, 1);
      EXPECT_EQ(c.face0, 0);
      EXPECT_EQ(c.face1, 1);
    }
  EXPECT_EQ(occluding, 1);
}

TEST(OccludingContours, ConvexSphereContourIsTheProjectedOutline) {
  // Every vertex of a sphere's contour edge has a normal within one edge angle of the
  // view plane, so it projects within that of the radius.
  const TriangleMesh s = testing::icosphere(3);
  const Eigen::Matrix3d r = view_rotation({25, 35, 10});
  OrthoView v;
  v.rotation = r;
  const TriangleMesh d = to_drawing(s, v);
  const auto e = occluding_contours(d);
  EXPECT_GT(e.size(), 30u);
  for (const auto& c : e) {
    EXPECT_EQ(c.kind, ContourKind::Occluding);
    for (int id : {c.a, c.b}) EXPECT_GT(d.vertices[id].head<2>().norm(), 0.985);
  }
}

}  // namespace
}  // namespace sketchlift::contour
