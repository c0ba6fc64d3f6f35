// core/quad/cycle_layout.cpp — thesis 3.2 end to end for one cycle.
#include "core/quad/cycle_layout.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <optional>

#include "core/errors.h"
#include "core/mesh/mesh_checks.h"
#include "core/mesh/quad_quality.h"
#include "core/quad/coons_patch.h"
#include "core/quad/corners.h"

namespace sketchlift::quad {
namespace {

/// `seg` matched by `partner` (a perfect matching fixed by the caller), with the costs the
/// refinement would give it: initial bridge directions, then the dominant-pair updates
/// through `partner` (thesis 3.2.1), each adjusted by `options.adjust_costs` when set.
MatchedSegmentation with_partner(const ClosedCurve& curve, const Segmentation& seg,
                                 const std::vector<int>& partner, const RefinementOptions& options) {
  MatchedSegmentation m;
  const double diameter = curve.diameter();
  m.segmentation = seg;
  m.shapes = segment_shapes(curve, seg, options.cost);
  m.directions = initial_bridge_directions(m.shapes, options.cost);
  m.cost = matching_costs(m.shapes, m.directions, diameter, options.cost);
  if (options.adjust_costs) options.adjust_costs(m.shapes, m.cost);
  for (int round = 0; round < options.direction_updates; ++round) {
    m.directions = update_bridge_directions(m.shapes, m.directions, partner, m.cost, options.cost);
    m.cost = matching_costs(m.shapes, m.directions, diameter, options.cost);
    if (options.adjust_costs) options.adjust_costs(m.shapes, m.cost);
  }
  m.partner = partner;
  m.average = matching_cost_squared_mean(m.cost, partner);
  m.worst = matching_cost_worst(m.cost, partner);
  return m;
}

/// Layout of a connected matching: smooth adjacent chords merged, embedded, then the
/// flow-dislocation swaps (thesis 3.2.2). `corners`: points whose breaks are never merged.
std::optional<CycleLayout> connected_layout(const ClosedCurve& curve, MatchedSegmentation m,
                                            const CycleLayoutOptions& options,
                                            const std::vector<Vec3>& corners,
                                            const Deadline& deadline) {
  int merges = 0;
  if (options.merge.enabled) {
    const PolychordMerge pm = merge_smooth_polychords(curve, m.segmentation, m.partner, corners, options.merge);
    if (pm.merges > 0) {
      m = with_partner(curve, pm.segmentation, pm.partner, options.refinement);
      merges = pm.merges;
    }
  }
  std::optional<EmbeddedLayout> first = embed_polychords(curve, m.segmentation, m.partner, options.interior, deadline);
  if (!first) return std::nullopt;
  const FlowDislocation fd = remove_flow_dislocations(curve, m.segmentation, m.cost, m.partner, *first,
                                                      options.interior, options.dislocation, deadline);
  m.partner = fd.partner;
  const EmbeddedLayout& best = fd.layout;
  const Segmentation& seg = m.segmentation;
  const int n = seg.size();
  const double len = curve.length();
  std::vector<Polyline3> segment_curves(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) segment_curves[static_cast<size_t>(k)] = curve.piece(seg.start(k), seg.end(k, len));
  CycleLayout out;
  out.boundary = curve;
  out.segmentation = seg;
  for (int i = 0; i < n; ++i)
    if (m.partner[i] > i) out.pairs.push_back({i, m.partner[i]});
  out.matching_cost = matching_cost_mean(m.cost, m.partner);
  out.matching_cost_squared = matching_cost_squared_mean(m.cost, m.partner);
  InteriorGeometry geometry =
      interior_geometry(best.layout, best.vertices, segment_curves, options.interior, options.curve_samples);
  out.vertices = std::move(geometry.vertices);
  out.curves = std::move(geometry.curves);
  for (const auto& e : best.layout.edges) {
    out.curve_ends.push_back({e.from, e.to});
    out.curve_segment.push_back(e.segment);
    out.curve_chord.push_back(e.chord);
  }
  out.chords = static_cast<int>(best.layout.chords.size());
  for (const auto& q : best.layout.quads) {
    LayoutPatch p;
    p.corners = q.corners;
    p.sides = q.sides;
    p.reversed = q.reversed;
    p.chords = q.chords;
    out.patches.push_back(p);
  }
  for (int v : best.layout.interior_valence) out.irregular_vertices += v != 4;
  out.min_scaled_jacobian = geometry.on_quadric ? layout_quality(best.layout, out.vertices).min : best.quality.min;
  out.merged_polychords = merges;
  out.dislocation_swaps = fd.swaps;
  return out;
}

Polyline3 resample(const Polyline3& line, int intervals) {
  Polyline3 out(static_cast<size_t>(intervals + 1));
  for (int k = 0; k <= intervals; ++k) out[k] = polyline_at(line, double(k) / intervals);
  out.front() = line.front();
  out.back() = line.back();
  return out;
}

}  // namespace

Polyline3 CycleLayout::side(int p, int k) const {
  const LayoutPatch& patch = patches[static_cast<size_t>(p)];
  Polyline3 c = curves[static_cast<size_t>(patch.sides[k])];
  if (patch.reversed[k]) std::reverse(c.begin(), c.end());
  return c;
}

namespace {

/// A closed sub-loop with the breaks it inherits (arc positions in the sub-loop).
struct SubLoop {
  ClosedCurve curve;
  Segmentation initial;
};

/// Points strictly between a and b on the straight segment a-b, about `spacing` apart.
Polyline3 straight_between(const Vec3& a, const Vec3& b, double spacing) {
  const int m = std::max(2, static_cast<int>(std::ceil((b - a).norm() / spacing)));
  Polyline3 out;
  for (int k = 1; k < m; ++k) out.push_back(a + (b - a) * (double(k) / m));
  return out;
}

/// Cuts the loop along the straight temporary segment from the end of segment `last` to the
/// start of segment `first`: sub-loop 0 holds segments first..last plus the segment, sub-loop
/// 1 the rest plus the segment walked backwards; the segment is locked in both (Fig. 3.8).
std::array<SubLoop, 2> split_loop(const ClosedCurve& c, const Segmentation& seg, int first, int last) {
  const int n = seg.size();
  const double len = c.length();
  const double a = seg.start(first);
  double b = seg.end(last, len);
  if (b <= a) b += len;
  const double spacing = len / std::max(c.size(), 8);
  const Vec3 pa = c.at(a), pb = c.at(b);
  const Polyline3 temp = straight_between(pb, pa, spacing);  // pb -> pa
  std::array<SubLoop, 2> out;
  {
    Polyline3 pts = c.piece(a, b);
    pts.pop_back();
    pts.push_back(pb);
    pts.insert(pts.end(), temp.begin(), temp.end());
    out[0].curve = make_closed_curve(pts);
    for (int k = first;; k = (k + 1) % n) {
      double s = seg.start(k) - a;
      if (s < 0) s += len;
      out[0].initial.breaks.push_back(s);
      out[0].initial.locked.push_back(seg.locked.empty() ? 0 : seg.locked[k]);
      if (k == last) break;
    }
    out[0].initial.breaks.push_back(b - a);
    out[0].initial.locked.push_back(1);
  }
  {
    Polyline3 pts = c.piece(b, a + len);
    pts.pop_back();
    pts.push_back(pa);
    for (auto it = temp.rbegin(); it != temp.rend(); ++it) pts.push_back(*it);
    out[1].curve = make_closed_curve(pts);
    for (int k = (last + 1) % n; k != first; k = (k + 1) % n) {
      double s = seg.start(k) - b;
      while (s < 0) s += len;
      out[1].initial.breaks.push_back(s);
      out[1].initial.locked.push_back(seg.locked.empty() ? 0 : seg.locked[k]);
    }
    out[1].initial.breaks.push_back(a + len - b);
    out[1].initial.locked.push_back(1);
  }
  return out;
}

/// Joins two layouts that share the temporary segment: coincident vertices merge, the shared
/// curve is kept once, and the chords crossing it on both sides become one chord.
CycleLayout merge_layouts(const CycleLayout& a, const CycleLayout& b, double tolerance) {
  CycleLayout out = a;
  std::vector<int> vmap(b.vertices.size(), -1);
  for (size_t v = 0; v < b.vertices.size(); ++v) {
    for (size_t w = 0; w < a.vertices.size(); ++w)
      if ((a.vertices[w] - b.vertices[v]).norm() <= tolerance) { vmap[v] = static_cast<int>(w); break; }
    if (vmap[v] < 0) { vmap[v] = static_cast<int>(out.vertices.size()); out.vertices.push_back(b.vertices[v]); }
  }
  // Chord ids of b follow a's; union-find merges chords that cross a shared curve.
  std::vector<int> parent(static_cast<size_t>(a.chords + b.chords));
  for (size_t k = 0; k < parent.size(); ++k) parent[k] = static_cast<int>(k);
  auto find = [&](int x) { while (parent[x] != x) x = parent[x] = parent[parent[x]]; return x; };
  std::vector<int> cmap(b.curves.size(), -1);
  std::vector<char> crev(b.curves.size(), 0);
  for (size_t e = 0; e < b.curves.size(); ++e) {
    const int from = vmap[b.curve_ends[e][0]], to = vmap[b.curve_ends[e][1]];
    for (size_t f = 0; f < a.curves.size(); ++f) {
      const auto& ends = a.curve_ends[f];
      const bool same = ends[0] == from && ends[1] == to, flip = ends[0] == to && ends[1] == from;
      if (!same && !flip) continue;
      // The same curve only if its middle matches too (two sides may share both ends).
      const Polyline3& pa = a.curves[f];
      Polyline3 pb = b.curves[e];
      if (flip) std::reverse(pb.begin(), pb.end());
      if ((polyline_at(pa, 0.5) - polyline_at(pb, 0.5)).norm() > 1e3 * tolerance) continue;
      cmap[e] = static_cast<int>(f);
      crev[e] = flip;
      out.curve_segment[f] = -1;  // the temporary segment is inside the cycle
      parent[find(a.chords + b.curve_chord[e])] = find(a.curve_chord[f]);
      break;
    }
    if (cmap[e] < 0) {
      cmap[e] = static_cast<int>(out.curves.size());
      out.curves.push_back(b.curves[e]);
      out.curve_ends.push_back({from, to});
      out.curve_segment.push_back(b.curve_segment[e]);
      out.curve_chord.push_back(a.chords + b.curve_chord[e]);
    }
  }
  for (const LayoutPatch& p : b.patches) {
    LayoutPatch q = p;
    for (int k = 0; k < 4; ++k) {
      q.corners[k] = vmap[p.corners[k]];
      q.sides[k] = cmap[p.sides[k]];
      q.reversed[k] = static_cast<char>(p.reversed[k] != crev[p.sides[k]]);
    }
    q.chords = {a.chords + p.chords[0], a.chords + p.chords[1]};
    out.patches.push_back(q);
  }
  // Renumber chords densely.
  std::vector<int> dense(parent.size(), -1);
  int count = 0;
  for (size_t k = 0; k < parent.size(); ++k)
    if (dense[find(static_cast<int>(k))] < 0) dense[find(static_cast<int>(k))] = count++;
  for (int& c : out.curve_chord) c = dense[find(c)];
  for (LayoutPatch& p : out.patches)
    for (int& c : p.chords) c = dense[find(c)];
  out.chords = count;
  out.irregular_vertices = a.irregular_vertices + b.irregular_vertices;
  out.min_scaled_jacobian = std::min(a.min_scaled_jacobian, b.min_scaled_jacobian);
  out.merged_polychords = a.merged_polychords + b.merged_polychords;
  out.dislocation_swaps = a.dislocation_swaps + b.dislocation_swaps;
  return out;
}

/// `seg` with every break moved to the nearest input sample of `c`, breaks that would share
/// a sample moved onto the next free one. Throws Unsolvable when the loop has fewer samples
/// than breaks (it is sampled too coarsely for its layout).
struct Snapped {
  Segmentation seg;
  bool rotated = false;  ///< the last break moved onto sample 0: indices shifted by one
};

Snapped snapped(const ClosedCurve& c, const Segmentation& seg, const std::string& where) {
  Segmentation out = seg;
  const int n = c.size();
  // Nearest sample of each break (n: sample 0 one lap on). Breaks that share a sample are
  // pushed onto the next free ones (back from the end if they run out of room), so a
  // segment shorter than the sample spacing still keeps one sample step.
  const size_t m = out.breaks.size();
  std::vector<int> idx(m);
  for (size_t i = 0; i < m; ++i) {
    const double b = out.breaks[i];
    int k = static_cast<int>(std::upper_bound(c.arc.begin(), c.arc.end(), b) - c.arc.begin()) - 1;
    k = std::clamp(k, 0, n - 1);
    const double next = c.arc[static_cast<size_t>(k) + 1];
    idx[i] = (b - c.arc[static_cast<size_t>(k)] <= next - b) ? k : k + 1;
  }
  if (m > 1) {
    for (size_t i = 1; i < m; ++i) idx[i] = std::max(idx[i], idx[i - 1] + 1);
    const int upper = std::min(n, idx[0] + n - 1);
    if (idx[m - 1] > upper) {
      idx[m - 1] = upper;
      for (size_t i = m - 1; i-- > 0;) idx[i] = std::min(idx[i], idx[i + 1] - 1);
    }
  }
  for (size_t i = 0; i < m; ++i)
    out.breaks[i] = idx[i] >= n ? 0.0 : c.arc[static_cast<size_t>(std::max(idx[i], 0))];
  const bool rotated = m > 1 && out.breaks.back() == 0.0;
  std::vector<size_t> order;
  if (rotated) order.push_back(m - 1);
  for (size_t k = 0; k + (rotated ? 1 : 0) < m; ++k) order.push_back(k);
  for (size_t k = 1; k < m; ++k)
    if (!(out.breaks[order[k]] > out.breaks[order[k - 1]]))
      throw Unsolvable(where, "the cycle is sampled too coarsely for its quad layout");
  Segmentation r;
  for (size_t k : order) {
    r.breaks.push_back(out.breaks[k]);
    r.locked.push_back(out.locked.empty() ? 0 : out.locked[k]);
  }
  return {r, rotated};
}

/// `m`'s breaks moved onto input samples (snapped()), its partners and costs shifted with
/// the segments when the last break moved onto sample 0.
void snap_matching(const ClosedCurve& curve, MatchedSegmentation& m, const std::string& where) {
  const Snapped snap = snapped(curve, m.segmentation, where);
  if (snap.rotated) {
    // Segment i became i+1: shift the partners and costs with it.
    const int n = m.size();
    std::vector<int> p(n);
    for (int i = 0; i < n; ++i) p[(i + 1) % n] = (m.partner[i] + 1) % n;
    m.partner = p;
    Eigen::MatrixXd c(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) c((i + 1) % n, (j + 1) % n) = m.cost(i, j);
    m.cost = c;
  }
  m.segmentation = snap.seg;
}

CycleLayout layout_loop(const ClosedCurve& curve, const Segmentation& initial,
                        const CycleLayoutOptions& options, const std::vector<Vec3>& corners,
                        const Deadline& deadline, int depth) {
  const Refinement r = refine_segmentation(curve, initial, options.refinement, deadline);
  MatchedSegmentation m = r.result;
  if (m.size() == 4 && !polychord_graph_connected(m.partner)) {
    // Four segments admit one layout only, opposite pairs (a single patch); adjacent pairs
    // would cut the cycle forever.
    m.partner = {2, 3, 0, 1};
    m.average = matching_cost_squared_mean(m.cost, m.partner);
    m.worst = matching_cost_worst(m.cost, m.partner);
  }
  for (int p : m.partner)
    if (p < 0)
      throw Unsolvable(options.error_pointer, "no perfect stable matching of the cycle's segments was found");
  if (options.snap_to_samples) snap_matching(curve, m, options.error_pointer);
  if (polychord_graph_connected(m.partner)) {
    std::optional<CycleLayout> out = connected_layout(curve, m, options, corners, deadline);
    if (!out) throw Unsolvable(options.error_pointer, "no valid quad layout for the cycle's segment pairs");
    return std::move(*out);
  }
  if (depth >= 6)
    throw Unsolvable(options.error_pointer, "the cycle's poly-chord graph stays disconnected after splitting");
  // Cut off a component whose segments run contiguously along the loop (one always
  // exists: components never cross), the smallest such.
  const int n = m.size();
  int first = -1, last = -1;
  size_t best = 0;
  for (const auto& comp : polychord_components(m.partner)) {
    if (static_cast<int>(comp.size()) == n) continue;
    std::vector<char> in(n, 0);
    for (int k : comp) in[k] = 1;
    // Contiguous iff exactly one position where "in" starts cyclically.
    int starts = 0, s = -1;
    for (int k = 0; k < n; ++k)
      if (in[k] && !in[(k + n - 1) % n]) { ++starts; s = k; }
    if (starts != 1) continue;
    if (first < 0 || comp.size() < best) {
      first = s;
      last = (s + static_cast<int>(comp.size()) - 1) % n;
      best = comp.size();
    }
  }
  if (first < 0) throw Unsolvable(options.error_pointer, "could not split the cycle's disconnected poly-chord graph");
  const std::array<SubLoop, 2> parts = split_loop(curve, m.segmentation, first, last);
  const CycleLayout la = layout_loop(parts[0].curve, parts[0].initial, options, corners, deadline, depth + 1);
  const CycleLayout lb = layout_loop(parts[1].curve, parts[1].initial, options, corners, deadline, depth + 1);
  CycleLayout out = merge_layouts(la, lb, 1e-9 * std::max(curve.diameter(), 1e-300));
  out.boundary = curve;
  out.segmentation = m.segmentation;
  out.pairs.clear();
  for (int i = 0; i < n; ++i)
    if (m.partner[i] > i) out.pairs.push_back({i, m.partner[i]});
  out.matching_cost = matching_cost_mean(m.cost, m.partner);
  out.matching_cost_squared = m.average;
  return out;
}

/// `seg` with every range of `spans` (sample indices, forward) made one locked segment:
/// breaks strictly inside a range are dropped, its ends become breaks.
Segmentation with_locked_segments(const ClosedCurve& curve, const Segmentation& seg,
                                  const std::vector<std::array<int, 2>>& spans) {
  const double len = curve.length();
  const double tol = 1e-9 * len;
  auto pos = [&](int k) {
    const double s = curve.arc[static_cast<size_t>(((k % curve.size()) + curve.size()) % curve.size())];
    return s >= len ? s - len : s;
  };
  auto inside = [&](double x, double a, double b) {  // strictly inside the forward range a -> b
    double d = x - a, w = b - a;
    while (d < 0) d += len;
    while (w <= 0) w += len;
    return d > tol && d < w - tol;
  };
  std::vector<std::pair<double, char>> items;
  for (int k = 0; k < seg.size(); ++k) {
    bool drop = false;
    for (const auto& sp : spans) drop = drop || inside(seg.start(k), pos(sp[0]), pos(sp[1]));
    if (!drop) items.emplace_back(seg.start(k), seg.locked.empty() ? char(0) : seg.locked[static_cast<size_t>(k)]);
  }
  for (const auto& sp : spans) {
    for (int e = 0; e < 2; ++e) {
      const double x = pos(sp[static_cast<size_t>(e)]);
      bool found = false;
      for (auto& it : items) {
        if (std::abs(it.first - x) <= tol || std::abs(std::abs(it.first - x) - len) <= tol) {
          found = true;
          if (e == 0) it.second = 1;
        }
      }
      if (!found) items.emplace_back(x, e == 0 ? char(1) : char(0));
    }
  }
  std::sort(items.begin(), items.end());
  Segmentation out;
  for (const auto& [b, l] : items) { out.breaks.push_back(b); out.locked.push_back(l); }
  return out;
}

/// A fixed segmentation with its pairing, tried when the thesis' matching fails.
struct FallbackMatching {
  Segmentation segmentation;
  std::vector<int> partner;
};

/// The fallback layouts of a cycle (ours, docs/design/quad_fallback.md):
/// - one patch on the four sharpest corners, opposite sides paired, when there are >= 4;
/// - midpoint subdivision of the sides between the corners (or, with fewer than 3 corners,
///   between the initial segmentation's breaks): every side halved, each second half paired
///   with the first half two sides on, n patches round one vertex (what the thesis' matching
///   gives a triangle or a pentagon, Fig. 3.10).
/// Segments too short for the loop's samples are caught when the breaks are snapped.
std::vector<FallbackMatching> fallback_matchings(const ClosedCurve& curve, const Corners& corners,
                                                 const Segmentation& initial) {
  const double len = curve.length();
  std::vector<FallbackMatching> out;
  std::vector<double> at;
  for (int k : corners.samples) at.push_back(curve.arc[static_cast<size_t>(k)]);
  if (at.size() >= 4) {
    std::vector<size_t> order(at.size());
    for (size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return corners.turn_deg[a] > corners.turn_deg[b]; });
    FallbackMatching one;
    for (size_t k = 0; k < 4; ++k) one.segmentation.breaks.push_back(at[order[k]]);
    std::sort(one.segmentation.breaks.begin(), one.segmentation.breaks.end());
    one.segmentation.locked.assign(4, 0);
    one.partner = {2, 3, 0, 1};
    out.push_back(std::move(one));
  }
  if (at.size() < 3) at = initial.breaks;
  const int n = static_cast<int>(at.size());
  if (n >= 3) {
    FallbackMatching mid;
    for (int k = 0; k < n; ++k) {
      const double a = at[static_cast<size_t>(k)];
      const double b = k + 1 < n ? at[static_cast<size_t>(k) + 1] : at[0] + len;
      mid.segmentation.breaks.push_back(a);
      mid.segmentation.breaks.push_back(curve.wrap(0.5 * (a + b)));
    }
    std::sort(mid.segmentation.breaks.begin(), mid.segmentation.breaks.end());
    mid.segmentation.locked.assign(static_cast<size_t>(2 * n), 0);
    // Halves in loop order from the first corner: side k is 2k (first half), 2k+1 (second).
    // Sorting keeps that order unless the last midpoint wrapped past 0, which rotates it.
    const int shift = mid.segmentation.breaks.front() < at.front() ? 1 : 0;
    mid.partner.assign(static_cast<size_t>(2 * n), -1);
    for (int k = 0; k < n; ++k) {
      const int second = (2 * k + 1 + shift) % (2 * n);
      const int first_two_on = (2 * ((k + 2) % n) + shift) % (2 * n);
      mid.partner[static_cast<size_t>(second)] = first_two_on;
      mid.partner[static_cast<size_t>(first_two_on)] = second;
    }
    out.push_back(std::move(mid));
  }
  return out;
}

/// Whether the layout's quads fold when meshed at `edge_length` (0: about 40 intervals across
/// the cycle), but never finer than 100 intervals across it, so a tiny requested edge length
/// cannot make the test itself the expensive step: a scaled Jacobian <= 0 or neighbours
/// facing opposite ways.
bool layout_folds(const CycleLayout& l, double edge_length) {
  const double diameter = l.boundary.diameter();
  const double h = edge_length > 0 ? std::max(edge_length, diameter / 100) : diameter / 40;
  const PolyMesh mesh = mesh_cycle_layout(l, chord_intervals(l, h));
  const std::vector<char> folded = folded_faces(mesh, std::vector<int>(mesh.faces.size(), 0));
  return std::find(folded.begin(), folded.end(), 1) != folded.end();
}

}  // namespace

