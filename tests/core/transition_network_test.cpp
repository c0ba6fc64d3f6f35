// A small network whose interval constraints have no exact solution (thesis 3.3, second stage
// of T-junction removal; docs/design/quad_four_sided.md): a ring of four-sided faces round an
// open hole closes onto a face whose opposite side is split by a neighbour's corner, as
// sewing_machine's two rings do. Built here, cycles given.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/mesh/mesh_checks.h"
#include "core/quad/quadrangulate.h"
#include "tests/core/quad_test_shapes.h"

namespace sketchlift::quad {
namespace {

using test::line;

/// Arc of the ellipse (a cos t, b sin t) from angle t0 to t1, `samples` points.
Polyline3 arc(double a, double b, double t0, double t1, int samples) {
  Polyline3 p;
  for (int k = 0; k < samples; ++k) {
    const double t = t0 + (t1 - t0) * k / (samples - 1);
    p.emplace_back(a * std::cos(t), b * std::sin(t), 0);
  }
  return p;
}

/// The annulus 1 < r < 2 cut by radial seams at 0, 90, 180 and 270 degrees into three
/// four-sided faces (0-270 degrees) and a fourth, F (270-360), that reaches out to the
/// ellipse (3 cos t, 2 sin t): its side along the 0-degree seam runs on to (3, 0), past the
/// corner (2, 0) of its neighbour. Around the ring the seams share one count s, so F's sides
/// along the seams would need s = s + (count of the piece from r = 2 to 3).
CurveNetwork ring_onto_split_side() {
  constexpr double q = std::numbers::pi / 2;
  CurveNetwork n;
  for (int k = 0; k < 4; ++k) {  // 0-3: inner arcs, counter-clockwise
    n.curves.push_back({"inner" + std::to_string(k), arc(1, 1, k * q, (k + 1) * q, 41)});
  }
  for (int k = 0; k < 3; ++k) {  // 4-6: outer arcs
    n.curves.push_back({"outer" + std::to_string(k), arc(2, 2, k * q, (k + 1) * q, 81)});
  }
  for (int k = 0; k < 4; ++k) {  // 7-10: seams, outwards
    const Vec3 dir(std::cos(k * q), std::sin(k * q), 0);
    n.curves.push_back({"seam" + std::to_string(k), line(dir, 2 * dir, 26)});
  }
  n.curves.push_back({"seam0_out", line({2, 0, 0}, {3, 0, 0}, 26)});          // 11
  n.curves.push_back({"ellipse", arc(3, 2, -q, 0, 121)});                     // 12: (0,-2) -> (3,0)
  for (int k = 0; k < 3; ++k) n.cycles.push_back({{7 + k, false}, {4 + k, false}, {8 + k, true}, {k, true}});
  n.cycles.push_back({{10, false}, {12, false}, {11, true}, {7, true}, {3, true}});
  return n;
}

TEST(TransitionNetwork, RingClosingOntoASplitSideIsWatertight) {
  const CurveNetwork net = ring_onto_split_side();
  QuadrangulateOptions opt;
  opt.edge_length = 0.1;
  const Quadrangulation q = quadrangulate(net, opt, Deadline::never());
  ASSERT_EQ(q.cycles.size(), 4u);
  EXPECT_EQ(q.unsurfaced_cycles, 0);
  // F is the transition patch: its seams have 10 intervals on one side and 10 + 10 on the
  // other (edge length 0.1), the ring's faces are plain 10 x 31 grids.
  EXPECT_EQ(q.transition_patches, 1);
  ASSERT_EQ(q.patches.size(), 4u);
  for (const Patch& p : q.patches) {
    EXPECT_EQ(p.transition, p.cycle == 3) << p.cycle;
    if (p.cycle != 3) EXPECT_EQ(p.grid, (std::array<int, 2>{10, 31})) << p.cycle;
  }
  EXPECT_EQ(q.patches[3].grid, (std::array<int, 2>{10, 40}));
  EXPECT_EQ(q.t_junctions, 0);
  EXPECT_TRUE(q.t_junction_sides.empty());
  EXPECT_TRUE(q.watertight);
  EXPECT_GT(q.min_scaled_jacobian, 0.0);
  const MeshCheck check = check_mesh(q.mesh);
  EXPECT_TRUE(check.watertight);
  EXPECT_EQ(check.t_junctions, 0);
  EXPECT_EQ(check.boundary_loops, 2);  // the hole and the outside
  // A difference of 10 takes five 1-to-3 templates, two valence-3 vertices each.
  EXPECT_EQ(q.irregular_vertices, 10);
  EXPECT_EQ(q.cycles[3].irregular_vertices, 10);
}

TEST(TransitionNetwork, WithTransitionPatchesOffTheTJunctionsAreListed) {
  const CurveNetwork net = ring_onto_split_side();
  QuadrangulateOptions opt;
  opt.edge_length = 0.1;
  opt.transition_patches = false;
  const Quadrangulation q = quadrangulate(net, opt, Deadline::never());
  EXPECT_EQ(q.unsurfaced_cycles, 0);
  EXPECT_EQ(q.transition_patches, 0);
  EXPECT_FALSE(q.watertight);
  // F's seam 3 (10 intervals, as its neighbour meshes it) is resampled with 20 on its own:
  // the 10 new vertices between its neighbour's are T-junctions, listed there.
  ASSERT_EQ(q.t_junction_sides.size(), 1u);
  const TJunctionSide& t = q.t_junction_sides[0];
  EXPECT_EQ(t.reason, "transition patches off");
  EXPECT_EQ(t.cycle, 3);
  EXPECT_EQ(t.curves, std::vector<int>{10});  // seam3
  EXPECT_EQ(q.t_junctions, 10);
  EXPECT_EQ(t.intervals[0], 10);  // the seam as the neighbour meshes it
  EXPECT_EQ(t.intervals[1], 20);  // the opposite side: seam and its extension, 10 + 10
  EXPECT_EQ(static_cast<int>(t.vertices.size()), q.t_junctions);
  EXPECT_EQ(q.cycles[static_cast<size_t>(t.cycle)].t_junctions, q.t_junctions);
  const MeshCheck check = check_mesh(q.mesh);
  EXPECT_EQ(check.t_junctions, q.t_junctions);
}

}  // namespace
}  // namespace sketchlift::quad
