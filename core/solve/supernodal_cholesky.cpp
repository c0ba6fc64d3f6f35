// Supernodal multifrontal Cholesky.
#include "core/solve/supernodal_cholesky.h"

#include <Eigen/Dense>
#include <Eigen/OrderingMethods>
#include <algorithm>
#include <cmath>

namespace sketchlift::solve {
namespace {

using Sparse = Eigen::SparseMatrix<double>;

/// Parent of each column in the elimination tree of the lower triangle `l` (Liu's
/// algorithm with path compression), -1 for roots.
std::vector<int> elimination_tree(const Sparse& l) {
  const int n = static_cast<int>(l.rows());
  const Sparse upper = l.transpose();  // column i: the k <= i with l(i, k) != 0
  std::vector<int> parent(n, -1), ancestor(n, -1);
  for (int i = 0; i < n; ++i)
    for (Sparse::InnerIterator it(upper, i); it; ++it) {
      for (int r = static_cast<int>(it.row()); r != -1 && r < i;) {
        const int next = ancestor[r];
        ancestor[r] = i;
        if (next == -1) parent[r] = i;
        r = next;
      }
    }
  return parent;
}

}  // namespace

void SupernodalCholesky::analyze(const Sparse& lower) {
  n_ = static_cast<int>(lower.rows());
  // The ordering, and the permuted lower triangle with a map back to lower's values.
  Sparse full = lower.selfadjointView<Eigen::Lower>();
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> inverse;
  Eigen::AMDOrdering<int>()(full, inverse);
  const Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> p = inverse.inverse();
  perm_.assign(p.indices().data(), p.indices().data() + n_);
  Sparse index = lower;
  for (Eigen::Index k = 0; k < index.nonZeros(); ++k) index.valuePtr()[k] = static_cast<double>(k);
  permuted_.resize(n_, n_);
  permuted_.selfadjointView<Eigen::Lower>() = index.selfadjointView<Eigen::Lower>().twistedBy(p);
  permuted_.makeCompressed();
  source_.resize(permuted_.nonZeros());
  for (Eigen::Index k = 0; k < permuted_.nonZeros(); ++k) source_[k] = static_cast<int>(permuted_.valuePtr()[k]);

  // Column structures of L: a column's own entries and its children's, below it.
  const std::vector<int> parent = elimination_tree(permuted_);
  std::vector<std::vector<int>> kids(n_);
  for (int j = 0; j < n_; ++j)
    if (parent[j] >= 0) kids[parent[j]].push_back(j);
  std::vector<int> count(n_, 0), mark(n_, -1);
  structural_nonzeros_ = 0;
  std::vector<std::vector<int>> structure(n_);
  for (int j = 0; j < n_; ++j) {
    std::vector<int>& s = structure[j];
    auto add = [&](int r) {
      if (r >= j && mark[r] != j) mark[r] = j, s.push_back(r);
    };
    add(j);
    for (Sparse::InnerIterator it(permuted_, j); it; ++it) add(static_cast<int>(it.row()));
    for (int c : kids[j]) {
      for (int r : structure[c]) add(r);
    }
    count[j] = static_cast<int>(s.size());
    structural_nonzeros_ += count[j];
  }
  // Fundamental supernodes: j joins j - 1's when j is its parent and their structures
  // nest exactly.
  std::vector<int> fundamental(1, 0);
  for (int j = 1; j < n_; ++j)
    if (!(parent[j - 1] == j && count[j - 1] == count[j] + 1)) fundamental.push_back(j);
  const int nf = static_cast<int>(fundamental.size());
  fundamental.push_back(n_);
  // Relaxed supernodes: a chain of fundamental ones merges into its parent when that is
  // the next one and the explicit zeros stay few (CHOLMOD's default thresholds).
  start_.assign(1, 0);
  std::vector<int> top_of;  // per merged supernode: its last fundamental one
  {
    long long zeros = 0;
    int first = 0;
    for (int f = 0; f < nf; ++f) {
      const int last = fundamental[f + 1] - 1;
      const long long width = fundamental[f + 1] - fundamental[first];
      const long long rows = width + (count[fundamental[f]] - (fundamental[f + 1] - fundamental[f]));
      bool merge = false;
      if (f + 1 < nf && parent[last] == fundamental[f + 1]) {
        const long long next_rows = count[fundamental[f + 1]];
        const long long added = width * (width + next_rows - rows);
        const long long w2 = width + fundamental[f + 2] - fundamental[f + 1];
        const long long entries = width * (width + next_rows) - width * (width - 1) / 2 +
                                  (fundamental[f + 2] - fundamental[f + 1]) * next_rows;
        const double z = static_cast<double>(zeros + added) / static_cast<double>(entries);
        merge = w2 <= 4 || (w2 <= 16 && z < 0.8) || (w2 <= 48 && z < 0.1);
        if (merge) zeros += added;
      }
      if (!merge) {
        top_of.push_back(f);
        start_.push_back(fundamental[f + 1]);
        first = f + 1;
        zeros = 0;
      }
    }
  }
  const int ns = static_cast<int>(start_.size()) - 1;
  std::vector<int> super_of(n_, 0);
  for (int s = 0; s < ns; ++s)
    for (int j = start_[s]; j < start_[s + 1]; ++j) super_of[j] = s;
  parent_.assign(ns, -1);
  children_.assign(ns, {});
  rows_begin_.assign(1, 0);
  rows_.clear();
  panel_begin_.assign(1, 0);
  for (int s = 0; s < ns; ++s) {
    const int last = start_[s + 1] - 1;
    if (parent[last] >= 0) parent_[s] = super_of[parent[last]], children_[parent_[s]].push_back(s);
    for (int j = start_[s]; j <= last; ++j) rows_.push_back(j);
    const int f = top_of[s];
    // The rows below the supernode: the top fundamental supernode's first column's
    // structure without that supernode's own columns.
    std::vector<int>& r = structure[fundamental[f]];
    std::sort(r.begin(), r.end());
    rows_.insert(rows_.end(), r.begin() + (fundamental[f + 1] - fundamental[f]), r.end());
    rows_begin_.push_back(static_cast<int>(rows_.size()));
    panel_begin_.push_back(panel_begin_.back() + static_cast<long long>(rows_begin_[s + 1] - rows_begin_[s]) *
                                                     (start_[s + 1] - start_[s]));
  }
  panels_.resize(panel_begin_.back());
  // Postorder of the supernodes: each one's children's updates are then on top of a stack.
  order_.clear();
  std::vector<std::pair<int, std::size_t>> path;
  for (int root = 0; root < ns; ++root) {
    if (parent_[root] != -1) continue;
    path.push_back({root, 0});
    while (!path.empty()) {
      auto& [s, next] = path.back();
      if (next < children_[s].size()) {
        const int c = children_[s][next++];
        path.push_back({c, 0});
      } else {
        order_.push_back(s);
        path.pop_back();
      }
    }
  }
  update_offset_.assign(ns, 0);
  std::size_t top = 0, peak = 0, front = 0;
  for (int s : order_) {
    const std::size_t m = rows_begin_[s + 1] - rows_begin_[s], w = start_[s + 1] - start_[s];
    front = std::max(front, m * m);
    for (int c : children_[s]) {
      const std::size_t cu = (rows_begin_[c + 1] - rows_begin_[c]) - (start_[c + 1] - start_[c]);
      top -= cu * cu;
    }
    update_offset_[s] = top;
    if (parent_[s] >= 0) top += (m - w) * (m - w);
    peak = std::max(peak, top);
  }
  stack_.resize(static_cast<Eigen::Index>(peak));
  front_.resize(static_cast<Eigen::Index>(front));
}

bool SupernodalCholesky::factorize(const Sparse& lower) {
  double* values = permuted_.valuePtr();
  const double* from = lower.valuePtr();
  for (std::size_t k = 0; k < source_.size(); ++k) values[k] = from[source_[k]];
  std::vector<int> position(n_, -1);
  for (int s : order_) {
    const int first = start_[s], width = start_[s + 1] - first;
    const int* rows = rows_.data() + rows_begin_[s];
    const int m = rows_begin_[s + 1] - rows_begin_[s];
    for (int k = 0; k < m; ++k) position[rows[k]] = k;
    // The front: the supernode's columns of A, then its children's updates (extend-add).
    Eigen::Map<Eigen::MatrixXd> front(front_.data(), m, m);
    front.setZero();
    for (int j = 0; j < width; ++j)
      for (Sparse::InnerIterator it(permuted_, first + j); it; ++it) front(position[it.row()], j) += it.value();
    for (int c : children_[s]) {
      const int cw = start_[c + 1] - start_[c];
      const int* crows = rows_.data() + rows_begin_[c] + cw;
      const int cm = rows_begin_[c + 1] - rows_begin_[c] - cw;
      const Eigen::Map<const Eigen::MatrixXd> u(stack_.data() + update_offset_[c], cm, cm);
      for (int j = 0; j < cm; ++j) {
        const int pj = position[crows[j]];
        for (int i = j; i < cm; ++i) front(position[crows[i]], pj) += u(i, j);
      }
    }
    // Dense Cholesky of the diagonal block, the rows below, and the update for the parent
    // (written over the children's, which are consumed).
    Eigen::Ref<Eigen::MatrixXd> diagonal = front.topLeftCorner(width, width);
    const Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower> llt(diagonal);
    if (llt.info() != Eigen::Success || !diagonal.diagonal().allFinite()) return false;
    if (m > width) {
      auto below = front.bottomLeftCorner(m - width, width);
      diagonal.triangularView<Eigen::Lower>().transpose().solveInPlace<Eigen::OnTheRight>(below);
      if (parent_[s] >= 0) {
        Eigen::Map<Eigen::MatrixXd> u(stack_.data() + update_offset_[s], m - width, m - width);
        u.triangularView<Eigen::Lower>() = front.bottomRightCorner(m - width, m - width);
        u.selfadjointView<Eigen::Lower>().rankUpdate(below, -1.0);
      }
    }
    Eigen::Map<Eigen::MatrixXd>(panels_.data() + panel_begin_[s], m, width) = front.leftCols(width);
  }
  return true;
}

Eigen::VectorXd SupernodalCholesky::solve(const Eigen::VectorXd& b) const {
  Eigen::VectorXd y(n_);
  for (int i = 0; i < n_; ++i) y[perm_[i]] = b[i];
  const int ns = supernodes();
  Eigen::VectorXd below;
  for (int s = 0; s < ns; ++s) {  // L y = P b
    const int first = start_[s], width = start_[s + 1] - first;
    const int m = rows_begin_[s + 1] - rows_begin_[s];
    const int* rows = rows_.data() + rows_begin_[s];
    const Eigen::Map<const Eigen::MatrixXd> panel(panels_.data() + panel_begin_[s], m, width);
    auto x = y.segment(first, width);
    panel.topRows(width).triangularView<Eigen::Lower>().solveInPlace(x);
    if (m > width) {
      below.noalias() = panel.bottomRows(m - width) * x;
      for (int k = 0; k < m - width; ++k) y[rows[width + k]] -= below[k];
    }
  }
  for (int s = ns - 1; s >= 0; --s) {  // L' z = y
    const int first = start_[s], width = start_[s + 1] - first;
    const int m = rows_begin_[s + 1] - rows_begin_[s];
    const int* rows = rows_.data() + rows_begin_[s];
    const Eigen::Map<const Eigen::MatrixXd> panel(panels_.data() + panel_begin_[s], m, width);
    auto x = y.segment(first, width);
    if (m > width) {
      below.resize(m - width);
      for (int k = 0; k < m - width; ++k) below[k] = y[rows[width + k]];
      x.noalias() -= panel.bottomRows(m - width).transpose() * below;
    }
    panel.topRows(width).triangularView<Eigen::Lower>().transpose().solveInPlace(x);
  }
  Eigen::VectorXd out(n_);
  for (int i = 0; i < n_; ++i) out[i] = y[perm_[i]];
  return out;
}

long long SupernodalCholesky::factor_nonzeros() const {
  long long total = 0;
  for (int s = 0; s < supernodes(); ++s) {
    const long long w = start_[s + 1] - start_[s], m = rows_begin_[s + 1] - rows_begin_[s];
    total += w * m - w * (w - 1) / 2;
  }
  return total;
}

}  // namespace sketchlift::solve
