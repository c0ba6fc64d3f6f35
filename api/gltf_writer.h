// api/gltf_writer.h — PolyMesh (+ optional skin) -> glTF 2.0 (GLB bytes or glTF JSON with
// buffers embedded as base64 data: URIs), and "this rig, posed" for pose-from-gesture.
// Output is byte-identical for identical input. See docs/design/gltf.md.
#pragma once
#include <Eigen/Core>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/mesh/poly_mesh.h"
#include "core/rig/rig.h"

namespace sketchlift::api {

/// The skeleton and the per-vertex skin of a mesh to be written as a glTF skin.
struct GltfSkinOutput {
  std::vector<std::string> joint_names;     ///< one per joint
  std::vector<int> parents;                 ///< index into the joints, -1 for a root
  /// World transform of each joint in the bind pose, in the mesh's frame (the same frame as
  /// PolyMesh::vertices). Must be translation * rotation * scale. Positions only:
  /// bind_world_from_positions().
  std::vector<Eigen::Matrix4d> bind_world;
  std::vector<Eigen::Vector4i> joints;   ///< per mesh vertex: 4 joint indices
  std::vector<Eigen::Vector4d> weights;  ///< per mesh vertex: 4 weights >= 0 (renormalised)
};

/// Translation-only bind transforms (joint axes parallel to the mesh frame).
std::vector<Eigen::Matrix4d> bind_world_from_positions(const std::vector<Vec3>& positions);

struct GltfWriteOptions {
  bool binary = true;               ///< GLB bytes (true) or glTF JSON text (false)
  /// Input is in API.md's drawing frame: write (x, y, z) as (x, -y, -z) (a rotation).
  bool from_drawing_frame = false;
  std::span<const Vec2> uv;         ///< per-vertex TEXCOORD_0, or empty for none
  std::string name = "sketchlift";  ///< name of the mesh and of its node
};

/// Encodes `mesh` as one TRIANGLES primitive: quads split along their shorter diagonal,
/// n-gons (n > 4) fanned from their first vertex, orientation kept. Attributes: POSITION
/// (with min/max), NORMAL (area-weighted, unit), TEXCOORD_0 when options.uv is given, and
/// with `skin`: JOINTS_0 (unsigned short), WEIGHTS_0 (float, sum 1), a skin whose joint
/// nodes form the given hierarchy under a node "armature", and inverseBindMatrices.
/// InvalidInput for faces with < 3 vertices or bad indices, NaN/Inf, inconsistent skin sizes,
/// a parent graph that is not a forest, or an empty mesh.
std::string write_gltf_mesh(const PolyMesh& mesh, const GltfSkinOutput* skin,
                            const GltfWriteOptions& options);

/// The input rig (GLB bytes when input_is_glb, else glTF JSON with data: URIs) with the
/// local TRS of the nodes of skins[0].joints replaced so that joint i has `joint_local[i]`
/// relative to its parent joint (rig::Joint::rest's convention; non-joint nodes between a
/// joint and its parent joint keep their transforms), and joint weights that do not sum to 1
/// rescaled so that they do (normalize_joint_weights). Everything else is kept as it was.
/// options.binary picks GLB or glTF output; other options are ignored. Errors as
/// read_rig_glb / read_rig_gltf_json, and InvalidInput at "/joints" for a count mismatch.
std::string write_posed_rig(std::string_view original_glb_or_gltf, bool input_is_glb,
                            const std::vector<rig::Transform>& joint_local,
                            const GltfWriteOptions& options);

/// A GLB 2.0 container of a JSON chunk (padded with spaces) and, when `bin` is not empty,
/// a BIN chunk (padded with zeros).
std::string make_glb(std::string_view json, std::string_view bin);

/// RFC 4648 base64 (with padding).
std::string base64_encode(std::string_view bytes);

}  // namespace sketchlift::api
