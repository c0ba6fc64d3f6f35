// core/rig/pose_library.h — named ground-truth poses for humanoid rigs, addressed by
// structure (joint_roles.h), not by joint names. Used by bench/ground_truth_bench.cpp.
#pragma once
#include <string>
#include <vector>

#include "core/rig/joint_roles.h"
#include "core/rig/pose.h"

namespace sketchlift::rig {

/// The library's pose names: "standing", "walking", "reaching", "crouching", "twisting",
/// "arms_crossed" (both forearms crossing in front of the chest).
const std::vector<std::string>& pose_library_names();

/// The pose `name` for `rig`. Each limb bone gets a target direction in the body frame
/// (left, up, forward of JointRoles); the World rotation that turns the bone there (after
/// its parents' rotations, minimal arc) is stored for the bone's start joint. Spine and
/// neck twists/leans are World rotations about the body axes. Finally the root is moved
/// along up so the lowest leg end stays at its bind height (feet on the ground).
/// Throws InvalidInput("/pose") for an unknown name; Unsolvable from find_joint_roles.
Pose library_pose(const Rig& rig, const std::string& name);

}  // namespace sketchlift::rig
