// core/solve/supernodal_cholesky.h — sparse Cholesky A = L L' by the supernodal multifrontal
// method over a fill-reducing ordering: the symbolic analysis is done once per pattern,
// each factorisation works on dense fronts (the reduced KKT matrix of the surfacing QP,
// thesis 4.4.3, is factored every interior-point iteration).
#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

namespace sketchlift::solve {

/// L L' of a symmetric positive definite sparse matrix given by its lower triangle. The
/// columns are ordered by approximate minimum degree (Eigen's AMD); the elimination tree's
/// chains of columns with nested structure (fundamental supernodes) are merged into their
/// parent while the explicit zeros stay few (relaxed supernodes, CHOLMOD's thresholds:
/// up to 4 columns always, 16 below 80% zeros, 48 below 10%), and each supernode is
/// factored as a dense front: a dense Cholesky of its diagonal block, a triangular solve
/// for the rows below it and a symmetric rank update passed on to the parent
/// (extend-add). Ours (the thesis hands its QPs to a QP package).
class SupernodalCholesky {
 public:
  /// Orders the columns of `lower` (square, column-major, lower triangle with the diagonal)
  /// and computes the supernodes and the structure of L. Values are ignored.
  void analyze(const Eigen::SparseMatrix<double>& lower);
  /// Factors a matrix with the pattern given to analyze(). False when it is not positive
  /// definite (a pivot <= 0 or not finite).
  bool factorize(const Eigen::SparseMatrix<double>& lower);
  /// x with A x = b, from the last successful factorize().
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;

  int supernodes() const { return static_cast<int>(start_.size()) - 1; }
  /// Entries of L's lower triangle (diagonal included) as stored: the structural nonzeros
  /// plus the explicit zeros of merged supernodes.
  long long factor_nonzeros() const;
  /// Entries of L's lower triangle that the elimination can make nonzero (its structure).
  long long structural_nonzeros() const { return structural_nonzeros_; }

 private:
  int n_ = 0;
  long long structural_nonzeros_ = 0;
  std::vector<int> perm_;        ///< perm_[i]: position of column i of A in the ordering
  std::vector<int> source_;      ///< per entry of the permuted lower triangle: A's value index
  Eigen::SparseMatrix<double> permuted_;  ///< P A P', lower triangle
  std::vector<int> start_;       ///< supernode s has columns [start_[s], start_[s + 1])
  std::vector<int> parent_;      ///< supernode parent in the elimination tree, or -1
  std::vector<int> rows_begin_;  ///< supernode s: rows_[rows_begin_[s] .. rows_begin_[s + 1])
  std::vector<int> rows_;        ///< sorted; the supernode's own columns come first
  std::vector<long long> panel_begin_;  ///< dense column-major |rows| x width panel of L
  Eigen::VectorXd panels_;
  std::vector<std::vector<int>> children_;
  std::vector<int> order_;                 ///< supernodes in postorder
  std::vector<std::size_t> update_offset_; ///< where each supernode's update lies on stack_
  Eigen::VectorXd stack_, front_;          ///< workspaces of factorize()
};

}  // namespace sketchlift::solve
