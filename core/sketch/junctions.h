// core/sketch/junctions.h — where strokes meet: T-junctions (a stroke ending on another's
// interior, the occlusion cue of thesis 4.3 scenario C and 5.5.3: the stem is behind the
// bar), end-to-end joins and X-crossings.
#pragma once
#include <vector>

#include "core/geometry/types.h"
#include "core/sketch/drawing.h"
#include "core/sketch/gestalt_continuity.h"

namespace sketchlift::sketch {

struct JunctionOptions {
  /// Distance within which an end touches another stroke; 0 means 1% of the bbox diagonal.
  /// Ours: the thesis gives no number; 1% is half its epsilon (2%, 5.4).
  double tolerance = 0.0;
  /// A touch this close (arc length) to the other stroke's own end is an end-to-end join,
  /// not a T; as a multiple of `tolerance`. Ours.
  double end_zone = 2.0;
};

/// A stroke end (the stem) ending on the interior of another stroke (the bar): the stem's
/// surface passes behind the bar's.
struct TJunction {
  StrokeEnd stem;
  int bar = -1;
  double bar_s = 0.0;        ///< arc length along the bar of the touch point
  Vec2 point = Vec2::Zero(); ///< the touch point on the bar
  double distance = 0.0;     ///< gap between the stem's end and the bar
};

/// Two stroke ends that meet (within the tolerance), e.g. a contour drawn in two strokes.
struct EndJoin {
  StrokeEnd a, b;
  double distance = 0.0;
};

/// Two strokes crossing at interior points.
struct XJunction {
  int a = -1, b = -1;
  double a_s = 0.0, b_s = 0.0;   ///< arc lengths of the crossing on each
  Vec2 point = Vec2::Zero();
};

struct Junctions {
  std::vector<TJunction> t_junctions;
  std::vector<EndJoin> end_joins;
  std::vector<XJunction> crossings;
  double tolerance = 0.0;  ///< the tolerance used (drawing units)
};

/// Finds the junctions of `drawing`. A closed stroke has no ends. Deterministic; cost
/// O(points + hits) with a segment index (geometry/segment_index2.h).
Junctions find_junctions(const Drawing& drawing, const JunctionOptions& options = {});

}  // namespace sketchlift::sketch
