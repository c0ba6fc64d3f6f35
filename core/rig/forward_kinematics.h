// core/rig/forward_kinematics.h — joint world transforms from local TRS (glTF node semantics).
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/rig/rig.h"

namespace sketchlift::rig {

/// Joint indices ordered so that every parent comes before its children (stable: among
/// joints whose parents are placed, lower index first). Rig::joints may list a child
/// before its parent (glTF skins do). Throws InvalidInput("/joints/<i>/parent") when a
/// parent index is out of range or the parents form a cycle.
std::vector<int> parents_first_order(const Rig& rig);

/// World transform of every joint for the given local transforms (one per joint, as glTF
/// node TRS): world[j] = world[parent] * local[j], and for a root joint
/// world[j] = joint.parent_world * local[j]. glTF 2.0 spec, "Transformations".
/// \pre local.size() == rig.joints.size() (else InvalidInput).
std::vector<Eigen::Matrix4d> joint_world_transforms(const Rig& rig,
                                                    const std::vector<Transform>& local);

/// World transforms of the bind (rest) pose: joint_world_transforms with every Joint::rest.
std::vector<Eigen::Matrix4d> bind_world_transforms(const Rig& rig);

/// The translation part (joint position) of each world transform.
std::vector<Vec3> joint_positions(const std::vector<Eigen::Matrix4d>& world);

}  // namespace sketchlift::rig
