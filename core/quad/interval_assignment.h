// core/quad/interval_assignment.h — interval counts per curve span, equal across quad sides.
#pragma once
#include <array>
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
  /// sum of the minimum counts (plus 64). Stops diverging greedy raises on infeasible systems.
  double max_growth = 2.0;
};

struct IntervalAssignment {
  std::vector<int> count;     ///< intervals per span, >= its minimum (and >= 1)
  std::vector<int> violated;  ///< indices of constraints whose sides still differ
};

/// Thesis 3.3 (interval assignment): pick an integer count per span, at least `minimum`
/// (length / edge length), such that both sides of every constraint sum to the same count,
/// keeping counts small. The thesis solves a mixed-integer QP with CPLEX; we use:
/// (1) union-find over constraints whose sides are single spans (those must be equal; the
/// class takes the largest minimum), then (2) a deterministic greedy that raises, on the
/// smaller side of each unequal constraint, the span class sampled coarsest (largest
/// length/count) among those whose raise actually grows that side, until no constraint
/// changes or the growth budget runs out. If it runs out, the constraints still unequal are
/// dropped and the greedy restarts from the minimums (up to 4 rounds), so one infeasible
/// loop does not inflate every count. Constraints that remain unequal (no class can help,
/// e.g. a = a + b, or dropped) are reported in `violated`; the caller then
/// meshes those sides with the larger count and reports T-junctions.
/// `length` (same size as `minimum`) ranks spans for raising. Checks `deadline`.
IntervalAssignment assign_intervals(const std::vector<int>& minimum,
                                    const std::vector<double>& length,
                                    const std::vector<SumConstraint>& constraints,
                                    const IntervalOptions& options, const Deadline& deadline);

}  // namespace sketchlift::quad
