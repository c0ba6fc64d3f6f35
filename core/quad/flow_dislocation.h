// core/quad/flow_dislocation.h — removing interior vertices by swapping pairs (thesis 3.2.2).
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/deadline.h"
#include "core/quad/closed_curve.h"
#include "core/quad/interior_vertices.h"
#include "core/quad/polychord_layout.h"
#include "core/quad/segmentation.h"

namespace sketchlift::quad {

struct FlowDislocationOptions {
  bool enabled = true;
  /// Quality must improve by more than this (LayoutQuality ranking, min then mean). Ours.
  double quality_tolerance = 1e-9;
  /// A new match may cost up to the worst match before the swap plus this. Ours (round-off).
  double cost_tolerance = 1e-12;
};

struct FlowDislocation {
  std::vector<int> partner;  ///< the matching after the swaps
  EmbeddedLayout layout;     ///< its embedding (the input layout when nothing was swapped)
  int swaps = 0;             ///< swaps performed
  int evaluated = 0;         ///< candidate swaps that needed a layout to judge
};

/// "Minimizing Flow Dislocation" (thesis 3.2.2, Fig. 3.12). Every interior vertex of the
/// layout is a cycle of the poly-chord graph; for each of its edges, the crossing of chords
/// (i, j) and (k, l) at a quad around the vertex, the swaps to (i, l), (k, j) and to
/// (i, k), (l, j) are judged. A swap is valid when (a) both new matches cost no more than
/// the worst match before it (`cost`: the segments' c matrix), (b) the crossing graph stays
/// connected and the layout has fewer interior vertices (no new cycle replaces the broken
/// one), and (c) its quad quality (scaled Jacobian, best embedding by embed_polychords) is
/// better than before. The valid swap with the least increase in summed match cost is made
/// (ties: first found, quads in layout order), and the search repeats on the new layout
/// until no swap is valid. Each swap removes an interior vertex, so at most that many
/// rounds. Pairs with a locked segment (temporary or bridge segments, which are pinned to
/// their partner) are never swapped. `first` is the embedding of `partner`. Deterministic.
FlowDislocation remove_flow_dislocations(const ClosedCurve& curve, const Segmentation& seg,
                                         const Eigen::MatrixXd& cost,
                                         const std::vector<int>& partner,
                                         const EmbeddedLayout& first,
                                         const InteriorVertexOptions& interior,
                                         const FlowDislocationOptions& options,
                                         const Deadline& deadline);

}  // namespace sketchlift::quad
