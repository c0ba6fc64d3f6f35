// Equality elimination by blocks: union-find over variables, a dense SVD per block.
#include "core/solve/equality_elimination.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "core/errors.h"

namespace sketchlift::solve {
namespace {

using RowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;
using Triplets = std::vector<Eigen::Triplet<double>>;

int find(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

/// One block of equality rows and the variables they touch (sorted).
struct Block {
  std::vector<int> rows, variables;
};

/// The blocks of the rows of `e` (rows without terms are checked against their rhs and left out).
std::vector<Block> equality_blocks(const RowMatrix& e, const Eigen::VectorXd& rhs, const EqualityEliminationOptions& o) {
  const int n = static_cast<int>(e.cols());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (int r = 0; r < e.rows(); ++r) {
    int first = -1;
    for (RowMatrix::InnerIterator it(e, r); it; ++it) {
      if (it.value() == 0.0) continue;
      const int j = static_cast<int>(it.col());
      if (first < 0) first = j;
      else parent[find(parent, j)] = find(parent, first);
    }
  }
  std::vector<int> block_of(n, -1);
  std::vector<Block> blocks;
  for (int r = 0; r < e.rows(); ++r) {
    int root = -1;
    for (RowMatrix::InnerIterator it(e, r); it; ++it)
      if (it.value() != 0.0) root = find(parent, static_cast<int>(it.col()));
    if (root < 0) {
      if (std::abs(rhs[r]) > o.consistency_tolerance * std::max(1.0, std::abs(rhs[r])))
        throw Unsolvable("", "quadratic program: an equality without terms cannot hold");
      continue;
    }
    if (block_of[root] < 0) block_of[root] = static_cast<int>(blocks.size()), blocks.emplace_back();
    blocks[block_of[root]].rows.push_back(r);
  }
  for (Block& b : blocks) {
    for (int r : b.rows)
      for (RowMatrix::InnerIterator it(e, r); it; ++it)
        if (it.value() != 0.0) b.variables.push_back(static_cast<int>(it.col()));
    std::sort(b.variables.begin(), b.variables.end());
    b.variables.erase(std::unique(b.variables.begin(), b.variables.end()), b.variables.end());
  }
  return blocks;
}

/// One eliminated block: its least-norm solution and the orthonormal null space of its rows.
struct BlockSolution {
  Eigen::VectorXd particular;
  Eigen::MatrixXd null_space;
  int rank = 0;
  double smallest_relative = 1.0;
};

BlockSolution solve_block(const RowMatrix& e, const Eigen::VectorXd& rhs, const Block& b,
                          const EqualityEliminationOptions& o) {
  const Eigen::Index rows = static_cast<Eigen::Index>(b.rows.size()), k = static_cast<Eigen::Index>(b.variables.size());
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(rows, k);
  Eigen::VectorXd r(rows);
  for (Eigen::Index i = 0; i < rows; ++i) {
    r[i] = rhs[b.rows[i]];
    for (RowMatrix::InnerIterator it(e, b.rows[i]); it; ++it) {
      if (it.value() == 0.0) continue;  // stored zeros are not among the block's variables
      const auto col = std::lower_bound(b.variables.begin(), b.variables.end(), static_cast<int>(it.col()));
      m(i, col - b.variables.begin()) += it.value();
    }
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::VectorXd& s = svd.singularValues();
  BlockSolution out;
  while (out.rank < s.size() && s[out.rank] > o.rank_tolerance * s[0]) ++out.rank;
  if (out.rank > 0) out.smallest_relative = s[out.rank - 1] / s[0];
  const Eigen::Index rk = out.rank;
  out.particular = svd.matrixV().leftCols(rk) *
                   (svd.matrixU().leftCols(rk).transpose() * r).cwiseQuotient(s.head(rk));
  const double scale = std::max(1.0, r.lpNorm<Eigen::Infinity>());
  if ((m * out.particular - r).lpNorm<Eigen::Infinity>() > o.consistency_tolerance * scale)
    throw Unsolvable("", "quadratic program: equalities that contradict each other");
  out.null_space = svd.matrixV().rightCols(k - rk);
  return out;
}

}  // namespace

Eigen::VectorXd EliminatedProgram::project(const Eigen::VectorXd& x) const {
  return basis.transpose() * (x - particular);
}

EliminatedProgram eliminate_equalities(const QuadraticProgram& qp, const EqualityEliminationOptions& o) {
  const int n = qp.variables();
  const RowMatrix e = qp.equality;
  const std::vector<Block> blocks = equality_blocks(e, qp.equality_rhs, o);
  EliminatedProgram out;
  out.particular = Eigen::VectorXd::Zero(n);
  // Per variable: the eliminated block it belongs to (-1: none), and per block its solution.
  std::vector<int> owner(n, -1);
  std::vector<BlockSolution> solved(blocks.size());
  std::vector<int> kept_rows;
  for (std::size_t bi = 0; bi < blocks.size(); ++bi) {
    const Block& b = blocks[bi];
    if (static_cast<int>(b.variables.size()) > o.max_block_variables) {
      kept_rows.insert(kept_rows.end(), b.rows.begin(), b.rows.end());
      continue;
    }
    solved[bi] = solve_block(e, qp.equality_rhs, b, o);
    for (std::size_t i = 0; i < b.variables.size(); ++i) {
      owner[b.variables[i]] = static_cast<int>(bi);
      out.particular[b.variables[i]] = solved[bi].particular[static_cast<Eigen::Index>(i)];
    }
    out.eliminated_rows += static_cast<int>(b.rows.size());
    out.dependent_rows += static_cast<int>(b.rows.size()) - solved[bi].rank;
    if (solved[bi].rank > 0)
      out.smallest_relative_singular_value = std::min(out.smallest_relative_singular_value, solved[bi].smallest_relative);
  }
  // Columns of Z in variable order: a unit column per free variable, a block's null space
  // where its first variable would be (keeps the reduced Hessian's pattern local).
  Triplets z;
  std::vector<int> unit_column(n, -1);
  int cols = 0;
  for (int j = 0; j < n; ++j) {
    if (owner[j] < 0) {
      unit_column[j] = cols;
      z.emplace_back(j, cols++, 1.0);
      continue;
    }
    const Block& b = blocks[owner[j]];
    if (b.variables.front() != j) continue;
    const Eigen::MatrixXd& ns = solved[owner[j]].null_space;
    for (Eigen::Index c = 0; c < ns.cols(); ++c, ++cols)
      for (Eigen::Index i = 0; i < ns.rows(); ++i)
        if (std::abs(ns(i, c)) > 1e-15) z.emplace_back(b.variables[i], cols, ns(i, c));
  }
  out.basis.resize(n, cols);
  out.basis.setFromTriplets(z.begin(), z.end());
  out.basis.makeCompressed();
  const Eigen::SparseMatrix<double>& zb = out.basis;
  const Eigen::VectorXd& xp = out.particular;

  QuadraticProgram& red = out.reduced;
  const Eigen::VectorXd hxp = qp.hessian * xp;
  const Eigen::SparseMatrix<double> zt = zb.transpose();
  const Eigen::SparseMatrix<double> hz = qp.hessian * zb;
  red.hessian = zt * hz;
  red.hessian.prune(0.0);
  red.gradient = zb.transpose() * (qp.gradient + hxp);
  red.constant = qp.constant + qp.gradient.dot(xp) + 0.5 * xp.dot(hxp);
  {
    Triplets t;
    for (std::size_t i = 0; i < kept_rows.size(); ++i)
      for (RowMatrix::InnerIterator it(e, kept_rows[i]); it; ++it) t.emplace_back(static_cast<int>(i), static_cast<int>(it.col()), it.value());
    Eigen::SparseMatrix<double> kept(static_cast<Eigen::Index>(kept_rows.size()), n);
    kept.setFromTriplets(t.begin(), t.end());
    red.equality = kept * zb;
    red.equality_rhs.resize(static_cast<Eigen::Index>(kept_rows.size()));
    const Eigen::VectorXd kxp = kept * xp;
    for (std::size_t i = 0; i < kept_rows.size(); ++i) red.equality_rhs[i] = qp.equality_rhs[kept_rows[i]] - kxp[i];
  }
  // Inequalities A Z, then a row of Z per finite bound of an eliminated variable.
  const bool bounded = qp.lower.size() == n;
  Triplets t;
  std::vector<double> lo, hi;
  const RowMatrix az = Eigen::SparseMatrix<double>(qp.inequality * zb);
  const Eigen::VectorXd axp = qp.inequality * xp;
  for (Eigen::Index r = 0; r < az.rows(); ++r) {
    for (RowMatrix::InnerIterator it(az, r); it; ++it) t.emplace_back(static_cast<int>(lo.size()), static_cast<int>(it.col()), it.value());
    lo.push_back(qp.inequality_lower[r] - axp[r]);
    hi.push_back(qp.inequality_upper[r] - axp[r]);
  }
  if (bounded) {
    red.lower = Eigen::VectorXd::Constant(cols, -std::numeric_limits<double>::infinity());
    red.upper = Eigen::VectorXd::Constant(cols, std::numeric_limits<double>::infinity());
    const RowMatrix zr = zb;
    for (int j = 0; j < n; ++j) {
      if (unit_column[j] >= 0) {
        red.lower[unit_column[j]] = qp.lower[j], red.upper[unit_column[j]] = qp.upper[j];
        continue;
      }
      if (!std::isfinite(qp.lower[j]) && !std::isfinite(qp.upper[j])) continue;
      if (zr.row(j).nonZeros() == 0) {
        const double slack = o.consistency_tolerance * std::max(1.0, std::abs(xp[j]));
        if (xp[j] < qp.lower[j] - slack || xp[j] > qp.upper[j] + slack)
          throw Unsolvable("", "quadratic program: equalities fix a variable outside its bounds");
        continue;
      }
      for (RowMatrix::InnerIterator it(zr, j); it; ++it) t.emplace_back(static_cast<int>(lo.size()), static_cast<int>(it.col()), it.value());
      lo.push_back(qp.lower[j] - xp[j]);
      hi.push_back(qp.upper[j] - xp[j]);
    }
  }
  red.inequality.resize(static_cast<Eigen::Index>(lo.size()), cols);
  red.inequality.setFromTriplets(t.begin(), t.end());
  red.inequality_lower = Eigen::VectorXd::Map(lo.data(), static_cast<Eigen::Index>(lo.size()));
  red.inequality_upper = Eigen::VectorXd::Map(hi.data(), static_cast<Eigen::Index>(hi.size()));
  return out;
}

}  // namespace sketchlift::solve
