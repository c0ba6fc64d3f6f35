// core/rig/joint_roles.cpp
#include "core/rig/joint_roles.h"

#include <algorithm>
#include <limits>

#include "core/errors.h"
#include "core/rig/forward_kinematics.h"
#include "core/rig/skinning.h"

namespace sketchlift::rig {
namespace {

struct Tree {
  std::vector<std::vector<int>> children;
  std::vector<Vec3> pos;
  std::vector<std::vector<Vec3>> skin;  ///< per joint: bind vertices it moves with weight > 1/2
};

int limb_count(const Tree& t, int j) {
  int n = 0;
  for (int c : t.children[j]) n += !t.children[c].empty();
  return n;
}

/// Per joint, the bind-pose skinned vertices whose largest weight (> 1/2) is that joint's.
std::vector<std::vector<Vec3>> skin_by_joint(const Rig& rig, const std::vector<Eigen::Matrix4d>& world) {
  std::vector<std::vector<Vec3>> out(rig.joints.size());
  const std::vector<Eigen::Matrix4d> s = skinning_matrices(rig, world);
  for (const SkinnedMesh& m : rig.meshes)
    for (size_t v = 0; v < m.positions.size(); ++v) {
      int k = 0;
      m.weights[v].maxCoeff(&k);
      const int j = m.joints[v][k];
      if (m.weights[v][k] <= 0.5 || j < 0 || j >= static_cast<int>(out.size())) continue;
      out[j].push_back((s[j] * m.positions[v].homogeneous()).head<3>());
    }
  return out;
}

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

/// Where a chain ends: its leaf joint; for a chain of one bone (hip, knee), the farthest
/// point of the skin the leaf moves along the direction from the leaf to that skin's
/// centroid (a shin hangs from the knee), when at least 10% of the chain's bone away, so
/// that the limb has its second bone.
Vec3 chain_tip(const Tree& t, const std::vector<int>& joints) {
  const int leaf = joints.back();
  if (joints.size() != 2 || t.skin[leaf].empty()) return t.pos[leaf];
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& v : t.skin[leaf]) centroid += v;
  centroid /= static_cast<double>(t.skin[leaf].size());
  const Vec3 d = (centroid - t.pos[leaf]).normalized();
  if (!d.allFinite()) return t.pos[leaf];
  double reach = 0.0;
  for (const Vec3& v : t.skin[leaf]) reach = std::max(reach, (v - t.pos[leaf]).dot(d));
  const double bone = (t.pos[leaf] - t.pos[joints[0]]).norm();
  return reach > 0.1 * bone ? Vec3(t.pos[leaf] + reach * d) : t.pos[leaf];
}

Limb make_limb(const Tree& t, std::vector<int> joints) {
  Limb limb;
  limb.joints = std::move(joints);
  limb.tip = chain_tip(t, limb.joints);
  std::vector<Vec3> ends;
  for (size_t k = 0; k < limb.joints.size(); ++k) ends.push_back(t.pos[limb.joints[k]]);
  const bool tip_bone = (limb.tip - ends.back()).norm() > 0;
  const int bones = static_cast<int>(limb.joints.size()) - (tip_bone ? 0 : 1);
  if (tip_bone) ends.push_back(limb.tip);
  std::vector<std::pair<double, int>> len;
  for (int b = 0; b < bones; ++b) len.emplace_back(-(ends[b + 1] - ends[b]).norm(), b);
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
  const std::vector<Eigen::Matrix4d> world = bind_world_transforms(rig);
  t.pos = joint_positions(world);
  t.skin = skin_by_joint(rig, world);
  t.children.resize(rig.joints.size());
  for (int j : order)
    if (rig.joints[j].parent >= 0) t.children[rig.joints[j].parent].push_back(j);
  JointRoles r;
  for (int j : order)
    if (limb_count(t, j) >= 3) {
      r.pelvis = j;
      break;
    }
  if (r.pelvis < 0) throw Unsolvable("/joints", "not a humanoid skeleton: no joint branches into three limbs");
  for (int j : order)
    if (j != r.pelvis && t.children[j].size() >= 3 && limb_count(t, j) >= 2 && in_subtree(rig, j, r.pelvis)) {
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

  // Legs: the pelvis limbs without the chest; of three or more (a tail), the pair most
  // alike (joint count, then length), ties to the lowest tips along up.
  std::vector<std::pair<double, std::vector<int>>> legs;
  for (int c : t.children[r.pelvis]) {
    if (in_subtree(rig, r.chest, c) || t.children[c].empty()) continue;
    std::vector<int> p = path_to_farthest_leaf(t, c);
    legs.emplace_back(chain_tip(t, p).dot(r.up), std::move(p));
  }
  std::sort(legs.begin(), legs.end());
  if (legs.size() < 2) throw Unsolvable("/joints", "not a humanoid skeleton: fewer than two legs");
  if (legs.size() > 2) {
    auto length = [&](const std::vector<int>& p) {
      double l = (t.pos[p[0]] - t.pos[r.pelvis]).norm();
      for (size_t k = 1; k < p.size(); ++k) l += (t.pos[p[k]] - t.pos[p[k - 1]]).norm();
      return l;
    };
    double best = std::numeric_limits<double>::infinity();
    size_t ba = 0, bb = 1;
    for (size_t a = 0; a < legs.size(); ++a)
      for (size_t b = a + 1; b < legs.size(); ++b) {
        const double la = length(legs[a].second), lb = length(legs[b].second);
        const double cost = std::abs(static_cast<double>(legs[a].second.size()) - legs[b].second.size()) +
                            std::abs(la - lb) / std::max({la, lb, 1e-12});
        if (cost < best - 1e-9) {
          best = cost;
          ba = a;
          bb = b;
        }
      }
    legs = {legs[ba], legs[bb]};
  }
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
  // A quadruped's legs hang across its spine, a humanoid's along it.
  const Vec3 leg_dir = (0.5 * (leg_a.tip + leg_b.tip) - t.pos[r.pelvis]).normalized();
  r.quadruped = leg_dir.dot(r.up) > -0.8;
  Vec3 fwd = Vec3::Zero();
  if (r.quadruped) {
    const Vec3 tips = 0.25 * (leg_a.tip + leg_b.tip + t.pos[arm_a.back()] + t.pos[arm_b.back()]);
    const Vec3 spine = t.pos[r.chest] - t.pos[r.pelvis];
    r.up = (0.5 * (t.pos[r.pelvis] + t.pos[r.chest]) - tips).normalized();
    fwd = spine - spine.dot(r.up) * r.up;
    if (fwd.norm() < 1e-9 * spine.norm()) throw Unsolvable("/joints", "the spine stands on the legs' ground");
  } else if (leg_a.end >= 0 && leg_b.end >= 0) {
    for (const Limb* l : {&leg_a, &leg_b}) {
      const Vec3 foot = l->bone_end(t.pos, l->end) - t.pos[l->joints[l->end]];
      fwd += foot - foot.dot(r.up) * r.up;
    }
    if (fwd.norm() < 1e-9) throw Unsolvable("/joints", "foot bones point straight along the spine");
  } else {
    // No foot bones: knees bend forward. The knee's offset from the hip-tip line.
    double length = 0.0;
    for (const Limb* l : {&leg_a, &leg_b}) {
      if (l->lower < 0) throw Unsolvable("/joints", "legs of one bone: cannot tell the front from the back");
      const Vec3 hip = t.pos[l->joints[l->upper]], knee = t.pos[l->joints[l->lower]];
      const Vec3 axis = (l->bone_end(t.pos, l->lower) - hip).normalized();
      const Vec3 off = (knee - hip) - (knee - hip).dot(axis) * axis;
      fwd += off - off.dot(r.up) * r.up;
      length += (knee - hip).norm();
    }
    if (fwd.norm() < 0.02 * length)
      throw Unsolvable("/joints", "legs without a foot bone and with straight knees: cannot tell the front from the back");
  }
  r.forward = fwd.normalized();
  r.left = r.up.cross(r.forward).normalized();
  const bool a_left = (t.pos[arm_a.back()] - t.pos[arm_b.back()]).dot(r.left) > 0;
  r.left_arm = make_limb(t, a_left ? arm_a : arm_b);
  r.right_arm = make_limb(t, a_left ? arm_b : arm_a);
  const bool la_left = (leg_a.tip - leg_b.tip).dot(r.left) > 0;
  r.left_leg = la_left ? leg_a : leg_b;
  r.right_leg = la_left ? leg_b : leg_a;
  return r;
}

}  // namespace sketchlift::rig
