// core/quad/segmentation_refinement.cpp — thesis 3.2.1 pseudo-code.
#include "core/quad/segmentation_refinement.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "core/quad/polychord_layout.h"

namespace sketchlift::quad {
namespace {

MatchedSegmentation evaluate(const ClosedCurve& curve, const Segmentation& seg, double diameter,
                             const RefinementOptions& options, int depth, PairTermCache* cache) {
  MatchedSegmentation m;
  m.segmentation = seg;
  m.shapes = segment_shapes(curve, seg, options.cost, cache);
  m.directions = initial_bridge_directions(m.shapes, options.cost);
  m.cost = matching_costs(m.shapes, m.directions, diameter, options.cost, cache);
  if (options.adjust_costs) options.adjust_costs(m.shapes, m.cost);
  StableMatching sm = stable_matching(m.cost, options.matching);
  for (int round = 0; round < options.direction_updates && !sm.odd_party; ++round) {
    m.directions = update_bridge_directions(m.shapes, m.directions, sm.partner, m.cost, options.cost);
    m.cost = matching_costs(m.shapes, m.directions, diameter, options.cost, cache);
    if (options.adjust_costs) options.adjust_costs(m.shapes, m.cost);
    sm = stable_matching(m.cost, options.matching);
  }
  int splittable = 0;
  if (sm.odd_party)
    for (int k : *sm.odd_party) splittable += seg.locked.empty() || !seg.locked[static_cast<size_t>(k)];
  // Resolve an odd party by splitting its members only when that leaves an even count;
  // otherwise the ordinary refinement cuts go on from the partial matching.
  if (sm.odd_party && depth < 2 && (seg.size() + splittable) % 2 == 0 &&
      seg.size() + splittable <= options.max_segments) {
    // Split every member of the odd party in two (from the last, so indices stay valid).
    std::vector<int> party = *sm.odd_party;
    std::sort(party.rbegin(), party.rend());
    Segmentation split = seg;
    bool any = false;
    for (int k : party) {
      if (!split.locked.empty() && split.locked[static_cast<size_t>(k)]) continue;
      const double s0 = split.start(k), s1 = split.end(k, curve.length());
      split = split_segment(split, k, 0.5 * (s0 + s1), curve.length());
      any = true;
    }
    if (any) return evaluate(curve, split, diameter, options, depth + 1, cache);
  }
  if (sm.odd_party) {
    // Unresolvable here: fall back to index tie-breaking, under which symmetric costs
    // always admit a stable matching.
    StableMatchingOptions by_index = options.matching;
    by_index.cyclic_ties = false;
    sm = stable_matching(m.cost, by_index);
  }
  m.partner = sm.partner;
  const int unmatched = static_cast<int>(std::count(m.partner.begin(), m.partner.end(), -1));
  // More unmatched segments than the odd one (an unresolved odd party) is no matching.
  m.average = unmatched > seg.size() % 2 ? std::numeric_limits<double>::infinity()
                                         : matching_cost_squared_mean(m.cost, m.partner);
  m.worst = matching_cost_worst(m.cost, m.partner);
  return m;
}

bool unlocked(const Segmentation& s, int k) {
  return s.locked.empty() || !s.locked[static_cast<size_t>(k)];
}

/// Where the flow lines that continue the sides of a concave corner meet the boundary
/// (arc-length positions, unwrapped into no particular range). At every reflex corner
/// (interior angle above pi + `reflex_margin`) between segments a and b, two rays leave the
/// corner into the region: a's end tangent carried on, and b's start tangent carried back.
/// Each ray's first crossing with the loop (in the loop's vector-area plane) is a cut
/// candidate. Thesis 3.2.1: internal flow lines should follow the input curve geometry, and
/// a concave region's pairing "is found through refinement of initial segments" (Fig. 3.14
/// g/h); a cut here lets a straight bridge continue the side. O(corners * n).
std::vector<double> reflex_projection_cuts(const ClosedCurve& curve, const MatchedSegmentation& m,
                                           double reflex_margin) {
  const int n = m.size();
  const int np = curve.size();
  const double len = curve.length();
  const Vec3 normal = curve.area_normal();
  const Vec3 ex = normal.unitOrthogonal(), ey = normal.cross(ex);
  std::vector<Eigen::Vector2d> flat(static_cast<size_t>(np));
  for (int k = 0; k < np; ++k) flat[k] = {curve.points[k].dot(ex), curve.points[k].dot(ey)};
  auto at2 = [&](double s) { const Vec3 p = curve.at(s); return Eigen::Vector2d(p.dot(ex), p.dot(ey)); };
  std::vector<double> out;
  for (int a = 0; a < n; ++a) {
    const int b = (a + 1) % n;
    if (n < 3 || interior_angle(m.shapes[a], m.shapes[b]) <= std::numbers::pi + reflex_margin) continue;
    const double corner = m.segmentation.start(b);
    const Eigen::Vector2d c = at2(corner);
    // Tangents over a short window next to the corner (a quarter of the shorter segment).
    const double h = 0.25 * std::min(m.shapes[a].length, m.shapes[b].length);
    for (const Eigen::Vector2d& d0 : {Eigen::Vector2d(c - at2(corner - h)), Eigen::Vector2d(c - at2(corner + h))}) {
      const double dn = d0.norm();
      if (!(dn > 0)) continue;
      const Eigen::Vector2d d = d0 / dn;
      double best_t = std::numeric_limits<double>::infinity(), best_s = 0;
      for (int k = 0; k < np; ++k) {
        const Eigen::Vector2d& p = flat[k];
        const Eigen::Vector2d& q = flat[(k + 1) % np];
        const Eigen::Vector2d e = q - p;
        const double den = d.x() * e.y() - d.y() * e.x();
        if (std::fabs(den) < 1e-14 * e.norm()) continue;
        const Eigen::Vector2d w = p - c;
        const double t = (w.x() * e.y() - w.y() * e.x()) / den;  // along the ray
        const double u = (w.x() * d.y() - w.y() * d.x()) / den;  // along the edge
        if (u < 0 || u > 1 || t <= 1e-6 * len || t >= best_t) continue;
        const double s0 = curve.arc[static_cast<size_t>(k)];
        const double s1 = curve.arc[static_cast<size_t>(k) + 1];
        const double s = s0 + u * (s1 - s0);
        // Skip the corner's own neighbourhood (the ray starts on the loop).
        double gap = std::fabs(s - corner);
        gap = std::min(gap, len - gap);
        if (gap < 1e-6 * len) continue;
        best_t = t;
        best_s = s;
      }
      if (std::isfinite(best_t)) out.push_back(best_s);
    }
  }
  return out;
}

}  // namespace

MatchedSegmentation match_segmentation(const ClosedCurve& curve, const Segmentation& seg,
                                       double diameter, const RefinementOptions& options) {
  return evaluate(curve, seg, diameter, options, 0, nullptr);
}

Refinement refine_segmentation(const ClosedCurve& curve, const Segmentation& initial,
                               const RefinementOptions& options, const Deadline& deadline) {
  const double len = curve.length();
  const double diameter = curve.diameter();
  const double min_len = options.min_segment_fraction * len;
  Refinement out;
  PairTermCache cache;
  auto eval = [&](const Segmentation& s) {
    deadline.check("segmentation");
    ++out.evaluated;
    return evaluate(curve, s, diameter, options, 0, &cache);
  };

  MatchedSegmentation cur = eval(initial);
  std::optional<MatchedSegmentation> best;
  double best_cost = std::numeric_limits<double>::infinity();
  double best_worst = std::numeric_limits<double>::infinity();
  for (;;) {
    // A quad layout needs at least four segments: one chord through a two-segment loop
    // crosses nothing, so it bounds no quad.
    if (cur.size() % 2 == 0 && cur.size() >= 4 &&
        (options.allow_disconnected || polychord_graph_connected(cur.partner))) {
      best = cur;
      best_cost = cur.average;
      best_worst = cur.worst;
      // Every pair already dominant: no poorly paired segment is left for refinement to
      // improve (thesis 3.2.1: refine "as necessary to reduce the matching cost of poorly
      // paired segments"); a further drop could only come from shorter, closer segments.
      if (options.stop_when_all_dominant && cur.worst < options.cost.dominant_cost) break;
    }
    if (cur.size() >= options.max_segments) break;

    // Candidate single-segment refinements: halves, then targeted length-ratio cuts.
    std::vector<std::pair<int, double>> cuts;
    auto add_cut = [&](int k, double at) {
      const double s0 = cur.segmentation.start(k), s1 = cur.segmentation.end(k, len);
      if (at - s0 < min_len || s1 - at < min_len) return;
      for (const auto& [kk, a] : cuts)
        if (kk == k && std::fabs(a - at) < 0.25 * min_len) return;
      cuts.emplace_back(k, at);
    };
    const int n = cur.size();
    for (int k = 0; k < n; ++k)
      if (unlocked(cur.segmentation, k))
        add_cut(k, 0.5 * (cur.segmentation.start(k) + cur.segmentation.end(k, len)));
    for (int i = 0; i < n; ++i) {
      const int j = cur.partner[i];
      if (j < 0 || !unlocked(cur.segmentation, i)) continue;
      // The k that want i most (at most `targeted_per_segment` of them, cheapest first).
      std::vector<int> wanting;
      for (int k = 0; k < n; ++k) {
        if (k == i || k == j) continue;
        const int l = cur.partner[k];
        if (l >= 0 && !(cur.cost(k, i) < cur.cost(k, l))) continue;
        wanting.push_back(k);
      }
      std::stable_sort(wanting.begin(), wanting.end(),
                       [&](int a, int b) { return cur.cost(a, i) < cur.cost(b, i); });
      if (static_cast<int>(wanting.size()) > options.targeted_per_segment)
        wanting.resize(static_cast<size_t>(options.targeted_per_segment));
      for (int k : wanting) {
        const double li = cur.shapes[i].length, lj = cur.shapes[j].length, lk = cur.shapes[k].length;
        const double s0 = cur.segmentation.start(i);
        for (double r : {lj / lk, lk / lj}) add_cut(i, s0 + li * r / (1 + r));
      }
    }
    // Continuations of concave corners' sides (ours, see reflex_projection_cuts): each one
    // alone, and all of them at once (the counterpart of the global mid-edge split: a
    // concave region usually needs every such cut before its chords connect).
    // Not in cycles with locked segments (bridges to holes, temporary splitting segments):
    // there a concave corner may be a hole's, and its ray may run across a bridge that is
    // no boundary; the bridge's own pairing (core/quad/interior_loops.h) decides those.
    Segmentation projected = cur.segmentation;
    const bool any_locked = std::any_of(cur.segmentation.locked.begin(), cur.segmentation.locked.end(),
                                        [](char l) { return l != 0; });
    for (double at : any_locked ? std::vector<double>{}
                                : reflex_projection_cuts(curve, cur, options.reflex_margin)) {
      for (int k = 0; k < n; ++k) {
        double x = at - cur.segmentation.start(k);
        x -= len * std::floor(x / len);
        if (x < cur.segmentation.length_of(k, len)) {
          if (unlocked(cur.segmentation, k)) add_cut(k, cur.segmentation.start(k) + x);
          break;
        }
      }
      for (int k = 0; k < projected.size(); ++k) {
        double x = at - projected.start(k);
        x -= len * std::floor(x / len);
        const double lk = projected.length_of(k, len);
        if (x < lk) {
          if (unlocked(projected, k) && x >= min_len && lk - x >= min_len)
            projected = split_segment(projected, k, projected.start(k) + x, len);
          break;
        }
      }
    }
    std::vector<Segmentation> candidates;
    for (const auto& [k, at] : cuts) candidates.push_back(split_segment(cur.segmentation, k, at, len));
    if (projected.size() > n + 1 && projected.size() <= options.max_segments) candidates.push_back(projected);
    std::optional<MatchedSegmentation> next;
    for (const Segmentation& cand : candidates) {
      MatchedSegmentation m = eval(cand);
      if (m.size() > options.max_segments) continue;
      if (!next || m.average < next->average - 1e-15) next = std::move(m);
    }
    if (!next || !(next->average < cur.average)) {
      // No single cut lowers the cost: the global mid-edge split, unless that would keep
      // an odd count odd (locked segments are not split), when the best single cut is taken.
      Segmentation all = cur.segmentation;
      for (int k = n - 1; k >= 0; --k)
        if (unlocked(all, k) && all.length_of(k, len) >= 2 * min_len)
          all = split_segment(all, k, 0.5 * (all.start(k) + all.end(k, len)), len);
      const bool keeps_odd = n % 2 == 1 && all.size() % 2 == 1;
      if (all.size() != n && all.size() <= options.max_segments && !(keeps_odd && next))
        next = eval(all);
    }
    if (!next) break;
    ++out.iterations;
    cur = std::move(*next);
    if (cur.size() % 2 == 0 &&
        (options.drop * cur.average > best_cost || best_worst < cur.worst))
      break;
  }
  if (!best) {
    // Never even (only locked or too short segments to cut): use what we have.
    best = cur;
  }
  out.result = std::move(*best);
  return out;
}

}  // namespace sketchlift::quad
