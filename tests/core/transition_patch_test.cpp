#include "core/quad/transition_patch.h"

#include <gtest/gtest.h>

#include <map>
#include <utility>

#include "core/mesh/mesh_checks.h"
#include "core/mesh/quad_quality.h"

namespace sketchlift::quad {
namespace {

/// The unit square's sides with n0..n3 even intervals, walked as CoonsBoundary wants.
CoonsBoundary unit_square(int n0, int n1, int n2, int n3) {
  const Vec3 c[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const int n[4] = {n0, n1, n2, n3};
  CoonsBoundary b;
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i <= n[k]; ++i)
      b.sides[static_cast<size_t>(k)].push_back(c[k] + (c[(k + 1) % 4] - c[k]) * (static_cast<double>(i) / n[k]));
  return b;
}

/// The transition mesh as a PolyMesh: boundary samples in loop order, then the interior.
PolyMesh as_mesh(const CoonsBoundary& b, const TransitionMesh& t) {
  PolyMesh m;
  for (const auto& side : b.sides) m.vertices.insert(m.vertices.end(), side.begin(), side.end() - 1);
  m.vertices.insert(m.vertices.end(), t.interior.begin(), t.interior.end());
  for (const auto& f : t.faces) m.faces.push_back({f[0], f[1], f[2], f[3]});
  return m;
}

double signed_area_xy(const PolyMesh& m) {
  double a = 0;
  for (const auto& f : m.faces)
    for (size_t k = 0; k < f.size(); ++k) {
      const Vec3& p = m.vertices[static_cast<size_t>(f[k])];
      const Vec3& q = m.vertices[static_cast<size_t>(f[(k + 1) % f.size()])];
      a += 0.5 * (p.x() * q.y() - q.x() * p.y());
    }
  return a;
}

TEST(TransitionPatch, JoinsEightIntervalsToFourWithoutTJunctions) {
  // Bottom 8, top 4, sides 3: the bottom row holds (8 - 4) / 2 = 2 templates (4 quads each)
  // and 2 plain quads, the two rows above 4 quads each: 18 quads, 4 vertices of valence 3.
  const CoonsBoundary b = unit_square(8, 3, 4, 3);
  const std::optional<TransitionMesh> t = transition_patch(b);
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(t->boundary_count, 18);
  EXPECT_EQ(t->faces.size(), 18u);
  EXPECT_EQ(t->irregular_vertices, 4);
  // Interior: 3 points on each of the two inner levels, 2 per template.
  EXPECT_EQ(t->interior.size(), 3u + 3u + 4u);
  const PolyMesh m = as_mesh(b, *t);
  const MeshCheck check = check_mesh(m);
  EXPECT_TRUE(check.oriented_manifold);
  EXPECT_EQ(check.t_junctions, 0);
  EXPECT_EQ(check.boundary_edges, 18);  // exactly the given boundary samples' edges
  EXPECT_EQ(check.boundary_loops, 1);
  EXPECT_EQ(check.unreferenced_vertices, 0);
  EXPECT_NEAR(signed_area_xy(m), 1.0, 1e-12);  // counter-clockwise, no overlap
  EXPECT_GT(quad_quality(m).min, 0.0);
  // Valence 3 at exactly the template vertices.
  std::map<int, int> valence;
  std::map<std::pair<int, int>, int> edges;
  for (const auto& f : m.faces)
    for (size_t k = 0; k < 4; ++k) edges[{std::min(f[k], f[(k + 1) % 4]), std::max(f[k], f[(k + 1) % 4])}]++;
  for (const auto& [e, n] : edges) {
    ++valence[e.first];
    ++valence[e.second];
  }
  int three = 0;
  for (const auto& [v, n] : valence)
    if (v >= t->boundary_count && n == 3) ++three;
  EXPECT_EQ(three, 4);
}

TEST(TransitionPatch, TheUnequalPairMayBeEitherAndEitherSideFiner) {
  for (const auto& [n0, n1, n2, n3] : {std::array<int, 4>{4, 3, 8, 3}, std::array<int, 4>{5, 10, 5, 2},
                                       std::array<int, 4>{5, 2, 5, 10}, std::array<int, 4>{3, 2, 7, 2}}) {
    const CoonsBoundary b = unit_square(n0, n1, n2, n3);
    const std::optional<TransitionMesh> t = transition_patch(b);
    ASSERT_TRUE(t.has_value()) << n0 << " " << n1 << " " << n2 << " " << n3;
    const PolyMesh m = as_mesh(b, *t);
    const MeshCheck check = check_mesh(m);
    EXPECT_TRUE(check.oriented_manifold);
    EXPECT_EQ(check.t_junctions, 0);
    EXPECT_EQ(check.boundary_edges, n0 + n1 + n2 + n3);
    EXPECT_NEAR(signed_area_xy(m), 1.0, 1e-12);
    EXPECT_GT(quad_quality(m).min, 0.0);
    EXPECT_EQ(t->irregular_vertices, std::abs(n0 + n1 - n2 - n3));  // 2 per 2 intervals of difference
  }
}

TEST(TransitionPatch, RefusesCountsNoQuadMeshJoinsThisWay) {
  EXPECT_FALSE(transition_patch(unit_square(7, 3, 4, 3)).has_value());  // odd difference
  EXPECT_FALSE(transition_patch(unit_square(8, 3, 4, 5)).has_value());  // both pairs differ
  EXPECT_FALSE(transition_patch(unit_square(4, 3, 4, 3)).has_value());  // nothing to join
  // One row can absorb a third of its intervals: 20 -> 14 in one row, not 20 -> 2.
  EXPECT_TRUE(transition_patch(unit_square(20, 1, 14, 1)).has_value());
  EXPECT_FALSE(transition_patch(unit_square(20, 1, 2, 1)).has_value());
  EXPECT_TRUE(transition_patch(unit_square(20, 3, 2, 3)).has_value());  // 20 -> 8 -> 4 -> 2
}

}  // namespace
}  // namespace sketchlift::quad
