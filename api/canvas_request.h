// api/canvas_request.h — the body of POST /v1/build-canvas (API.md) -> core drawing,
// skeleton joints and canvas options, strictly validated.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "api/request_context.h"
#include "core/canvas/build_canvas.h"
#include "core/canvas/skeleton.h"
#include "core/sketch/drawing.h"

namespace sketchlift::api {

struct CanvasRequest {
  Drawing drawing;
  canvas::Skeleton skeleton;          ///< validated tree (canvas::make_skeleton)
  canvas::CanvasOptions options;      ///< ring_vertices, symmetric (as joint indices)
  std::optional<double> max_seconds;
  std::optional<std::int64_t> seed;   ///< accepted; the pipeline has no random step
};

/// Parses and validates a build-canvas request:
///  - the body is a JSON object with `drawing`, `skeleton` and optional `options`; any other
///    key, or an unknown key inside them -> InvalidInput at its pointer;
///  - `drawing`: exactly one of `svg` (a string, read by api/svg_reader.h) or `strokes`
///    (api/strokes_json.h); a drawing without strokes -> InvalidInput at "/drawing";
///  - `skeleton.joints`: objects {name, parent (string or null), position [x, y, z]}; wrong
///    types, NaN -> InvalidInput at the joint's field; not a tree, repeated names, zero-length
///    bones -> InvalidInput (canvas::make_skeleton);
///  - `options`: ring_vertices (integer 8..240), symmetric ([[joint, joint], ...] naming
///    joints), max_seconds (> 0), seed (integer);
///  - over limits.max_joints joints, max_strokes strokes or max_points points -> TooLarge;
///  - malformed JSON -> ParseError.
CanvasRequest parse_canvas_request(std::string_view body, const Limits& limits);

/// `application/json` (also `application/<x>+json`, or no Content-Type) is the one
/// accepted media type; anything else -> UnsupportedMediaType.
void check_canvas_media_type(std::string_view content_type);

}  // namespace sketchlift::api