CycleLayout cycle_layout(const Polyline3& loop, const std::vector<int>& joins,
                         const CycleLayoutOptions& options, const Deadline& deadline) {
  const ClosedCurve curve = make_closed_curve(loop);
  const std::vector<int> j = curve.size() == static_cast<int>(loop.size()) ? joins : std::vector<int>{};
  Segmentation initial = initial_segmentation(curve, j, options.segmentation);
  if (!options.locked_segments.empty()) initial = with_locked_segments(curve, initial, options.locked_segments);
  // The real corners: breaks there are never merged (sub-loops share these points).
  const Corners found = find_corners(curve.points, j, options.segmentation.corners);
  std::vector<Vec3> corners;
  for (int k : found.samples) corners.push_back(curve.points[static_cast<size_t>(k)]);
  const bool may_fall_back = options.fallback && options.locked_segments.empty();
  if (!may_fall_back) return layout_loop(curve, initial, options, corners, deadline, 0);

  std::optional<CycleLayout> thesis;
  std::optional<Unsolvable> failure;
  try {
    thesis = layout_loop(curve, initial, options, corners, deadline, 0);
    if (!layout_folds(*thesis, options.fold_check_edge_length)) return std::move(*thesis);
  } catch (const Unsolvable& e) {
    failure = e;
  }
  // The thesis' layout failed or folds: the best fallback that does not fold, by the
  // scaled Jacobian of its patches.
  std::optional<CycleLayout> best;
  for (const FallbackMatching& f : fallback_matchings(curve, found, initial)) {
    deadline.check("layout");
    MatchedSegmentation m = with_partner(curve, f.segmentation, f.partner, options.refinement);
    try {
      if (options.snap_to_samples) snap_matching(curve, m, options.error_pointer);
    } catch (const Unsolvable&) {
      continue;
    }
    std::optional<CycleLayout> l = connected_layout(curve, m, options, corners, deadline);
    if (!l || layout_folds(*l, options.fold_check_edge_length)) continue;
    if (!best || l->min_scaled_jacobian > best->min_scaled_jacobian) best = std::move(l);
  }
  if (best) {
    best->fallback = true;
    return std::move(*best);
  }
  if (thesis) return std::move(*thesis);  // folds: the caller's fold check reports it
  throw *failure;
}

