// core/gesture/tree_mrf.h — exact minimisation of a tree-structured high-order MRF by
// dynamic programming (thesis 5.5.5: the matching energy over the skeleton tree, with unary,
// per-bone and parent-joint-child triplet terms).
#pragma once
#include <Eigen/Core>
#include <functional>
#include <map>
#include <memory>
#include <vector>

namespace sketchlift {
class Deadline;
}

namespace sketchlift::gesture {

/// A triplet cost of the form of C_n (thesis 5.5.3) given as data, so the dynamic program
/// evaluates it inline. For node i with parent p and grandparent g: gamma in [0, pi] is the
/// angle at p between the bones p -> g and p -> i, from the directions (atan2)
/// direction[p](a_g, a_p) of g -> p and direction[i](a_p, a_i) of p -> i; the cost is
/// 1 - exp(-(gamma - bind[i])^2 / 2 s^2) with s = sigma_shared when
/// contour[g][a_g] == contour[p][a_p] == contour[i][a_i] >= 0, else sigma_other.
struct AngleTriplets {
  std::vector<Eigen::MatrixXd> direction;  ///< [node](parent label, label); empty for the root
  std::vector<std::vector<int>> contour;   ///< [node][label]; -1 = on no contour
  std::vector<double> bind;                ///< [node]: the preferred angle at its parent
  double sigma_shared = 0.0, sigma_other = 0.0;
  /// The cost for node i at label a, its parent at ap and grandparent at ag.
  double operator()(const std::vector<int>& parent, int i, int ag, int ap, int a) const;
};

/// E(a) = sum_i unary[i][a_i] + sum_{i != root} pairwise[i](a_parent(i), a_i)
///      + sum_{i with a grandparent} ternary(i, a_grandparent, a_parent, a_i).
/// Nodes are numbered parents first (parent[i] < i); node 0 is the root.
struct TreeMrf {
  std::vector<int> parent;                       ///< -1 for node 0
  std::vector<std::vector<double>> unary;        ///< [node][label]
  std::vector<Eigen::MatrixXd> pairwise;         ///< [node](parent label, label); empty for the root
  /// Triplet cost of node i's label with its parent's and grandparent's labels (may be empty).
  std::function<double(int node, int grandparent_label, int parent_label, int label)> ternary;
  /// When set, the dynamic program evaluates the triplet costs from this data instead of
  /// calling `ternary` (the caller keeps both equal; mrf_energy uses `ternary`).
  std::shared_ptr<const AngleTriplets> angles;
};

struct MrfSolution {
  std::vector<int> labels;  ///< per node
  double energy = 0.0;      ///< +infinity when every labelling has an infinite term
};

/// The upward pass' tables of node c (parent i, grandparent p), kept from one dynamic
/// program to the next over one TreeMrf whose allowed labels differ elsewhere in the tree
/// (the terminal search of 5.5.5 changes one terminal at a time): they depend only on the
/// allowed labels of c's subtree, i and p. A pass keeps the tables it computed or reused
/// and drops the rest, so the cache holds one pass' tables. Identical tables, so identical
/// results, with or without it.
class MrfCache {
 public:
  struct Tables {
    Eigen::MatrixXd contribution;  ///< (p label, i label): least energy c's subtree adds
    Eigen::MatrixXi best_child;    ///< the minimising label index of c
  };
  using Key = std::vector<int>;
  /// Starts a pass over `mrf` (everything is dropped when it is another one).
  void begin_pass(const TreeMrf* mrf);
  /// The tables stored under `key` by this pass or the previous one; null when none.
  std::shared_ptr<const Tables> find(int node, const Key& key);
  void store(int node, Key key, std::shared_ptr<const Tables> tables);
  /// Drops the previous pass' tables that this pass did not reuse.
  void end_pass() { previous_.clear(); }
  int hits = 0, misses = 0;

 private:
  using Map = std::map<std::pair<int, Key>, std::shared_ptr<const Tables>>;
  const TreeMrf* mrf_ = nullptr;
  Map current_, previous_;
};

/// The exact minimiser over the labels allowed per node (`allowed[i]`, indices into
/// unary[i]; empty `allowed` = all labels). O(sum over nodes of K_grandparent K_parent K_node)
/// at worst; each child's labels are scanned by increasing subtree energy and the scan stops
/// once that energy alone exceeds the best found, so with ternary costs in [0, 1] only the
/// labels within 1 of the child's best are visited. Ties go to the lowest label. Checks
/// `deadline` per node. `cache` (optional) reuses the tables of unchanged subtrees.
/// \pre every ternary value is >= 0 (used to prune).
MrfSolution solve_tree_mrf(const TreeMrf& mrf, const std::vector<std::vector<int>>& allowed = {},
                           const Deadline* deadline = nullptr, MrfCache* cache = nullptr);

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
                                 const Deadline* deadline = nullptr, MrfCache* cache = nullptr);

/// E(labels) evaluated directly.
double mrf_energy(const TreeMrf& mrf, const std::vector<int>& labels);

}  // namespace sketchlift::gesture
