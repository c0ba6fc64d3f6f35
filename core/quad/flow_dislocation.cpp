// core/quad/flow_dislocation.cpp — thesis 3.2.2 "Minimizing Flow Dislocation".
#include "core/quad/flow_dislocation.h"

#include <algorithm>
#include <array>
#include <optional>
#include <set>

namespace sketchlift::quad {
namespace {

double worst_cost(const Eigen::MatrixXd& cost, const std::vector<int>& partner) {
  double w = 0;
  for (size_t i = 0; i < partner.size(); ++i)
    if (partner[i] > static_cast<int>(i)) w = std::max(w, cost(static_cast<Eigen::Index>(i), partner[i]));
  return w;
}

/// The two swaps of chords (a, b) and (c, d): {a, d}, {c, b} and {a, c}, {d, b}.
std::array<std::array<std::array<int, 2>, 2>, 2> swaps_of(std::array<int, 2> x, std::array<int, 2> y) {
  const int i = x[0], j = x[1], k = y[0], l = y[1];
  return {{{{{i, l}, {k, j}}}, {{{i, k}, {l, j}}}}};
}

}  // namespace

FlowDislocation remove_flow_dislocations(const ClosedCurve& curve, const Segmentation& seg,
                                         const Eigen::MatrixXd& cost,
                                         const std::vector<int>& partner,
                                         const EmbeddedLayout& first,
                                         const InteriorVertexOptions& interior,
                                         const FlowDislocationOptions& options,
                                         const Deadline& deadline) {
  FlowDislocation out{partner, first, 0, 0};
  if (!options.enabled) return out;
  const int n = seg.size();
  auto locked = [&](int k) { return !seg.locked.empty() && seg.locked[static_cast<size_t>(k)]; };
  for (;;) {
    const EmbeddedLayout& cur = out.layout;
    const int segments = cur.layout.segments;
    const int interior_before = cur.interior_vertices();
    if (interior_before == 0) break;
    const double worst = worst_cost(cost, out.partner);
    // Edges of the dual cycles: crossings (quads) with a corner at an interior vertex.
    // Each gives two swaps; those passing (a) are judged cheapest first.
    struct Swap {
      std::array<std::array<int, 2>, 2> pairs;
      double increase;
    };
    std::vector<Swap> candidates;
    std::set<std::array<int, 2>> seen;
    for (const auto& q : cur.layout.quads) {
      if (std::none_of(q.corners.begin(), q.corners.end(), [&](int c) { return c >= segments; })) continue;
      const std::array<int, 2> key{std::min(q.chords[0], q.chords[1]), std::max(q.chords[0], q.chords[1])};
      if (!seen.insert(key).second) continue;
      const auto& ca = cur.layout.chords[static_cast<size_t>(key[0])].ends;
      const auto& cb = cur.layout.chords[static_cast<size_t>(key[1])].ends;
      if (locked(ca[0]) || locked(ca[1]) || locked(cb[0]) || locked(cb[1])) continue;
      const double before = cost(ca[0], ca[1]) + cost(cb[0], cb[1]);
      for (const auto& pairs : swaps_of(ca, cb)) {
        // (a) no new match worse than the worst one before the swap.
        const double c0 = cost(pairs[0][0], pairs[0][1]), c1 = cost(pairs[1][0], pairs[1][1]);
        if (c0 > worst + options.cost_tolerance || c1 > worst + options.cost_tolerance) continue;
        candidates.push_back({pairs, c0 + c1 - before});
      }
    }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Swap& a, const Swap& b) { return a.increase < b.increase; });
    std::optional<EmbeddedLayout> chosen;
    std::vector<int> chosen_partner;
    for (const Swap& sw : candidates) {
      deadline.check("layout");
      std::vector<int> p = out.partner;
      for (const auto& pr : sw.pairs) {
        p[static_cast<size_t>(pr[0])] = pr[1];
        p[static_cast<size_t>(pr[1])] = pr[0];
      }
      // (b) connected and fewer cycles: topology first (cheap), then the embedding.
      if (!polychord_graph_connected(p) || polychord_interior_vertices(p) >= interior_before) continue;
      ++out.evaluated;
      std::optional<EmbeddedLayout> l = embed_polychords(curve, seg, p, interior, deadline);
      if (!l || l->interior_vertices() >= interior_before) continue;
      // (c) better quads.
      if (!better_quality(l->quality, cur.quality, options.quality_tolerance)) continue;
      chosen = std::move(l);
      chosen_partner = std::move(p);
      break;
    }
    if (!chosen) break;
    out.partner = std::move(chosen_partner);
    out.layout = std::move(*chosen);
    ++out.swaps;
    if (out.swaps > n) break;  // cannot happen: every swap removes an interior vertex
  }
  return out;
}

}  // namespace sketchlift::quad
