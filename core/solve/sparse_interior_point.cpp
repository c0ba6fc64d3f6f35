// Mehrotra predictor-corrector over a reduced KKT system with a fixed sparse pattern.
#include "core/solve/sparse_interior_point.h"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/deadline.h"
#include "core/errors.h"
#include "core/solve/equality_elimination.h"
#include "core/solve/supernodal_cholesky.h"

namespace sketchlift::solve {
namespace {

using RowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;
using Vector = Eigen::VectorXd;

/// The inequality rows and the finite variable bounds as rows of unit norm, lo <= C x <= hi.
struct Ranges {
  RowMatrix rows;
  Vector lo, hi;
  Vector has_lo, has_hi;  ///< 1 where that side is finite, else 0
};

Ranges unit_ranges(const QuadraticProgram& qp) {
  const Eigen::Index n = qp.variables();
  const RowMatrix a = qp.inequality;
  std::vector<Eigen::Triplet<double>> t;
  std::vector<double> lo, hi;
  for (Eigen::Index r = 0; r < a.rows(); ++r) {
    const double l = qp.inequality_lower[r], h = qp.inequality_upper[r];
    if (!std::isfinite(l) && !std::isfinite(h)) continue;
    if (l > h) throw Unsolvable("", "quadratic program: a range whose lower end is above its upper end");
    const double norm = a.row(r).norm();
    if (norm == 0.0) {
      if (l > 0.0 || h < 0.0) throw Unsolvable("", "quadratic program: a constraint without terms cannot hold");
      continue;
    }
    const int row = static_cast<int>(lo.size());
    for (RowMatrix::InnerIterator it(a, r); it; ++it) t.emplace_back(row, static_cast<int>(it.col()), it.value() / norm);
    lo.push_back(l / norm);
    hi.push_back(h / norm);
  }
  if (qp.lower.size() == n)
    for (Eigen::Index j = 0; j < n; ++j) {
      if (!std::isfinite(qp.lower[j]) && !std::isfinite(qp.upper[j])) continue;
      if (qp.lower[j] > qp.upper[j]) throw Unsolvable("", "quadratic program: a bound whose lower end is above its upper end");
      t.emplace_back(static_cast<int>(lo.size()), static_cast<int>(j), 1.0);
      lo.push_back(qp.lower[j]);
      hi.push_back(qp.upper[j]);
    }
  const Eigen::Index m = static_cast<Eigen::Index>(lo.size());
  Ranges out;
  out.rows = RowMatrix(m, n);
  out.rows.setFromTriplets(t.begin(), t.end());
  out.rows.makeCompressed();
  out.lo.resize(m), out.hi.resize(m), out.has_lo.resize(m), out.has_hi.resize(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    out.has_lo[i] = std::isfinite(lo[i]) ? 1.0 : 0.0;
    out.has_hi[i] = std::isfinite(hi[i]) ? 1.0 : 0.0;
    out.lo[i] = out.has_lo[i] ? lo[i] : 0.0;
    out.hi[i] = out.has_hi[i] ? hi[i] : 0.0;
  }
  return out;
}

/// The reduced KKT matrix K(D) = [H + C'DC + delta I, E'; E, -delta I] (lower triangle) with
/// its pattern, ordering and symbolic factorisation fixed at construction; factor(D) only
/// rewrites values. Without equality rows K(D) is positive definite and is factored by the
/// supernodal Cholesky (supernodal_cholesky.h); with them, by Eigen's simplicial LDLT.
class ReducedKkt {
 public:
  ReducedKkt(const QuadraticProgram& qp, const RowMatrix& c, double delta)
      : n_(qp.variables()), me_(qp.equality.rows()), size_(n_ + me_) {
    std::vector<Eigen::Triplet<double>> t;
    for (int k = 0; k < qp.hessian.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(qp.hessian, k); it; ++it)
        if (it.row() >= it.col()) t.emplace_back(static_cast<int>(it.row()), static_cast<int>(it.col()), it.value());
    for (int k = 0; k < qp.equality.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(qp.equality, k); it; ++it)
        t.emplace_back(static_cast<int>(n_ + it.row()), static_cast<int>(it.col()), it.value());
    regularization_.resize(size_);
    for (Eigen::Index i = 0; i < size_; ++i) {
      regularization_[i] = i < n_ ? delta : -delta;
      t.emplace_back(static_cast<int>(i), static_cast<int>(i), regularization_[i]);
    }
    for (int r = 0; r < c.outerSize(); ++r)
      for (RowMatrix::InnerIterator p(c, r); p; ++p)
        for (RowMatrix::InnerIterator q(c, r); q; ++q)
          if (p.col() >= q.col()) t.emplace_back(static_cast<int>(p.col()), static_cast<int>(q.col()), 0.0);
    // C'C's entries enter the pattern with value 0: the values are the fixed part.
    matrix_.resize(size_, size_);
    matrix_.setFromTriplets(t.begin(), t.end());
    matrix_.makeCompressed();
    base_ = Vector::Map(matrix_.valuePtr(), matrix_.nonZeros());
    for (int r = 0; r < c.outerSize(); ++r) {
      row_start_.push_back(static_cast<int>(slot_.size()));
      for (RowMatrix::InnerIterator p(c, r); p; ++p)
        for (RowMatrix::InnerIterator q(c, r); q; ++q)
          if (p.col() >= q.col()) {
            slot_.push_back(slot_of(p.col(), q.col()));
            product_.push_back(p.value() * q.value());
          }
    }
    row_start_.push_back(static_cast<int>(slot_.size()));
    if (definite())
      llt_.analyze(matrix_);
    else
      ldlt_.analyzePattern(matrix_);
  }

