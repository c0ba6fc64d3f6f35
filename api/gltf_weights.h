// api/gltf_weights.h — the buffers of a rig document, and its joint weights rescaled to
// sum to 1 per vertex, as glTF 2.0 requires of WEIGHTS_n (3.7.3.3).
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace sketchlift::api {

/// The bytes of every buffer of `doc`: a buffer without a uri is the GLB's BIN chunk `bin`,
/// the others are decoded from their base64 data: URIs (a uri of another kind gives an
/// empty string). InvalidInput at "/buffers/i/uri" for malformed base64.
std::vector<std::string> buffer_bytes(const nlohmann::ordered_json& doc, std::string_view bin);

/// Rescales every primitive's joint weights, over all its WEIGHTS_n sets together, to sum
/// to 1 per vertex, in place in `buffers` (indexed like doc["buffers"]). Float weights are
/// divided by their sum when it is off 1 by more than 1e-6; normalized unsigned byte/short
/// weights are rounded to sum to the type's maximum exactly, the remainder given to the
/// largest. A vertex whose weights sum to 0, and sparse, out-of-range or mixed-type sets,
/// are left as they are. Accessors whose weights changed lose their min/max. Returns, per
/// buffer, whether its bytes changed. O(vertices).
std::vector<char> normalize_joint_weights(nlohmann::ordered_json& doc, std::vector<std::string>& buffers);

}  // namespace sketchlift::api
