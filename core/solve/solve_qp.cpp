// solve_qp: a direct KKT solve for equality-only programs, Ipopt's interior point otherwise.
// The only translation unit that includes Ipopt.
#include <Eigen/SparseLU>
#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "core/deadline.h"
#include "core/errors.h"
#include "core/solve/quadratic_program.h"

namespace sketchlift::solve {
namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr double kIpoptInfinity = 1e19;

double ipopt_bound(double v) {
  if (v == std::numeric_limits<double>::infinity()) return kIpoptInfinity;
  if (v == -std::numeric_limits<double>::infinity()) return -kIpoptInfinity;
  return v;
}

bool has_bounds(const QuadraticProgram& qp) {
  if (qp.lower.size() == 0) return false;
  for (Eigen::Index i = 0; i < qp.lower.size(); ++i)
    if (std::isfinite(qp.lower[i]) || std::isfinite(qp.upper[i])) return true;
  return false;
}

/// [H E'; E 0] [x; l] = [-g; e], solved by sparse LU. Empty when singular.
std::optional<Eigen::VectorXd> solve_kkt(const QuadraticProgram& qp) {
  const Eigen::Index n = qp.variables(), m = qp.equality.rows();
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(qp.hessian.nonZeros() + 2 * qp.equality.nonZeros()));
  for (int k = 0; k < qp.hessian.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(qp.hessian, k); it; ++it)
      t.emplace_back(it.row(), it.col(), it.value());
  for (int k = 0; k < qp.equality.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(qp.equality, k); it; ++it) {
      t.emplace_back(n + it.row(), it.col(), it.value());
      t.emplace_back(it.col(), n + it.row(), it.value());
    }
  Eigen::SparseMatrix<double> kkt(n + m, n + m);
  kkt.setFromTriplets(t.begin(), t.end());
  kkt.makeCompressed();
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(kkt);
  if (lu.info() != Eigen::Success) return std::nullopt;
  Eigen::VectorXd rhs(n + m);
  rhs << -qp.gradient, qp.equality_rhs;
  Eigen::VectorXd sol = lu.solve(rhs);
  if (lu.info() != Eigen::Success || !sol.allFinite()) return std::nullopt;
  // A singular system can factor "successfully" into garbage: accept only a true solution.
  const double residual = (kkt * sol - rhs).norm();
  if (!(residual <= 1e-8 * std::max(1.0, rhs.norm()))) return std::nullopt;
  return Eigen::VectorXd(sol.head(n));
}

/// The QP as Ipopt's TNLP: constraints g = [E; A] x, constant Jacobian and Hessian.
class QpTnlp : public Ipopt::TNLP {
 public:
  QpTnlp(const QuadraticProgram& qp, const Deadline* deadline, const Eigen::VectorXd* initial)
      : qp_(qp), deadline_(deadline), initial_(initial) {
    stacked_ = Eigen::SparseMatrix<double, Eigen::RowMajor>(qp.equality.rows() + qp.inequality.rows(),
                                                            qp.variables());
    std::vector<Eigen::Triplet<double>> t;
    for (int k = 0; k < qp.equality.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(qp.equality, k); it; ++it)
        t.emplace_back(it.row(), it.col(), it.value());
    for (int k = 0; k < qp.inequality.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(qp.inequality, k); it; ++it)
        t.emplace_back(qp.equality.rows() + it.row(), it.col(), it.value());
    stacked_.setFromTriplets(t.begin(), t.end());
    stacked_.makeCompressed();
    Eigen::SparseMatrix<double> lower_h = qp.hessian.triangularView<Eigen::Lower>();
    lower_h.makeCompressed();
    lower_hessian_ = lower_h;
  }

