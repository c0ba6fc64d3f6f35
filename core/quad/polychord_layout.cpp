// core/quad/polychord_layout.cpp — arrangement of straight chords in a disk (thesis 3.2.2).
#include "core/quad/polychord_layout.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "core/mesh/quad_quality.h"
#include "core/quad/interior_vertices.h"

namespace sketchlift::quad {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

/// Candidate circle placements of the chord end points (one per segment): by arc length of
/// the segment midpoints, and by their polar angle about the centroid in the loop's plane
/// when that runs monotonically round. Each with two tiny deterministic perturbations so
/// that three chords never meet in a point; the perturbation sign picks which way such a
/// triple resolves (thesis Fig. 3.9).
std::vector<std::vector<double>> placements(const ClosedCurve& c, const Segmentation& s) {
  const int n = s.size();
  const double len = c.length();
  std::vector<double> mids(n);
  for (int k = 0; k < n; ++k) mids[k] = 0.5 * (s.start(k) + s.end(k, len));
  std::vector<std::vector<double>> bases;
  {
    std::vector<double> a(n);
    for (int k = 0; k < n; ++k) a[k] = kTwoPi * mids[k] / len;
    bases.push_back(a);
  }
  {
    const Vec3 normal = c.area_normal();
    const Vec3 ex = normal.unitOrthogonal(), ey = normal.cross(ex);
    Vec3 centre = Vec3::Zero();
    for (int k = 0; k < n; ++k) centre += c.at(mids[k]);
    centre /= n;
    std::vector<double> a(n);
    bool monotone = true;
    for (int k = 0; k < n; ++k) {
      const Vec3 d = c.at(mids[k]) - centre;
      a[k] = std::atan2(d.dot(ey), d.dot(ex));
      if (k > 0) {
        while (a[k] <= a[k - 1]) a[k] += kTwoPi;
        if (a[k] - a[0] >= kTwoPi) monotone = false;
      }
    }
    if (monotone) {
      const double a0 = a[0];
      for (double& x : a) x -= a0;
      bases.push_back(a);
    }
  }
  std::vector<std::vector<double>> out;
  for (const auto& b : bases)
    for (double sign : {1.0, -1.0}) {
      std::vector<double> a = b;
      for (int k = 0; k < n; ++k) {
        const double next = k + 1 < n ? b[k + 1] : b[0] + kTwoPi;
        const double prev = k > 0 ? b[k - 1] : b[n - 1] - kTwoPi;
        const double room = std::min(next - b[k], b[k] - prev);
        a[k] = b[k] + sign * 0.05 * room * std::sin(2.4 * k + 0.7);
      }
      out.push_back(a);
    }
  return out;
}

bool interleaved(int a, int b, int c, int d) {
  if (a > b) std::swap(a, b);
  return ((a < c && c < b) != (a < d && d < b));
}

struct Chords {
  std::vector<std::array<int, 2>> ends;
};

Chords chords_of(const std::vector<int>& partner) {
  Chords c;
  for (int i = 0; i < static_cast<int>(partner.size()); ++i)
    if (partner[i] > i) c.ends.push_back({i, partner[i]});
  return c;
}

int find(std::vector<int>& p, int x) {
  while (p[x] != x) x = p[x] = p[p[x]];
  return x;
}

}  // namespace

std::vector<std::vector<int>> polychord_components(const std::vector<int>& partner) {
  const Chords ch = chords_of(partner);
  const int m = static_cast<int>(ch.ends.size());
  std::vector<int> parent(m);
  std::iota(parent.begin(), parent.end(), 0);
  for (int a = 0; a < m; ++a)
    for (int b = a + 1; b < m; ++b)
      if (interleaved(ch.ends[a][0], ch.ends[a][1], ch.ends[b][0], ch.ends[b][1]))
        parent[find(parent, a)] = find(parent, b);
  std::vector<std::vector<int>> out;
  std::vector<int> slot(m, -1);
  for (int a = 0; a < m; ++a) {
    const int r = find(parent, a);
    if (slot[r] < 0) { slot[r] = static_cast<int>(out.size()); out.emplace_back(); }
    out[slot[r]].push_back(ch.ends[a][0]);
    out[slot[r]].push_back(ch.ends[a][1]);
  }
  for (auto& c : out) std::sort(c.begin(), c.end());
  std::sort(out.begin(), out.end());
  return out;
}

bool polychord_graph_connected(const std::vector<int>& partner) {
  return polychord_components(partner).size() <= 1;
}

