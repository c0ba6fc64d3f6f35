// core/gesture/tree_embedding.cpp
#include "core/gesture/tree_embedding.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <queue>
#include <set>

#include "core/deadline.h"
#include "core/errors.h"

namespace sketchlift::gesture {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Bind-pose angle at node p between its parent g and its child i (3D, view-independent).
double bind_angle(const GestureSkeleton& s, int g, int p, int i) {
  const Vec3 a = s.bind[s.node_joint[g]] - s.bind[s.node_joint[p]];
  const Vec3 b = s.bind[s.node_joint[i]] - s.bind[s.node_joint[p]];
  if (a.norm() < 1e-12 || b.norm() < 1e-12) return M_PI;
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

/// Vertical share of the bind bone parent(i) -> i along the rig's up (model +Y).
double bind_up(const GestureSkeleton& s, int i) {
  const Vec3 b = s.bind[s.node_joint[i]] - s.bind[s.node_joint[s.node_parent[i]]];
  return b.norm() > 0 ? b.y() / b.norm() : 0.0;
}

bool shares_contour(const Candidate& a, const Candidate& b, const Candidate& c) {
  return a.contour >= 0 && a.contour == b.contour && b.contour == c.contour;
}

}  // namespace

std::vector<int> bone_segment(const ContourSamples& cs, const Candidate& a, const Candidate& b) {
  std::vector<int> out;
  if (a.sample < 0 || b.sample < 0 || a.side != b.side) return out;
  const ContourSample& sa = cs.samples[a.sample];
  const ContourSample& sb = cs.samples[b.sample];
  if (sa.stroke != sb.stroke) return out;
  const double lo = std::min(sa.s, sb.s), hi = std::max(sa.s, sb.s);
  const bool wrap = cs.closed[sa.stroke] && hi - lo > 0.5 * cs.stroke_length[sa.stroke];
  for (int k : cs.stroke_samples[sa.stroke]) {
    const double s = cs.samples[k].s;
    const bool inside = s >= lo && s <= hi;
    if (inside != wrap || s == lo || s == hi) out.push_back(k);
  }
  return out;
}

TreeMrf matching_mrf(const EmbeddingInput& input, const Deadline* deadline) {
  const GestureSkeleton& s = *input.skeleton;
  const auto& cand = *input.candidates;
  const int n = s.nodes();
  TreeMrf mrf;
  mrf.parent = s.node_parent;
  mrf.unary.resize(n);
  mrf.pairwise.resize(n);
  // The triplet costs as data (directions of every bone from its parent's location, bind
  // angles, contours), which the dynamic program evaluates inline.
  auto angles = std::make_shared<AngleTriplets>();
  angles->direction.resize(n);
  for (int i = 0; i < n; ++i) {
    for (const Candidate& c : cand[i].list) mrf.unary[i].push_back(c.unary);
    const int p = s.node_parent[i];
    if (p < 0) continue;
    if (deadline) deadline->check("pose-from-gesture: bone costs");
    const auto& cp = cand[p].list;
    const auto& ci = cand[i].list;
    const double length = s.node_length[i] * input.scale;
    const double up = bind_up(s, i);
    Eigen::MatrixXd m(cp.size(), ci.size());
    Eigen::MatrixXd d(cp.size(), ci.size());
    for (size_t a = 0; a < cp.size(); ++a)
      for (size_t b = 0; b < ci.size(); ++b) {
        m(a, b) = bone_cost(input.costs, cp[a], ci[b], length) +
                  upright_cost(input.costs.options, cp[a], ci[b], up);
        const Vec2 v = ci[b].position - cp[a].position;
        d(a, b) = std::atan2(v.y(), v.x());
      }
    mrf.pairwise[i] = std::move(m);
    angles->direction[i] = std::move(d);
  }
  angles->bind.assign(n, M_PI);
  for (int i = 0; i < n; ++i) {
    const int p = s.node_parent[i];
    if (p >= 0 && s.node_parent[p] >= 0) angles->bind[i] = bind_angle(s, s.node_parent[p], p, i);
  }
  const std::vector<int> parent = s.node_parent;
  const CostOptions& options = input.costs.options;
  angles->contour.resize(n);
  for (int i = 0; i < n; ++i)
    for (const Candidate& c : cand[i].list) angles->contour[i].push_back(c.contour);
  angles->sigma_shared = options.angle_sigma_shared;
  angles->sigma_other = options.angle_sigma_other;
  mrf.angles = angles;
  // The same costs as a function, for mrf_energy.
  mrf.ternary = [angles, parent](int i, int ag, int ap, int a) { return (*angles)(parent, i, ag, ap, a); };
  return mrf;
}

EnergyTerms matching_terms(const EmbeddingInput& input, const std::vector<Candidate>& j) {
  const GestureSkeleton& s = *input.skeleton;
  const CostOptions& o = input.costs.options;
  EnergyTerms t;
  for (int i = 0; i < s.nodes(); ++i) {
    t.unary += j[i].unary;
    const int p = s.node_parent[i];
    if (p < 0) continue;
    const BoneTerms b = bone_terms(input.costs, j[p], j[i], s.node_length[i] * input.scale);
    if (!std::isfinite(b.total)) {
      t.total = kInf;
      return t;
    }
    t.length += b.length;
    t.conformity += b.conformity;
    t.consistency += b.consistency;
    t.contour += 1.0 - (1.0 - b.conformity) * (1.0 - o.consistency_weight * b.consistency);
    t.shared_bones += j[p].contour >= 0 && j[p].contour == j[i].contour ? 1 : 0;
    const double up = upright_cost(o, j[p], j[i], bind_up(s, i));
    t.upright += up;
    t.total += b.total + up;
    const int g = s.node_parent[p];
    if (g < 0) continue;
    const double gamma = angle_at(j[p].position, j[g].position, j[i].position);
    t.angle += angle_cost(gamma, bind_angle(s, g, p, i), shares_contour(j[g], j[p], j[i]), o);
  }
  t.total += t.unary + t.angle;
  return t;
}

double matching_energy(const EmbeddingInput& input, const std::vector<Candidate>& j) {
  return matching_terms(input, j).total;
}

void evaluate_global(const EmbeddingInput& input, const EmbeddingOptions& options, Embedding& e) {
  const GestureSkeleton& s = *input.skeleton;
  const ContourSamples& cs = *input.costs.samples;
  e.overlap_penalty = options.overlap_penalty;
  std::vector<char> covered(cs.samples.size(), 0);
  const double eps = cs.epsilon;
  auto mark = [&](const Vec2& p, double r) {
    input.costs.sample_grid->for_each_within(p, r, [&](int k) { covered[k] = 1; });
  };
  for (int i = 0; i < s.nodes(); ++i) {
    mark(e.joints[i].position, options.coverage_radii * e.joints[i].radius + eps);
    const int p = s.node_parent[i];
    if (p < 0) continue;
    const Vec2 a = e.joints[p].position, b = e.joints[i].position;
    const double r = options.coverage_radii * std::max(e.joints[p].radius, e.joints[i].radius) + eps;
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (0.5 * eps))));
    for (int k = 0; k <= steps; ++k) mark(a + (b - a) * (static_cast<double>(k) / steps), r);
  }
  const double total = static_cast<double>(cs.samples.size());
  e.coverage = total > 0 ? std::count(covered.begin(), covered.end(), 1) / total : 0.0;

  // Overlaps: same-side contour segments of bones that share no joint.
  std::vector<std::vector<int>> segment(s.nodes());
  for (int i = 1; i < s.nodes(); ++i)
    segment[i] = bone_segment(cs, e.joints[s.node_parent[i]], e.joints[i]);
  e.overlaps = 0;
  for (int i = 1; i < s.nodes(); ++i)
    for (int k = i + 1; k < s.nodes(); ++k) {
      if (segment[i].size() < 2 || segment[k].size() < 2) continue;
      const int pi = s.node_parent[i], pk = s.node_parent[k];
      if (pi == pk || pi == k || pk == i) continue;  // adjacent bones share a joint
      if (e.joints[i].side != e.joints[k].side) continue;
      std::vector<int> both;
      std::set_intersection(segment[i].begin(), segment[i].end(), segment[k].begin(),
                            segment[k].end(), std::back_inserter(both));
      if (both.size() >= 2) ++e.overlaps;
    }
}

