// core/quad/polychord_layout.h — quad connectivity induced by matched segment pairs.
#pragma once
#include <array>
#include <vector>

namespace sketchlift::quad {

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

/// Embeds the chords of a perfect matching `partner` (all >= 0) as straight lines between
/// points on a circle at angles `angle[k]` (strictly increasing in [0, 2pi), one per
/// segment), so that interleaved chords cross exactly once and others never: a minimal-
/// crossing embedding (thesis 3.2.2: every new poly-chord crosses only what it must).
/// Faces of the arrangement become vertices, crossings become quads. Returns an empty
/// layout (no quads) when the embedding is degenerate (three chords through one point).
PolychordLayout polychord_layout(const std::vector<int>& partner, const std::vector<double>& angle);

}  // namespace sketchlift::quad
