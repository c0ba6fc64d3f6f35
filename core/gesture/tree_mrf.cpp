// core/gesture/tree_mrf.cpp
#include "core/gesture/tree_mrf.h"

#include <algorithm>
#include <limits>

#include "core/deadline.h"
#include "core/errors.h"

namespace sketchlift::gesture {

MrfSolution solve_tree_mrf(const TreeMrf& mrf, const std::vector<std::vector<int>>& allowed_in,
                           const Deadline* deadline) {
  const int n = static_cast<int>(mrf.parent.size());
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<int>> allowed = allowed_in;
  allowed.resize(n);
  for (int i = 0; i < n; ++i) {
    if (!allowed[i].empty()) continue;
    for (int a = 0; a < static_cast<int>(mrf.unary[i].size()); ++a) allowed[i].push_back(a);
  }
  for (int i = 0; i < n; ++i)
    if (allowed[i].empty()) throw Unsolvable("", "tree MRF node " + std::to_string(i) + " has no labels");
  std::vector<std::vector<int>> children(n);
  for (int i = 1; i < n; ++i) children[mrf.parent[i]].push_back(i);

  // message[i](p, j): best energy of the subtree of i given its parent's label index p and
  // its own label index j (indices into allowed). best_child[c](p, j): argmin label index of
  // child c given (parent of i, i) = (p, j); for children of the root it is indexed (0, j).
  std::vector<Eigen::MatrixXd> message(n);
  std::vector<Eigen::MatrixXi> best_child(n);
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
    for (int c : children[i]) {
      const int kc = static_cast<int>(allowed[c].size());
      // Per label b of i: the child's labels by increasing message; as ternary >= 0, the
      // scan for (a, b) stops at the first message above the best sum found.
      std::vector<std::vector<int>> by_cost(ki);
      for (int b = 0; b < ki; ++b) {
        for (int k = 0; k < kc; ++k)
          if (message[c](b, k) < kInf) by_cost[b].push_back(k);
        std::sort(by_cost[b].begin(), by_cost[b].end(), [&](int x, int y) {
          const double mx = message[c](b, x), my = message[c](b, y);
          return mx < my || (mx == my && x < y);
        });
      }
      Eigen::MatrixXi arg(kp, ki);
      for (int a = 0; a < kp; ++a)
        for (int b = 0; b < ki; ++b) {
          double best = kInf;
          int best_k = 0;
          for (int k : by_cost[b]) {
            double e = message[c](b, k);
            if (e > best) break;
            if (p >= 0 && mrf.ternary) e += mrf.ternary(c, allowed[p][a], allowed[i][b], allowed[c][k]);
            if (e < best || (e == best && k < best_k)) { best = e; best_k = k; }
          }
          m(a, b) += best;
          arg(a, b) = best_k;
        }
      best_child[c] = std::move(arg);
      message[c].resize(0, 0);
    }
    message[i] = std::move(m);
  }
  MrfSolution out;
  out.labels.assign(n, -1);
  std::vector<int> index(n, 0);
  int root_best = 0;
  out.energy = message[0](0, 0);
  for (int b = 1; b < message[0].cols(); ++b)
    if (message[0](0, b) < out.energy) { out.energy = message[0](0, b); root_best = b; }
  index[0] = root_best;
  for (int i = 1; i < n; ++i) {  // parents first
    const int p = mrf.parent[i];
    const int a = mrf.parent[p] < 0 ? 0 : index[mrf.parent[p]];
    index[i] = best_child[i](a, index[p]);
  }
  for (int i = 0; i < n; ++i) out.labels[i] = allowed[i][index[i]];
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
