// core/quad/quadrangulate.h — surface a network of closed 3D design curves with quads.
#pragma once
#include <functional>
#include <string_view>

#include "core/deadline.h"
#include "core/quad/corners.h"
#include "core/quad/curve_network.h"
#include "core/quad/interval_assignment.h"
#include "core/quad/quadrangulation.h"

namespace sketchlift::quad {

struct QuadrangulateOptions {
  /// Target quad edge length; <= 0 (or not finite) means 1/50 of the network's
  /// bounding-box diagonal (API.md).
  double edge_length = 0;
  /// Called once per stage ("cycles", "segmentation", "layout", "meshing") with its wall time.
  std::function<void(std::string_view stage, double seconds)> on_stage;
  /// Corner detection on each cycle's boundary (thesis 3.2.1, initial segmentation).
  CornerOptions corners;
  /// Consecutive curves of a cycle must meet within this fraction of the bounding-box
  /// diagonal (a gap is InvalidInput at "/cycles/<i>/<k>"). Curve ends closer than this are
  /// one mesh vertex. Ours; docs/design/quad_four_sided.md.
  double join_tolerance = 1e-6;
  /// More quads than this is InvalidInput at "/options/edge_length" (before meshing).
  double max_quads = 4e6;
  /// A segment break of one cycle this close to a break of its neighbour on a shared curve
  /// (arc length, in median sample spacings delta of the network's curves) is moved onto it
  /// (thesis 3.3: 5 delta; the thesis' delta is the minimum spacing, ours the median, which a
  /// single doubled sample cannot drive to 0). 0 turns merging off.
  double break_merge_spacings = 5;
  /// A patch one of whose pairs of opposite sides the interval assignment leaves unequal is
  /// meshed as a transition patch (core/quad/transition_patch.h) instead of a grid over a
  /// resampled side, which has T-junctions along it (thesis 3.3, second stage). Ours.
  bool transition_patches = true;
  /// Threads that lay out cycles at once (stage "segmentation"), the caller's included;
  /// <= 0 means std::thread::hardware_concurrency(). All calls of a process share one budget
  /// of that many threads (core/quad/parallel_cycles.h), so a server running several
  /// requests does not oversubscribe its cores. The result does not depend on it.
  int layout_threads = 0;
  /// Network-wide interval assignment (thesis 3.3): CBC's integer program, greedy fallback.
  IntervalOptions intervals;
};

/// Quadrangulates every cycle of `network` (cycles are found first when the list is empty)
/// and welds the patches into one mesh: a vertex on a shared curve appears once.
/// Thesis chapter 3: four-cornered cycles are one discrete Coons patch, others take the
/// general layout of 3.2 (core/quad/cycle_layout.h); close breaks of neighbouring cycles are
/// merged and interval counts assigned network-wide (3.3). A requested cycle that cannot be
/// surfaced is Unsolvable at "/cycles/<i>"; a found one is left out and reported. Throws InvalidInput (pointer into the request) for unusable
/// geometry, DeadlineExceeded when time runs out. Deterministic.
Quadrangulation quadrangulate(const CurveNetwork& network, const QuadrangulateOptions& options,
                              const Deadline& deadline);

}  // namespace sketchlift::quad
