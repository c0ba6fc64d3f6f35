// core/canvas/skeleton.h — the posed straight-line skeleton of a build-canvas request
// (API.md: joints with a parent name and a drawing-frame position), validated as a tree.
#pragma once
#include <string>
#include <vector>

#include "core/geometry/types.h"
#include "core/sketch/drawing.h"

namespace sketchlift::canvas {

/// One bone: the segment from joint `parent` to joint `child` (indices into the joints).
struct Bone {
  int parent = -1;
  int child = -1;
};

/// A skeleton in the drawing frame (x right, y down, z depth away from the viewer).
/// Bones are listed in the joint order of their child (API.md mesh.bone).
struct Skeleton {
  std::vector<std::string> names;
  std::vector<int> parents;           ///< -1 for the root
  std::vector<Vec3> positions;
  std::vector<Bone> bones;            ///< one per non-root joint, in joint order
  std::vector<int> bone_of_child;     ///< joint -> index of the bone ending there, -1 for the root
  std::vector<std::vector<int>> children;  ///< joint -> child joints, in joint order

  int joint_count() const { return static_cast<int>(names.size()); }
  int bone_count() const { return static_cast<int>(bones.size()); }
  Vec3 head(int bone) const { return positions[bones[bone].parent]; }
  Vec3 tail(int bone) const { return positions[bones[bone].child]; }
  double length(int bone) const { return (tail(bone) - head(bone)).norm(); }
  double length_2d(int bone) const { return (tail(bone) - head(bone)).head<2>().norm(); }
};

/// A joint as the request gives it: `parent` empty for the root.
struct JointInput {
  std::string name;
  std::string parent;
  bool has_parent = false;
  Vec3 position = Vec3::Zero();
};

/// Builds and validates the bone tree. Throws InvalidInput with a pointer below `pointer`
/// ("/skeleton/joints/<i>/...") for: no joints, an empty or repeated name, an unknown
/// parent, a joint its own parent, no root or two roots, a cycle, a non-finite position,
/// a zero-length bone (its two joints coincide in 3D). Needs at least one bone. O(n log n).
Skeleton make_skeleton(const std::vector<JointInput>& joints,
                       const std::string& pointer = "/skeleton/joints");

/// Throws InvalidInput at the joint's position pointer when a joint lies outside the
/// drawing's bounding box grown by `margin` times its diagonal: a bone that no drawn
/// contour can outline. Ours: margin 0.25.
void check_skeleton_over_drawing(const Skeleton& skeleton, const Drawing& drawing,
                                 double margin = 0.25,
                                 const std::string& pointer = "/skeleton/joints");

}  // namespace sketchlift::canvas