  /// Factors K(D). False when the factorisation fails.
  bool factor(const Vector& d) {
    Vector::Map(matrix_.valuePtr(), matrix_.nonZeros()) = base_;
    double* values = matrix_.valuePtr();
    for (std::size_t r = 0; r + 1 < row_start_.size(); ++r)
      for (int k = row_start_[r]; k < row_start_[r + 1]; ++k) values[slot_[k]] += d[static_cast<Eigen::Index>(r)] * product_[k];
    if (definite()) return llt_.factorize(matrix_);
    ldlt_.factorize(matrix_);
    return ldlt_.info() == Eigen::Success;
  }

  /// Solves the unregularised system with the last factorisation and iterative refinement.
  Vector solve(const Vector& rhs, int refinement_steps) const {
    Vector y = solve_once(rhs);
    const double scale = std::max(1.0, rhs.lpNorm<Eigen::Infinity>());
    for (int step = 0; step < refinement_steps; ++step) {
      const Vector r = rhs - (matrix_.selfadjointView<Eigen::Lower>() * y - regularization_.cwiseProduct(y));
      if (!(r.lpNorm<Eigen::Infinity>() > 1e-14 * scale)) break;
      y += solve_once(r);
    }
    return y;
  }

 private:
  bool definite() const { return me_ == 0; }
  Vector solve_once(const Vector& rhs) const { return definite() ? llt_.solve(rhs) : Vector(ldlt_.solve(rhs)); }

  /// Index into the value array of entry (row, col), row >= col.
  int slot_of(Eigen::Index row, Eigen::Index col) const {
    const int* begin = matrix_.innerIndexPtr() + matrix_.outerIndexPtr()[col];
    const int* end = matrix_.innerIndexPtr() + matrix_.outerIndexPtr()[col + 1];
    return static_cast<int>(std::lower_bound(begin, end, static_cast<int>(row)) - matrix_.innerIndexPtr());
  }