int polychord_interior_vertices(const std::vector<int>& partner) {
  const Chords ch = chords_of(partner);
  const int m = static_cast<int>(ch.ends.size());
  int crossings = 0;
  for (int a = 0; a < m; ++a)
    for (int b = a + 1; b < m; ++b)
      crossings += interleaved(ch.ends[a][0], ch.ends[a][1], ch.ends[b][0], ch.ends[b][1]);
  return crossings - m + 1;
}

namespace {

/// Half-edge of the chord arrangement: an arc k -> k+1 (kind 0), k+1 -> k (kind 1), or a
/// chord piece (kind 2), pushed in twin pairs.
struct Half {
  int from, to, chord = -1, piece = -1;
  bool forward = true;  // along the chord's own direction
  int kind = 2;
};

/// The chords drawn straight in the unit disk (thesis 3.2.2), stage by stage.
struct Arrangement {
  int n = 0, m = 0;                                          ///< circle points, chords
  std::vector<Eigen::Vector2d> node;                         ///< n circle points, then crossings
  std::vector<std::vector<std::pair<double, int>>> along;    ///< (t, node) per chord, sorted
  std::vector<Half> half;
  std::vector<std::vector<int>> outgoing;                    ///< per node, by direction angle
  std::vector<int> twin, pos;                                ///< pos: index in outgoing
  std::vector<int> face;                                     ///< per half-edge
  std::vector<std::vector<int>> faces;
  std::vector<int> vertex_of;                                ///< face -> primal vertex (-1 outer)
  std::vector<std::vector<int>> piece_edge;                  ///< per chord piece: primal edge