  Eigen::VectorXd x;
  Ipopt::SolverReturn status = Ipopt::UNASSIGNED;
  bool cancelled = false;
  int iterations = 0;

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = qp_.variables();
    m = static_cast<Index>(stacked_.rows());
    nnz_jac_g = static_cast<Index>(stacked_.nonZeros());
    nnz_h_lag = static_cast<Index>(lower_hessian_.nonZeros());
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    const bool bounded = qp_.lower.size() == n;
    for (Index i = 0; i < n; ++i) {
      x_l[i] = bounded ? ipopt_bound(qp_.lower[i]) : -kIpoptInfinity;
      x_u[i] = bounded ? ipopt_bound(qp_.upper[i]) : kIpoptInfinity;
    }
    const Index me = static_cast<Index>(qp_.equality.rows());
    for (Index r = 0; r < me; ++r) g_l[r] = g_u[r] = qp_.equality_rhs[r];
    for (Index r = me; r < m; ++r) {
      g_l[r] = ipopt_bound(qp_.inequality_lower[r - me]);
      g_u[r] = ipopt_bound(qp_.inequality_upper[r - me]);
    }
    return true;
  }

  bool get_starting_point(Index n, bool, Number* x0, bool, Number*, Number*, Index, bool,
                          Number*) override {
    for (Index i = 0; i < n; ++i) x0[i] = initial_ ? (*initial_)[i] : 0.0;
    return true;
  }

  bool eval_f(Index n, const Number* x0, bool, Number& value) override {
    value = qp_.objective(Eigen::Map<const Eigen::VectorXd>(x0, n));
    return true;
  }

  bool eval_grad_f(Index n, const Number* x0, bool, Number* grad) override {
    Eigen::Map<Eigen::VectorXd>(grad, n) =
        qp_.hessian * Eigen::Map<const Eigen::VectorXd>(x0, n) + qp_.gradient;
    return true;
  }

  bool eval_g(Index n, const Number* x0, bool, Index m, Number* g) override {
    if (m > 0) Eigen::Map<Eigen::VectorXd>(g, m) = stacked_ * Eigen::Map<const Eigen::VectorXd>(x0, n);
    return true;
  }

  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index* rows, Index* cols,
                  Number* values) override {
    Index k = 0;
    for (int r = 0; r < stacked_.outerSize(); ++r)
      for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(stacked_, r); it; ++it, ++k) {
        if (values) values[k] = it.value();
        else { rows[k] = static_cast<Index>(it.row()); cols[k] = static_cast<Index>(it.col()); }
      }
    return true;
  }

  bool eval_h(Index, const Number*, bool, Number obj_factor, Index, const Number*, bool, Index,
              Index* rows, Index* cols, Number* values) override {
    Index k = 0;
    for (int c = 0; c < lower_hessian_.outerSize(); ++c)
      for (Eigen::SparseMatrix<double>::InnerIterator it(lower_hessian_, c); it; ++it, ++k) {
        if (values) values[k] = obj_factor * it.value();
        else { rows[k] = static_cast<Index>(it.row()); cols[k] = static_cast<Index>(it.col()); }
      }
    return true;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number,
                             Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations = iter;
    if (deadline_ && deadline_->expired()) {
      cancelled = true;
      return false;
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn s, Index n, const Number* x0, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    status = s;
    x = Eigen::Map<const Eigen::VectorXd>(x0, n);
  }

 private:
  const QuadraticProgram& qp_;
  const Deadline* deadline_;
  const Eigen::VectorXd* initial_;
  Eigen::SparseMatrix<double, Eigen::RowMajor> stacked_;
  Eigen::SparseMatrix<double> lower_hessian_;
};

QpSolution solve_interior_point(const QuadraticProgram& qp, const QpOptions& options,
                                const Deadline* deadline, const Eigen::VectorXd* initial) {
  Ipopt::SmartPtr<QpTnlp> tnlp = new QpTnlp(qp, deadline, initial);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("tol", options.tolerance);
  app->Options()->SetIntegerValue("max_iter", options.max_iterations);
  app->Options()->SetStringValue("hessian_constant", "yes");
  app->Options()->SetStringValue("jac_c_constant", "yes");
  app->Options()->SetStringValue("jac_d_constant", "yes");
  app->Options()->SetStringValue("mehrotra_algorithm", "yes");
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  if (app->Initialize() != Ipopt::Solve_Succeeded)
    throw Unsolvable("", "the QP solver (Ipopt) failed to initialise");
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(tnlp));
  if (tnlp->cancelled || (deadline && deadline->expired())) {
    if (deadline) deadline->check("quadratic program");
    throw DeadlineExceeded("the quadratic program ran out of time");
  }
  const bool ok = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  if (!ok || tnlp->x.size() != qp.variables() || !tnlp->x.allFinite()) {
    const char* why = status == Ipopt::Infeasible_Problem_Detected
                          ? "its constraints cannot all hold (infeasible)"
                          : "the interior-point solver did not converge";
    throw Unsolvable("", std::string("quadratic program: ") + why + " (Ipopt status " +
                             std::to_string(static_cast<int>(status)) + ")");
  }
  QpSolution out;
  out.x = tnlp->x;
  out.iterations = tnlp->iterations;
  out.used_interior_point = true;
  return out;
}

void check_sizes(const QuadraticProgram& qp) {
  const Eigen::Index n = qp.variables();
  const bool ok = qp.hessian.rows() == n && qp.hessian.cols() == n &&
                  qp.equality.cols() == (qp.equality.rows() ? n : qp.equality.cols()) &&
                  qp.equality.rows() == qp.equality_rhs.size() &&
                  qp.inequality.rows() == qp.inequality_lower.size() &&
                  qp.inequality.rows() == qp.inequality_upper.size() &&
                  qp.lower.size() == qp.upper.size() && (qp.lower.size() == 0 || qp.lower.size() == n);
  if (!ok) throw InvalidInput("", "quadratic program: inconsistent sizes");
}

}  // namespace

QpSolution solve_qp(const QuadraticProgram& qp, const QpOptions& options,
                    const Deadline* deadline, const Eigen::VectorXd* initial) {
  check_sizes(qp);
  if (deadline) deadline->check("quadratic program");
  QpSolution out;
  if (qp.variables() == 0) return out;
  std::optional<Eigen::VectorXd> direct;
  if (qp.inequality.rows() == 0 && !has_bounds(qp)) direct = solve_kkt(qp);
  if (direct) {
    out.x = *direct;
  } else {
    out = solve_interior_point(qp, options, deadline, initial);
  }
  out.objective = qp.objective(out.x);
  out.max_violation = qp.max_violation(out.x);
  return out;
}

}  // namespace sketchlift::solve
