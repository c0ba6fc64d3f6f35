// core/solve/equality_elimination.h — a presolve that removes the equality rows of a QP by
// substitution, x = x_p + Z y, block by block, dropping dependent rows on the way (the
// conformity equalities of thesis 4.4.3 couple only the variables of one ring).
#pragma once
#include "core/solve/quadratic_program.h"

namespace sketchlift::solve {

struct EqualityEliminationOptions {
  /// Equality rows linked by shared variables form a block; a block over at most this many
  /// variables is eliminated by a dense SVD, a larger one stays in the reduced program.
  int max_block_variables = 64;
  /// A block's singular values below this times its largest are zero: those combinations
  /// of its rows are dependent, and are dropped when the right-hand side agrees.
  double rank_tolerance = 1e-10;
  /// Dependent rows disagreeing by more than this times max(1, largest |rhs| of the block)
  /// make the program Unsolvable.
  double consistency_tolerance = 1e-8;
};

/// The program in y, with x = particular + basis * y. The basis has orthonormal columns:
/// unit columns for the variables of no eliminated block, the null space of each
/// eliminated block's rows for its variables.
struct EliminatedProgram {
  QuadraticProgram reduced;
  Eigen::SparseMatrix<double> basis;  ///< Z, n x reduced.variables()
  Eigen::VectorXd particular;         ///< x_p, the least-norm solution of the eliminated rows
  int eliminated_rows = 0;            ///< equality rows substituted away
  int dependent_rows = 0;             ///< of those, linear combinations of the others
  /// Smallest kept singular value of an eliminated block relative to the block's largest
  /// (1 when nothing was eliminated): how close the kept rows are to dependent.
  double smallest_relative_singular_value = 1.0;

  Eigen::VectorXd lift(const Eigen::VectorXd& y) const { return particular + basis * y; }
  /// The y whose lift is closest to x (Z' (x - x_p)).
  Eigen::VectorXd project(const Eigen::VectorXd& x) const;
};

/// Eliminates the equality rows of `qp` in blocks (rows sharing variables, found by
/// union-find over the variables). Each block of at most `max_block_variables` variables is
/// decomposed by SVD: its least-norm solution becomes part of x_p and its null space columns
/// of Z; rows in larger blocks stay equalities of the reduced program. Inequality rows become
/// A Z with bounds shifted by A x_p; finite bounds of eliminated variables become inequality
/// rows. Cost O(nnz(H) + nnz(A)) plus O(k^3) per block of k variables. Ours (thesis 4.4.3
/// hands its QP to a QP package). Throws Unsolvable when equalities contradict each other or
/// a fixed variable lies outside its bounds.
/// \pre qp's sizes agree.
EliminatedProgram eliminate_equalities(const QuadraticProgram& qp, const EqualityEliminationOptions& options = {});

}  // namespace sketchlift::solve