  int next(int h) const {
    const int v = half[h].to;
    const auto& o = outgoing[v];
    const int deg = static_cast<int>(o.size());
    return o[(pos[twin[h]] - 1 + deg) % deg];
  }
};

/// Nodes: the n circle points at `angle`, then every crossing of two interleaved chords;
/// false when two chords are parallel or two nodes of a chord (nearly) coincide.
bool place_nodes(Arrangement& A, const Chords& ch, const std::vector<double>& angle) {
  const int n = A.n, m = A.m;
  auto& node = A.node;
  auto& along = A.along;
  for (int k = 0; k < n; ++k) node.emplace_back(std::cos(angle[k]), std::sin(angle[k]));
  along.resize(m);
  for (int a = 0; a < m; ++a) {
    along[a].push_back({0.0, ch.ends[a][0]});
    along[a].push_back({1.0, ch.ends[a][1]});
  }
  for (int a = 0; a < m; ++a)
    for (int b = a + 1; b < m; ++b) {
      if (!interleaved(ch.ends[a][0], ch.ends[a][1], ch.ends[b][0], ch.ends[b][1])) continue;
      const Eigen::Vector2d p = node[ch.ends[a][0]], r = node[ch.ends[a][1]] - p;
      const Eigen::Vector2d q = node[ch.ends[b][0]], s = node[ch.ends[b][1]] - q;
      const double den = r.x() * s.y() - r.y() * s.x();
      if (std::fabs(den) < 1e-14) return false;
      const double t = ((q - p).x() * s.y() - (q - p).y() * s.x()) / den;
      const double u = ((q - p).x() * r.y() - (q - p).y() * r.x()) / den;
      const int id = static_cast<int>(node.size());
      node.push_back(p + t * r);
      along[a].push_back({t, id});
      along[b].push_back({u, id});
    }
  for (auto& l : along) {
    std::sort(l.begin(), l.end());
    for (size_t k = 1; k < l.size(); ++k)
      if (l[k].first - l[k - 1].first < 1e-9) return false;
  }
  return true;
}

/// Half-edges of the arcs and chord pieces, each node's outgoing ones sorted by angle.
void link_half_edges(Arrangement& A) {
  const int n = A.n, m = A.m;
  auto& half = A.half;
  const auto& node = A.node;
  const auto& along = A.along;
  for (int k = 0; k < n; ++k) {
    half.push_back({k, (k + 1) % n, -1, -1, true, 0});
    half.push_back({(k + 1) % n, k, -1, -1, true, 1});
  }
  for (int a = 0; a < m; ++a)
    for (size_t k = 0; k + 1 < along[a].size(); ++k) {
      half.push_back({along[a][k].second, along[a][k + 1].second, a, static_cast<int>(k), true, 2});
      half.push_back({along[a][k + 1].second, along[a][k].second, a, static_cast<int>(k), false, 2});
    }
  const int nh = static_cast<int>(half.size());
  const int nn = static_cast<int>(node.size());
  A.outgoing.assign(nn, {});
  for (int h = 0; h < nh; ++h) A.outgoing[half[h].from].push_back(h);
  auto dir_angle = [&](int h) {
    const Eigen::Vector2d d = node[half[h].to] - node[half[h].from];
    return std::atan2(d.y(), d.x());
  };
  for (auto& o : A.outgoing)
    std::sort(o.begin(), o.end(), [&](int a, int b) { return dir_angle(a) < dir_angle(b); });
  A.twin.resize(nh);
  for (int h = 0; h < nh; ++h) A.twin[h] = h ^ 1;  // pushed in pairs
  A.pos.resize(nh);
  for (int v = 0; v < nn; ++v)
    for (size_t k = 0; k < A.outgoing[v].size(); ++k) A.pos[A.outgoing[v][k]] = static_cast<int>(k);
}

/// Faces of the arrangement and their primal vertices: a boundary face owns one forward arc
/// (its corner), the outer face owns every kind-1 arc, the others are interior vertices.
/// False when the faces do not close or do not have that shape. Sets out.vertices.
bool find_faces(Arrangement& A, PolychordLayout& out) {
  const int n = A.n;
  const int nh = static_cast<int>(A.half.size());
  auto& face = A.face;
  auto& faces = A.faces;
  face.assign(nh, -1);
  for (int h = 0; h < nh; ++h) {
    if (face[h] >= 0) continue;
    const int f = static_cast<int>(faces.size());
    faces.emplace_back();
    int e = h;
    for (int guard = 0; face[e] < 0 && guard < nh; ++guard) {
      face[e] = f;
      faces[f].push_back(e);
      e = A.next(e);
    }
    if (e != h) return false;
  }
  auto& vertex_of = A.vertex_of;
  vertex_of.assign(faces.size(), -2);
  for (size_t f = 0; f < faces.size(); ++f) {
    int arcs = 0, outer = 0, corner = -1;
    for (int h : faces[f]) {
      if (A.half[h].kind == 0) { ++arcs; corner = A.half[h].to; }
      if (A.half[h].kind == 1) ++outer;
    }
    if (outer > 0) {
      if (outer != n || arcs > 0) return false;
      vertex_of[f] = -1;
    } else if (arcs == 1) {
      vertex_of[f] = corner;
    } else if (arcs > 1) {
      return false;
    }
  }
  int next_vertex = n;
  for (size_t f = 0; f < faces.size(); ++f)
    if (vertex_of[f] == -2) vertex_of[f] = next_vertex++;
  out.vertices = next_vertex;
  return true;
}

/// Primal edges, one per chord piece, between the vertices of the faces on its two sides;
/// a chord's end pieces are the boundary segments it starts and ends at.
bool primal_edges(Arrangement& A, const Chords& ch, PolychordLayout& out) {
  const int n = A.n, m = A.m;
  const int nh = static_cast<int>(A.half.size());
  const auto& half = A.half;
  const auto& along = A.along;
  auto& piece_edge = A.piece_edge;
  piece_edge.assign(m, {});
  out.chords.resize(m);
  for (int a = 0; a < m; ++a) {
    out.chords[a].ends = ch.ends[a];
    piece_edge[a].assign(along[a].size() - 1, -1);
  }
  for (int h = 0; h < nh; ++h) {
    if (half[h].kind != 2 || !half[h].forward) continue;
    const int a = half[h].chord, k = half[h].piece;
    PolychordLayout::Edge e;
    e.from = A.vertex_of[A.face[h]];
    e.to = A.vertex_of[A.face[A.twin[h]]];
    e.chord = a;
    bool left_is_from = true;
    const int last = static_cast<int>(along[a].size()) - 2;
    if (k == 0 || k == last) {
      e.segment = k == 0 ? ch.ends[a][0] : ch.ends[a][1];
      if (e.from != e.segment) { std::swap(e.from, e.to); left_is_from = false; }
      if (e.from != e.segment || e.to != (e.segment + 1) % n) return false;
    }
    if (e.from < 0 || e.to < 0 || e.from == e.to) return false;
    piece_edge[a][k] = static_cast<int>(out.edges.size());
    out.edges.push_back(e);
    out.chords[a].edges.resize(along[a].size() - 1);
    out.chords[a].left_is_from.resize(along[a].size() - 1);
    out.chords[a].edges[k] = piece_edge[a][k];
    out.chords[a].left_is_from[k] = left_is_from;
  }
  return true;
}

/// Quads, one per crossing node, with each chord's quads in order and the valence of every
/// interior vertex. False when a crossing is not of two chords meeting in four edges.
bool primal_quads(const Arrangement& A, PolychordLayout& out) {
  const int n = A.n, m = A.m;
  const int nn = static_cast<int>(A.node.size());
  const auto& half = A.half;
  std::vector<int> quad_of(nn, -1);
  for (int v = n; v < nn; ++v) {
    const auto& o = A.outgoing[v];
    if (o.size() != 4) return false;
    PolychordLayout::Quad q;
    for (int k = 0; k < 4; ++k) q.corners[k] = A.vertex_of[A.face[o[(k + 3) % 4]]];
    for (int k = 0; k < 4; ++k) {
      const int e = A.piece_edge[half[o[k]].chord][half[o[k]].piece];
      q.sides[k] = e;
      const auto& ed = out.edges[e];
      if (ed.from == q.corners[k] && ed.to == q.corners[(k + 1) % 4]) q.reversed[k] = 0;
      else if (ed.to == q.corners[k] && ed.from == q.corners[(k + 1) % 4]) q.reversed[k] = 1;
      else return false;
    }
    q.chords = {half[o[0]].chord, half[o[1]].chord};
    if (q.chords[0] == q.chords[1]) return false;
    quad_of[v] = static_cast<int>(out.quads.size());
    out.quads.push_back(q);
  }
  for (int a = 0; a < m; ++a)
    for (size_t k = 1; k + 1 < A.along[a].size(); ++k) out.chords[a].quads.push_back(quad_of[A.along[a][k].second]);
  out.interior_valence.assign(out.vertices - n, 0);
  for (const auto& q : out.quads)
    for (int c : q.corners)
      if (c >= n) ++out.interior_valence[c - n];
  return true;
}

}  // namespace

