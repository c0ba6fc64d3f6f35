// api/build_canvas_endpoint.h — POST /v1/build-canvas (and `sketchlift build-canvas`).
#pragma once
#include <string_view>

#include "api/request_context.h"

namespace sketchlift::api {

/// Parses and validates the request (api/canvas_request.h), builds the canvas
/// (core/canvas/build_canvas.h) under the request's deadline, and encodes it in
/// `context.format`: the JSON of API.md (with "diagnostics": {"svg"} when
/// context.diagnostics_svg), OBJ with quads kept, or a skinned GLB / glTF (drawing frame
/// mapped to glTF's Y-up frame). Throws api::ParseError / TooLarge / UnsupportedMediaType
/// and core's typed errors.
Encoded build_canvas_endpoint(std::string_view body, std::string_view content_type,
                              const RequestContext& context);

}  // namespace sketchlift::api
