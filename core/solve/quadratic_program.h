// core/solve/quadratic_program.h — convex quadratic programs with linear equality and
// inequality constraints, the one interface canvas surfacing (thesis 4.4.1, 4.4.3) and the
// gesture 3D pose (5.7) solve through. Only core/solve/*.cpp talks to Ipopt.
#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <limits>
#include <utility>
#include <vector>

namespace sketchlift {
class Deadline;
}

namespace sketchlift::solve {

/// minimise 0.5 x'Hx + g'x + constant
/// subject to  E x = e,  lo <= A x <= hi,  lower <= x <= upper.
/// Infinite entries of lo/hi/lower/upper mean "no bound". Empty `lower`/`upper` mean unbounded.
struct QuadraticProgram {
  Eigen::SparseMatrix<double> hessian;      ///< n x n, symmetric, full storage, positive semidefinite
  Eigen::VectorXd gradient;                 ///< n
  double constant = 0.0;
  Eigen::SparseMatrix<double> equality;     ///< m_e x n
  Eigen::VectorXd equality_rhs;             ///< m_e
  Eigen::SparseMatrix<double> inequality;   ///< m_i x n
  Eigen::VectorXd inequality_lower;         ///< m_i (may be -inf)
  Eigen::VectorXd inequality_upper;         ///< m_i (may be +inf)
  Eigen::VectorXd lower, upper;             ///< n each, or both empty

  int variables() const { return static_cast<int>(gradient.size()); }
  double objective(const Eigen::VectorXd& x) const;
  /// Largest violation of any constraint or bound at x (0 when feasible).
  double max_violation(const Eigen::VectorXd& x) const;
};

/// One sparse linear form: sum of coefficient * x[index].
using LinearTerms = std::vector<std::pair<int, double>>;

/// Accumulates a QuadraticProgram from weighted squared linear residuals and linear
/// constraints, the form every energy of thesis chapters 4 and 5 takes. Cost O(terms).
class QpBuilder {
 public:
  explicit QpBuilder(int variables);

  int variables() const { return n_; }
  /// Adds weight * (terms . x - rhs)^2 to the objective. \pre weight >= 0.
  void add_squared(const LinearTerms& terms, double rhs = 0.0, double weight = 1.0);
  /// Adds terms . x to the objective (a linear term).
  void add_linear(const LinearTerms& terms);
  /// terms . x == rhs.
  void add_equality(const LinearTerms& terms, double rhs);
  /// lower <= terms . x <= upper (either may be infinite).
  void add_inequality(const LinearTerms& terms, double lower,
                      double upper = std::numeric_limits<double>::infinity());
  /// lower <= x[index] <= upper.
  void set_bounds(int index, double lower, double upper);

  QuadraticProgram build() const;

 private:
  int n_;
  /// The squared residuals as rows of a sparse Jacobian J with weights W: H = J' W J,
  /// formed once by build() (a residual of k terms stores k entries, not k^2).
  std::vector<Eigen::Triplet<double>> residuals_;
  std::vector<double> residual_weights_;
  Eigen::VectorXd gradient_;
  double constant_ = 0.0;
  std::vector<Eigen::Triplet<double>> equality_;
  std::vector<double> equality_rhs_;
  std::vector<Eigen::Triplet<double>> inequality_;
  std::vector<double> inequality_lower_, inequality_upper_;
  Eigen::VectorXd lower_, upper_;
  bool bounded_ = false;
};

struct QpOptions {
  double tolerance = 1e-8;     ///< Ipopt's relative convergence tolerance
  int max_iterations = 500;    ///< interior-point iterations before giving up
};

struct QpSolution {
  Eigen::VectorXd x;
  double objective = 0.0;
  double max_violation = 0.0;  ///< of the returned x, over every constraint and bound
  int iterations = 0;          ///< 0 for the direct KKT solve
  bool used_interior_point = false;  ///< false: equality-only, solved directly
};

/// Solves `qp`. Without inequalities or bounds, the KKT system is solved directly (sparse
/// LDLT / LU), which is exact and cheap; otherwise Ipopt's interior-point method runs with
/// constant Hessian and Jacobians. `initial` (size n) is a starting point for Ipopt.
/// Checks `deadline` every iteration. Throws Unsolvable when the program is infeasible or
/// the solver fails, DeadlineExceeded when the deadline runs out.
/// \pre qp's sizes agree; hessian symmetric positive semidefinite.
QpSolution solve_qp(const QuadraticProgram& qp, const QpOptions& options = {},
                    const Deadline* deadline = nullptr,
                    const Eigen::VectorXd* initial = nullptr);

}  // namespace sketchlift::solve
