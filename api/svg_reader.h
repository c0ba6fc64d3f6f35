// api/svg_reader.h — SVG documents -> core Drawing (strokes in the drawing frame).
// Design notes and every decision left open by the spec: docs/design/svg.md.
#pragma once
#include <cstddef>
#include <string>
#include <string_view>

#include "api/request_context.h"
#include "core/sketch/drawing.h"

namespace sketchlift::api {

struct SvgReadOptions {
  /// Largest distance (drawing-frame units) between a flattened curve (C S Q T A, circle,
  /// ellipse, rounded rect corner) and the true curve. Guaranteed by a bound on the curve's
  /// second derivative, so it holds for every curve whose segment count is not capped.
  double flatten_tolerance = 0.25;
  /// Cap on the segments one curve may become (a huge arc at a tiny tolerance would otherwise
  /// explode); a capped curve is sampled uniformly and may exceed the tolerance.
  std::size_t max_segments_per_curve = 10'000;
  /// false (default): shapes that are only filled (a fill paint and no stroke paint, or stroke
  /// "none") are skipped. true: their outlines become strokes too (illustrations like boy.svg
  /// whose contours are fill boundaries).
  bool include_filled = false;
  /// JSON pointer of the document inside the request (e.g. "/drawing/svg"); every error
  /// carries it, the message names the element, its line and the position inside the attribute.
  std::string pointer;
};

/// Reads an SVG document into strokes: every subpath of every rendered <path>, <line>,
/// <polyline>, <polygon>, <rect>, <circle>, <ellipse> (also through <use href="#id">) becomes one
/// stroke, closed when the subpath/shape is closed. Coordinates are in the outermost viewport's
/// CSS px after all transforms and viewBox mappings. Fills, text, images, external references,
/// <defs>/<symbol> content (unless used), clipPath/mask/markers/patterns and style sheets are
/// ignored; display="none" and visibility hidden elements are skipped.
/// Errors: malformed XML, bad path/points/transform syntax, a DOCTYPE declaring entities or a
/// root that is not <svg> -> ParseError; out-of-range numbers (overflow, negative sizes,
/// non-finite results), <use> cycles -> InvalidInput; more than limits.max_svg_elements
/// elements (counting <use> instances), more than limits.max_points points or
/// limits.max_strokes strokes -> TooLarge; nesting deeper than limits.max_svg_depth -> TooLarge.
/// A valid document may yield no strokes (all hidden or fill-only): the endpoint decides.
Drawing read_svg(std::string_view document, const SvgReadOptions& options, const Limits& limits);

}  // namespace sketchlift::api