  Eigen::Index n_, me_, size_;
  Eigen::SparseMatrix<double> matrix_;
  Vector base_, regularization_;
  std::vector<int> row_start_, slot_;
  std::vector<double> product_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt_;
  SupernodalCholesky llt_;
};

/// The iterate: x, equality multipliers nu, and per range row the slacks and multipliers of
/// its two sides (zero on an infinite side).
struct Iterate {
  Vector x, nu, s_lo, z_lo, s_hi, z_hi;
};

struct Residuals {
  Vector dual, eq, lo, hi;
  double mu = 0.0;
};

Residuals residuals(const QuadraticProgram& qp, const Ranges& rg, const Iterate& v, double pairs) {
  Residuals r;
  const Vector cx = rg.rows * v.x;
  r.dual = qp.hessian * v.x + qp.gradient - rg.rows.transpose() * (v.z_lo - v.z_hi);
  if (qp.equality.rows() > 0) r.dual += qp.equality.transpose() * v.nu;
  r.eq = qp.equality.rows() > 0 ? Vector(qp.equality * v.x - qp.equality_rhs) : Vector();
  r.lo = (cx - v.s_lo - rg.lo).cwiseProduct(rg.has_lo);
  r.hi = (rg.hi - cx - v.s_hi).cwiseProduct(rg.has_hi);
  r.mu = pairs > 0 ? (v.s_lo.dot(v.z_lo) + v.s_hi.dot(v.z_hi)) / pairs : 0.0;
  return r;
}

/// a ./ b where mask is 1, else 0 (b is positive where mask is 1).
Vector masked_quotient(const Vector& a, const Vector& b, const Vector& mask) {
  Vector out(a.size());
  for (Eigen::Index i = 0; i < a.size(); ++i) out[i] = mask[i] != 0.0 ? a[i] / b[i] : 0.0;
  return out;
}

struct Step {
  Vector x, nu, s_lo, z_lo, s_hi, z_hi;
};

/// One Newton direction for complementarity targets s z = -comp (per side), with K(D) factored.
Step newton_step(const QuadraticProgram& qp, const Ranges& rg, const ReducedKkt& kkt, const Iterate& v,
                 const Residuals& r, const Vector& comp_lo, const Vector& comp_hi, int refinement) {
  const Eigen::Index n = qp.variables(), me = qp.equality.rows();
  const Vector w = masked_quotient(-comp_lo - v.z_lo.cwiseProduct(r.lo), v.s_lo, rg.has_lo) -
                   masked_quotient(-comp_hi - v.z_hi.cwiseProduct(r.hi), v.s_hi, rg.has_hi);
  Vector rhs(n + me);
  rhs.head(n) = -r.dual + rg.rows.transpose() * w;
  if (me > 0) rhs.tail(me) = -r.eq;
  const Vector y = kkt.solve(rhs, refinement);
  Step d;
  d.x = y.head(n);
  d.nu = y.tail(me);
  const Vector cd = rg.rows * d.x;
  d.s_lo = (cd + r.lo).cwiseProduct(rg.has_lo);
  d.s_hi = (r.hi - cd).cwiseProduct(rg.has_hi);
  d.z_lo = masked_quotient(-comp_lo - v.z_lo.cwiseProduct(d.s_lo), v.s_lo, rg.has_lo);
  d.z_hi = masked_quotient(-comp_hi - v.z_hi.cwiseProduct(d.s_hi), v.s_hi, rg.has_hi);
  return d;
}

/// The longest steps in [0, 1] keeping every present slack (primal) and multiplier (dual)
/// non-negative.
std::pair<double, double> max_steps(const Iterate& v, const Step& d, const Ranges& rg) {
  auto limit = [](double a, const Vector& x, const Vector& dx, const Vector& mask) {
    for (Eigen::Index i = 0; i < x.size(); ++i)
      if (mask[i] != 0.0 && dx[i] < 0.0) a = std::min(a, -x[i] / dx[i]);
    return a;
  };
  const double p = limit(limit(1.0, v.s_lo, d.s_lo, rg.has_lo), v.s_hi, d.s_hi, rg.has_hi);
  const double q = limit(limit(1.0, v.z_lo, d.z_lo, rg.has_lo), v.z_hi, d.z_hi, rg.has_hi);
  return {p, q};
}

/// Moves x and the slacks by a_primal, the multipliers by a_dual (one step length for both
/// keeps the dual residual's decrease linear in the step, as a QP needs).
void advance(Iterate& v, const Step& d, double a_primal, double a_dual) {
  v.x += a_primal * d.x;
  v.s_lo += a_primal * d.s_lo, v.s_hi += a_primal * d.s_hi;
  v.nu += a_dual * d.nu;
  v.z_lo += a_dual * d.z_lo, v.z_hi += a_dual * d.z_hi;
}

/// Start: x solves the program without ranges (or is `initial`).
Iterate starting_point(const QuadraticProgram& qp, const Ranges& rg, ReducedKkt& kkt, const Vector* initial,
                       int refinement, double z0) {
  const Eigen::Index n = qp.variables(), me = qp.equality.rows(), m = rg.rows.rows();
  Iterate v;
  v.x = Vector::Zero(n);
  v.nu = Vector::Zero(me);
  if (initial && initial->size() == n) {
    v.x = *initial;
  } else if (kkt.factor(Vector::Zero(m))) {
    Vector rhs(n + me);
    rhs.head(n) = -qp.gradient;
    rhs.tail(me) = qp.equality_rhs;
    const Vector y = kkt.solve(rhs, refinement);
    if (y.allFinite()) v.x = y.head(n), v.nu = y.tail(me);
  }
  // Slacks: of a two-sided range, half its width each (they add up to the width); of a
  // one-sided one, the true one but at least 1. Multipliers z0.
  const Vector cx = rg.rows * v.x;
  v.s_lo = Vector::Zero(m), v.s_hi = Vector::Zero(m);
  v.z_lo = z0 * rg.has_lo, v.z_hi = z0 * rg.has_hi;
  for (Eigen::Index i = 0; i < m; ++i) {
    if (rg.has_lo[i] && rg.has_hi[i]) {
      const double width = std::max(rg.hi[i] - rg.lo[i], 1e-12);
      v.s_lo[i] = v.s_hi[i] = 0.5 * width;
    } else if (rg.has_lo[i]) {
      v.s_lo[i] = std::max(cx[i] - rg.lo[i], 1.0);
    } else {
      v.s_hi[i] = std::max(rg.hi[i] - cx[i], 1.0);
    }
  }
  return v;
}

/// Mehrotra's iteration on `qp`. True with out.x the optimum when it converged; false with
/// out.x the last iterate (or empty) otherwise. out.iterations counts the iterations run.
bool mehrotra(const QuadraticProgram& qp, const SparseInteriorPointOptions& o, const Deadline* deadline,
              const Eigen::VectorXd* initial, QpSolution& out) {
  const Ranges rg = unit_ranges(qp);
  const double h_scale =
      qp.hessian.nonZeros() > 0 ? std::max(1.0, qp.hessian.coeffs().cwiseAbs().maxCoeff()) : 1.0;
  ReducedKkt kkt(qp, rg.rows, o.regularization * h_scale);
  Iterate v = starting_point(qp, rg, kkt, initial, o.refinement_steps,
                             o.initial_multiplier * std::max(1.0, qp.gradient.lpNorm<Eigen::Infinity>()));
  const double pairs = rg.has_lo.sum() + rg.has_hi.sum();
  const double dual_scale = std::max(1.0, qp.gradient.lpNorm<Eigen::Infinity>());
  double primal_scale = 1.0;
  if (qp.equality.rows() > 0) primal_scale = std::max(primal_scale, qp.equality_rhs.lpNorm<Eigen::Infinity>());
  if (rg.rows.rows() > 0)
    primal_scale = std::max({primal_scale, rg.lo.lpNorm<Eigen::Infinity>(), rg.hi.lpNorm<Eigen::Infinity>()});
  for (int it = 0; it < o.max_iterations; ++it) {
    if (deadline) deadline->check("quadratic program");
    const Residuals r = residuals(qp, rg, v, pairs);
    const double primal = std::max({r.eq.size() ? r.eq.lpNorm<Eigen::Infinity>() : 0.0,
                                    r.lo.size() ? r.lo.lpNorm<Eigen::Infinity>() : 0.0,
                                    r.hi.size() ? r.hi.lpNorm<Eigen::Infinity>() : 0.0});
    if (!std::isfinite(primal) || !r.dual.allFinite()) break;
    if (primal <= o.tolerance * primal_scale && r.dual.lpNorm<Eigen::Infinity>() <= o.dual_tolerance * dual_scale &&
        (r.mu <= o.tolerance ||
         (o.gap_tolerance > 0 && r.mu * pairs <= o.gap_tolerance * std::max(1.0, std::abs(qp.objective(v.x)))))) {
      out.x = v.x;
      out.iterations = it;
      return true;
    }
    const Vector d = masked_quotient(v.z_lo, v.s_lo, rg.has_lo) + masked_quotient(v.z_hi, v.s_hi, rg.has_hi);
    if (!kkt.factor(d)) break;
    // Predictor (affine scaling), then Mehrotra's centring and second-order corrector.
    const Vector c_lo = v.s_lo.cwiseProduct(v.z_lo), c_hi = v.s_hi.cwiseProduct(v.z_hi);
    const Step aff = newton_step(qp, rg, kkt, v, r, c_lo, c_hi, 0);
    const auto [p_aff, d_aff] = max_steps(v, aff, rg);
    const double a_aff = std::min(p_aff, d_aff);
    Iterate trial = v;
    advance(trial, aff, a_aff, a_aff);
    const double mu_aff =
        pairs > 0 ? (trial.s_lo.dot(trial.z_lo) + trial.s_hi.dot(trial.z_hi)) / pairs : 0.0;
    const double sigma = r.mu > 0 ? std::pow(std::clamp(mu_aff / r.mu, 0.0, 1.0), 3) : 0.0;
    const Vector k_lo = (c_lo + aff.s_lo.cwiseProduct(aff.z_lo) - Vector::Constant(c_lo.size(), sigma * r.mu))
                            .cwiseProduct(rg.has_lo);
    const Vector k_hi = (c_hi + aff.s_hi.cwiseProduct(aff.z_hi) - Vector::Constant(c_hi.size(), sigma * r.mu))
                            .cwiseProduct(rg.has_hi);
    const Step step = newton_step(qp, rg, kkt, v, r, k_lo, k_hi, o.refinement_steps);
    const auto [p_max, d_max] = max_steps(v, step, rg);
    const double alpha = std::min(1.0, o.step_fraction * std::min(p_max, d_max));
    advance(v, step, alpha, alpha);
    out.iterations = it + 1;
  }
  if (v.x.allFinite()) out.x = v.x;
  return false;
}

}  // namespace

QpSolution solve_qp_sparse_interior_point(const QuadraticProgram& qp, const SparseInteriorPointOptions& o,
                                          const Deadline* deadline, const Eigen::VectorXd* initial) {
  if (deadline) deadline->check("quadratic program");
  QpSolution out;
  if (qp.variables() == 0) return out;
  QpSolution inner;
  Eigen::VectorXd x;
  bool converged = false;
  if (qp.equality.rows() == 0 || !o.eliminate_equalities) {
    converged = mehrotra(qp, o, deadline, initial, inner);
    x = inner.x;
  } else {
    const EliminatedProgram e = eliminate_equalities(qp, o.elimination);
    Eigen::VectorXd y0;
    if (initial && initial->size() == qp.variables()) y0 = e.project(*initial);
    converged = mehrotra(e.reduced, o, deadline, y0.size() ? &y0 : nullptr, inner);
    if (inner.x.size() == e.reduced.variables()) x = e.lift(inner.x);
  }
  if (!converged) {
    QpSolution s = solve_qp(qp, QpOptions{}, deadline, x.size() ? &x : nullptr);
    s.iterations += inner.iterations;
    return s;
  }
  out.x = x;
  out.iterations = inner.iterations;
  out.used_interior_point = true;
  out.objective = qp.objective(x);
  out.max_violation = qp.max_violation(x);
  return out;
}

}  // namespace sketchlift::solve
