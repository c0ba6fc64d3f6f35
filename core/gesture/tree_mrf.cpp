// core/gesture/tree_mrf.cpp
#include "core/gesture/tree_mrf.h"

#include <algorithm>
#include <limits>
#include <memory>

#include "core/deadline.h"
#include "core/errors.h"

namespace sketchlift::gesture {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The upward pass. Indices are into `allowed`. message[i](a, b): least energy of the
/// subtree of i with i's parent at a and i at b (a = 0 for the root). contribution[c](a, b):
/// what child c adds to its parent i's message, min over c's labels of message[c](b, k) +
/// ternary, with i's parent at a and i at b; best_child[c](a, b) the minimising k.
struct UpPass {
  std::vector<std::vector<int>> allowed;
  std::vector<std::vector<int>> children;
  std::vector<Eigen::MatrixXd> message;
  std::vector<Eigen::MatrixXd> contribution;
  std::vector<Eigen::MatrixXi> best_child;
};

/// Per column b of `value` (rows k): the finite rows by increasing value (ties: lower k).
std::vector<std::vector<int>> rows_by_value(const Eigen::MatrixXd& value, bool transpose) {
  const int cols = static_cast<int>(transpose ? value.rows() : value.cols());
  const int rows = static_cast<int>(transpose ? value.cols() : value.rows());
  std::vector<std::vector<int>> out(cols);
  for (int b = 0; b < cols; ++b) {
    auto v = [&](int k) { return transpose ? value(b, k) : value(k, b); };
    for (int k = 0; k < rows; ++k)
      if (v(k) < kInf) out[b].push_back(k);
    std::sort(out[b].begin(), out[b].end(), [&](int x, int y) {
      return v(x) < v(y) || (v(x) == v(y) && x < y);
    });
  }
  return out;
}

UpPass up_pass(const TreeMrf& mrf, const std::vector<std::vector<int>>& allowed_in,
               const Deadline* deadline) {
  const int n = static_cast<int>(mrf.parent.size());
  UpPass u;
  u.allowed = allowed_in;
  u.allowed.resize(n);
  for (int i = 0; i < n; ++i) {
    if (!u.allowed[i].empty()) continue;
    for (int a = 0; a < static_cast<int>(mrf.unary[i].size()); ++a) u.allowed[i].push_back(a);
  }
  for (int i = 0; i < n; ++i)
    if (u.allowed[i].empty())
      throw Unsolvable("", "tree MRF node " + std::to_string(i) + " has no labels");
  const auto& allowed = u.allowed;
  u.children.resize(n);
  for (int i = 1; i < n; ++i) u.children[mrf.parent[i]].push_back(i);
  u.message.resize(n);
  u.contribution.resize(n);
  u.best_child.resize(n);
  for (int i = n - 1; i >= 0; --i) {
    if (deadline) deadline->check("pose-from-gesture: tree dynamic program");
    const int p = mrf.parent[i];
    const int kp = p < 0 ? 1 : static_cast<int>(allowed[p].size());
    const int ki = static_cast<int>(allowed[i].size());
    Eigen::MatrixXd m(kp, ki);
    for (int a = 0; a < kp; ++a)
      for (int b = 0; b < ki; ++b) {
        const int lb = allowed[i][b];
        m(a, b) = mrf.unary[i][lb] + (p < 0 ? 0.0 : mrf.pairwise[i](allowed[p][a], lb));
      }
    for (int c : u.children[i]) {
      // Per label b of i: the child's labels by increasing message; as ternary >= 0, the
      // scan for (a, b) stops at the first message above the best sum found.
      const std::vector<std::vector<int>> by_cost = rows_by_value(u.message[c], true);
      Eigen::MatrixXd add(kp, ki);
      Eigen::MatrixXi arg(kp, ki);
      for (int a = 0; a < kp; ++a)
        for (int b = 0; b < ki; ++b) {
          double best = kInf;
          int best_k = 0;
          for (int k : by_cost[b]) {
            double e = u.message[c](b, k);
            if (e > best) break;
            if (p >= 0 && mrf.ternary) e += mrf.ternary(c, allowed[p][a], allowed[i][b], allowed[c][k]);
            if (e < best || (e == best && k < best_k)) { best = e; best_k = k; }
          }
          add(a, b) = best;
          arg(a, b) = best_k;
        }
      m += add;
      u.contribution[c] = std::move(add);
      u.best_child[c] = std::move(arg);
    }
    u.message[i] = std::move(m);
  }
  return u;
}

/// Labels (indices into allowed) of every node not yet set (-1), parents first, from the
/// upward pass' argmins.
void backtrack(const TreeMrf& mrf, const UpPass& u, std::vector<int>& index) {
  for (int i = 1; i < static_cast<int>(index.size()); ++i) {
    if (index[i] >= 0) continue;
    const int p = mrf.parent[i];
    const int a = mrf.parent[p] < 0 ? 0 : index[mrf.parent[p]];
    index[i] = u.best_child[i](a, index[p]);
  }
}

std::vector<int> to_labels(const UpPass& u, const std::vector<int>& index) {
  std::vector<int> out(index.size());
  for (size_t i = 0; i < index.size(); ++i) out[i] = u.allowed[i][index[i]];
  return out;
}

}  // namespace

