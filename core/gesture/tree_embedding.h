// core/gesture/tree_embedding.h — the discrete 2D skeleton embedding (thesis 5.5.4–5.5.5):
// the matching energy E_match (eq. 5.4) minimised exactly over the skeleton tree for each
// terminal assignment, assignments taken in increasing unary cost, accepted once the
// embedding covers >= 90% of the contours (the thesis: 85%) without overlaps; plus its
// symmetric permutations.
#pragma once
#include <vector>

#include "core/gesture/embedding_costs.h"
#include "core/gesture/gesture_skeleton.h"
#include "core/gesture/solution_space.h"
#include "core/gesture/tree_mrf.h"

namespace sketchlift {
class Deadline;
}

namespace sketchlift::gesture {

struct EmbeddingOptions {
  /// Placements of a terminal embedded and judged per search step: the best by exact
  /// E_match of the rest (min-marginals), at least spot_apart * epsilon apart. Ours: the
  /// thesis enumerates the terminals' below-maximum placements in unary order, about a
  /// dozen each on its drawings; here a terminal has dozens and its true placement ranks
  /// up to 64th by unary cost.
  int terminal_choices = 8;
  double spot_apart = 2.0;
  /// Passes over the terminals (each re-places every terminal with the others held);
  /// stops early when a pass changes nothing. Ours (the bound).
  int sweeps = 2;
  double overlap_penalty = 10.0;  ///< thesis 5.5.4
  /// An embedding is acceptable when it covers this fraction of the contour samples (thesis
  /// 5.5.4: 85%). Ours: 90%, because our coverage is a distance (coverage_radii), looser
  /// than the thesis' contour-segment association: a torso bone's radius reaches the
  /// outlines of arms folded onto it, so embeddings that leave a limb unexplained pass 85%.
  double min_coverage = 0.9;
  /// Between two embeddings that both miss the coverage or overlap: the cost per unit of
  /// coverage below min_coverage added to E_match + overlap penalty (1 per percentage
  /// point). Ours: the thesis' coverage is a stopping test; a greedy search needs a slope.
  double coverage_weight = 100.0;
  /// A contour sample is covered when it lies within this many joint radii (plus epsilon) of
  /// an embedded bone or joint. Ours: the thesis' contour-segment association, as a distance.
  double coverage_radii = 1.0;
  int max_permutations = 16;      ///< symmetric permutations evaluated (5.5.5). Ours (the bound).
};

/// The problem: skeleton, candidates, costs, and the camera scale (drawing units per model unit).
struct EmbeddingInput {
  const GestureSkeleton* skeleton = nullptr;
  const std::vector<NodeCandidates>* candidates = nullptr;
  CostContext costs;
  double scale = 1.0;
};

/// A complete embedding: one location per skeleton node.
struct Embedding {
  std::vector<Candidate> joints;   ///< per node
  double energy = 0.0;             ///< E_match (eq. 5.4)
  double coverage = 0.0;           ///< fraction of contour samples covered
  int overlaps = 0;                ///< same-side contour overlaps of disjoint bones
  int assignments_tried = 0;      ///< embeddings judged by coverage and overlaps
  double overlap_penalty = 10.0;   ///< set by evaluate_global from the options
  double score() const { return energy + overlap_penalty * overlaps; }
};

/// The MRF of eq. 5.4 over the candidates: unary C, per-bone E(i, j), triplet C_n.
TreeMrf matching_mrf(const EmbeddingInput& input, const Deadline* deadline = nullptr);

/// E_match of an embedding given directly as locations (e.g. a permutation).
double matching_energy(const EmbeddingInput& input, const std::vector<Candidate>& joints);

/// E_match split by term (sums over the skeleton), for diagnostics. `total` is
/// matching_energy; `contour` is the bones' 1 - (1 - C_cf)(1 - W_c C_c) part of E(i, j).
struct EnergyTerms {
  double unary = 0.0, length = 0.0, conformity = 0.0, consistency = 0.0, contour = 0.0;
  double upright = 0.0, angle = 0.0, total = 0.0;
  int shared_bones = 0;  ///< bones whose end-joints originate on one contour
};
EnergyTerms matching_terms(const EmbeddingInput& input, const std::vector<Candidate>& joints);

/// Coverage and overlaps of `e` (fills those fields).
void evaluate_global(const EmbeddingInput& input, const EmbeddingOptions& options, Embedding& e);

/// The contour samples matched to the bone between locations a and b (5.5.3 "Bone
/// Contours"): those between the two originating samples when both lie on one stroke on the
/// same side, sorted by index; empty otherwise.
std::vector<int> bone_segment(const ContourSamples& samples, const Candidate& a, const Candidate& b);

/// Thesis 5.5.5. Throws Unsolvable when no assignment has a finite energy.
Embedding embed_skeleton(const EmbeddingInput& input, const EmbeddingOptions& options = {},
                         const Deadline* deadline = nullptr);

/// The embedding with the locations of mirror-symmetric subtrees swapped, for every subset
/// of the skeleton's symmetric groups (at most max_permutations, the identity first), each
/// with its energy, coverage and overlaps; infinite-energy ones are left out.
std::vector<Embedding> symmetric_permutations(const EmbeddingInput& input, const Embedding& e,
                                              const EmbeddingOptions& options = {});

}  // namespace sketchlift::gesture
