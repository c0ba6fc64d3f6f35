#include "core/mesh/untangle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include "core/deadline.h"
#include "core/mesh/quad_quality.h"
#include "core/quad/cycle_layout.h"
#include "tests/core/random_loops.h"

namespace sketchlift {
namespace {

/// An n x n grid of unit quads in the plane z = 0 starting at x = x0, counter-clockwise;
/// vertex (i, j) is x0_index + j * (n + 1) + i.
void add_grid(PolyMesh& mesh, int n, double x0) {
  const int base = static_cast<int>(mesh.vertices.size());
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) mesh.vertices.emplace_back(x0 + i, j, 0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = base + j * (n + 1) + i;
      mesh.faces.push_back({a, a + 1, a + n + 2, a + n + 1});
    }
}

/// Grid boundary vertices fixed, interior ones free.
std::vector<char> boundary_fixed(const PolyMesh& mesh, int n, int grids) {
  std::vector<char> fixed(mesh.vertices.size(), 0);
  for (int g = 0; g < grids; ++g)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        if (i == 0 || j == 0 || i == n || j == n) fixed[static_cast<size_t>(g * (n + 1) * (n + 1) + j * (n + 1) + i)] = 1;
  return fixed;
}

TEST(Untangle, DisplacedVertexIsPulledBackAndTheBoundaryStays) {
  PolyMesh mesh;
  add_grid(mesh, 4, 0);
  const std::vector<char> fixed = boundary_fixed(mesh, 4, 1);
  const PolyMesh original = mesh;
  mesh.vertices[6] = Vec3(2.6, 1.2, 0);  // vertex (1, 1) pushed past (2, 1): quads invert
  const std::vector<int> group(mesh.faces.size(), 0);
  const std::vector<char> folded = folded_faces(mesh, group);
  ASSERT_GT(std::count(folded.begin(), folded.end(), 1), 0);
  const UntangleResult r = untangle_folds(mesh, fixed, group);
  EXPECT_GT(r.folded_before, 0);
  EXPECT_EQ(r.folded_after, 0);
  EXPECT_GT(r.moved, 0);
  EXPECT_GT(quad_quality(mesh).min, 0.0);
  for (size_t v = 0; v < mesh.vertices.size(); ++v)
    if (fixed[v]) EXPECT_EQ(mesh.vertices[v], original.vertices[v]) << v;
  // Smoothing a planar grid keeps it planar; the pushed vertex ends near its grid place.
  for (const Vec3& p : mesh.vertices) EXPECT_EQ(p.z(), 0.0);
  EXPECT_LT((mesh.vertices[6] - Vec3(1, 1, 0)).norm(), 0.2);
}

TEST(Untangle, UnfoldedMeshIsUntouched) {
  PolyMesh mesh;
  add_grid(mesh, 3, 0);
  mesh.vertices[5] += Vec3(0.2, -0.1, 0);  // irregular but valid
  const PolyMesh original = mesh;
  const UntangleResult r = untangle_folds(mesh, boundary_fixed(mesh, 3, 1), std::vector<int>(mesh.faces.size(), 0));
  EXPECT_EQ(r.folded_before, 0);
  EXPECT_EQ(r.moved, 0);
  EXPECT_EQ(mesh.vertices, original.vertices);
}

TEST(Untangle, EachGroupIsRepairedOrLeftAsItWas) {
  // Group 0: a repairable fold. Group 1: a fold made by a fixed vertex, which nothing may move.
  PolyMesh mesh;
  add_grid(mesh, 3, 0);
  add_grid(mesh, 3, 10);
  std::vector<char> fixed = boundary_fixed(mesh, 3, 2);
  std::vector<int> group(mesh.faces.size(), 0);
  std::fill(group.begin() + 9, group.end(), 1);
  mesh.vertices[5] = Vec3(2.7, 1.1, 0);        // group 0, interior vertex (1, 1)
  mesh.vertices[16 + 1] = Vec3(11.5, 2.5, 0);  // group 1, boundary vertex (1, 0): fixed
  const PolyMesh before = mesh;
  const UntangleResult r = untangle_folds(mesh, fixed, group);
  EXPECT_GT(r.folded_before, 0);
  EXPECT_GT(r.folded_after, 0);
  const std::vector<char> folded = folded_faces(mesh, group);
  for (size_t f = 0; f < 9; ++f) EXPECT_EQ(folded[f], 0) << f;
  for (size_t v = 16; v < mesh.vertices.size(); ++v) EXPECT_EQ(mesh.vertices[v], before.vertices[v]) << v;
}

TEST(Untangle, RepairNeverMovesAnotherGroupsVertices) {
  // One 4 x 4 grid, two groups (columns 0-1 and 2-3) meeting along the fixed column x = 2.
  // The fold is next to that column; the right group's free vertices one ring away stay.
  PolyMesh mesh;
  add_grid(mesh, 4, 0);
  std::vector<char> fixed = boundary_fixed(mesh, 4, 1);
  for (int j = 0; j <= 4; ++j) fixed[static_cast<size_t>(j * 5 + 2)] = 1;
  std::vector<int> group(mesh.faces.size());
  for (size_t f = 0; f < group.size(); ++f) group[f] = f % 4 < 2 ? 0 : 1;
  mesh.vertices[6] = Vec3(2.4, 1.3, 0);  // vertex (1, 1) pushed past the shared column
  for (int j = 1; j < 4; ++j) mesh.vertices[static_cast<size_t>(j * 5 + 3)] += Vec3(0.2, 0.1, 0);  // valid, not smooth
  const PolyMesh before = mesh;
  const UntangleResult r = untangle_folds(mesh, fixed, group);
  EXPECT_GT(r.folded_before, 0);
  EXPECT_EQ(r.folded_after, 0);
  for (int j = 1; j < 4; ++j) EXPECT_EQ(mesh.vertices[static_cast<size_t>(j * 5 + 3)], before.vertices[static_cast<size_t>(j * 5 + 3)]) << j;
}

}  // namespace
}  // namespace sketchlift

