// api/gltf_reader.h — a rigged, skinned glTF 2.0 character (GLB bytes or glTF JSON with
// embedded data: URIs) -> rig::Rig. Never opens a file or URL. See docs/design/gltf.md.
#pragma once
#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "api/request_context.h"
#include "core/rig/rig.h"

namespace sketchlift::api {

/// Reads the rig of `skins[0]` from GLB bytes (the `rig.glb_base64` form, decoded).
/// Joints in `skins[0].joints` order with names (node name or "joint_<i>"), parents (nearest
/// ancestor node that is a joint), rest TRS (node `matrix` decomposed when given),
/// `parent_world` of root joints (world matrix of their non-joint ancestors), inverse bind
/// matrices (identity when absent), and one SkinnedMesh per TRIANGLES primitive of every
/// mesh instanced by a node with `skin` == 0 (the node's own transform is ignored, as the
/// glTF spec says). Weights renormalised to sum 1; up to 4 influences kept (the largest,
/// over all JOINTS_n/WEIGHTS_n sets).
/// Errors: ParseError (not a GLB / JSON syntax); InvalidInput with a pointer for a `uri`
/// that is not a data: URI, missing skin or skinned mesh, a non-TRIANGLES mode, NaN/Inf,
/// out-of-range indices, accessors outside their buffers, a node graph that is not a
/// forest; TooLarge when joints or triangles exceed `limits`.
/// GLB locations are reported at pointer "/rig/glb_base64", the glTF path in the message.
rig::Rig read_rig_glb(std::string_view bytes, const Limits& limits);

/// Same as read_rig_glb for the `{"gltf": {...}}` form: `json_text` is that glTF object
/// serialised. Locations are reported as pointers under "/rig/gltf".
rig::Rig read_rig_gltf_json(std::string_view json_text, const Limits& limits);

/// A rig plus, per joint, the matrix of the non-joint nodes between the joint node and its
/// parent joint (identity when the parent node is the parent joint, and for root joints,
/// whose ancestors are in `parent_world`): joints[i].rest == offset[i] * node_local[i].
struct GltfRigNodes {
  rig::Rig rig;
  std::vector<Eigen::Matrix4d> joint_offset;
};

/// read_rig_glb (is_glb) or read_rig_gltf_json, also returning the joint offsets that
/// write_posed_rig needs to turn joint-local transforms back into node TRS.
GltfRigNodes read_rig_nodes(std::string_view bytes, bool is_glb, const Limits& limits);

/// The two chunks of a GLB container (views into the input). `bin` is empty when absent.
struct GlbChunks {
  std::string_view json;
  std::string_view bin;
};

/// Splits a GLB 2.0 container: 12-byte header, JSON chunk, optional BIN chunk; validates
/// magic, version, lengths and chunk types. Not a GLB: ParseError at "/rig/glb_base64".
GlbChunks split_glb(std::string_view bytes);

/// Decomposes an affine matrix into glTF's T * R * S (a reflection goes into scale.x).
/// InvalidInput at `pointer` when the matrix is not affine or has shear (not a TRS).
rig::Transform decompose_transform(const Eigen::Matrix4d& m, const std::string& pointer);

}  // namespace sketchlift::api
