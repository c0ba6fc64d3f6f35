// core/rig/skinning.h — linear-blend skinning of a rig's meshes (glTF 2.0 "Skins").
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/mesh/triangle_mesh.h"
#include "core/rig/rig.h"

namespace sketchlift::rig {

/// Per-joint skinning matrices world[j] * inverse_bind[j].
/// \pre world.size() == rig.inverse_bind.size() == rig.joints.size() (else InvalidInput).
std::vector<Eigen::Matrix4d> skinning_matrices(const Rig& rig,
                                               const std::vector<Eigen::Matrix4d>& world);

/// Linear-blend skinned positions of one mesh: v' = sum_k w_k * S[j_k] * v, with the
/// skinning matrices S from skinning_matrices(). The mesh node's own transform plays no
/// part (glTF 2.0: "only the joint transforms are applied to the skinned mesh").
/// Weights are divided by their sum (glTF requires it to be 1; this absorbs float error).
/// Throws InvalidInput("/meshes/<m>/joints/<v>") for an out-of-range joint index and
/// ("/meshes/<m>/weights/<v>") for negative, non-finite or all-zero weights.
TriangleMesh skin_mesh(const SkinnedMesh& mesh, const std::vector<Eigen::Matrix4d>& skinning,
                       int mesh_index = 0);

/// All meshes of the rig skinned and concatenated into one triangle mesh (vertex indices
/// of mesh m offset by the vertex counts of meshes 0..m-1).
TriangleMesh skin_rig(const Rig& rig, const std::vector<Eigen::Matrix4d>& world);

}  // namespace sketchlift::rig
