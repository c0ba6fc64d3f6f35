// core/gesture/gesture_skeleton.h — the skeleton tree that pose-from-gesture embeds (thesis
// 5.4–5.5): the rig's skin joints as one tree, its bones, terminals, the reduced tree of
// joints long enough to be seen in a drawing, and the mirror-symmetric subtrees (5.5.4).
#pragma once
#include <utility>
#include <vector>

#include "core/geometry/types.h"
#include "core/rig/rig.h"

namespace sketchlift::gesture {

struct SkeletonOptions {
  /// A joint closer than this fraction of the character's bind height to its nearest
  /// embedded ancestor is not embedded on its own: it rides rigidly with that ancestor
  /// (fingers, toe tips, twist helpers are shorter than the drawing's discretization).
  /// Ours: the thesis embeds every joint of its rigs, which have no such short bones.
  double min_bone_fraction = 0.04;
  /// Two sibling subtrees are mirror-symmetric when they have the same shape and their bone
  /// lengths agree within this relative tolerance. Ours.
  double symmetry_tolerance = 0.1;
  /// Digits: when at least `min_digits` branchless chains hang off one joint (or off joints
  /// at its position, as one palm joint per finger) and each is at most `digit_fraction` of
  /// the bone into that joint long, they ride with it: the hand or foot is one rigid
  /// terminal. Ours: a gesture drawing shows a hand as a shape, not its fingers' pose.
  int min_digits = 3;
  double digit_fraction = 0.5;
};

/// The skeleton as the embedding sees it. Joint indices are those of Rig::joints.
struct GestureSkeleton {
  int root = -1;
  std::vector<int> parent;                 ///< per joint, -1 for the root
  std::vector<std::vector<int>> children;  ///< per joint, ascending
  std::vector<int> order;                  ///< parents first
  std::vector<Vec3> bind;                  ///< bind-pose joint positions (rig world)
  double height = 0.0;                     ///< extent of the bind joints along their longest bbox axis

  /// The reduced tree: nodes are the embedded joints (node 0 is the root joint).
  std::vector<int> node_joint;             ///< node -> joint
  std::vector<int> joint_node;             ///< joint -> node, or -1 when the joint rides along
  std::vector<int> rides_with;             ///< joint -> the embedded joint it follows (itself when embedded)
  std::vector<int> node_parent;            ///< node -> parent node, -1 for the root
  std::vector<std::vector<int>> node_children;
  std::vector<double> node_length;         ///< bind distance node -> parent node (model units)
  /// Pairs of nodes that correspond in mirror-symmetric sibling subtrees (thesis 5.5.4
  /// symmetric permutations), grouped per subtree pair.
  std::vector<std::vector<std::pair<int, int>>> symmetric_groups;

  int nodes() const { return static_cast<int>(node_joint.size()); }
  bool terminal(int node) const { return node_children[node].empty(); }
};

/// Builds the skeleton of `rig`. Not embedded (riders): joints within
/// `min_bone_fraction` of their embedded ancestor or of an embedded sibling, digits (see
/// SkeletonOptions), and, when the rig has meshes, leaf joints that move no vertex (IK and
/// pole targets). Throws InvalidInput("/rig") when the skin joints do not
/// form one tree (several roots) or there are fewer than two joints, naming the roots.
/// O(joints).
GestureSkeleton gesture_skeleton(const rig::Rig& rig, const SkeletonOptions& options = {});

}  // namespace sketchlift::gesture