std::vector<int> chord_intervals(const CycleLayout& layout, double edge_length) {
  std::vector<int> n(static_cast<size_t>(layout.chords), 1);
  for (size_t e = 0; e < layout.curves.size(); ++e) {
    double len = 0;
    const Polyline3& c = layout.curves[e];
    for (size_t k = 1; k < c.size(); ++k) len += (c[k] - c[k - 1]).norm();
    const int want = edge_length > 0 ? static_cast<int>(std::ceil(len / edge_length - 1e-9)) : 1;
    n[layout.curve_chord[e]] = std::max(n[layout.curve_chord[e]], std::max(1, want));
  }
  return n;
}

PolyMesh mesh_cycle_layout(const CycleLayout& layout, const std::vector<int>& intervals) {
  // Sample each curve once so both patches along it share identical points.
  std::vector<Polyline3> sampled(layout.curves.size());
  for (size_t e = 0; e < layout.curves.size(); ++e)
    sampled[e] = resample(layout.curves[e], intervals[layout.curve_chord[e]]);
  PolyMesh mesh;
  double size = 0;
  for (const Vec3& v : layout.vertices) size = std::max(size, v.cwiseAbs().maxCoeff());
  for (const LayoutPatch& p : layout.patches) {
    CoonsBoundary b;
    for (int k = 0; k < 4; ++k) {
      b.sides[k] = sampled[p.sides[k]];
      if (p.reversed[k]) std::reverse(b.sides[k].begin(), b.sides[k].end());
    }
    const CoonsGrid g = coons_patch(b);
    const int base = static_cast<int>(mesh.vertices.size());
    mesh.vertices.insert(mesh.vertices.end(), g.points.begin(), g.points.end());
    for (int jj = 0; jj < g.nv; ++jj)
      for (int i = 0; i < g.nu; ++i) {
        auto id = [&](int a, int bb) { return base + bb * (g.nu + 1) + a; };
        mesh.faces.push_back({id(i, jj), id(i + 1, jj), id(i + 1, jj + 1), id(i, jj + 1)});
      }
  }
  return weld_vertices(mesh, 1e-9 * std::max(size, 1e-300)).mesh;
}

}  // namespace sketchlift::quad