namespace {

/// The acceptance order of 5.5.5: an embedding meeting the coverage without overlaps beats
/// one that does not; then the lower E_match + overlap penalty + coverage shortfall.
bool better(const Embedding& a, bool a_ok, const Embedding& b, bool b_ok,
            const EmbeddingOptions& o) {
  if (a_ok != b_ok) return a_ok;
  auto key = [&](const Embedding& e) {
    return e.score() + o.coverage_weight * std::max(0.0, o.min_coverage - e.coverage);
  };
  return key(a) < key(b);
}

}  // namespace

Embedding embed_skeleton(const EmbeddingInput& input, const EmbeddingOptions& options,
                         const Deadline* deadline) {
  const GestureSkeleton& s = *input.skeleton;
  const auto& cand = *input.candidates;
  const TreeMrf mrf = matching_mrf(input, deadline);
  const double eps = input.costs.samples->epsilon;
  std::vector<int> terminals;
  for (int i = 1; i < s.nodes(); ++i)
    if (s.terminal(i)) terminals.push_back(i);

  int tried = 0;
  auto make = [&](const std::vector<int>& labels, double energy) {
    Embedding e;
    for (int i = 0; i < s.nodes(); ++i) e.joints.push_back(cand[i].list[labels[i]]);
    e.energy = energy;
    evaluate_global(input, options, e);
    ++tried;
    return e;
  };
  auto ok = [&](const Embedding& e) {
    return e.coverage >= options.min_coverage && e.overlaps == 0;
  };
  // The unrestricted minimum of E_match first (every terminal free).
  // The terminal search changes one terminal at a time: the other subtrees' tables are reused.
  MrfCache cache;
  const MrfSolution free = solve_tree_mrf(mrf, {}, deadline, &cache);
  if (!std::isfinite(free.energy))
    throw Unsolvable("/drawing", "no embedding of the skeleton on the drawing satisfies the "
                                 "contour orientation constraints");
  std::vector<int> labels = free.labels;
  Embedding best = make(labels, free.energy);
  bool best_ok = ok(best);
  // Terminal by terminal, the others held: every placement of the terminal scored at once by
  // the exact E_match of the rest (min-marginals); the best few distinct placements are
  // embedded and judged by coverage and overlaps.
  for (int sweep = 0; sweep < options.sweeps; ++sweep) {
    bool changed = false;
    for (int t : terminals) {
      std::vector<std::vector<int>> allowed(s.nodes());
      for (int u : terminals)
        if (u != t) allowed[u] = {labels[u]};
      const NodeMarginals m = node_min_marginals(mrf, t, allowed, deadline, &cache);
      std::vector<int> order(m.labels.size());
      for (size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
      std::stable_sort(order.begin(), order.end(),
                       [&](int x, int y) { return m.energy[x] < m.energy[y]; });
      std::vector<Vec2> spots;
      for (int k : order) {
        if (static_cast<int>(spots.size()) >= options.terminal_choices) break;
        if (!std::isfinite(m.energy[k])) break;
        const Vec2 at = cand[t].list[m.labels[k]].position;
        bool near = false;
        for (const Vec2& q : spots) near = near || (q - at).norm() < options.spot_apart * eps;
        if (near) continue;
        spots.push_back(at);
        const std::vector<int> l = m.labelling(k);
        Embedding e = make(l, m.energy[k]);
        const bool e_ok = ok(e);
        if (better(e, e_ok, best, best_ok, options)) {
          best = std::move(e);
          best_ok = e_ok;
          changed = changed || l != labels;
          labels = l;
        }
      }
    }
    if (!changed) break;
  }
  best.assignments_tried = tried;
  return best;
}

std::vector<Embedding> symmetric_permutations(const EmbeddingInput& input, const Embedding& e,
                                              const EmbeddingOptions& options) {
  const auto& groups = input.skeleton->symmetric_groups;
  const int g = std::min<int>(static_cast<int>(groups.size()), 8);
  std::vector<Embedding> out;
  for (long mask = 0; mask < (1L << g) && static_cast<int>(out.size()) < options.max_permutations;
       ++mask) {
    Embedding p = e;
    for (int k = 0; k < g; ++k)
      if (mask & (1L << k))
        for (auto [a, b] : groups[k]) std::swap(p.joints[a], p.joints[b]);
    p.energy = matching_energy(input, p.joints);
    if (!std::isfinite(p.energy)) continue;
    evaluate_global(input, options, p);
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace sketchlift::gesture
