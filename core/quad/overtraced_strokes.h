// core/quad/overtraced_strokes.h — strokes sketched twice along each other become one.
#pragma once
#include "core/quad/curve_network.h"

namespace sketchlift::quad {

/// Tuning of over-trace consolidation. Ours: the thesis takes clean networks (3.3); issue 11
/// asks for over-traced strokes to be consolidated with a tolerance relative to the local
/// stroke spacing (docs/design/networks.md).
struct OvertraceOptions {
  /// Two strokes run side by side where every sample of one lies within this many local
  /// sample spacings of the other (the larger spacing of the two strokes there). 0: off.
  /// Sliver faces between over-traced strokes on the shared boat, car and spaceship networks
  /// measure 0.3-1.9 median spacings across.
  double spacings = 2.0;
  /// No distance above this (model units; <= 0: no cap). find_cycles passes 2 % of the
  /// bounding-box diagonal, the snap tolerance's own cap.
  double max_distance = 0;
  /// A side-by-side run counts when it is at least this many times its distance long
  /// (shorter ones are crossings and junctions, which find_cycles snaps).
  double min_length = 4.0;
  /// ... and the strokes' directions differ by less than this along it (degrees).
  double max_angle_degrees = 25.0;
};

struct OvertraceResult {
  int merged_runs = 0;    ///< side-by-side runs replaced by one stroke
  double distance = 0;    ///< median distance used over the merged runs (0 when none)
};

/// Finds runs where a stroke B follows another stroke A within the tolerance and replaces
/// them by one: A's samples along the run move to the midpoint of A and B, and B loses the
/// run; what is left of B (before and after it, pieces longer than the tolerance) ends
/// exactly on A's new run ends, so find_cycles joins them there as T-junctions. The longer
/// run goes first; passes repeat until no run is left. B's remaining second piece is named
/// "<id>'" (more primes until unique). An open stroke that runs back along itself (a hairpin,
/// or a loop drawn round twice) is consolidated the same way (self_remainder); closed strokes
/// are not matched with themselves.
/// O(points) per pass (one hashed grid of samples). Deterministic.
OvertraceResult consolidate_overtraced_strokes(CurveNetwork& network, const OvertraceOptions& options);

}  // namespace sketchlift::quad
