// core/quad/interval_assignment.h — interval counts per curve span, equal across quad sides.
#pragma once
#include <array>
#include <limits>
#include <vector>

#include "core/deadline.h"

namespace sketchlift::quad {

/// "The interval counts of these spans must add up to those of those": one per pair of
/// opposite patch sides (each side a chain of spans; a span may repeat).
struct SumConstraint {
  std::array<std::vector<int>, 2> sides;
};

struct IntervalOptions {
  /// Upper bound on the total increments above the minimum counts, as a multiple of the
  /// sum of the minimum counts (plus 64): the greedy's budget on infeasible systems, and
  /// every count's upper bound in the integer program (Ours).
  double max_growth = 2.0;
  /// w: cost of one interval of mismatch between opposite patch sides (thesis 3.3, w = 1000).
  double mismatch_weight = 1000.0;
  /// A system whose solution leaves some sides unequal by an odd count is solved again with
  /// every mismatch even, so that the mesher can join those sides with a transition patch (a
  /// quad mesh of a disc has an even number of boundary edges; core/quad/transition_patch.h).
  /// Ours; quadrangulate() turns it on when it meshes unequal sides as transition patches.
  /// The greedy does not enforce it.
  bool even_mismatch = false;
  /// Solve the thesis' integer program with CBC; false: the greedy alone (Ours).
  bool use_solver = true;
  /// Wall-clock limit of CBC for the whole network, seconds (Ours): a safety bound only; the
  /// deadline's remaining time applies when smaller. When it stops CBC before the node limit,
  /// assign_intervals() throws DeadlineExceeded instead of returning counts that would depend
  /// on machine load. Default: the deadline alone.
  double solver_seconds = std::numeric_limits<double>::infinity();
  /// Branch-and-bound nodes per connected system of constraints (Ours): the deterministic
  /// bound on CBC's work, what stops it in normal operation; the best assignment found within
  /// it is used.
  int solver_nodes = 500;
};

/// How the counts were found.
enum class IntervalMethod {
  optimal,   ///< every system of constraints solved to optimality by CBC
  limited,   ///< CBC stopped on its node limit, or failed, in some system: there the best
             ///< solution found, or the greedy's counts, are used
  greedy,    ///< the greedy alone (solver off)
};

struct IntervalAssignment {
  std::vector<int> count;     ///< intervals per span, >= its minimum (and >= 1)
  std::vector<int> violated;  ///< indices of constraints whose sides still differ
  IntervalMethod method = IntervalMethod::greedy;
  double cost = 0.0;          ///< interval_cost() of `count`
};

/// The objective the assignment minimises (thesis 3.3, linearised; the weighting is Ours):
///   w * #{k : sides differ}  +  sum_k |sides[0] - sides[1]|  +  sum_s (count_s - m_s) / m_s,
/// with m_s = max(minimum_s, 1). The thesis weights the squared mismatch by w; here w counts
/// the constraints left unequal, because the caller meshes the coarser side of each with its
/// own vertices, so every one costs T-junctions along a whole side whatever the size of its
/// mismatch. The mismatch itself then breaks ties. The last term is the thesis' "minimise the
/// total interval count", per unit of each span's target so that raises go to the spans they
/// distort least (long spans). \pre count.size() == minimum.size(), indices valid.
double interval_cost(const std::vector<int>& minimum, const std::vector<SumConstraint>& constraints,
                     const std::vector<int>& count, double mismatch_weight = 1000.0);

/// Thesis 3.3 (interval assignment): pick an integer count per span, at least `minimum`
/// (length / edge length), such that both sides of every constraint sum to the same count,
/// keeping counts small: the mixed-integer program of interval_cost() (counts integer in
/// [m_s, upper]; per constraint two non-negative slacks and a binary "unequal" that bounds
/// them), solved by CBC per connected system of constraints, started from the greedy below so
/// it is never worse than it.
/// Greedy (the fallback when the solver is off or CBC fails):
/// (1) union-find over constraints whose sides are single spans (those must be equal; the
/// class takes the largest minimum), then (2) raise, on the smaller side of each unequal
/// constraint, the span class sampled coarsest (largest length/count) among those whose
/// raise grows that side, until no constraint changes or the growth budget runs out; then
/// the constraints still unequal are dropped and the greedy restarts from the minimums (up
/// to 4 rounds). Constraints that remain unequal (e.g. a = a + b) are reported in
/// `violated`; the caller meshes those sides with the larger count and reports T-junctions.
/// `length` (same size as `minimum`) ranks spans for the greedy's raises. Deterministic: CBC
/// stops on its node limit; throws DeadlineExceeded when the deadline or `solver_seconds`
/// runs out first (a deadline event, never silently different counts).
IntervalAssignment assign_intervals(const std::vector<int>& minimum,
                                    const std::vector<double>& length,
                                    const std::vector<SumConstraint>& constraints,
                                    const IntervalOptions& options, const Deadline& deadline);

}  // namespace sketchlift::quad
