// core/gesture/gesture_skeleton.cpp
#include "core/gesture/gesture_skeleton.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "core/errors.h"
#include "core/rig/forward_kinematics.h"

namespace sketchlift::gesture {
namespace {

/// Canonical shape of the subtree of `node`: "(" + sorted child shapes + ")".
std::string shape(const GestureSkeleton& s, int node, std::vector<std::string>& memo) {
  if (!memo[node].empty()) return memo[node];
  std::vector<std::string> parts;
  for (int c : s.node_children[node]) parts.push_back(shape(s, c, memo));
  std::sort(parts.begin(), parts.end());
  std::string out = "(";
  for (const auto& p : parts) out += p;
  return memo[node] = out + ")";
}

/// Children of `node` in canonical order: by shape, then by subtree bone length, then index.
std::vector<int> canonical_children(const GestureSkeleton& s, int node,
                                    std::vector<std::string>& memo,
                                    const std::vector<double>& subtree_length) {
  std::vector<int> c = s.node_children[node];
  std::sort(c.begin(), c.end(), [&](int a, int b) {
    const std::string& sa = shape(s, a, memo);
    const std::string& sb = shape(s, b, memo);
    if (sa != sb) return sa < sb;
    if (subtree_length[a] != subtree_length[b]) return subtree_length[a] < subtree_length[b];
    return a < b;
  });
  return c;
}

/// Corresponding node pairs of subtrees a and b when they mirror each other, else empty.
bool match_subtrees(const GestureSkeleton& s, int a, int b, double tol,
                    std::vector<std::string>& memo, const std::vector<double>& subtree_length,
                    std::vector<std::pair<int, int>>& pairs) {
  if (shape(s, a, memo) != shape(s, b, memo)) return false;
  const double la = s.node_length[a], lb = s.node_length[b];
  if (std::abs(la - lb) > tol * std::max(la, lb)) return false;
  pairs.emplace_back(a, b);
  const auto ca = canonical_children(s, a, memo, subtree_length);
  const auto cb = canonical_children(s, b, memo, subtree_length);
  for (size_t k = 0; k < ca.size(); ++k)
    if (!match_subtrees(s, ca[k], cb[k], tol, memo, subtree_length, pairs)) return false;
  return true;
}

/// Joints that ride whatever their distance: digits and helper leaves (gesture_skeleton).
std::vector<char> forced_riders(const rig::Rig& rig, const GestureSkeleton& s, double min_length,
                                const SkeletonOptions& o) {
  const int n = static_cast<int>(rig.joints.size());
  std::vector<char> ride(n, 0);
  if (!rig.meshes.empty()) {
    std::vector<char> moves(n, 0);
    for (const rig::SkinnedMesh& m : rig.meshes)
      for (size_t v = 0; v < m.weights.size(); ++v)
        for (int k = 0; k < 4; ++k)
          if (m.weights[v][k] > 0 && m.joints[v][k] >= 0 && m.joints[v][k] < n) moves[m.joints[v][k]] = 1;
    for (int j = 0; j < n; ++j) ride[j] = s.children[j].empty() && !moves[j] && s.parent[j] >= 0;
  }
  // Length of the branchless chain from j to its leaf, -1 when the subtree branches.
  std::vector<double> chain(n, -1.0);
  for (auto it = s.order.rbegin(); it != s.order.rend(); ++it) {
    const int j = *it;
    if (s.children[j].empty()) chain[j] = 0.0;
    else if (s.children[j].size() == 1 && chain[s.children[j][0]] >= 0)
      chain[j] = (s.bind[s.children[j][0]] - s.bind[j]).norm() + chain[s.children[j][0]];
  }
  for (int g = 0; g < n; ++g) {
    const int p = s.parent[g];
    if (p < 0) continue;
    const double limit = o.digit_fraction * (s.bind[g] - s.bind[p]).norm();
    std::vector<int> digits;
    for (int k : s.children[p]) {
      if ((s.bind[k] - s.bind[g]).norm() >= min_length) continue;  // g itself, or at its place
      for (int c : s.children[k])
        if (chain[c] >= 0 && (s.bind[c] - s.bind[g]).norm() + chain[c] <= limit) digits.push_back(c);
    }
    if (static_cast<int>(digits.size()) < o.min_digits) continue;
    for (int c : digits)
      for (int j = c;; j = s.children[j][0]) {
        ride[j] = 1;
        if (s.children[j].empty()) break;
      }
  }
  return ride;
}

void find_symmetry(GestureSkeleton& s, double tol) {
  std::vector<std::string> memo(s.nodes());
  std::vector<double> subtree_length(s.nodes(), 0.0);
  for (int k = s.nodes() - 1; k >= 0; --k) {  // nodes are parents-first
    subtree_length[k] += s.node_length[k];
    if (s.node_parent[k] >= 0) subtree_length[s.node_parent[k]] += subtree_length[k];
  }
  for (int n = 0; n < s.nodes(); ++n) {
    const auto c = canonical_children(s, n, memo, subtree_length);
    std::vector<bool> used(c.size(), false);
    for (size_t i = 0; i < c.size(); ++i) {
      if (used[i]) continue;
      for (size_t j = i + 1; j < c.size(); ++j) {
        if (used[j]) continue;
        std::vector<std::pair<int, int>> pairs;
        if (match_subtrees(s, c[i], c[j], tol, memo, subtree_length, pairs)) {
          used[i] = used[j] = true;
          s.symmetric_groups.push_back(std::move(pairs));
          break;
        }
      }
    }
  }
}

}  // namespace

GestureSkeleton gesture_skeleton(const rig::Rig& rig, const SkeletonOptions& options) {
  const int n = static_cast<int>(rig.joints.size());
  if (n < 2) throw InvalidInput("/rig", "the rig's skin has " + std::to_string(n) +
                                            " joint(s); posing needs a skeleton of at least 2");
  GestureSkeleton s;
  s.order = rig::parents_first_order(rig);
  s.parent.resize(n);
  s.children.assign(n, {});
  std::vector<int> roots;
  for (int j = 0; j < n; ++j) {
    s.parent[j] = rig.joints[j].parent;
    if (s.parent[j] < 0) roots.push_back(j);
    else s.children[s.parent[j]].push_back(j);
  }
  if (roots.size() != 1) {
    std::string names;
    for (size_t k = 0; k < roots.size() && k < 5; ++k)
      names += (k ? ", " : "") + rig.joints[roots[k]].name;
    throw InvalidInput("/rig", "the skin joints (skins[0].joints) form " +
                                   std::to_string(roots.size()) + " separate trees (roots " +
                                   names + "); pose-from-gesture needs one skeleton tree");
  }
  s.root = roots[0];
  s.bind = rig::joint_positions(rig::bind_world_transforms(rig));
  Vec3 lo = s.bind[0], hi = s.bind[0];
  for (const Vec3& p : s.bind) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  s.height = (hi - lo).maxCoeff();
  if (!(s.height > 0)) throw InvalidInput("/rig", "all skin joints are at the same bind position");

  // The reduced tree: a joint is embedded when it lies far enough from its embedded ancestor.
  const double min_length = options.min_bone_fraction * s.height;
  s.joint_node.assign(n, -1);
  s.rides_with.assign(n, -1);
  const std::vector<char> forced = forced_riders(rig, s, min_length, options);
  for (int j : s.order) {
    int anchor = -1;
    if (s.parent[j] >= 0) anchor = s.rides_with[s.parent[j]];
    bool embed = anchor < 0 || (!forced[j] && (s.bind[j] - s.bind[anchor]).norm() >= min_length);
    if (embed && s.parent[j] >= 0)
      for (int k : s.children[s.parent[j]])  // an embedded sibling at its place
        if (k != j && s.joint_node[k] >= 0 && (s.bind[k] - s.bind[j]).norm() < min_length) embed = false;
    if (embed) {
      s.joint_node[j] = s.nodes();
      s.node_joint.push_back(j);
      const int pn = anchor < 0 ? -1 : s.joint_node[anchor];
      s.node_parent.push_back(pn);
      s.node_length.push_back(anchor < 0 ? 0.0 : (s.bind[j] - s.bind[anchor]).norm());
      s.node_children.emplace_back();
      if (pn >= 0) s.node_children[pn].push_back(s.joint_node[j]);
      s.rides_with[j] = j;
    } else {
      s.rides_with[j] = anchor;
    }
  }
  if (s.nodes() < 2)
    throw InvalidInput("/rig", "the skeleton has no bone longer than " +
                                   std::to_string(options.min_bone_fraction * 100) +
                                   "% of its height; nothing to embed in a drawing");
  find_symmetry(s, options.symmetry_tolerance);
  return s;
}

}  // namespace sketchlift::gesture
