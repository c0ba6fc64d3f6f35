// core/rig/joint_roles.h — which joints of an unnamed humanoid or quadruped skeleton are the spine,
// neck, arms and legs, found from the hierarchy and bind positions alone.
#pragma once
#include <vector>

#include "core/geometry/types.h"
#include "core/rig/rig.h"

namespace sketchlift::rig {

/// A limb as a joint path from the joint attached to the body to its farthest leaf.
/// Bone b runs from joints[b] to joints[b + 1]; in a chain of two joints whose leaf moves
/// skin, a second bone runs from the leaf to `tip` (a leg that stops at the knee, its foot
/// an IK helper parented elsewhere). `upper` and `lower` are the two longest bones in chain
/// order (thigh/shin, upper arm/forearm), as indices into `joints` of the bone's start
/// joint; `end` is the bone after `lower` (foot/hand), or -1 when the chain stops there.
struct Limb {
  std::vector<int> joints;
  int upper = -1;
  int lower = -1;
  int end = -1;
  /// Where the limb ends (bind, rig world): the leaf joint, or, for a chain of two joints
  /// whose leaf moves skin, the farthest point of that skin in the direction from the leaf
  /// to the skin's centroid.
  Vec3 tip = Vec3::Zero();
  /// Position of bone b's far end: joints[b + 1], or `tip` past the last joint.
  Vec3 bone_end(const std::vector<Vec3>& bind, int b) const {
    return b + 1 < static_cast<int>(joints.size()) ? bind[joints[b + 1]] : tip;
  }
};

/// The character's structural parts and its body frame (rig world, bind pose).
struct JointRoles {
  int pelvis = -1;          ///< where the legs and the spine branch (lowest branch joint)
  int chest = -1;           ///< where the arms and the neck branch
  std::vector<int> spine;   ///< path pelvis -> chest, both included
  std::vector<int> neck;    ///< path from the chest's neck child to the head leaf
  Limb left_arm, right_arm, left_leg, right_leg;  ///< the character's own left/right
  /// Whether the legs hang across the spine (hind legs at the pelvis, front legs as arms).
  bool quadruped = false;
  Vec3 up = Vec3::UnitY();       ///< pelvis -> chest; a quadruped's: away from its four feet
  Vec3 forward = Vec3::UnitZ();  ///< where the feet point (a quadruped's: toward the chest), perpendicular to up
  Vec3 left = Vec3::UnitX();     ///< up x forward: the character's left
};

/// Structural identification (docs/design/ground_truth.md, docs/design/gesture.md "Rigs"):
///  - a joint's *limbs* are its children that have children themselves: leaves hanging off
///    a joint (IK targets, pole targets, a foot parented to the root) are no limbs.
///  - pelvis: the first joint (parents-first order, so the shallowest) with >= 3 limbs;
///    chest: the first joint below it with >= 3 children, >= 2 of them limbs (the head may
///    be a leaf). up = chest - pelvis.
///  - legs: the two pelvis limbs not holding the chest (of three or more, as with a tail,
///    the pair most alike in joint count and length; then the lowest tips along up); arms:
///    the two chest subtrees whose leaves lie farthest from the up axis; neck: the
///    remaining chest subtree whose leaf lies highest.
///  - quadruped: the legs leave the pelvis across the spine (the angle between pelvis ->
///    legs' tips and up is under 143 degrees, cos > -0.8); then the arms are the front legs, up points
///    from the four tips' mean to the spine's middle and forward is pelvis -> chest,
///    perpendicular to up (toward the head).
///  - a chain of two joints whose leaf moves skin ends at the tip of that skin (Limb::tip),
///    so a leg of two joints (hip, knee) has two bones.
///  - otherwise forward: the mean direction of the two foot bones (the bone after the shin),
///    perpendicular to up; without foot bones, the direction the knees bend (the knee's
///    offset from the hip-tip line, perpendicular to up). left = up x forward; the left
///    arm/leg is the one on +left.
/// Throws Unsolvable("/joints") when the skeleton does not have that shape (no two branch
/// joints, fewer than two legs or arms, legs with neither foot bones nor bent knees).
JointRoles find_joint_roles(const Rig& rig);

}  // namespace sketchlift::rig
