// api/skeleton_json.h — a rig's posed joints in the drawing frame -> the skeleton JSON that
// POST /v1/build-canvas takes (API.md: skeleton.joints = [{name, parent, position}]).
#pragma once
#include <vector>

#include <nlohmann/json.hpp>

#include "core/geometry/types.h"
#include "core/rig/rig.h"

namespace sketchlift::api {

/// {"joints": [{"name": ..., "parent": <parent name> | null, "position": [x, y, z]}]} in
/// Rig::joints order (= skins[0].joints order); `positions` are drawing-frame points (x, y
/// on the page, z depth), one per joint. Throws InvalidInput when the sizes differ or a
/// name repeats (the skeleton would not be a tree of names).
nlohmann::json skeleton_json(const rig::Rig& rig, const std::vector<Vec3>& positions);

}  // namespace sketchlift::api