PolychordLayout polychord_layout(const std::vector<int>& partner, const std::vector<double>& angle) {
  PolychordLayout out;
  const int n = static_cast<int>(partner.size());
  out.segments = n;
  const auto failed = [n] {
    PolychordLayout empty;
    empty.segments = n;
    return empty;
  };
  if (n < 4 || static_cast<int>(angle.size()) != n) return out;
  for (int p : partner)
    if (p < 0) return out;
  if (!polychord_graph_connected(partner)) return out;
  const Chords ch = chords_of(partner);
  Arrangement A;
  A.n = n;
  A.m = static_cast<int>(ch.ends.size());
  if (!place_nodes(A, ch, angle)) return failed();
  link_half_edges(A);
  if (!find_faces(A, out) || !primal_edges(A, ch, out) || !primal_quads(A, out)) return failed();
  return out;
}

LayoutQuality layout_quality(const PolychordLayout& layout, const std::vector<Vec3>& x) {
  LayoutQuality q{1, 0};
  for (const auto& quad : layout.quads) {
    const auto& c = quad.corners;
    const auto j = scaled_jacobians(x[c[0]], x[c[1]], x[c[2]], x[c[3]]);
    const double m = *std::min_element(j.begin(), j.end());
    q.min = std::min(q.min, m);
    q.mean += m;
  }
  if (!layout.quads.empty()) q.mean /= static_cast<double>(layout.quads.size());
  return q;
}

bool better_quality(const LayoutQuality& a, const LayoutQuality& b, double tolerance) {
  if (a.min > b.min + tolerance) return true;
  return a.min > b.min - tolerance && a.mean > b.mean + tolerance;
}

std::optional<EmbeddedLayout> embed_polychords(const ClosedCurve& curve, const Segmentation& seg,
                                               const std::vector<int>& partner,
                                               const InteriorVertexOptions& interior,
                                               const Deadline& deadline) {
  const int n = seg.size();
  if (static_cast<int>(partner.size()) != n || !polychord_graph_connected(partner)) return std::nullopt;
  std::vector<Vec3> corners(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) corners[static_cast<size_t>(k)] = curve.at(seg.start(k));
  std::optional<EmbeddedLayout> best;
  for (const auto& angles : placements(curve, seg)) {
    deadline.check("layout");
    PolychordLayout l = polychord_layout(partner, angles);
    if (l.quads.empty()) continue;
    std::vector<Vec3> x = interior_vertex_positions(l, corners, interior, deadline);
    const LayoutQuality q = layout_quality(l, x);
    if (!best || better_quality(q, best->quality)) best = EmbeddedLayout{std::move(l), std::move(x), q};
  }
  return best;
}

}  // namespace sketchlift::quad