MrfSolution solve_tree_mrf(const TreeMrf& mrf, const std::vector<std::vector<int>>& allowed,
                           const Deadline* deadline) {
  const UpPass u = up_pass(mrf, allowed, deadline);
  const int n = static_cast<int>(mrf.parent.size());
  std::vector<int> index(n, -1);
  MrfSolution out;
  int root_best = 0;
  out.energy = u.message[0](0, 0);
  for (int b = 1; b < u.message[0].cols(); ++b)
    if (u.message[0](0, b) < out.energy) { out.energy = u.message[0](0, b); root_best = b; }
  index[0] = root_best;
  backtrack(mrf, u, index);
  out.labels = to_labels(u, index);
  return out;
}

NodeMarginals node_min_marginals(const TreeMrf& mrf, int node,
                                 const std::vector<std::vector<int>>& allowed,
                                 const Deadline* deadline) {
  UpPass u = up_pass(mrf, allowed, deadline);
  const int n = static_cast<int>(mrf.parent.size());
  NodeMarginals out;
  out.labels = u.allowed[node];
  std::vector<int> path;  // root .. node
  for (int v = node; v >= 0; v = mrf.parent[v]) path.push_back(v);
  std::reverse(path.begin(), path.end());
  const int kn = static_cast<int>(u.allowed[node].size());
  std::vector<int> via(kn, 0);  // per label of node: its parent's label index
  // outside[k](a, b): least energy of every term outside message[path[k]], with the parent
  // at a and path[k] at b; up_arg[k](a, b) the grandparent's label index attaining it.
  std::vector<Eigen::MatrixXd> outside(path.size());
  std::vector<Eigen::MatrixXi> up_arg(path.size());
  for (size_t k = 1; k < path.size(); ++k) {
    if (deadline) deadline->check("pose-from-gesture: tree dynamic program");
    const int i = path[k], p = path[k - 1], g = mrf.parent[p];
    const int kg = g < 0 ? 1 : static_cast<int>(u.allowed[g].size());
    const int kp = static_cast<int>(u.allowed[p].size());
    const int ki = static_cast<int>(u.allowed[i].size());
    // inner(a_g, a_p): everything but i's subtree and i's own triplet, given (g, p).
    Eigen::MatrixXd inner(kg, kp);
    for (int x = 0; x < kg; ++x)
      for (int a = 0; a < kp; ++a)
        inner(x, a) = mrf.unary[p][u.allowed[p][a]] +
                      (g < 0 ? 0.0 : mrf.pairwise[p](u.allowed[g][x], u.allowed[p][a]));
    for (int s : u.children[p])
      if (s != i) inner += u.contribution[s];
    if (k >= 2) inner += outside[k - 1];
    Eigen::MatrixXd o(kp, ki);
    Eigen::MatrixXi arg = Eigen::MatrixXi::Zero(kp, ki);
    const std::vector<std::vector<int>> by_cost = rows_by_value(inner, false);
    for (int a = 0; a < kp; ++a)
      for (int b = 0; b < ki; ++b) {
        double best = kInf;
        int best_g = 0;
        for (int x : by_cost[a]) {
          double e = inner(x, a);
          if (e > best) break;
          if (g >= 0 && mrf.ternary) e += mrf.ternary(i, u.allowed[g][x], u.allowed[p][a], u.allowed[i][b]);
          if (e < best || (e == best && x < best_g)) { best = e; best_g = x; }
        }
        o(a, b) = best;
        arg(a, b) = best_g;
      }
    outside[k] = std::move(o);
    up_arg[k] = std::move(arg);
  }
  out.energy.assign(kn, kInf);
  if (path.size() == 1) {
    for (int b = 0; b < kn; ++b) out.energy[b] = u.message[node](0, b);
  } else {
    const Eigen::MatrixXd total = outside.back() + u.message[node];
    for (int b = 0; b < kn; ++b)
      for (int a = 0; a < total.rows(); ++a)
        if (total(a, b) < out.energy[b]) { out.energy[b] = total(a, b); via[b] = a; }
  }
  auto shared = std::make_shared<UpPass>(std::move(u));
  const TreeMrf* m = &mrf;
  out.labelling = [shared, m, path, via, up_arg, n](int b) {
    std::vector<int> index(n, -1);
    const size_t last = path.size() - 1;
    index[path[last]] = b;
    if (last >= 1) index[path[last - 1]] = via[b];
    for (size_t k = last; k >= 2; --k)
      index[path[k - 2]] = up_arg[k](index[path[k - 1]], index[path[k]]);
    backtrack(*m, *shared, index);
    return to_labels(*shared, index);
  };
  return out;
}

double mrf_energy(const TreeMrf& mrf, const std::vector<int>& labels) {
  double e = 0.0;
  const int n = static_cast<int>(mrf.parent.size());
  for (int i = 0; i < n; ++i) {
    e += mrf.unary[i][labels[i]];
    const int p = mrf.parent[i];
    if (p < 0) continue;
    e += mrf.pairwise[i](labels[p], labels[i]);
    if (mrf.parent[p] >= 0 && mrf.ternary) e += mrf.ternary(i, labels[mrf.parent[p]], labels[p], labels[i]);
  }
  return e;
}

}  // namespace sketchlift::gesture
