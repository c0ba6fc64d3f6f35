// api/request_context.h — what every endpoint function takes besides the body, and what
// it returns. The server and the CLI both fill a RequestContext, so a batch job and an
// HTTP request run identical code.
#pragma once
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace sketchlift::api {

/// Output encodings of a mesh-producing endpoint (API.md "Output format").
enum class OutputFormat { json, obj, glb, gltf };

/// Upper bounds on what one request may contain. Over a bound: TooLarge (HTTP 413).
struct Limits {
  std::size_t max_points = 1'000'000;   ///< total polyline points (curves or strokes)
  std::size_t max_curves = 10'000;      ///< curves in a network
  std::size_t max_cycles = 5'000;       ///< cycles in a network
  std::size_t max_strokes = 20'000;     ///< strokes in a drawing
  std::size_t max_joints = 1'000;       ///< joints in a skeleton or rig
  std::size_t max_triangles = 2'000'000;///< triangles in a rig
  std::size_t max_svg_elements = 200'000; ///< XML elements in an SVG document
  std::size_t max_svg_depth = 64;       ///< XML nesting depth in an SVG document
  std::size_t max_output_faces = 4'000'000; ///< faces a solve may produce
  /// Estimated peak bytes of one solve and its answer (api/memory_estimate.h); 0: no limit.
  std::size_t max_request_memory = 0;
};

/// Everything about a request that is not its body.
struct RequestContext {
  OutputFormat format = OutputFormat::json;
  bool diagnostics_svg = false;       ///< ?diagnostics=svg
  double default_max_seconds = 30;    ///< server default; options.max_seconds may lower it
  double max_seconds_cap = 300;       ///< options.max_seconds above this is clamped
  const std::atomic<bool>* cancel = nullptr;  ///< set when the server shuts down
  Limits limits;
  /// Called once per solver stage with its wall time (for /metrics); may be empty.
  std::function<void(std::string_view stage, double seconds)> on_stage;

  /// The solve's time budget: the request's options.max_seconds when given, else the server
  /// default, never above the server's cap.
  double deadline_seconds(std::optional<double> requested) const {
    return std::min(requested.value_or(default_max_seconds), max_seconds_cap);
  }
};

/// An encoded response body.
struct Encoded {
  std::string body;
  std::string content_type;
};

/// Media type of an output format ("application/json", "model/obj", ...).
std::string_view media_type(OutputFormat format);

/// The output format asked for by `?format=` (wins when given) or else by `Accept`.
/// Unknown `?format=` value: InvalidInput at "/format". No preference: json.
OutputFormat negotiate_format(std::optional<std::string_view> format_param,
                              std::string_view accept_header);

}  // namespace sketchlift::api
