// core/gesture/embedding_costs.cpp
#include "core/gesture/embedding_costs.h"

#include <algorithm>

namespace sketchlift::gesture {

double circle_alignment(const CostContext& c, const Vec2& centre, double r, bool terminal,
                        std::vector<int>* aligned) {
  const ContourSamples& cs = *c.samples;
  const int n = c.options.circle_samples;
  const double reach = std::min(cs.epsilon, 0.5 * r);
  const double cos_alpha = std::cos(c.options.alpha_degrees * M_PI / 180.0);
  int matched = 0;
  if (aligned) aligned->clear();
  for (int k = 0; k < n; ++k) {
    const double t = 2.0 * M_PI * k / n;
    const Vec2 dir(std::cos(t), std::sin(t));
    const Vec2 sc = centre + r * dir;
    bool hit = false;
    c.sample_grid->for_each_within(sc, reach, [&](int i) {
      if (std::abs(dir.dot(cs.samples[i].normal)) < cos_alpha) return;
      hit = true;
      if (aligned) aligned->push_back(i);
    });
    matched += hit ? 1 : 0;
  }
  if (aligned) {
    std::sort(aligned->begin(), aligned->end());
    aligned->erase(std::unique(aligned->begin(), aligned->end()), aligned->end());
  }
  const double fraction = static_cast<double>(matched) / n;
  if (terminal && fraction < c.options.terminal_fraction) return 1.0;
  return 1.0 - fraction;
}

void set_matched_chains(const ContourSamples& cs, Candidate& c) {
  c.chains.clear();
  for (int k : c.aligned) c.chains.push_back(cs.samples[k].chain);
  if (c.sample >= 0) c.chains.push_back(cs.samples[c.sample].chain);
  std::sort(c.chains.begin(), c.chains.end());
  c.chains.erase(std::unique(c.chains.begin(), c.chains.end()), c.chains.end());
}

namespace {

bool share_chain(const std::vector<int>& a, const std::vector<int>& b) {
  for (size_t x = 0, y = 0; x < a.size() && y < b.size();) {
    if (a[x] == b[y]) return true;
    (a[x] < b[y] ? x : y) += 1;
  }
  return false;
}

}  // namespace

bool orientation_violated(const Candidate& a, const Candidate& b) {
  return a.contour >= 0 && a.contour == b.contour && a.side != b.side;
}

double angle_at(const Vec2& centre, const Vec2& a, const Vec2& b) {
  const Vec2 u = a - centre, v = b - centre;
  if (u.squaredNorm() < 1e-24 || v.squaredNorm() < 1e-24) return 0.0;
  return std::atan2(std::abs(u.x() * v.y() - u.y() * v.x()), u.dot(v));
}

namespace {

/// The matched samples of a location (sorted, unique): aligned plus the originating sample.
void matched_samples(const Candidate& c, std::vector<int>& out) {
  out = c.aligned;
  if (c.sample >= 0 && !std::binary_search(out.begin(), out.end(), c.sample))
    out.insert(std::lower_bound(out.begin(), out.end(), c.sample), c.sample);
}

}  // namespace

BoneContour bone_contour(const ContourSamples& cs, const Candidate& a, const Candidate& b) {
  BoneContour out;
  thread_local std::vector<int> ma, mb;
  matched_samples(a, ma);
  matched_samples(b, mb);
  if (ma.empty() || mb.empty()) return out;
  // Samples are numbered stroke by stroke in arc order, so sorted indices are grouped by
  // stroke: walk both lists stroke by stroke.
  size_t i = 0, j = 0;
  while (i < ma.size() && j < mb.size()) {
    const int sa = cs.samples[ma[i]].stroke, sb = cs.samples[mb[j]].stroke;
    if (sa != sb) {
      (sa < sb ? i : j) = sa < sb ? i + 1 : j + 1;
      continue;
    }
    size_t ie = i, je = j;
    while (ie < ma.size() && cs.samples[ma[ie]].stroke == sa) ++ie;
    while (je < mb.size() && cs.samples[mb[je]].stroke == sa) ++je;
    // Closest pair along the stroke (two pointers; the wrap-around pairs when closed).
    int best_a = ma[i], best_b = mb[j];
    double best = cs.arc_between(best_a, best_b);
    for (size_t x = i, y = j; x < ie && y < je;) {
      const double d = cs.arc_between(ma[x], mb[y]);
      if (d < best) { best = d; best_a = ma[x]; best_b = mb[y]; }
      (cs.samples[ma[x]].s < cs.samples[mb[y]].s ? x : y) += 1;
    }
    if (cs.closed[sa])
      for (auto [x, y] : {std::pair{ma[i], mb[je - 1]}, std::pair{ma[ie - 1], mb[j]}})
        if (cs.arc_between(x, y) < best) { best = cs.arc_between(x, y); best_a = x; best_b = y; }
    const ContourSample& pa = cs.samples[best_a];
    const ContourSample& pb = cs.samples[best_b];
    const double chord = (pa.point - pb.point).norm();
    out.excess = std::min(out.excess, best - chord);
    const double lo = std::min(pa.s, pb.s), hi = std::max(pa.s, pb.s);
    out.segments.push_back({sa, lo, hi, cs.closed[sa] && best < hi - lo - 1e-9, best_a, best_b, best});
    out.chained = true;
    i = ie;
    j = je;
  }
  if (out.chained) return out;
  thread_local std::vector<int> ca, cb;
  ca.clear();
  cb.clear();
  for (int k : ma) ca.push_back(cs.samples[k].chain);
  for (int k : mb) cb.push_back(cs.samples[k].chain);
  std::sort(ca.begin(), ca.end());
  std::sort(cb.begin(), cb.end());
  for (size_t x = 0, y = 0; x < ca.size() && y < cb.size() && !out.chained;) {
    if (ca[x] == cb[y]) out.chained = true;
    else (ca[x] < cb[y] ? x : y) += 1;
  }
  return out;
}

namespace {

/// The end-joints lie on opposite sides of the stroke at the segment's ends.
bool opposite_sides(const ContourSamples& cs, const Candidate& a, const Candidate& b,
                    const BoneContour::Segment& g) {
  auto side = [&](const Candidate& j, int sample) {
    const ContourSample& p = cs.samples[sample];
    return (j.position - p.point).dot(p.normal) >= 0;
  };
  return side(a, g.end_a) != side(b, g.end_b);
}

}  // namespace

bool orientation_violated(const CostContext& c, const Candidate& a, const Candidate& b,
                          const BoneContour& contour) {
  const ContourSamples& cs = *c.samples;
  const double min_arc = c.options.orientation_min_arc * cs.epsilon;
  for (const BoneContour::Segment& g : contour.segments)
    if (g.arc >= min_arc && opposite_sides(cs, a, b, g)) return true;
  return orientation_violated(a, b) &&
         cs.samples[a.sample].stroke != cs.samples[b.sample].stroke;
}

bool crosses_own_contour(const CostContext& c, const Candidate& a, const Candidate& b,
                         const BoneContour& contour) {
  const double min_arc = c.options.orientation_min_arc * c.samples->epsilon;
  for (const BoneContour::Segment& g : contour.segments)
    if (g.arc < min_arc && opposite_sides(*c.samples, a, b, g)) return true;
  return false;
}

BoneTerms bone_terms(const CostContext& c, const Candidate& a, const Candidate& b, double length) {
  BoneTerms t;
  BoneContour bc;
  if (c.options.matched_contours) bc = bone_contour(*c.samples, a, b);
  if (c.options.matched_contours ? orientation_violated(c, a, b, bc)
                                 : orientation_violated(a, b)) {
    t.total = std::numeric_limits<double>::infinity();
    return t;
  }
  const double sigma = c.sigma();
  const double drawn = (a.position - b.position).norm();
  const double dl = drawn - length;
  if (c.options.additive_length) {
    const double s = drawn > length ? sigma / 3.0 : c.options.foreshortening_sigma * sigma;
    t.length = std::min(drawn > length ? c.options.stretch_cap : c.options.max_length_cost,
                        dl * dl / (2 * s * s));
  } else {
    const double s = drawn > length ? sigma / 3.0 : sigma;
    t.length = 1.0 - std::exp(-dl * dl / (2 * s * s));
  }

  const bool shared = a.contour >= 0 && a.contour == b.contour;
  t.conformity = 1.0;
  bool chained = shared || (a.chain >= 0 && a.chain == b.chain);
  const bool matched_only = !chained && !c.options.matched_contours &&
                            c.options.matched_chains && share_chain(a.chains, b.chains);
  chained = chained || matched_only;
  if (c.options.matched_contours) {
    chained = bc.chained;
    // Only across a bridge or a touch: the contour is taken as straight (C_cf = 0).
    if (std::isfinite(bc.excess))
      t.conformity = 1.0 - std::exp(-bc.excess * bc.excess / (2 * sigma * sigma));
    else if (chained)
      t.conformity = 0.0;
  } else if (shared) {
    const ContourSample& sa = c.samples->samples[a.sample];
    const ContourSample& sb = c.samples->samples[b.sample];
    if (sa.stroke == sb.stroke) {
      const double arc = c.samples->arc_between(a.sample, b.sample);
      const double chord = (sa.point - sb.point).norm();
      const double d = arc - chord;
      t.conformity = 1.0 - std::exp(-d * d / (2 * sigma * sigma));
    } else {
      t.conformity = 0.0;
    }
  }
  if (!c.options.matched_contours && chained && !shared)
    t.conformity = 0.0;  // joined at a touch: straight, like a bridge
  t.consistency = chained ? 0.0 : 1.0;
  if (t.consistency == 0.0 && c.options.matched_contours && crosses_own_contour(c, a, b, bc))
    t.consistency = 1.0;
  if (t.consistency == 0.0 && drawn > 1e-12) {
    const Vec2 d = (b.position - a.position) / drawn;
    if (!c.options.matched_contours || c.options.cross_any_stroke) {
      if (c.strokes->ray_crosses(a.position, d, drawn)) t.consistency = 1.0;
    } else {
      for (const geometry::PolylineHit& h : c.strokes->ray_hits(a.position, d, drawn)) {
        bool own = false;
        for (const BoneContour::Segment& g : bc.segments)
          own = own || (h.polyline == g.stroke && (h.s >= g.lo && h.s <= g.hi) != g.wraps);
        if (own) {
          t.consistency = 1.0;
          break;
        }
      }
    }
  }
  const double wc = c.options.consistency_weight;
  const double contour = 1.0 - (1.0 - t.conformity) * (1.0 - wc * t.consistency);
  t.total = c.options.additive_length
                ? contour + t.length
                : 1.0 - (1.0 - t.length) * (1.0 - t.conformity) * (1.0 - wc * t.consistency);
  return t;
}

double bone_cost(const CostContext& c, const Candidate& a, const Candidate& b, double length) {
  return bone_terms(c, a, b, length).total;
}

double upright_cost(const CostOptions& o, const Candidate& a, const Candidate& b, double bind_up) {
  const Vec2 d = b.position - a.position;
  const double n = d.norm();
  if (n < 1e-12) return 0.0;
  const double drawn_up = -d.y() / n;  // drawing y points down
  return o.upright_weight * std::max(0.0, -drawn_up * bind_up);
}

}  // namespace sketchlift::gesture
