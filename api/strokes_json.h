// api/strokes_json.h — the JSON stroke form of a drawing (API.md build-canvas `drawing`):
// {"strokes": [[[x, y], ...], ...]} in the drawing frame -> core Drawing.
#pragma once
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "api/request_context.h"
#include "core/sketch/drawing.h"

namespace sketchlift::api {

/// Reads `drawing` = {"strokes": [[[x, y], ...], ...]} (other members are ignored).
/// Each stroke is an array of at least 2 points, each point an array of exactly 2 finite
/// numbers. Consecutive equal points are merged; a stroke whose last point equals its first
/// (and that has at least 3 points) is closed, and its repeated last point dropped, so the
/// result keeps the invariants of core/sketch/drawing.h. `viewport` stays empty.
/// Errors (JSON pointers below `pointer`, e.g. "/drawing/strokes/3/1/0"):
///  - wrong types, missing or empty `strokes`, a stroke with fewer than 2 distinct points,
///    NaN/Inf -> InvalidInput;
///  - more than limits.max_strokes strokes or limits.max_points points in all -> TooLarge
///    (checked before any point is read).
Drawing read_strokes_json(const nlohmann::json& drawing, const Limits& limits,
                          const std::string& pointer = "/drawing");

}  // namespace sketchlift::api
