// core/quad/find_cycles.h — find the closed cycles of a 3D curve network (thesis 3.3).
#pragma once
#include "core/deadline.h"
#include "core/quad/curve_network.h"

#include <string>
#include <vector>

namespace sketchlift::quad {

/// Tuning of cycle finding. Defaults are ours: the thesis only says the network's
/// junctions are snapped and its loops traced (section 3.3); see docs/design/networks.md.
struct FindCyclesOptions {
  /// Distance under which curves are taken to meet: curve ends closer than this merge into
  /// one junction, an end this close to the interior of another curve splits that curve
  /// (a T-junction), and two curves passing this close cross (an X-junction, both split).
  /// <= 0: automatic, 2 x the median sample spacing clamped to [0.2%, 2%] of the
  /// bounding-box diagonal (sketched crossings pass within half a spacing; the thesis
  /// merges vertices within 5 x the minimum spacing, 3.3, which is too eager for crossings).
  double snap_tolerance = 0;
  /// Faces narrower than this many snap tolerances are left out (<= 0: keep all). Width
  /// is the median distance from a boundary sample to the boundary across the face. Two
  /// strokes sketched along each other within the tolerance (an over-traced edge) are
  /// joined at their contacts and bound slivers between them; on the shared car, boat and
  /// spaceship networks those measure 0.15-0.97 tolerances, real faces >= 1.02. Ours.
  double min_width = 1.0;
  /// A curve end that meets nothing within the snap tolerance is extended by a straight
  /// piece to the closest curve point ahead of it within this many tolerances (a stroke that
  /// stops short of the curve it was drawn to; 0 or <= 1: off). On the shared spaceship
  /// network such gaps measure 1-4 tolerances. Ours.
  double max_gap = 4.0;
  /// Strokes that run side by side within this many local sample spacings (capped at 2 % of
  /// the bounding-box diagonal) are consolidated into one before anything else
  /// (core/quad/overtraced_strokes.h; 0: off). Ours.
  double overtrace_spacings = 2.0;
};

/// A traced face that was not kept as a cycle, and why.
struct LeftOutFace {
  Cycle curves;        ///< the face as traced, indexing CycleSearch::network.curves
  /// "not simple", "turns right", "winds around", "thinner than min_width" or "repeated"
  std::string reason;
  std::string detail;  ///< one sentence saying what the reason means for this face
};

/// The network after snapping, splitting and cycle tracing.
struct CycleSearch {
  /// Curves snapped to shared junctions and split at T-junctions (split pieces are named
  /// "<id>.1", "<id>.2", ...; untouched curves keep their id), dangling chains removed,
  /// and `cycles` filled.
  CurveNetwork network;
  int snapped_endpoints = 0;  ///< curve ends moved onto a junction they nearly touched
  int dropped_dangling = 0;   ///< curves removed because they lead to an open end
  int closed_gaps = 0;        ///< curve ends extended onto a curve they stopped short of
  int dropped_thin = 0;       ///< faces left out as narrower than options.min_width
  int consolidated_runs = 0;  ///< over-traced stretches merged into one stroke
  double overtrace_distance = 0;  ///< median distance between the strokes merged (0: none)
  std::vector<LeftOutFace> left_out;  ///< traced faces not kept, with the reason
};

/// Consolidates over-traced strokes (options.overtrace_spacings), extends curve ends that
/// stop short of another curve (options.max_gap), snaps nearly
/// touching curve ends into junctions, splits curves at T- and X-junctions, drops dangling
/// chains, then traces the faces of a rotation system (edge ends ordered about a normal at
/// each junction; every curve bounds at most two faces). Each junction's order and normal
/// sign is chosen by local search so that the kept faces through it are longest. A traced
/// face is kept when it is simple, turns left in total about the normals (or by about 0 and
/// is flat: the outer face of an open sheet turns right), does not wind round part of the
/// network and is at least options.min_width tolerances wide; a loop traced on both sides is
/// kept once. The rest are listed in `left_out` with the reason. Thesis 3.3 (docs/design/
/// networks.md). Cost near-linear in the points: hashed grids, contacts on curves thinned to
/// quarter-tolerance steps. `network.cycles` is ignored. Deterministic. Throws InvalidInput
/// at "/curves" when the curves form no closed cycle, DeadlineExceeded when `deadline` runs out.
CycleSearch find_cycles(const CurveNetwork& network, const FindCyclesOptions& options,
                        const Deadline& deadline);

}  // namespace sketchlift::quad
