#include "core/quad/polychord_layout.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

namespace sketchlift::quad {
namespace {

std::vector<double> even_angles(int n) {
  std::vector<double> a(n);
  for (int k = 0; k < n; ++k) a[k] = 2 * std::numbers::pi * (k + 0.5) / n + 0.01 * std::sin(2.4 * k);
  return a;
}

/// Every edge is used by one quad (boundary segments) or two (interior), with opposite
/// directions when two: the layout is an oriented disk.
void expect_oriented_disk(const PolychordLayout& l) {
  std::vector<int> uses(l.edges.size(), 0), forward(l.edges.size(), 0);
  for (const auto& q : l.quads)
    for (int k = 0; k < 4; ++k) { ++uses[q.sides[k]]; forward[q.sides[k]] += q.reversed[k] ? -1 : 1; }
  for (size_t e = 0; e < l.edges.size(); ++e) {
    if (l.edges[e].segment >= 0) {
      EXPECT_EQ(uses[e], 1);
      EXPECT_EQ(forward[e], 1);  // boundary walked counter-clockwise
    } else {
      EXPECT_EQ(uses[e], 2);
      EXPECT_EQ(forward[e], 0);
    }
  }
}

TEST(PolychordLayout, SquareIsOneQuad) {
  const PolychordLayout l = polychord_layout({2, 3, 0, 1}, even_angles(4));
  ASSERT_EQ(l.quads.size(), 1u);
  EXPECT_EQ(l.vertices, 4);
  std::array<int, 4> c = l.quads[0].corners;
  std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
  EXPECT_EQ(c, (std::array<int, 4>{0, 1, 2, 3}));  // counter-clockwise, like the loop
  expect_oriented_disk(l);
}

TEST(PolychordLayout, TriangleHalvesGiveThreeQuadsAroundOneValenceThreeVertex) {
  const PolychordLayout l = polychord_layout({3, 4, 5, 0, 1, 2}, even_angles(6));
  ASSERT_EQ(l.quads.size(), 3u);
  ASSERT_EQ(l.interior_valence, (std::vector<int>{3}));
  expect_oriented_disk(l);
}

TEST(PolychordLayout, PentagonHalvesGiveFiveQuadsAroundOneVertex) {
  std::vector<int> p(10);
  for (auto [a, b] : std::vector<std::pair<int, int>>{{0, 7}, {1, 4}, {2, 9}, {3, 6}, {5, 8}}) {
    p[a] = b;
    p[b] = a;
  }
  const PolychordLayout l = polychord_layout(p, even_angles(10));
  ASSERT_EQ(l.quads.size(), 5u);
  EXPECT_EQ(l.interior_valence, (std::vector<int>{5}));
  expect_oriented_disk(l);
}

TEST(PolychordLayout, LShapeIsThreeQuadsWithoutInteriorVertices) {
  std::vector<int> p(8);
  for (auto [a, b] : std::vector<std::pair<int, int>>{{0, 5}, {1, 3}, {2, 7}, {4, 6}}) {
    p[a] = b;
    p[b] = a;
  }
  const PolychordLayout l = polychord_layout(p, even_angles(8));
  ASSERT_EQ(l.quads.size(), 3u);
  EXPECT_TRUE(l.interior_valence.empty());
  expect_oriented_disk(l);
  // The corner square is crossed by both long chords and has corner 0 (the L's corner).
  std::set<int> with_corner0;
  for (size_t q = 0; q < l.quads.size(); ++q)
    for (int c : l.quads[q].corners)
      if (c == 0) with_corner0.insert(static_cast<int>(q));
  EXPECT_EQ(with_corner0.size(), 1u);
}

TEST(PolychordLayout, HexagonRegularPairsGiveTwoQuads) {
  const PolychordLayout l = polychord_layout({3, 5, 4, 0, 2, 1}, even_angles(6));
  ASSERT_EQ(l.quads.size(), 2u);
  EXPECT_TRUE(l.interior_valence.empty());
  expect_oriented_disk(l);
}

TEST(PolychordLayout, DisconnectedGraphIsDetected) {
  // U-like: (2,3) and (5,6) cross nothing.
  std::vector<int> p{4, 7, 3, 2, 0, 6, 5, 1};
  EXPECT_FALSE(polychord_graph_connected(p));
  EXPECT_EQ(polychord_components(p).size(), 3u);
  EXPECT_TRUE(polychord_layout(p, even_angles(8)).quads.empty());
}

}  // namespace
}  // namespace sketchlift::quad
