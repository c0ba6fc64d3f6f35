// core/solve/integer_program.h — mixed-integer linear programs, the interface interval
// assignment (thesis 3.3) solves through. Only core/solve/integer_program.cpp talks to CBC.
#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <limits>
#include <vector>

#include "core/solve/quadratic_program.h"  // LinearTerms

namespace sketchlift {
class Deadline;
}

namespace sketchlift::solve {

/// minimise  cost'x
/// subject to  row_lower <= A x <= row_upper,  lower <= x <= upper,
///             x[j] integer wherever integer[j] is set.
/// Infinite entries of row_lower/row_upper/lower/upper mean "no bound".
struct IntegerProgram {
  Eigen::VectorXd cost;                  ///< n
  Eigen::VectorXd lower, upper;          ///< n each
  std::vector<char> integer;             ///< n: 1 = integer variable, 0 = continuous
  Eigen::SparseMatrix<double> rows;      ///< m x n
  Eigen::VectorXd row_lower, row_upper;  ///< m each

  int variables() const { return static_cast<int>(cost.size()); }
  double objective(const Eigen::VectorXd& x) const { return cost.dot(x); }
  /// Largest violation at x of any row, bound or integrality (0 when feasible).
  double max_violation(const Eigen::VectorXd& x) const;
};

/// Accumulates an IntegerProgram one variable and one row at a time. Cost O(terms).
class IpBuilder {
 public:
  /// A new variable with bounds and objective coefficient; returns its index.
  int add_variable(double lower, double upper, double cost, bool integer);
  /// lower <= terms . x <= upper (either may be infinite).
  void add_row(const LinearTerms& terms, double lower, double upper);
  void add_equality(const LinearTerms& terms, double rhs) { add_row(terms, rhs, rhs); }

  int variables() const { return static_cast<int>(cost_.size()); }
  IntegerProgram build() const;

 private:
  std::vector<double> cost_, lower_, upper_;
  std::vector<char> integer_;
  std::vector<Eigen::Triplet<double>> rows_;
  std::vector<double> row_lower_, row_upper_;
};

struct IpOptions {
  /// Wall-clock limit for the branch and bound (Ours). The smaller of this and the
  /// deadline's remaining time applies. When it fires the best solution found is returned
  /// (`feasible`, `out_of_time` set), so the answer then depends on machine speed.
  double max_seconds = std::numeric_limits<double>::infinity();
  /// Branch-and-bound node limit (Ours): a deterministic bound on the work.
  int max_nodes = 100000;
  /// Stop once the incumbent is proven within this absolute gap of the optimum. CBC's default
  /// (1e-10 relative) would prove optimality; a gap below the smallest cost step is exact.
  double absolute_gap = 1e-6;
};

enum class IpStatus {
  optimal,   ///< proven optimal (within absolute_gap)
  feasible,  ///< a limit stopped the search; x is the best solution found
};

struct IpSolution {
  Eigen::VectorXd x;          ///< integer variables rounded to integers exactly
  double objective = 0.0;     ///< cost'x
  double max_violation = 0.0; ///< of x, over rows, bounds and integrality
  IpStatus status = IpStatus::optimal;
  int nodes = 0;              ///< branch-and-bound nodes explored
  bool out_of_time = false;   ///< the wall-clock limit stopped the search (not the node limit)
};

/// Solves `ip` with CBC (COIN-OR branch and cut over Clp; probing, Gomory, knapsack-cover,
/// mixed-integer-rounding and clique cuts at the root, rounding heuristic, no strong
/// branching: small programs, many calls). `start` (size n), when given and feasible, is the
/// first incumbent, so the result is never worse than it. Single-threaded; the same program
/// gives the same answer unless the time limit fires.
/// Throws Unsolvable when the program is infeasible or unbounded or CBC fails,
/// DeadlineExceeded when the time runs out before any feasible solution is known.
/// \pre ip's sizes agree; lower <= upper.
IpSolution solve_ip(const IntegerProgram& ip, const IpOptions& options = {},
                    const Deadline* deadline = nullptr, const Eigen::VectorXd* start = nullptr);

}  // namespace sketchlift::solve
