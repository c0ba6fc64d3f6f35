// core/gesture/refine_embedding.h — continuous 2D refinement of the discrete embedding
// (thesis 5.6): a local random walk per joint that lowers E_match (eq. 5.4) while keeping
// the joint on the same side of every contour and the bones consistent.
#pragma once
#include <cstdint>

#include "core/gesture/tree_embedding.h"

namespace sketchlift {
class Deadline;
}

namespace sketchlift::gesture {

struct RefineOptions {
  int rounds = 3;             ///< sweeps over all joints. Ours.
  int tries = 10;             ///< random moves tried per joint per sweep. Ours.
  double step_fraction = 0.5; ///< move standard deviation, as a fraction of epsilon. Ours.
  std::uint32_t seed = 1;     ///< fixed seed: same request, same answer (API.md)
};

/// Moves each joint of `e` in turn (parents first) by Gaussian steps, keeping a move when
/// E_match drops, the straight path of the move crosses no stroke (the joint keeps its side
/// of every contour) and no bone becomes inconsistent. A joint's unary cost is recomputed
/// at its new location (eq. 5.1). Returns the refined embedding (energy updated; coverage
/// and overlaps re-evaluated). Deterministic for a given seed. Checks `deadline` per joint.
/// Reduced-DOF joints (the ICP step of 5.6) are not constrained: every joint moves freely.
Embedding refine_embedding(const EmbeddingInput& input, const Embedding& e,
                           const EmbeddingOptions& embedding_options,
                           const RefineOptions& options = {}, const Deadline* deadline = nullptr);

}  // namespace sketchlift::gesture
