// QpBuilder and the QP's own checks; the solvers are in solve_qp.cpp.
#include "core/solve/quadratic_program.h"

#include <algorithm>
#include <cmath>

#include "core/solve/bounds.h"

namespace sketchlift::solve {
namespace {

Eigen::SparseMatrix<double> from_triplets(int rows, int cols,
                                          const std::vector<Eigen::Triplet<double>>& t) {
  Eigen::SparseMatrix<double> m(rows, cols);
  m.setFromTriplets(t.begin(), t.end());
  m.makeCompressed();
  return m;
}

}  // namespace

double QuadraticProgram::objective(const Eigen::VectorXd& x) const {
  return 0.5 * x.dot(hessian * x) + gradient.dot(x) + constant;
}

double QuadraticProgram::max_violation(const Eigen::VectorXd& x) const {
  double v = 0.0;
  if (equality.rows() > 0) v = std::max(v, (equality * x - equality_rhs).lpNorm<Eigen::Infinity>());
  if (inequality.rows() > 0) {
    const Eigen::VectorXd ax = inequality * x;
    for (Eigen::Index i = 0; i < ax.size(); ++i)
      v = std::max(v, range_violation(ax[i], inequality_lower[i], inequality_upper[i]));
  }
  if (lower.size() == x.size())
    for (Eigen::Index i = 0; i < x.size(); ++i)
      v = std::max(v, range_violation(x[i], lower[i], upper[i]));
  return v;
}

QpBuilder::QpBuilder(int variables)
    : n_(variables),
      gradient_(Eigen::VectorXd::Zero(variables)),
      lower_(Eigen::VectorXd::Constant(variables, -std::numeric_limits<double>::infinity())),
      upper_(Eigen::VectorXd::Constant(variables, std::numeric_limits<double>::infinity())) {}

void QpBuilder::add_squared(const LinearTerms& terms, double rhs, double weight) {
  if (weight == 0.0) return;
  // w (a.x - b)^2 = 0.5 x' (2w a a') x - 2 w b a.x + w b^2; the row a joins J, 2w joins W.
  const int row = static_cast<int>(residual_weights_.size());
  for (const auto& [i, ai] : terms) {
    residuals_.emplace_back(row, i, ai);
    gradient_[i] -= 2.0 * weight * rhs * ai;
  }
  residual_weights_.push_back(2.0 * weight);
  constant_ += weight * rhs * rhs;
}

void QpBuilder::add_linear(const LinearTerms& terms) {
  for (const auto& [i, ai] : terms) gradient_[i] += ai;
}

void QpBuilder::add_equality(const LinearTerms& terms, double rhs) {
  const int row = static_cast<int>(equality_rhs_.size());
  for (const auto& [i, ai] : terms) equality_.emplace_back(row, i, ai);
  equality_rhs_.push_back(rhs);
}

void QpBuilder::add_inequality(const LinearTerms& terms, double lower, double upper) {
  const int row = static_cast<int>(inequality_lower_.size());
  for (const auto& [i, ai] : terms) inequality_.emplace_back(row, i, ai);
  inequality_lower_.push_back(lower);
  inequality_upper_.push_back(upper);
}

void QpBuilder::set_bounds(int index, double lower, double upper) {
  lower_[index] = lower;
  upper_[index] = upper;
  bounded_ = true;
}

QuadraticProgram QpBuilder::build() const {
  QuadraticProgram qp;
  const Eigen::SparseMatrix<double> j =
      from_triplets(static_cast<int>(residual_weights_.size()), n_, residuals_);
  const Eigen::SparseMatrix<double> jt = j.transpose();
  qp.hessian = jt * (to_vector(residual_weights_).asDiagonal() * j);
  qp.hessian.makeCompressed();
  qp.gradient = gradient_;
  qp.constant = constant_;
  qp.equality = from_triplets(static_cast<int>(equality_rhs_.size()), n_, equality_);
  qp.equality_rhs = to_vector(equality_rhs_);
  qp.inequality = from_triplets(static_cast<int>(inequality_lower_.size()), n_, inequality_);
  qp.inequality_lower = to_vector(inequality_lower_);
  qp.inequality_upper = to_vector(inequality_upper_);
  if (bounded_) {
    qp.lower = lower_;
    qp.upper = upper_;
  }
  return qp;
}

}  // namespace sketchlift::solve