namespace sketchlift::quad {
namespace {

TEST(Untangle, WinslowRepairsAGridTheNeighbourMeansLeaveFolded) {
  // Loop 96 of the seeded random loops (on a wavy height field; its lower side dips and
  // bulges): laid out as one Coons patch whose rows next to the dip cross, 3 folded
  // quads at edge length 0.08. The neighbour means cannot unfold them; the Winslow pass does,
  // leaving every vertex on the loop where it was.
  std::mt19937 rng(20261224);
  test::RandomLoop loop;
  for (int i = 0; i <= 96; ++i) loop = test::random_loop(rng);
  CycleLayoutOptions options;
  options.fold_check_edge_length = 0.08;
  const CycleLayout layout = cycle_layout(loop.points, {}, options, Deadline::never());
  ASSERT_EQ(layout.patches.size(), 1u);
  const PolyMesh folded = mesh_cycle_layout(layout, chord_intervals(layout, 0.08));
  std::map<std::pair<int, int>, int> uses;
  for (const auto& f : folded.faces)
    for (size_t k = 0; k < f.size(); ++k) ++uses[std::minmax(f[k], f[(k + 1) % f.size()])];
  std::vector<char> fixed(folded.vertices.size(), 0);
  for (const auto& [edge, count] : uses)
    if (count == 1) fixed[static_cast<size_t>(edge.first)] = fixed[static_cast<size_t>(edge.second)] = 1;
  const std::vector<int> one(folded.faces.size(), 0);

  PolyMesh means = folded;
  UntangleOptions no_winslow;
  no_winslow.winslow_sweeps = 0;
  const UntangleResult m = untangle_folds(means, fixed, one, no_winslow);
  EXPECT_EQ(m.folded_before, 3);
  EXPECT_EQ(m.folded_after, 3);
  EXPECT_TRUE(means.vertices == folded.vertices);  // all or nothing: put back

  PolyMesh repaired = folded;
  const UntangleResult w = untangle_folds(repaired, fixed, one);
  EXPECT_EQ(w.folded_after, 0);
  EXPECT_GT(w.moved, 0);
  EXPECT_GT(quad_quality(repaired).min, 0.005);
  for (size_t v = 0; v < fixed.size(); ++v)
    if (fixed[v]) EXPECT_EQ(repaired.vertices[v], folded.vertices[v]) << v;
}

}  // namespace
}  // namespace sketchlift::quad
