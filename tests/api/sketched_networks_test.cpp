// The shared sketched curve networks (tests/data/networks, OBJ) through OBJ parsing,
// cycle finding and quadrangulation: the fast ones only (< ~3 s each on the 2-core VM; the
// full set with timings is in docs/design/networks.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "api/curves_request.h"
#include "core/errors.h"
#include "core/eval/curve_coverage.h"
#include "core/mesh/mesh_checks.h"
#include "core/quad/find_cycles.h"
#include "core/quad/quadrangulate.h"
#include "tests/api/rig_files.h"

namespace sketchlift::api {
namespace {

quad::CurveNetwork shared_network(const std::string& name) {
  const std::string text =
      testing::read_file(std::string(SKETCHLIFT_SHARED_DATA) + "/networks/" + name + ".obj");
  return parse_curves_obj(text, Limits{}).network;
}

struct Expected {
  const char* name;
  int cycles;          ///< found by find_cycles
  int unsurfaced;      ///< found cycles the layouter leaves out (reported, not silent)
  bool watertight;
  int max_t_junctions;
};

class SketchedNetwork : public ::testing::TestWithParam<Expected> {};

TEST_P(SketchedNetwork, QuadrangulatesWithValidQuads) {
  const Expected e = GetParam();
  const quad::CurveNetwork input = shared_network(e.name);
  const quad::Quadrangulation q = quad::quadrangulate(input, {}, Deadline(600));
  // Found cycles first, then the faces cycle finding left out (unsurfaced, with a reason).
  EXPECT_EQ(static_cast<int>(q.cycles.size()) - q.left_out_faces, e.cycles);
  EXPECT_EQ(q.unsurfaced_cycles - q.left_out_faces, e.unsurfaced);
  EXPECT_GT(q.mesh.faces.size(), 0u);
  for (const auto& f : q.mesh.faces) ASSERT_EQ(f.size(), 4u);
  EXPECT_GT(q.min_scaled_jacobian, 0.0);  // no folded or degenerate quad
  EXPECT_EQ(q.watertight, e.watertight);
  EXPECT_LE(q.t_junctions, e.max_t_junctions);
  // Every cycle is either surfaced by patches or says why not.
  std::set<int> with_patches;
  for (const quad::Patch& p : q.patches) with_patches.insert(p.cycle);
  int unsurfaced = 0;
  for (size_t c = 0; c < q.cycles.size(); ++c) {
    if (q.cycles[c].surfaced) {
      EXPECT_TRUE(with_patches.count(static_cast<int>(c))) << c;
    } else {
      ++unsurfaced;
      EXPECT_FALSE(with_patches.count(static_cast<int>(c))) << c;
      EXPECT_FALSE(q.cycles[c].problem.empty()) << c;
      EXPECT_FALSE(q.cycles[c].reason.empty()) << c;
      const bool left_out = c + static_cast<size_t>(q.left_out_faces) >= q.cycles.size();
      EXPECT_EQ(left_out, q.cycles[c].reason != "no quad layout" && q.cycles[c].reason != "quads fold") << c;
    }
  }
  EXPECT_EQ(unsurfaced, q.unsurfaced_cycles);
  // The mesh's own check agrees with the reported numbers.
  const MeshCheck check = check_mesh(q.mesh);
  EXPECT_EQ(check.t_junctions, q.t_junctions);
  EXPECT_EQ(check.watertight, q.watertight);
  // Every T-junction left is listed where it is, with its reason.
  size_t listed = 0;
  for (const quad::TJunctionSide& t : q.t_junction_sides) listed += t.vertices.size();
  EXPECT_EQ(listed, check.t_junction_vertices.size());
  if (e.max_t_junctions == 0) EXPECT_TRUE(q.t_junction_sides.empty());
}

// Closed networks: every curve bounds two cycles, the mesh is watertight. The dress is a
// closed network (top and hem discs split by one cross-section loop: 6 faces). Boat's
// over-traced strokes are consolidated (66 faces); 2 are unsurfaced, a small one whose quads
// fold among them (reported, never meshed with folded quads; docs/design/quad_fallback.md).
// A found face that folds is left out and the rest laid out again without it, so its
// neighbours' sides stay equal (no T-junction; the hole is its boundary). Iron has 36 faces,
// all surfaced. Spaceship's strokes that stop short are extended
// onto their targets and its over-traced ones consolidated (51 faces); 5 of its faces have no
// valid layout or fold, and are reported.
INSTANTIATE_TEST_SUITE_P(Shared, SketchedNetwork,
                         ::testing::Values(Expected{"box", 30, 0, true, 0},
                                           Expected{"torus", 16, 0, true, 0},
                                           Expected{"spherecylinder", 16, 0, true, 0},
                                           Expected{"dress", 6, 0, true, 0},
                                           Expected{"iron", 36, 0, true, 0},
                                           Expected{"boat", 66, 2, true, 0},
                                           Expected{"spaceship", 51, 5, true, 0},
                                           Expected{"sewing_machine", 34, 0, true, 0}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(SketchedNetworks, OverTracedStrokesAreConsolidated) {
  // car, boat and spaceship have strokes drawn twice along each other (or back along
  // themselves). Consolidated, most of their slivers are never traced; the filter leaves out
  // the rest. Snapshot of the counts, with consolidation off for comparison.
  struct Case {
    const char* name;
    int cycles;
    int min_runs;
    int thin, thin_unconsolidated;
  };
  for (const Case& c : {Case{"car", 59, 4, 2, 8}, Case{"boat", 66, 4, 6, 25}, Case{"spaceship", 51, 9, 4, 14}}) {
    const quad::CurveNetwork input = shared_network(c.name);
    const quad::CycleSearch s = quad::find_cycles(input, {}, Deadline(600));
    EXPECT_EQ(static_cast<int>(s.network.cycles.size()), c.cycles) << c.name;
    EXPECT_GE(s.consolidated_runs, c.min_runs) << c.name;
    EXPECT_EQ(s.dropped_thin, c.thin) << c.name;
    quad::FindCyclesOptions off;
    off.overtrace_spacings = 0;
    EXPECT_EQ(quad::find_cycles(input, off, Deadline(600)).dropped_thin, c.thin_unconsolidated) << c.name;
    // Each curve bounds at most two faces.
    std::vector<int> uses(s.network.curves.size(), 0);
    for (const auto& cycle : s.network.cycles)
      for (const auto& r : cycle) ++uses[static_cast<size_t>(r.curve)];
    for (size_t k = 0; k < uses.size(); ++k) EXPECT_LE(uses[k], 2) << c.name << " " << k;
  }
}

TEST(SketchedNetworks, FoundFacesCoverTheDrawnCurves) {
  // Issue 11's measure: the share of input curve points within 0.5 % of the bbox diagonal
  // of the mesh. Dress was 0.25 (2 of its 6 faces found), iron 0.87. Boat was 0.875 while
  // junction normals were oriented along the shortest edges first (its cockpit was two
  // faces over floor, walls and deck); spaceship was 0.939 while a folded wing top that the
  // neighbour means could not repair was left out; what they still miss is in
  // docs/design/networks.md.
  struct Case {
    const char* name;
    double min_share;
  };
  for (const Case& c : {Case{"dress", 0.999}, Case{"iron", 0.999}, Case{"torus", 0.999}, Case{"boat", 0.95},
                        Case{"spaceship", 0.95}}) {
    const quad::CurveNetwork input = shared_network(c.name);
    const quad::Quadrangulation q = quad::quadrangulate(input, {}, Deadline(600));
    std::vector<Polyline3> curves;
    for (const quad::Curve& k : input.curves) curves.push_back(k.points);
    EXPECT_GE(eval::curve_coverage(curves, q.mesh).share, c.min_share) << c.name;
  }
}

TEST(SketchedNetworks, MergingCloseBreaksRemovesTJunctions) {
  // Thesis 3.3: a break of one cycle within 5 delta of its neighbour's break on a shared curve
  // is moved onto it. On sewing_machine (34 cycles, many small general faces) that removes
  // short spans whose interval counts could not be equalised: fewer T-junctions, every cycle
  // still surfaced with valid quads.
  // Transition patches are off in both: they would mesh the unequal sides without T-junctions.
  const quad::CurveNetwork input = shared_network("sewing_machine");
  quad::QuadrangulateOptions off, on;
  off.break_merge_spacings = 0;
  off.transition_patches = on.transition_patches = false;
  const quad::Quadrangulation without = quad::quadrangulate(input, off, Deadline(600));
  const quad::Quadrangulation with = quad::quadrangulate(input, on, Deadline(600));
  EXPECT_LT(with.t_junctions, without.t_junctions);
  EXPECT_EQ(with.unsurfaced_cycles, 0);
  EXPECT_GT(with.min_scaled_jacobian, 0.0);
  EXPECT_EQ(check_mesh(with.mesh).t_junctions, with.t_junctions);
}

TEST(SketchedNetworks, IntegerProgramLeavesFewerTJunctionsThanTheGreedy) {
  // sewing_machine's interval constraints have no exact solution; the integer program
  // (thesis 3.3) leaves fewer constraints unequal than the greedy, hence fewer T-junctions
  // when the unequal sides are meshed over a resampled side (transition patches off).
  const quad::CurveNetwork input = shared_network("sewing_machine");
  quad::QuadrangulateOptions greedy, solver;
  greedy.intervals.use_solver = false;
  greedy.transition_patches = solver.transition_patches = false;
  const quad::Quadrangulation g = quad::quadrangulate(input, greedy, Deadline(600));
  const quad::Quadrangulation s = quad::quadrangulate(input, solver, Deadline(600));
  EXPECT_LT(s.t_junctions, g.t_junctions);
  EXPECT_GT(s.t_junctions, 0);  // what stays is reported, not hidden
  EXPECT_EQ(check_mesh(s.mesh).t_junctions, s.t_junctions);
  EXPECT_EQ(s.unsurfaced_cycles, 0);
  EXPECT_GT(s.min_scaled_jacobian, 0.0);
}

TEST(SketchedNetworks, TransitionPatchesLeaveSewingMachineWatertight) {
  // sewing_machine's interval constraints have no exact solution: two rings of four-sided
  // faces each close onto a face whose opposite side is split by a neighbour's corner, so one
  // pair of opposite sides per ring must differ. Over a resampled side those pairs leave
  // T-junctions; as transition patches (thesis 3.3, second stage) they leave none, every face
  // is surfaced and the mesh's own check finds it closed and manifold.
  const quad::CurveNetwork input = shared_network("sewing_machine");
  quad::QuadrangulateOptions off;
  off.transition_patches = false;
  const quad::Quadrangulation before = quad::quadrangulate(input, off, Deadline(600));
  const quad::Quadrangulation after = quad::quadrangulate(input, {}, Deadline(600));
  const MeshCheck b = check_mesh(before.mesh), a = check_mesh(after.mesh);
  EXPECT_GT(b.t_junctions, 0);
  EXPECT_FALSE(b.watertight);
  EXPECT_EQ(before.transition_patches, 0);
  EXPECT_EQ(a.t_junctions, 0);
  EXPECT_TRUE(a.watertight);
  EXPECT_TRUE(after.watertight);
  EXPECT_EQ(a.boundary_edges, 0);  // a closed network: no open border
  EXPECT_EQ(a.non_manifold_edges, 0);
  EXPECT_GE(after.transition_patches, 1);
  EXPECT_EQ(after.unsurfaced_cycles, 0);
  EXPECT_GT(after.min_scaled_jacobian, 0.0);
  std::vector<Polyline3> curves;
  for (const quad::Curve& c : input.curves) curves.push_back(c.points);
  EXPECT_GE(eval::curve_coverage(curves, after.mesh).share, 0.999);
  int transitions = 0;
  for (const quad::Patch& p : after.patches) {
    if (!p.transition) {
      EXPECT_EQ(p.face_count, p.grid[0] * p.grid[1]);
      continue;
    }
    ++transitions;
    EXPECT_GT(p.face_count, 0);
  }
  EXPECT_EQ(transitions, after.transition_patches);
}

TEST(SketchedNetworks, TJunctionsLeftAreListedOnTheirSides) {
  // sewing_machine with transition patches off: the pairs of sides the interval assignment
  // leaves unequal are meshed over a resampled side. Each is listed with its patch, counts,
  // curves and reason, and the mesh check's T-junction vertices are exactly theirs, on those
  // curves.
  const quad::CurveNetwork input = shared_network("sewing_machine");
  quad::QuadrangulateOptions off;
  off.transition_patches = false;
  const quad::Quadrangulation q = quad::quadrangulate(input, off, Deadline(600));
  const MeshCheck check = check_mesh(q.mesh);
  ASSERT_GT(check.t_junctions, 0);
  ASSERT_FALSE(q.t_junction_sides.empty());
  Vec3 lo = q.mesh.vertices[0], hi = lo;
  for (const Vec3& p : q.mesh.vertices) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double diagonal = (hi - lo).norm();
  std::vector<int> listed;
  std::vector<int> per_cycle(q.cycles.size(), 0);
  for (const quad::TJunctionSide& t : q.t_junction_sides) {
    EXPECT_EQ(t.reason, "transition patches off");
    EXPECT_NE(t.problem.find("intervals"), std::string::npos) << t.problem;
    ASSERT_GE(t.patch, 0);
    ASSERT_LT(t.patch, static_cast<int>(q.patches.size()));
    EXPECT_EQ(q.patches[static_cast<size_t>(t.patch)].cycle, t.cycle);
    EXPECT_LT(t.intervals[0], t.intervals[1]);
    EXPECT_FALSE(t.curves.empty());
    for (int v : t.vertices) {  // on one of the side's curves
      const Vec3& x = q.mesh.vertices[static_cast<size_t>(v)];
      double best = 1e300;
      for (int cv : t.curves) {
        const Polyline3& pts = q.network.curves[static_cast<size_t>(cv)].points;
        for (size_t i = 0; i + 1 < pts.size(); ++i) {
          const Vec3 d = pts[i + 1] - pts[i];
          const double s = std::clamp((x - pts[i]).dot(d) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
          best = std::min(best, (x - (pts[i] + s * d)).norm());
        }
      }
      EXPECT_LT(best, 1e-6 * diagonal) << v;
    }
    listed.insert(listed.end(), t.vertices.begin(), t.vertices.end());
    per_cycle[static_cast<size_t>(t.cycle)] += static_cast<int>(t.vertices.size());
  }
  std::sort(listed.begin(), listed.end());
  EXPECT_EQ(listed, check.t_junction_vertices);
  for (size_t c = 0; c < q.cycles.size(); ++c) EXPECT_EQ(q.cycles[c].t_junctions, per_cycle[c]) << c;
}

TEST(SketchedNetworks, SpaceshipDoesNotDependOnTheSolversTimeBudget) {
  // CBC's node limit is what stops it; its wall-clock limit is a safety bound. A budget too
  // small for the node limit (as a loaded machine makes any budget) is a deadline event,
  // never a different network (silently keeping CBC's incumbent would give one).
  const quad::CurveNetwork input = shared_network("spaceship");
  quad::QuadrangulateOptions tiny, generous;
  tiny.intervals.solver_seconds = 0.05;
  generous.intervals.solver_seconds = 600.0;
  const quad::Quadrangulation d = quad::quadrangulate(input, {}, Deadline(600));
  const quad::Quadrangulation g = quad::quadrangulate(input, generous, Deadline(600));
  EXPECT_EQ(d.unsurfaced_cycles - d.left_out_faces, 5);
  EXPECT_EQ(g.unsurfaced_cycles, d.unsurfaced_cycles);
  EXPECT_EQ(g.mesh.faces.size(), d.mesh.faces.size());
  EXPECT_TRUE(g.mesh.vertices == d.mesh.vertices);  // the same mesh, not only the same counts
  EXPECT_EQ(g.t_junctions, d.t_junctions);
  try {
    const quad::Quadrangulation t = quad::quadrangulate(input, tiny, Deadline(600));
    EXPECT_EQ(t.unsurfaced_cycles, d.unsurfaced_cycles);  // only if CBC finished in 0.05 s
    EXPECT_EQ(t.mesh.faces.size(), d.mesh.faces.size());
  } catch (const DeadlineExceeded& e) {
    EXPECT_NE(std::string(e.what()).find("interval assignment"), std::string::npos) << e.what();
  }
}
TEST(SketchedNetworks, ParallelLayoutEqualsSerialLayout) {
  // Boat's 66 found cycles, two the layouter leaves out: laid out on one thread and on four,
  // the answer is the same to the last bit.
  const quad::CurveNetwork input = shared_network("boat");
  quad::QuadrangulateOptions serial, parallel;
  serial.layout_threads = 1;
  parallel.layout_threads = 4;
  const quad::Quadrangulation s = quad::quadrangulate(input, serial, Deadline(600));
  const quad::Quadrangulation p = quad::quadrangulate(input, parallel, Deadline(600));
  EXPECT_EQ(s.unsurfaced_cycles - s.left_out_faces, 2);
  EXPECT_TRUE(p.mesh.vertices == s.mesh.vertices);
  EXPECT_TRUE(p.mesh.faces == s.mesh.faces);
  ASSERT_EQ(p.patches.size(), s.patches.size());
  for (size_t k = 0; k < s.patches.size(); ++k) {
    EXPECT_EQ(p.patches[k].cycle, s.patches[k].cycle);
    EXPECT_EQ(p.patches[k].corners, s.patches[k].corners);
  }
  ASSERT_EQ(p.cycles.size(), s.cycles.size());
  for (size_t c = 0; c < s.cycles.size(); ++c) {
    EXPECT_EQ(p.cycles[c].segment_breaks, s.cycles[c].segment_breaks) << c;
    EXPECT_EQ(p.cycles[c].pairs, s.cycles[c].pairs) << c;
    EXPECT_EQ(p.cycles[c].matching_cost, s.cycles[c].matching_cost) << c;
    EXPECT_EQ(p.cycles[c].surfaced, s.cycles[c].surfaced) << c;
    EXPECT_EQ(p.cycles[c].reason, s.cycles[c].reason) << c;
  }
  EXPECT_EQ(p.t_junctions, s.t_junctions);
  EXPECT_EQ(p.watertight, s.watertight);
}

}  // namespace
}  // namespace sketchlift::api
