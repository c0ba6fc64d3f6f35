// api/quadrangulate_endpoint.h — POST /v1/quadrangulate (and `sketchlift quadrangulate`).
#pragma once
#include <string_view>

#include "api/request_context.h"

namespace sketchlift::api {

/// Parses a request body (`application/json` curves request, or `model/obj` polylines),
/// validates it against `context.limits`, solves, and encodes the answer in
/// `context.format` (JSON response of API.md, OBJ with quads kept, GLB or glTF).
/// Throws api::ParseError / TooLarge / UnsupportedMediaType and core's typed errors.
Encoded quadrangulate_endpoint(std::string_view body, std::string_view content_type,
                               const RequestContext& context);

}  // namespace sketchlift::api
