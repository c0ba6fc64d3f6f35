// core/solve/sparse_interior_point.h — Mehrotra's predictor-corrector interior-point method
// for convex QPs, over one sparse LDLT pattern that is analysed once (thesis 4.4.3's
// surfacing QP: ~24k variables, ~12k profile-slope ranges, a few of them binding).
#pragma once
#include "core/solve/equality_elimination.h"
#include "core/solve/quadratic_program.h"

namespace sketchlift::solve {

struct SparseInteriorPointOptions {
  /// Converged when the primal residual (relative to the largest right-hand side) and the
  /// mean complementarity are below `tolerance`, and the dual residual (relative to the
  /// largest gradient entry) below `dual_tolerance`; or, when gap_tolerance > 0, the
  /// residuals are that small and the duality gap (the sum of slack times multiplier, an
  /// upper bound on the distance to the optimal objective) is below gap_tolerance times
  /// max(1, |objective|), whatever the mean complementarity.
  double tolerance = 1e-9;
  double dual_tolerance = 1e-7;
  double gap_tolerance = 0.0;
  /// Iterations before the program is handed to solve_qp (Ipopt), started at the last iterate.
  int max_iterations = 60;
  /// Quasi-definite regularisation of the reduced KKT matrix (primal +delta, dual -delta,
  /// relative to the largest Hessian entry), removed again by iterative refinement; it
  /// makes LDLT without pivoting stable for any ordering.
  double regularization = 1e-10;
  int refinement_steps = 1;
  /// Every multiplier starts at this times the largest gradient entry (slacks start in the
  /// middle of their ranges). Binding ranges of the surfacing QP carry multipliers of that
  /// order; starting at 1 took 35-80 iterations instead of 25-35 there.
  double initial_multiplier = 100.0;
  double step_fraction = 0.99;  ///< of the longest step that keeps slacks and multipliers positive
  /// Substitute the equality rows away first (equality_elimination.h), block by block.
  bool eliminate_equalities = true;
  EqualityEliminationOptions elimination;
};

/// Solves `qp` (the same program as solve_qp) by Mehrotra's predictor-corrector method.
/// The equality rows are first substituted away block by block (equality_elimination.h).
/// Kept as rows of the regularised KKT matrix, nearly dependent equalities (the two
/// conformity rows of a ring whose axis lies almost in the view plane, relative singular
/// value 3e-7 on the CesiumMan bind pose) give its equality block eigenvalues far below the
/// regularisation, and each regularised solve then removes only a few percent of the
/// equality residual. Each range row lo <= c.x <= hi (inequalities and finite variable
/// bounds) gets a slack and a multiplier per finite side; these are eliminated, leaving the
/// reduced KKT system [H + C'DC  E'; E  0] (D diagonal, > 0; E the equality rows left, none
/// for the surfacing QP) whose pattern is H's plus C'C's: its fill-reducing ordering and
/// symbolic factorisation are computed once, and every iteration costs one numeric
/// factorisation (supernodal Cholesky without E, simplicial LDLT with it) and two solves. The interior-point iteration count does not depend on how many ranges bind,
/// and nearly parallel ranges (degenerate, as where two neighbours' slope ranges meet at a
/// vertex's ideal position) do not trouble it. Ours (the thesis hands its QPs to a QP
/// package). Falls back to solve_qp on the original program when it does not converge.
/// Checks `deadline` every iteration. Throws Unsolvable (infeasible ranges, contradicting
/// equalities, solver failure), DeadlineExceeded.
/// \pre qp.hessian positive semidefinite; equality rows in blocks over more than
/// options.elimination.max_block_variables variables linearly independent.
QpSolution solve_qp_sparse_interior_point(const QuadraticProgram& qp,
                                          const SparseInteriorPointOptions& options = {},
                                          const Deadline* deadline = nullptr,
                                          const Eigen::VectorXd* initial = nullptr);

}  // namespace sketchlift::solve
