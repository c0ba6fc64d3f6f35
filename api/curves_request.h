// api/curves_request.h — the body of POST /v1/quadrangulate -> core curve network + options.
// Design notes and the decisions API.md leaves open: docs/design/networks.md.
#pragma once
#include <cstdint>
#include <optional>
#include <string_view>

#include "api/request_context.h"
#include "core/quad/curve_network.h"
#include "core/quad/quadrangulate.h"

namespace sketchlift::api {

/// A validated quadrangulation request.
struct CurvesRequest {
  quad::CurveNetwork network;           ///< curves (ids unique) and the cycles given, if any
  quad::QuadrangulateOptions options;   ///< edge_length (0 = solver default); on_stage unset
  std::optional<double> max_seconds;    ///< options.max_seconds when given (> 0, finite)
  std::optional<std::int64_t> seed;     ///< options.seed when given (accepted, reserved)
};

/// How a body is to be read, from its Content-Type.
enum class CurvesBodyKind { json, obj };

/// `application/json`, any `application/<x>+json`, or an empty Content-Type -> json;
/// `model/obj` -> obj; parameters (`; charset=utf-8`) are ignored, names are case-insensitive.
/// Anything else: UnsupportedMediaType naming the accepted types.
CurvesBodyKind curves_body_kind(std::string_view content_type);

/// Parses and validates a JSON curves request (API.md "POST /v1/quadrangulate").
/// Malformed JSON -> ParseError (pointer "", message with the byte offset); wrong types,
/// non-finite or out-of-range numbers, empty arrays, short curves, duplicate or unknown ids,
/// unknown keys -> InvalidInput with a JSON pointer per problem (up to 20 collected);
/// `holes` ([[outer_cycle, hole_cycle], ...], needs `cycles`): an unknown cycle index at
/// "/holes/<k>/<0|1>", a cycle as its own hole or a hole listed twice at "/holes/<k>/1", a
/// hole that has holes at "/holes/<k>/0" (whether a hole lies inside its outer face is
/// checked by quad::quadrangulate, at "/holes/<k>/1");
/// more than limits.max_points points in total, max_curves curves or max_cycles cycles ->
/// TooLarge at the array that overflows.
CurvesRequest parse_curves_request(std::string_view body, const Limits& limits);

/// A `model/obj` body (api/obj_polylines.h): its chained polylines become the curves, named
/// by their index ("0", "1", ...); no cycles (they are found) and default options.
/// Errors as read_obj_polylines; no `l` record at all -> InvalidInput at "".
CurvesRequest parse_curves_obj(std::string_view body, const Limits& limits);

/// parse_curves_request or parse_curves_obj, by curves_body_kind(content_type).
CurvesRequest parse_curves_body(std::string_view body, std::string_view content_type,
                                const Limits& limits);

}  // namespace sketchlift::api
