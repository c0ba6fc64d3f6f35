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

bool orientation_violated(const Candidate& a, const Candidate& b) {
  return a.contour >= 0 && a.contour == b.contour && a.side != b.side;
}

double angle_at(const Vec2& centre, const Vec2& a, const Vec2& b) {
  const Vec2 u = a - centre, v = b - centre;
  if (u.squaredNorm() < 1e-24 || v.squaredNorm() < 1e-24) return 0.0;
  return std::atan2(std::abs(u.x() * v.y() - u.y() * v.x()), u.dot(v));
}

BoneTerms bone_terms(const CostContext& c, const Candidate& a, const Candidate& b, double length) {
  BoneTerms t;
  if (orientation_violated(a, b)) {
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
  if (shared) {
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
  const bool chained = shared || (a.chain >= 0 && a.chain == b.chain);
  if (chained && !shared) t.conformity = 0.0;  // joined at a touch: straight, like a bridge
  t.consistency = chained ? 0.0 : 1.0;
  if (t.consistency == 0.0 && drawn > 1e-12) {
    const Vec2 d = (b.position - a.position) / drawn;
    if (!c.strokes->ray_hits(a.position, d, drawn).empty()) t.consistency = 1.0;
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
