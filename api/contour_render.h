// api/contour_render.h — the files of `sketchlift render-contours`: the contour SVG and the
// skeleton/answer JSON of a posed rig (also written by bench/ground_truth_bench.cpp).
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "api/contour_svg.h"
#include "core/contour/character_drawing.h"

namespace sketchlift::api {

struct ContourRender {
  std::string svg;      ///< contour_svg of the drawing, page = fitted width x height
  nlohmann::json json;  ///< see contour_render_json
};

/// The answer JSON: {"joints": [...]} exactly as build-canvas' `skeleton` (skeleton_json,
/// drawing frame), plus "view": {"yaw", "pitch", "roll"} (degrees), "camera": {"scale"}
/// (drawing units per model unit, as pose-from-gesture's camera.scale),
/// "view_from_model" (16 numbers, column-major: rig world -> drawing frame),
/// "page": {"width", "height"}, and "pose" (write_pose_json) when `pose` is given.
nlohmann::json contour_render_json(const rig::Rig& rig, const contour::CharacterDrawing& d,
                                   const contour::ViewAngles& view, const rig::Pose* pose);

/// Draws `rig` in `pose` (draw_character) and formats both files.
ContourRender render_contours(const rig::Rig& rig, const rig::Pose& pose,
                              const contour::CharacterDrawingOptions& options,
                              const ContourSvgOptions& svg = {});

}  // namespace sketchlift::api
