// core/rig/joint_roles.cpp
#include "core/rig/joint_roles.h"

#include <algorithm>
#include <limits>

#include "core/errors.h"
#include "core/rig/forward_kinematics.h"

namespace sketchlift::rig {
namespace {

struct Tree {
  std::vector<std::vector<int>> children;
  std::vector<Vec3> pos;
};

/// Path from `start` down to its farthest (by bind distance) descendant leaf.
std::vector<int> path_to_farthest_leaf(const Tree& t, int start) {
  std::vector<int> best = {start};
  double best_d = -1.0;
  std::vector<std::vector<int>> stack = {{start}};
  while (!stack.empty()) {
    std::vector<int> path = std::move(stack.back());
    stack.pop_back();
    const int j = path.back();
    if (t.children[j].empty()) {
      const double d = (t.pos[j] - t.pos[start]).norm();
      if (d > best_d) {
        best_d = d;
        best = path;
      }
      continue;
    }
    for (auto it = t.children[j].rbegin(); it != t.children[j].rend(); ++it) {
      std::vector<int> next = path;
      next.push_back(*it);
      stack.push_back(std::move(next));
    }
  }
  return best;
}

bool in_subtree(const Rig& rig, int j, int root) {
  for (int k = j; k >= 0; k = rig.joints[k].parent)
    if (k == root) return true;
  return false;
}

Limb make_limb(const Tree& t, std::vector<int> joints) {
  Limb limb;
  limb.joints = std::move(joints);
  const int bones = static_cast<int>(limb.joints.size()) - 1;
  std::vector<std::pair<double, int>> len;
  for (int b = 0; b < bones; ++b)
    len.emplace_back(-(t.pos[limb.joints[b + 1]] - t.pos[limb.joints[b]]).norm(), b);
  std::sort(len.begin(), len.end());
  if (bones >= 2) {
    limb.upper = std::min(len[0].second, len[1].second);
    limb.lower = std::max(len[0].second, len[1].second);
    limb.end = limb.lower + 1 < bones ? limb.lower + 1 : -1;
  } else if (bones == 1) {
    limb.upper = 0;
  }
  return limb;
}

}  // namespace

JointRoles find_joint_roles(const Rig& rig) {
  const std::vector<int> order = parents_first_order(rig);
  Tree t;
  t.pos = joint_positions(bind_world_transforms(rig));
  t.children.resize(rig.joints.size());
  for (int j : order)
    if (rig.joints[j].parent >= 0) t.children[rig.joints[j].parent].push_back(j);
  JointRoles r;
  for (int j : order)
    if (t.children[j].size() >= 3) {
      r.pelvis = j;
      break;
    }
  if (r.pelvis < 0) throw Unsolvable("/joints", "not a humanoid skeleton: no joint branches into three");
  for (int j : order)
    if (j != r.pelvis && t.children[j].size() >= 3 && in_subtree(rig, j, r.pelvis)) {
      r.chest = j;
      break;
    }
  if (r.chest < 0)
    throw Unsolvable("/joints", "not a humanoid skeleton: no second branch joint (chest) below the pelvis");
  for (int k = r.chest; k != r.pelvis; k = rig.joints[k].parent) r.spine.push_back(k);
  r.spine.push_back(r.pelvis);
  std::reverse(r.spine.begin(), r.spine.end());
  r.up = (t.pos[r.chest] - t.pos[r.pelvis]).normalized();
  if (!r.up.allFinite()) throw Unsolvable("/joints", "pelvis and chest coincide");

  // Legs: pelvis subtrees without the chest, lowest leaves first.
  std::vector<std::pair<double, std::vector<int>>> legs;
  for (int c : t.children[r.pelvis]) {
    if (in_subtree(rig, r.chest, c)) continue;
    std::vector<int> p = path_to_farthest_leaf(t, c);
    legs.emplace_back(t.pos[p.back()].dot(r.up), std::move(p));
  }
  std::sort(legs.begin(), legs.end());
  if (legs.size() < 2) throw Unsolvable("/joints", "not a humanoid skeleton: fewer than two legs");
  // Arms and neck from the chest.
  std::vector<std::pair<double, std::vector<int>>> branches;
  for (int c : t.children[r.chest]) {
    std::vector<int> p = path_to_farthest_leaf(t, c);
    const Vec3 d = t.pos[p.back()] - t.pos[r.chest];
    branches.emplace_back(-(d - d.dot(r.up) * r.up).norm(), std::move(p));
  }
  std::sort(branches.begin(), branches.end());
  std::vector<int> arm_a = branches[0].second, arm_b = branches[1].second;
  double best_up = -std::numeric_limits<double>::infinity();
  for (size_t k = 2; k < branches.size(); ++k) {
    const double h = t.pos[branches[k].second.back()].dot(r.up);
    if (h > best_up) {
      best_up = h;
      r.neck = branches[k].second;
    }
  }
  Limb leg_a = make_limb(t, legs[0].second), leg_b = make_limb(t, legs[1].second);
  if (leg_a.end < 0 || leg_b.end < 0)
    throw Unsolvable("/joints", "legs without a foot bone: cannot tell the front from the back");
  Vec3 fwd = Vec3::Zero();
  for (const Limb* l : {&leg_a, &leg_b}) {
    const Vec3 foot = t.pos[l->joints[l->end + 1]] - t.pos[l->joints[l->end]];
    fwd += foot - foot.dot(r.up) * r.up;
  }
  if (fwd.norm() < 1e-9) throw Unsolvable("/joints", "foot bones point straight along the spine");
  r.forward = fwd.normalized();
  r.left = r.up.cross(r.forward).normalized();
  const bool a_left = (t.pos[arm_a.back()] - t.pos[arm_b.back()]).dot(r.left) > 0;
  r.left_arm = make_limb(t, a_left ? arm_a : arm_b);
  r.right_arm = make_limb(t, a_left ? arm_b : arm_a);
  const bool la_left = (t.pos[leg_a.joints.back()] - t.pos[leg_b.joints.back()]).dot(r.left) > 0;
  r.left_leg = la_left ? leg_a : leg_b;
  r.right_leg = la_left ? leg_b : leg_a;
  return r;
}

}  // namespace sketchlift::rig
