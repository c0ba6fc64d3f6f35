// core/quad/find_cycles.h — find the closed cycles of a 3D curve network (thesis 3.3).
#pragma once
#include "core/deadline.h"
#include "core/quad/curve_network.h"

namespace sketchlift::quad {

/// Tuning of cycle finding. Defaults are ours: the thesis only says the network's
/// junctions are snapped and its loops traced (section 3.3); see docs/design/networks.md.
struct FindCyclesOptions {
  /// Distance under which curve ends are merged into one junction, and under which an end
  /// lying near the interior of another curve splits that curve (a T-junction).
  /// <= 0: automatic, max(5 * median sample spacing, 1% of the bounding-box diagonal)
  /// (5δ is the thesis' merging threshold in 3.3, taken with the median spacing).
  double snap_tolerance = 0;
  /// A cycle is accepted only while its non-planarity (RMS distance of its points to
  /// their best-fit plane over the cycle's length) stays below this. Cycles above it are
  /// left out; a network whose every cycle fails gets InvalidInput.
  double max_nonplanarity = 0.25;
};

/// The network after snapping, splitting and cycle tracing.
struct CycleSearch {
  /// Curves snapped to shared junctions and split at T-junctions (split pieces are named
  /// "<id>.1", "<id>.2", ...; untouched curves keep their id), dangling chains removed,
  /// and `cycles` filled.
  CurveNetwork network;
  int snapped_endpoints = 0;  ///< curve ends moved onto a junction they nearly touched
  int dropped_dangling = 0;   ///< curves removed because they lead to an open end
};

/// Snaps nearly touching curve ends into junctions, splits curves at T-junctions, drops
/// dangling chains, then traces the face cycles of the network (a rotation system about
/// local normals at each junction; every curve bounds at most two cycles).
/// `network.cycles` is ignored. Deterministic. Throws InvalidInput at "/curves" when the
/// curves form no closed cycle, DeadlineExceeded when `deadline` runs out.
CycleSearch find_cycles(const CurveNetwork& network, const FindCyclesOptions& options,
                        const Deadline& deadline);

}  // namespace sketchlift::quad
