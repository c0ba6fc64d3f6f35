// core/sketch/gestalt_continuity.h — the Gestalt continuation test of thesis 4.3 (scenario D,
// Fig. 4.10) and the stroke bridges of 5.4: two curve ends are perceived as one contour when
// the angles between each end's tangent and the straight line joining the ends are both
// below 18 degrees (more than 90% of viewers connect such ends; thesis ref. [55]).
#pragma once
#include <vector>

#include "core/geometry/types.h"
#include "core/sketch/drawing.h"

namespace sketchlift::sketch {

struct GestaltOptions {
  double max_angle_degrees = 18.0;  ///< thesis 4.3 / 5.4: both angles under 18 degrees
  /// Tangents at an end are measured over this arc length (drawing units); 0 means 2% of the
  /// drawing's bounding-box diagonal (the thesis' epsilon, 5.4). Ours: the thesis gives none.
  double tangent_length = 0.0;
  /// Bridges longer than this fraction of the bbox diagonal are not reported by
  /// gestalt_bridges (the test itself has no length limit). Ours: 0.25.
  double max_gap_fraction = 0.25;
};

/// Both angles of the test, in degrees.
struct ContinuityAngles {
  double at_a = 0.0;
  double at_b = 0.0;
};

/// The two angles between the outgoing directions `out_a` (at point a, pointing away from
/// its curve, into the gap) and `out_b` (at b) and the chord a -> b (resp. b -> a).
/// Coincident points give (0, angle between out_a and -out_b). Directions need not be unit.
ContinuityAngles continuity_angles(const Vec2& a, const Vec2& out_a, const Vec2& b,
                                   const Vec2& out_b);

/// True when both angles are below `max_angle_degrees`.
bool gestalt_continuous(const Vec2& a, const Vec2& out_a, const Vec2& b, const Vec2& out_b,
                        double max_angle_degrees = 18.0);

/// One stroke end: the stroke and whether it is the last point (true) or the first.
struct StrokeEnd {
  int stroke = -1;
  bool at_end = false;
};

/// The point and the outgoing unit direction (away from the stroke) at a stroke end,
/// the tangent taken over `tangent_length` of arc.
struct EndFrame {
  Vec2 point = Vec2::Zero();
  Vec2 outward = Vec2::UnitX();
};
EndFrame end_frame(const Polyline2& stroke, bool at_end, double tangent_length);

/// A Gestalt-continuous connection between two open-stroke ends (thesis 5.4 "all four end
/// configurations": start-start, start-end, end-start, end-end; also a stroke to itself).
struct GestaltBridge {
  StrokeEnd a, b;
  double gap = 0.0;               ///< distance between the two ends
  ContinuityAngles angles;        ///< degrees
};

/// Every pair of ends of open strokes that passes the test and is no longer than
/// max_gap_fraction of the bbox diagonal, best (smallest max angle, then shortest) first;
/// each end appears in at most one bridge (greedy on that order). O(ends^2).
std::vector<GestaltBridge> gestalt_bridges(const Drawing& drawing,
                                           const GestaltOptions& options = {});

}  // namespace sketchlift::sketch
