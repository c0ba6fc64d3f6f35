// core/canvas/skeleton.cpp
#include "core/canvas/skeleton.h"

#include <cmath>
#include <map>

#include "core/errors.h"

namespace sketchlift::canvas {

namespace {

std::string at(const std::string& pointer, std::size_t i, const char* field) {
  return pointer + "/" + std::to_string(i) + "/" + field;
}

}  // namespace

Skeleton make_skeleton(const std::vector<JointInput>& joints, const std::string& pointer) {
  if (joints.size() < 2)
    throw InvalidInput(pointer, "the skeleton needs at least two joints (one bone), got " +
                                    std::to_string(joints.size()));
  Skeleton s;
  std::map<std::string, int> index;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const JointInput& j = joints[i];
    if (j.name.empty()) throw InvalidInput(at(pointer, i, "name"), "a joint name must not be empty");
    if (!index.emplace(j.name, static_cast<int>(i)).second)
      throw InvalidInput(at(pointer, i, "name"), "joint name \"" + j.name + "\" repeats (joint " +
                                                    std::to_string(index[j.name]) + " has it)");
    if (!j.position.allFinite())
      throw InvalidInput(at(pointer, i, "position"), "joint \"" + j.name + "\" has a non-finite position");
    s.names.push_back(j.name);
    s.positions.push_back(j.position);
  }
  int root = -1;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const JointInput& j = joints[i];
    if (!j.has_parent) {
      if (root >= 0)
        throw InvalidInput(at(pointer, i, "parent"), "joint \"" + j.name + "\" is a second root (joint \"" +
                                                         s.names[root] + "\" has no parent either)");
      root = static_cast<int>(i);
      s.parents.push_back(-1);
      continue;
    }
    const auto it = index.find(j.parent);
    if (it == index.end())
      throw InvalidInput(at(pointer, i, "parent"), "joint \"" + j.name + "\" names an unknown parent \"" +
                                                       j.parent + "\"");
    if (it->second == static_cast<int>(i))
      throw InvalidInput(at(pointer, i, "parent"), "joint \"" + j.name + "\" is its own parent");
    s.parents.push_back(it->second);
  }
  if (root < 0) throw InvalidInput(pointer, "the skeleton has no root (every joint names a parent): it has a cycle");
  // Every joint must reach the root; walking up more than n steps means a cycle.
  const int n = static_cast<int>(joints.size());
  for (int i = 0; i < n; ++i) {
    int j = i;
    for (int steps = 0; j >= 0; ++steps) {
      if (steps > n)
        throw InvalidInput(at(pointer, static_cast<std::size_t>(i), "parent"),
                           "joint \"" + s.names[i] + "\" is on a cycle of parents, not below the root \"" +
                               s.names[root] + "\"");
      j = s.parents[j];
    }
  }
  s.children.assign(n, {});
  s.bone_of_child.assign(n, -1);
  for (int i = 0; i < n; ++i) {
    const int p = s.parents[i];
    if (p < 0) continue;
    if ((s.positions[i] - s.positions[p]).norm() <= 1e-9 * (1.0 + s.positions[p].norm()))
      throw InvalidInput(at(pointer, static_cast<std::size_t>(i), "position"),
                         "bone \"" + s.names[p] + "\" -> \"" + s.names[i] + "\" has zero length");
    s.children[p].push_back(i);
    s.bone_of_child[i] = static_cast<int>(s.bones.size());
    s.bones.push_back({p, i});
  }
  return s;
}

void check_skeleton_over_drawing(const Skeleton& skeleton, const Drawing& drawing, double margin,
                                 const std::string& pointer) {
  const Rect2 box = bounding_box(drawing);
  const double grow = margin * std::hypot(box.width, box.height);
  for (int i = 0; i < skeleton.joint_count(); ++i) {
    const Vec3& p = skeleton.positions[i];
    if (p.x() < box.x - grow || p.x() > box.x + box.width + grow || p.y() < box.y - grow ||
        p.y() > box.y + box.height + grow)
      throw InvalidInput(pointer + "/" + std::to_string(i) + "/position",
                         "joint \"" + skeleton.names[i] + "\" at (" + std::to_string(p.x()) + ", " +
                             std::to_string(p.y()) + ") lies outside the drawing");
  }
}

}  // namespace sketchlift::canvas
