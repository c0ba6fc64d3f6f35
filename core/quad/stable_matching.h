// core/quad/stable_matching.h — Irving's stable roommates matching of boundary segments.
#pragma once
#include <Eigen/Core>
#include <optional>
#include <vector>

namespace sketchlift::quad {

/// Result of pairing n segments so that no two prefer each other to their partners.
struct StableMatching {
  std::vector<int> partner;          ///< partner[i] = j, or -1 for the one left out when n is odd
  std::optional<std::vector<int>> odd_party;  ///< set when no stable matching exists (thesis 3.2.1)
};

struct StableMatchingOptions {
  /// Costs closer than this are ties (thesis 3.2.1: an odd party is "an odd-length cycle of
  /// segments with equal pairwise costs"). A tie is broken in favour of the segment that
  /// follows sooner along the loop ((j - i) mod n smaller), which is rotation-symmetric, so a
  /// symmetric configuration such as an equilateral triangle shows up as an odd party instead
  /// of being decided arbitrarily by index. Ours; see docs/design/quad_general.md.
  double tie_tolerance = 1e-9;
  /// Break ties by loop order (above). false: by index, which orders all pairs consistently,
  /// so a symmetric cost matrix then always has a stable matching (no odd party).
  bool cyclic_ties = true;
};

/// Irving's stable-roommates algorithm on a symmetric n-by-n cost matrix (lower is preferred).
/// Thesis section 3.2.1, "Stable matching of segment pairs". O(n^2).
/// Phase 1 proposals leave out a participant whose list runs empty (the one left out when n
/// is odd); phase 2 eliminates rotations and stops at an odd party (odd k, p_i = q_{i+(k+1)/2}),
/// returning its members in `odd_party` and the partners found so far (others -1).
/// \pre cost is square and symmetric; the diagonal is ignored. Deterministic.
StableMatching stable_matching(const Eigen::MatrixXd& cost, const StableMatchingOptions& options = {});

/// The same algorithm on explicit preference lists: preferences[i] lists the other
/// participants, most preferred first (every other participant exactly once).
/// Throws InvalidInput("/preferences/<i>") when a list is not such a permutation.
StableMatching stable_matching(const std::vector<std::vector<int>>& preferences);

/// Average squared cost of the matched pairs, cost(M, sigma) of thesis 3.2.1:
/// sum over ordered matched pairs of c_ij^2 divided by 2 * floor(n / 2). 0 for n < 2.
double matching_cost_squared_mean(const Eigen::MatrixXd& cost, const std::vector<int>& partner);

/// Plain mean of c_ij over matched pairs (what the API reports as matching_cost); 0 when none.
double matching_cost_mean(const Eigen::MatrixXd& cost, const std::vector<int>& partner);

/// Largest c_ij over matched pairs (the "worst match" of thesis 3.2.1); 0 when none.
double matching_cost_worst(const Eigen::MatrixXd& cost, const std::vector<int>& partner);

}  // namespace sketchlift::quad
