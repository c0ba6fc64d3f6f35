// core/gesture/tree_mrf.h — exact minimisation of a tree-structured high-order MRF by
// dynamic programming (thesis 5.5.5: the matching energy over the skeleton tree, with unary,
// per-bone and parent-joint-child triplet terms).
#pragma once
#include <Eigen/Core>
#include <functional>
#include <vector>

namespace sketchlift {
class Deadline;
}

namespace sketchlift::gesture {

/// E(a) = sum_i unary[i][a_i] + sum_{i != root} pairwise[i](a_parent(i), a_i)
///      + sum_{i with a grandparent} ternary(i, a_grandparent, a_parent, a_i).
/// Nodes are numbered parents first (parent[i] < i); node 0 is the root.
struct TreeMrf {
  std::vector<int> parent;                       ///< -1 for node 0
  std::vector<std::vector<double>> unary;        ///< [node][label]
  std::vector<Eigen::MatrixXd> pairwise;         ///< [node](parent label, label); empty for the root
  /// Triplet cost of node i's label with its parent's and grandparent's labels (may be empty).
  std::function<double(int node, int grandparent_label, int parent_label, int label)> ternary;
};

struct MrfSolution {
  std::vector<int> labels;  ///< per node
  double energy = 0.0;      ///< +infinity when every labelling has an infinite term
};

/// The exact minimiser over the labels allowed per node (`allowed[i]`, indices into
/// unary[i]; empty `allowed` = all labels). O(sum over nodes of K_grandparent K_parent K_node)
/// at worst; each child's labels are scanned by increasing subtree energy and the scan stops
/// once that energy alone exceeds the best found, so with ternary costs in [0, 1] only the
/// labels within 1 of the child's best are visited. Ties go to the lowest label. Checks
/// `deadline` per node.
/// \pre every ternary value is >= 0 (used to prune).
MrfSolution solve_tree_mrf(const TreeMrf& mrf, const std::vector<std::vector<int>>& allowed = {},
                           const Deadline* deadline = nullptr);

/// The min-marginals of one node: for each label allowed for `node`, the least energy of a
/// labelling that gives the node that label, and such a labelling (thesis 5.5.5: every
/// placement of one terminal scored by the exact E_match of the rest at once). The upward
/// pass of solve_tree_mrf plus a downward pass along the root-to-node path only.
struct NodeMarginals {
  std::vector<int> labels;     ///< the node's allowed labels
  std::vector<double> energy;  ///< per entry of `labels`; +infinity when none is finite
  /// The labelling attaining energy[k] (k indexes `labels`).
  std::function<std::vector<int>(int k)> labelling;
};
NodeMarginals node_min_marginals(const TreeMrf& mrf, int node,
                                 const std::vector<std::vector<int>>& allowed = {},
                                 const Deadline* deadline = nullptr);

/// E(labels) evaluated directly.
double mrf_energy(const TreeMrf& mrf, const std::vector<int>& labels);

}  // namespace sketchlift::gesture
