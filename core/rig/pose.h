// core/rig/pose.h — the one shared pose description: per-joint rotations plus root placement.
//
// Used by hand-written pose files (api/pose_json.h), the ground-truth pose library, the
// canvas rig and pose-from-gesture output. Semantics (docs/design/ground_truth.md):
//   Local  rotation q: posed local rotation = rest rotation * q  (q about the joint's own
//                      bind-pose axes, i.e. a delta in the joint's local frame).
//   World  rotation R: a delta about an axis given in the rig's world (model) frame of the
//                      bind pose, pivoting at the joint; converted to the local delta
//                      B^-1 R B (B = the joint's bind world rotation), so it rides along
//                      with the parents' rotations. Composition down a chain: the subtree of
//                      joint j turns by R_root ... R_parent R_j in world terms.
//   Node   rotation q: the glTF node's local rotation itself (replaces the rest rotation);
//                      what pose-from-gesture reports as `rotation`.
// Joints without an entry keep their rest rotation. The root placement moves the whole
// character by a world-frame offset.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/mesh/triangle_mesh.h"
#include "core/rig/rig.h"

namespace sketchlift::rig {

enum class RotationFrame { Local, World, Node };

/// One joint's rotation. `joint` indexes Rig::joints.
struct JointRotation {
  int joint = -1;
  RotationFrame frame = RotationFrame::Local;
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();  ///< normalised when applied
};

/// A pose: at most one rotation per joint, plus the root's placement.
struct Pose {
  std::vector<JointRotation> rotations;
  /// World-frame offset added to the position of every root joint (and so to the whole
  /// character); zero keeps the bind placement.
  Vec3 root_translation = Vec3::Zero();
};

/// A rig in a pose: local TRS per joint (glTF node values), world transforms, positions.
struct PosedRig {
  std::vector<Transform> local;
  std::vector<Eigen::Matrix4d> world;
  std::vector<Vec3> joint_positions;  ///< world-frame joint origins
};

/// Axis-angle rotation (axis need not be unit; angle in radians) as a quaternion.
/// Throws InvalidInput(pointer) for a zero or non-finite axis or angle.
Eigen::Quaterniond axis_angle(const Vec3& axis, double radians, const std::string& pointer = "");

/// Index of the joint named `name` (Joint::name), or -1.
int find_joint(const Rig& rig, const std::string& name);

/// Applies `pose` to `rig` (see the header comment for the semantics).
/// Throws InvalidInput("/joints/<k>/joint") for an out-of-range or repeated joint and
/// ("/joints/<k>/rotation") for a non-finite or zero quaternion.
PosedRig apply_pose(const Rig& rig, const Pose& pose);

/// The bind pose (no rotations, no offset).
PosedRig bind_pose(const Rig& rig);

/// The rig's meshes, linear-blend skinned into the posed rig and concatenated.
TriangleMesh posed_mesh(const Rig& rig, const PosedRig& posed);

/// The Pose (Node rotations for every joint, root offset) that reproduces the given local
/// transforms, e.g. glTF node TRS from a solver. Only root translations may differ from
/// the rest pose (all roots by the same world offset); other translation changes are
/// rejected with InvalidInput("/joints/<j>/translation").
Pose pose_from_local_transforms(const Rig& rig, const std::vector<Transform>& local);

}  // namespace sketchlift::rig
