// core/rig/forward_kinematics.cpp
#include "core/rig/forward_kinematics.h"

#include <string>

#include "core/errors.h"

namespace sketchlift::rig {

std::vector<int> parents_first_order(const Rig& rig) {
  const int n = static_cast<int>(rig.joints.size());
  for (int j = 0; j < n; ++j) {
    const int p = rig.joints[j].parent;
    if (p < -1 || p >= n || p == j)
      throw InvalidInput("/joints/" + std::to_string(j) + "/parent",
                         "joint " + std::to_string(j) + " has an invalid parent index " +
                             std::to_string(p));
  }
  std::vector<std::vector<int>> children(n);
  std::vector<int> order;
  order.reserve(n);
  for (int j = 0; j < n; ++j) {
    if (rig.joints[j].parent < 0)
      order.push_back(j);
    else
      children[rig.joints[j].parent].push_back(j);
  }
  for (size_t k = 0; k < order.size(); ++k)
    for (int c : children[order[k]]) order.push_back(c);
  if (static_cast<int>(order.size()) != n) {
    std::vector<bool> placed(n, false);
    for (int j : order) placed[j] = true;
    int bad = 0;
    while (placed[bad]) ++bad;
    throw InvalidInput("/joints/" + std::to_string(bad) + "/parent",
                       "the joint hierarchy is not a forest: joint " + std::to_string(bad) +
                           " lies on a parent cycle");
  }
  return order;
}

std::vector<Eigen::Matrix4d> joint_world_transforms(const Rig& rig,
                                                    const std::vector<Transform>& local) {
  if (local.size() != rig.joints.size())
    throw InvalidInput("/joints", "expected " + std::to_string(rig.joints.size()) +
                                      " local transforms, got " + std::to_string(local.size()));
  std::vector<Eigen::Matrix4d> world(rig.joints.size(), Eigen::Matrix4d::Identity());
  for (int j : parents_first_order(rig)) {
    const Joint& joint = rig.joints[j];
    const Eigen::Matrix4d parent =
        joint.parent < 0 ? joint.parent_world : world[joint.parent];
    world[j] = parent * local[j].matrix();
  }
  return world;
}

std::vector<Eigen::Matrix4d> bind_world_transforms(const Rig& rig) {
  std::vector<Transform> local;
  local.reserve(rig.joints.size());
  for (const Joint& j : rig.joints) local.push_back(j.rest);
  return joint_world_transforms(rig, local);
}

std::vector<Vec3> joint_positions(const std::vector<Eigen::Matrix4d>& world) {
  std::vector<Vec3> out;
  out.reserve(world.size());
  for (const auto& m : world) out.push_back(m.topRightCorner<3, 1>());
  return out;
}

}  // namespace sketchlift::rig
