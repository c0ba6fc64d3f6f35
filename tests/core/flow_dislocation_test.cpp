#include "core/quad/flow_dislocation.h"

#include <gtest/gtest.h>

#include "core/quad/cycle_layout.h"
#include "core/quad/segmentation_refinement.h"
#include "quad_test_shapes.h"

namespace sketchlift::quad {
namespace {

std::vector<int> matching(int n, const std::vector<std::array<int, 2>>& pairs) {
  std::vector<int> p(static_cast<size_t>(n), -1);
  for (const auto& [a, b] : pairs) { p[static_cast<size_t>(a)] = b; p[static_cast<size_t>(b)] = a; }
  return p;
}

/// Symmetric n x n costs, `other` everywhere except the listed pairs.
Eigen::MatrixXd costs(int n, double other, const std::vector<std::pair<std::array<int, 2>, double>>& set) {
  Eigen::MatrixXd c = Eigen::MatrixXd::Constant(n, n, other);
  c.diagonal().setZero();
  for (const auto& [p, v] : set) c(p[0], p[1]) = c(p[1], p[0]) = v;
  return c;
}

/// A 3 x 1 rectangle with blunt tips (segments 0 bottom, 1, 2 right, 3 top, 4, 5 left)
/// matched (0,3), (1,4), (2,5): three chords crossing pairwise, three quads round one
/// valence-3 vertex, the worst with a 0.69 scaled Jacobian. Swapping (1,4), (2,5) to (1,5),
/// (2,4) gives two trapezoids (0.93) and no interior vertex (thesis Fig. 3.12).
struct Hexagon {
  ClosedCurve curve = make_closed_curve(test::polygon2({{0, 0}, {3, 0}, {3.2, 0.5}, {3, 1}, {0, 1}, {-0.2, 0.5}}));
  Segmentation seg = initial_segmentation(curve, {});
  std::vector<int> partner = matching(6, {{0, 3}, {1, 4}, {2, 5}});
};

FlowDislocation run(const Hexagon& h, const Eigen::MatrixXd& c, const EmbeddedLayout& first) {
  return remove_flow_dislocations(h.curve, h.seg, c, h.partner, first, {}, {}, Deadline::never());
}

TEST(FlowDislocation, HexagonSwapRemovesTheInteriorVertexAtSlightlyHigherCost) {
  const Hexagon h;
  ASSERT_EQ(h.seg.size(), 6);
  const auto first = embed_polychords(h.curve, h.seg, h.partner, {}, Deadline::never());
  ASSERT_TRUE(first);
  ASSERT_EQ(first->interior_vertices(), 1);
  ASSERT_EQ(first->layout.quads.size(), 3u);
  // Fig. 3.12: the swapped pairs cost more (0.3 + 0.3 > 0.2 + 0.2) but no more than the
  // worst match before (0.5).
  const Eigen::MatrixXd c = costs(6, 1.0, {{{0, 3}, 0.5}, {{1, 4}, 0.2}, {{2, 5}, 0.2}, {{1, 5}, 0.3}, {{2, 4}, 0.3}});
  const FlowDislocation fd = run(h, c, *first);
  EXPECT_EQ(fd.swaps, 1);
  EXPECT_EQ(fd.partner, matching(6, {{0, 3}, {1, 5}, {2, 4}}));
  EXPECT_EQ(fd.layout.interior_vertices(), 0);
  EXPECT_EQ(fd.layout.layout.quads.size(), 2u);
  EXPECT_LT(first->quality.min, 0.7);
  // The two trapezoids: the smallest corner is the 68.2 deg one at (3.2, 0.5).
  EXPECT_NEAR(fd.layout.quality.min, std::sin(std::atan2(0.5, 0.2)), 1e-9);
}

TEST(FlowDislocation, SwapCostingMoreThanTheWorstMatchIsInvalid) {
  const Hexagon h;
  const auto first = embed_polychords(h.curve, h.seg, h.partner, {}, Deadline::never());
  ASSERT_TRUE(first);
  const Eigen::MatrixXd c = costs(6, 1.0, {{{0, 3}, 0.5}, {{1, 4}, 0.2}, {{2, 5}, 0.2}, {{1, 5}, 0.6}, {{2, 4}, 0.3}});
  const FlowDislocation fd = run(h, c, *first);
  EXPECT_EQ(fd.swaps, 0);
  EXPECT_EQ(fd.evaluated, 0);  // every swap fails the cost test before any layout
  EXPECT_EQ(fd.partner, h.partner);
  EXPECT_EQ(fd.layout.interior_vertices(), 1);
}

TEST(FlowDislocation, RealCostsAlsoPreferTheRegularHexagonLayout) {
  const Hexagon h;
  const MatchedSegmentation m = match_segmentation(h.curve, h.seg, h.curve.diameter());
  const auto first = embed_polychords(h.curve, h.seg, h.partner, {}, Deadline::never());
  ASSERT_TRUE(first);
  const FlowDislocation fd = run(h, m.cost, *first);
  EXPECT_EQ(fd.swaps, 1);
  EXPECT_EQ(fd.partner, matching(6, {{0, 3}, {1, 5}, {2, 4}}));
}

/// Essential interior vertices (thesis: "in some cases these vertices are essential"): with
/// every pair costing the same, only quality decides, and every swap that removes the
/// vertex makes some quad worse (a corner of 180 deg at a side's midpoint).
void expect_vertex_stays(const Polyline3& loop, int segments) {
  const CycleLayout l = cycle_layout(loop, {}, {}, Deadline::never());
  ASSERT_EQ(l.segments(), segments);
  ASSERT_EQ(l.irregular_vertices, 1);
  EXPECT_EQ(l.dislocation_swaps, 0);
  std::vector<int> partner(static_cast<size_t>(segments));
  for (const auto& [a, b] : l.pairs) { partner[static_cast<size_t>(a)] = b; partner[static_cast<size_t>(b)] = a; }
  const auto first = embed_polychords(l.boundary, l.segmentation, partner, {}, Deadline::never());
  ASSERT_TRUE(first);
  const Eigen::MatrixXd equal = costs(segments, 0.5, {});
  const FlowDislocation fd =
      remove_flow_dislocations(l.boundary, l.segmentation, equal, partner, *first, {}, {}, Deadline::never());
  EXPECT_GT(fd.evaluated, 0);  // some swaps did remove the vertex and were judged on quality
  EXPECT_EQ(fd.swaps, 0);
  EXPECT_EQ(fd.partner, partner);
  EXPECT_EQ(fd.layout.interior_vertices(), 1);
}

TEST(FlowDislocation, TriangleCentreIsEssential) { expect_vertex_stays(test::regular_polygon(3), 6); }

TEST(FlowDislocation, PentagonCentreIsEssential) { expect_vertex_stays(test::regular_polygon(5), 10); }

TEST(FlowDislocation, DisabledChangesNothing) {
  const Hexagon h;
  const auto first = embed_polychords(h.curve, h.seg, h.partner, {}, Deadline::never());
  ASSERT_TRUE(first);
  FlowDislocationOptions off;
  off.enabled = false;
  const Eigen::MatrixXd c = costs(6, 0.1, {});
  const FlowDislocation fd = remove_flow_dislocations(h.curve, h.seg, c, h.partner, *first, {}, off, Deadline::never());
  EXPECT_EQ(fd.swaps, 0);
  EXPECT_EQ(fd.partner, h.partner);
}

TEST(FlowDislocation, InteriorVertexCountFromTopology) {
  EXPECT_EQ(polychord_interior_vertices(matching(6, {{0, 3}, {1, 4}, {2, 5}})), 1);
  EXPECT_EQ(polychord_interior_vertices(matching(6, {{0, 3}, {1, 5}, {2, 4}})), 0);
  EXPECT_EQ(polychord_interior_vertices(matching(8, {{0, 5}, {1, 4}, {2, 7}, {3, 6}})), 1);  // 2 x 2 grid
}

}  // namespace
}  // namespace sketchlift::quad
