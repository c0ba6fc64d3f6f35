// core/quad/quadrangulation.h — the result of quadrangulating a curve network (thesis ch. 3).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "core/mesh/poly_mesh.h"
#include "core/quad/curve_network.h"

namespace sketchlift::quad {

/// One coarse quad patch of the layout: four corner vertices (indices into the mesh) and
/// the number of intervals along its u and v sides.
struct Patch {
  int cycle = -1;
  std::array<int, 4> corners{};
  std::array<int, 2> grid{};  ///< {nu, nv}
  /// Its nu * nv faces are mesh.faces[first_face ...], row by row: face (i, j) is
  /// first_face + j * nu + i, walked (i,j), (i+1,j), (i+1,j+1), (i,j+1).
  int first_face = 0;
  /// Its faces are mesh.faces[first_face, first_face + face_count): nu * nv for a grid.
  int face_count = 0;
  /// A transition patch (core/quad/transition_patch.h): one pair of opposite sides differs
  /// in count, `grid` holds the counts of sides 0 and 1, and the faces are not a grid.
  bool transition = false;
};

/// Where the mesh keeps T-junctions, and why. Mostly a pair of opposite patch sides meshed with
/// different interval counts: the interval assignment left them unequal (thesis 3.3) and no
/// transition patch joins them, so the coarser side is resampled on its own with the finer
/// count. Otherwise ("unshared boundary", patch and side -1): the T-junctions of one cycle on
/// no such side.
struct TJunctionSide {
  int cycle = -1;
  int patch = -1;                  ///< index into Quadrangulation::patches
  int side = -1;                   ///< the coarser side of the patch (side k runs from corner k)
  std::vector<int> curves;         ///< the network curves it runs along (network.curves indices)
  std::array<int, 2> intervals{};  ///< {its count as its neighbour meshes it, the finer count}
  /// Mesh vertices the mesh check finds at T-junctions along it (check_mesh).
  std::vector<int> vertices;
  /// Why no transition patch joins the pair, one of: "transition patches off" (the option),
  /// "both pairs unequal", "odd mismatch" (a quad mesh of a disc has an even boundary count),
  /// "too few rows" (the rows between the sides absorb less than the difference); or
  /// "unshared boundary": two cycles' boundaries run along each other on curves they do not
  /// share (given cycles are not snapped together), so their samplings differ.
  std::string reason;
  std::string problem;  ///< the same in a sentence, with the counts and why they differ
};

/// What the solver decided for one cycle.
struct CycleReport {
  Cycle curves;                          ///< the cycle as surfaced
  int segments = 0;                      ///< number of boundary segments
  std::vector<std::array<int, 2>> pairs; ///< matched segment pairs (segment indices)
  int patches = 0;
  int irregular_vertices = 0;
  double matching_cost = 0;              ///< average matching cost of the pairs
  /// The cycle's boundary as walked (closed implicitly, input samples).
  Polyline3 boundary;
  /// Per segment k: index into `boundary` of its start (segment k runs to the start of k + 1).
  std::vector<int> segment_breaks;
  /// Per segment k: the mesh vertex at its start.
  std::vector<int> segment_vertices;
  /// false: a found cycle (the request named none) that has no patches: the layouter could
  /// not surface it, or cycle finding traced it but did not keep it as a face (a left-out
  /// face; docs/design/networks.md, partial results). `reason` and `problem` say why.
  bool surfaced = true;
  /// Why a cycle is not surfaced, one of: "no quad layout", "quads fold" (the layouter), or
  /// find_cycles' "not simple", "turns right", "winds around", "thinner than min_width".
  std::string reason;
  std::string problem;  ///< the same in a sentence, with the details of this cycle
  /// The thesis' layout failed or folded and a fallback layout was used (one patch on the
  /// four sharpest corners, or midpoint subdivision; core/quad/cycle_layout.h).
  bool fallback_layout = false;
  /// T-junction vertices along its patches' unequal sides (Quadrangulation::t_junction_sides).
  int t_junctions = 0;
};

/// The welded quad mesh of the whole network plus its coarse layout.
struct Quadrangulation {
  PolyMesh mesh;  ///< all faces are quads
  std::vector<Patch> patches;
  /// The cycles surfaced or tried, in network order (Patch::cycle indexes them), then the
  /// left-out faces of cycle finding (none when the request named its cycles).
  std::vector<CycleReport> cycles;
  int irregular_vertices = 0;
  /// Pairs of opposite patch sides the interval assignment left unequal that were meshed as
  /// transition patches (no T-junction; two irregular vertices per template, counted in
  /// irregular_vertices).
  int transition_patches = 0;
  int t_junctions = 0;  ///< boundary vertices inside another boundary edge (check_mesh)
  /// Where the T-junctions are and why, one entry per unequal side; their `vertices` together
  /// are the t_junctions vertices the mesh check finds on them.
  std::vector<TJunctionSide> t_junction_sides;
  bool watertight = false;
  int unsurfaced_cycles = 0;  ///< cycles with surfaced == false (never for requested cycles)
  /// Of those, the faces cycle finding traced but did not keep; they come last in `cycles`.
  int left_out_faces = 0;
  /// Smallest scaled Jacobian over all quad corners (1 = all rectangles, <= 0 = folded).
  double min_scaled_jacobian = 1;
  /// The network the cycles refer to: the input, or the one find_cycles() built (snapped,
  /// split curves) when the request named no cycles. CycleReport::curves index into it.
  CurveNetwork network;
};

}  // namespace sketchlift::quad
