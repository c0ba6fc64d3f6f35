// core/rig/joint_roles.h — which joints of an unnamed humanoid skeleton are the spine,
// neck, arms and legs, found from the hierarchy and bind positions alone.
#pragma once
#include <vector>

#include "core/geometry/types.h"
#include "core/rig/rig.h"

namespace sketchlift::rig {

/// A limb as a joint path from the joint attached to the body to its farthest leaf.
/// `upper` and `lower` are the two longest bones in chain order (thigh/shin,
/// upper arm/forearm), as indices into `joints` of the bone's start joint; `end` is the bone
/// after `lower` (foot/hand), or -1 when the chain stops there.
struct Limb {
  std::vector<int> joints;
  int upper = -1;
  int lower = -1;
  int end = -1;
};

/// The character's structural parts and its body frame (rig world, bind pose).
struct JointRoles {
  int pelvis = -1;          ///< where the legs and the spine branch (lowest branch joint)
  int chest = -1;           ///< where the arms and the neck branch
  std::vector<int> spine;   ///< path pelvis -> chest, both included
  std::vector<int> neck;    ///< path from the chest's neck child to the head leaf
  Limb left_arm, right_arm, left_leg, right_leg;  ///< the character's own left/right
  Vec3 up = Vec3::UnitY();       ///< pelvis -> chest, unit
  Vec3 forward = Vec3::UnitZ();  ///< where the feet point (perpendicular to up), unit
  Vec3 left = Vec3::UnitX();     ///< up x forward: the character's left
};

/// Structural identification (docs/design/ground_truth.md):
///  - pelvis: the first joint (parents-first order) with >= 3 children; chest: the first
///    joint below it with >= 3 children. up = chest - pelvis.
///  - legs: the two pelvis subtrees not holding the chest whose farthest leaves lie lowest
///    along up; arms: the two chest subtrees whose leaves lie farthest from the up axis;
///    neck: the remaining chest subtree whose leaf lies highest.
///  - forward: the mean direction of the two foot bones (the bone after the shin),
///    perpendicular to up; left = up x forward; the left arm/leg is the one on +left.
/// Throws Unsolvable("/joints") when the skeleton does not have that shape (no two branch
/// joints, fewer than two legs or arms, legs without a foot bone).
JointRoles find_joint_roles(const Rig& rig);

}  // namespace sketchlift::rig
