// quadrangulate() on cycles that are not four-cornered: the general layouter's path.
#include <gtest/gtest.h>

#include <cmath>

#include "core/mesh/mesh_checks.h"
#include "core/quad/quadrangulate.h"
#include "tests/core/quad_test_shapes.h"

namespace sketchlift::quad {
namespace {

using test::line;

/// One cycle of straight curves through `corners` (closed), each sampled every ~0.05.
void add_polygon(CurveNetwork& n, const std::vector<Vec3>& corners, const std::string& name) {
  Cycle cyc;
  for (size_t k = 0; k < corners.size(); ++k) {
    const Vec3& a = corners[k];
    const Vec3& b = corners[(k + 1) % corners.size()];
    const int samples = 1 + std::max(2, static_cast<int>(std::ceil((b - a).norm() / 0.05)));
    cyc.push_back({static_cast<int>(n.curves.size()), false});
    n.curves.push_back({name + std::to_string(k), line(a, b, samples)});
  }
  n.cycles.push_back(cyc);
}

TEST(QuadrangulateGeneral, LShapeIsThreeWeldedPatches) {
  CurveNetwork n;
  add_polygon(n, {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}}, "l");
  QuadrangulateOptions o;
  o.edge_length = 0.1;
  const Quadrangulation q = quadrangulate(n, o, Deadline::never());
  ASSERT_EQ(q.cycles.size(), 1u);
  EXPECT_EQ(q.cycles[0].segments, 8);
  EXPECT_EQ(q.cycles[0].patches, 3);
  EXPECT_EQ(q.cycles[0].irregular_vertices, 0);
  EXPECT_EQ(q.patches.size(), 3u);
  EXPECT_GT(q.min_scaled_jacobian, 0.0);
  const MeshCheck c = check_mesh(q.mesh);
  EXPECT_TRUE(c.watertight);
  EXPECT_EQ(c.boundary_loops, 1);
  EXPECT_EQ(q.mesh.faces.size(), 3u * 100u);  // three unit squares of 10 x 10 quads
}

// A polygon given by its corners alone (one closed curve of 7 points, as a script would
// send it) gets the same layout as the densely sampled one: long edges are densified.
TEST(QuadrangulateGeneral, CornersOnlyPolygonIsLaidOutLikeADenseOne) {
  CurveNetwork n;
  n.curves.push_back({"l", {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}, {0, 0, 0}}});
  n.cycles.push_back({{0, false}});
  QuadrangulateOptions o;
  o.edge_length = 0.1;
  const Quadrangulation q = quadrangulate(n, o, Deadline::never());
  EXPECT_EQ(q.cycles[0].segments, 8);
  EXPECT_EQ(q.cycles[0].patches, 3);
  EXPECT_EQ(q.cycles[0].irregular_vertices, 0);
  EXPECT_TRUE(check_mesh(q.mesh).watertight);
  EXPECT_EQ(q.mesh.faces.size(), 3u * 100u);
}

TEST(QuadrangulateGeneral, TriangleNextToASquareShareTheirCurve) {
  CurveNetwork n;
  add_polygon(n, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, "s");
  // The triangle walks the square's right side backwards.
  Cycle tri{{1, true}};
  n.curves.push_back({"t0", line({1, 0, 0}, {2, 0.5, 0.3}, 25)});
  n.curves.push_back({"t1", line({2, 0.5, 0.3}, {1, 1, 0}, 25)});
  tri = {{static_cast<int>(n.curves.size()) - 2, false}, {static_cast<int>(n.curves.size()) - 1, false}, {1, true}};
  n.cycles.push_back(tri);
  QuadrangulateOptions o;
  o.edge_length = 0.1;
  const Quadrangulation q = quadrangulate(n, o, Deadline::never());
  ASSERT_EQ(q.cycles.size(), 2u);
  EXPECT_EQ(q.cycles[0].patches, 1);
  EXPECT_EQ(q.cycles[1].patches, 3);
  EXPECT_EQ(q.cycles[1].irregular_vertices, 1);
  EXPECT_EQ(q.irregular_vertices, 1);
  EXPECT_GT(q.min_scaled_jacobian, 0.0);
  const MeshCheck c = check_mesh(q.mesh);
  EXPECT_TRUE(c.oriented_manifold);
  EXPECT_EQ(c.t_junctions, 0);
  EXPECT_TRUE(c.watertight);
}

TEST(QuadrangulateGeneral, PentagonIsFivePatchesAroundOneVertex) {
  CurveNetwork n;
  std::vector<Vec3> c;
  for (int k = 0; k < 5; ++k) c.emplace_back(std::cos(1.2566370614359172 * k), std::sin(1.2566370614359172 * k), 0);
  add_polygon(n, c, "p");
  QuadrangulateOptions o;
  o.edge_length = 0.1;
  const Quadrangulation q = quadrangulate(n, o, Deadline::never());
  EXPECT_EQ(q.cycles[0].segments, 10);
  EXPECT_EQ(q.cycles[0].patches, 5);
  EXPECT_EQ(q.cycles[0].irregular_vertices, 1);
  EXPECT_EQ(q.cycles[0].pairs.size(), 5u);
  EXPECT_GT(q.cycles[0].matching_cost, 0.0);
  EXPECT_GT(q.min_scaled_jacobian, 0.0);
  EXPECT_TRUE(check_mesh(q.mesh).watertight);
}

}  // namespace
}  // namespace sketchlift::quad
