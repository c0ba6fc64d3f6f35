// api/pose_from_gesture_endpoint.h — POST /v1/pose-from-gesture (and `sketchlift pose`).
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "api/request_context.h"
#include "core/rig/rig.h"
#include "core/sketch/drawing.h"

namespace sketchlift::api {

/// A validated pose-from-gesture request.
struct PoseRequest {
  std::string rig_bytes;     ///< GLB bytes, or glTF JSON text
  bool rig_is_glb = true;
  Drawing drawing;
  std::optional<double> scale;        ///< camera.scale
  int candidates = 1;                 ///< options.candidates, 1..10
  std::optional<double> max_seconds;  ///< options.max_seconds
  std::uint32_t seed = 1;             ///< options.seed
};

/// Reads a request body:
///  - `application/json` (or empty / +json): {rig: {glb_base64 | gltf}, drawing: {svg |
///    strokes}, camera?: {scale}, options?: {candidates, max_seconds, seed}}; unknown keys,
///    wrong types, both or neither of a choice -> InvalidInput at the member's pointer;
///  - `multipart/form-data`: parts `rig` (GLB bytes, or glTF JSON) and `drawing` (SVG);
///    other part names -> InvalidInput at "/<name>";
///  - anything else: UnsupportedMediaType.
/// Malformed JSON / multipart framing: ParseError. Counts over `limits`: TooLarge.
PoseRequest parse_pose_request(std::string_view body, std::string_view content_type,
                               const Limits& limits);

/// Parses, solves (core/gesture/pose_from_gesture.h) and encodes the answer in
/// `context.format`: JSON (API.md), or the posed input rig as GLB / glTF.
/// `context.diagnostics_svg` adds "diagnostics": {"svg": ...} to the JSON.
/// Throws api and core typed errors; never anything else for bad input.
Encoded pose_from_gesture_endpoint(std::string_view body, std::string_view content_type,
                                   const RequestContext& context);

}  // namespace sketchlift::api
