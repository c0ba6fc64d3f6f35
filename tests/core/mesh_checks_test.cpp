#include "core/mesh/mesh_checks.h"

#include <gtest/gtest.h>

namespace sketchlift {
namespace {

/// n x m grid of unit quads at x offset `x0`, counter-clockwise seen from +z.
PolyMesh grid(int n, int m, double x0 = 0, double w = 1) {
  PolyMesh g;
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i <= n; ++i) g.vertices.emplace_back(x0 + w * i / n, static_cast<double>(j) / m, 0.0);
  auto id = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) g.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return g;
}

PolyMesh join(const PolyMesh& a, const PolyMesh& b) {
  PolyMesh out = a;
  const int off = static_cast<int>(a.vertices.size());
  out.vertices.insert(out.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (auto f : b.faces) {
    for (int& v : f) v += off;
    out.faces.push_back(f);
  }
  return out;
}

TEST(MeshChecks, GridIsWatertightWithOneBoundaryLoop) {
  const MeshCheck c = check_mesh(grid(4, 3));
  EXPECT_EQ(c.edges, 4 * 4 + 5 * 3);
  EXPECT_EQ(c.boundary_edges, 14);
  EXPECT_EQ(c.boundary_loops, 1);
  EXPECT_EQ(c.misoriented_edges, 0);
  EXPECT_TRUE(c.oriented_manifold);
  EXPECT_TRUE(c.watertight);
}

TEST(MeshChecks, FlippedFaceIsMisoriented) {
  PolyMesh g = grid(2, 1);
  std::reverse(g.faces[1].begin(), g.faces[1].end());
  const MeshCheck c = check_mesh(g);
  EXPECT_EQ(c.misoriented_edges, 1);
  EXPECT_FALSE(c.watertight);
}

TEST(MeshChecks, UnweldedNeighboursAreCoincidentThenWeldedAreWatertight) {
  const PolyMesh two = join(grid(3, 3, 0), grid(3, 3, 1));
  const MeshCheck c = check_mesh(two);
  EXPECT_EQ(c.coincident_vertices, 4);
  EXPECT_EQ(c.boundary_loops, 2);
  EXPECT_FALSE(c.watertight);
  const WeldedMesh w = weld_vertices(two, 1e-9);
  EXPECT_EQ(w.mesh.vertices.size(), 2u * 16u - 4u);
  const MeshCheck cw = check_mesh(w.mesh);
  EXPECT_TRUE(cw.watertight);
  EXPECT_EQ(cw.boundary_loops, 1);
  EXPECT_EQ(w.remap[16 + 0], w.remap[3]);  // (1, 0) of the right grid is (1, 0) of the left
}

TEST(MeshChecks, DifferentCountsAcrossASharedSideAreTJunctions) {
  // Left grid has 3 rows, right grid 2 rows along x = 1: after welding the common corners,
  // the left's 2 inner vertices on x = 1 and the right's 1 lie inside the other's edges.
  const WeldedMesh w = weld_vertices(join(grid(3, 3, 0), grid(2, 2, 1)), 1e-9);
  const MeshCheck c = check_mesh(w.mesh);
  EXPECT_EQ(c.t_junctions, 3);
  EXPECT_FALSE(c.watertight);
  EXPECT_TRUE(c.oriented_manifold);
}

TEST(MeshChecks, NonManifoldAndDegenerateFaces) {
  PolyMesh g = grid(1, 1);
  g.vertices.emplace_back(0.5, 0.5, 1.0);
  g.vertices.emplace_back(0.5, 0.5, -1.0);
  g.faces.push_back({0, 1, 4});
  g.faces.push_back({1, 0, 5});
  g.faces.push_back({0, 0, 1, 2});
  const MeshCheck c = check_mesh(g);
  EXPECT_EQ(c.non_manifold_edges, 1);
  EXPECT_EQ(c.degenerate_faces, 1);
  EXPECT_FALSE(c.oriented_manifold);
}

}  // namespace
}  // namespace sketchlift
