// core/quad/polychord_layout.h — quad connectivity induced by matched segment pairs.
#pragma once
#include <array>
#include <optional>
#include <vector>

#include "core/deadline.h"
#include "core/geometry/types.h"
#include "core/quad/closed_curve.h"
#include "core/quad/segmentation.h"

namespace sketchlift::quad {

struct InteriorVertexOptions;  // core/quad/interior_vertices.h

/// The quad network dual to an embedded poly-chord graph (thesis 3.2.2, "Extracting Quad
/// Connectivity"). Boundary corner k (the start of segment k) is vertex k; interior
/// vertices follow. Every primal edge is dual to one piece of one poly-chord.
struct PolychordLayout {
  struct Edge {
    int from = -1, to = -1;  ///< vertex ids
    int chord = -1;          ///< the poly-chord this edge is dual to (it crosses the edge)
    int segment = -1;        ///< boundary segment it is (from = k, to = k+1), or -1 inside
  };
  struct Quad {
    std::array<int, 4> corners{};  ///< vertex ids, counter-clockwise about the loop normal
    std::array<int, 4> sides{};    ///< side k joins corners[k] -> corners[k+1]: an edge id
    std::array<char, 4> reversed{};  ///< side k walks its edge to -> from
    std::array<int, 2> chords{};   ///< chord crossing sides 0/2 and chord crossing sides 1/3
  };
  /// One poly-chord: its two segments and the chain of edges it crosses, from segment
  /// `ends[0]` to `ends[1]`, with the quads between them.
  struct Chord {
    std::array<int, 2> ends{};
    std::vector<int> edges;        ///< size quads + 1; edges.front() is segment ends[0]
    std::vector<char> left_is_from;  ///< per edge: walking the chord, edge.from lies on the left
    std::vector<int> quads;
  };
  int segments = 0;
  int vertices = 0;  ///< segments + interior vertices
  std::vector<Edge> edges;
  std::vector<Quad> quads;
  std::vector<Chord> chords;
  /// valence (number of quads) of every interior vertex, index v - segments.
  std::vector<int> interior_valence;
};

/// True when the poly-chords (i, partner[i]) of n segments form one connected crossing
/// graph (two chords cross when their segments interleave along the loop). Thesis 3.2.2
/// requires this for a valid quadrangulation.
bool polychord_graph_connected(const std::vector<int>& partner);

/// Connected components of the crossing graph: for each, its chords' segments, increasing.
std::vector<std::vector<int>> polychord_components(const std::vector<int>& partner);

/// Interior vertices of the layout of a connected perfect matching, from its topology
/// alone: crossings - chords + 1 (a disk cut by m chords with X crossings has 1 + m + X
/// faces, 2m of them on the boundary).
int polychord_interior_vertices(const std::vector<int>& partner);

/// Embeds the chords of a perfect matching `partner` (all >= 0) as straight lines between
/// points on a circle at angles `angle[k]` (strictly increasing in [0, 2pi), one per
/// segment), so that interleaved chords cross exactly once and others never: a minimal-
/// crossing embedding (thesis 3.2.2: every new poly-chord crosses only what it must).
/// Faces of the arrangement become vertices, crossings become quads. Returns an empty
/// layout (no quads) when the embedding is degenerate (three chords through one point).
PolychordLayout polychord_layout(const std::vector<int>& partner, const std::vector<double>& angle);

/// Quality of a layout's coarse quads (corners at the layout vertices): the scaled
/// Jacobian [19] of each quad is its smallest corner value; `min` over all quads, `mean` of
/// them. Thesis 3.2.2 ranks embeddings by it (Fig. 3.9) and the flow-dislocation swaps
/// require it to improve.
struct LayoutQuality {
  double min = -2;
  double mean = -2;
};

/// Quality of `layout` with vertex positions `x` (x.size() == layout.vertices).
LayoutQuality layout_quality(const PolychordLayout& layout, const std::vector<Vec3>& x);

/// The ranking: a is better than b when its min is larger by more than `tolerance`, or
/// equal within it and its mean larger by more than `tolerance`.
bool better_quality(const LayoutQuality& a, const LayoutQuality& b, double tolerance = 1e-9);

/// A layout with its vertex positions (corners, then interior ones by eq. 3.1).
struct EmbeddedLayout {
  PolychordLayout layout;
  std::vector<Vec3> vertices;
  LayoutQuality quality;
  int interior_vertices() const { return layout.vertices - layout.segments; }
};

/// The poly-chord embedding of the perfect matching `partner` of `seg`'s segments on
/// `curve` (thesis 3.2.2, "Extracting Quad Connectivity"): candidate circle placements of
/// the chord ends (segment midpoints by arc length, and by polar angle about their centroid
/// when that runs monotonically round; each with two tiny deterministic perturbations whose
/// sign picks how a chord triple resolves, Fig. 3.9), each a minimal-crossing layout; the
/// interior vertices by eq. 3.1; the candidate with the best quality wins (first on ties).
/// nullopt when the graph is disconnected or no candidate gives a valid layout.
std::optional<EmbeddedLayout> embed_polychords(const ClosedCurve& curve, const Segmentation& seg,
                                               const std::vector<int>& partner,
                                               const InteriorVertexOptions& interior,
                                               const Deadline& deadline);

}  // namespace sketchlift::quad
