// api/canvas_json.h — a built canvas as the JSON response of POST /v1/build-canvas (API.md),
// and as a skinned glTF.
#pragma once
#include <string>

#include "api/gltf_writer.h"
#include "core/canvas/build_canvas.h"

namespace sketchlift::api {

/// {"mesh": {vertices, faces, bone, uv}, "skin": {joints, indices, weights},
///  "segmentation": [{stroke, from, to, bone: [parent, child], side}],
///  "curve_skeleton": [{bone: [parent, child], points}], "stats": {...}} in that order;
/// `diagnostics_svg` (may be empty) adds "diagnostics": {"svg": ...}. Numbers are rounded as
/// api/mesh_json.h does; stats.solve_ms and stats.stage_ms are the only run-dependent values.
std::string canvas_response_json(const canvas::Canvas& c, const canvas::Skeleton& skeleton,
                                 double solve_ms, const std::string& diagnostics_svg);

/// The skin of the canvas for write_gltf_mesh: joints = the skeleton, translation-only bind
/// transforms at the joint positions (drawing frame), four influences per vertex.
GltfSkinOutput canvas_gltf_skin(const canvas::Canvas& c, const canvas::Skeleton& skeleton);

}  // namespace sketchlift::api
