// api/gesture_diagnostics_svg.h — the drawing with the skeleton embedded in it
// (?diagnostics=svg on POST /v1/pose-from-gesture; thesis Fig. 5.9 b–c).
#pragma once
#include <string>

#include "core/gesture/pose_from_gesture.h"
#include "core/sketch/drawing.h"

namespace sketchlift::api {

/// One SVG document in the drawing's frame: the strokes (class "stroke"), the contour
/// matched to each bone (class "match", one colour per bone, the bone's colour), the
/// embedded bones (class "bone") and a circle of the joint's radius at every embedded joint
/// (class "joint", with a <title> naming it). Numbers with two decimals: deterministic.
std::string gesture_diagnostics_svg(const Drawing& drawing, const rig::Rig& rig,
                                    const gesture::PoseFromGesture& result);

}  // namespace sketchlift::api
