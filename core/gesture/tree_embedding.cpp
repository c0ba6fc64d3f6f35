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

double wrapped_difference(double a, double b) {
  double d = std::abs(a - b);
  if (d > M_PI) d = 2 * M_PI - d;
  return d;
}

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
  // Directions (atan2) of every bone from its parent's location, for the triplet angles.
  auto down = std::make_shared<std::vector<Eigen::MatrixXd>>(n);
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
    (*down)[i] = std::move(d);
  }
  auto bind = std::make_shared<std::vector<double>>(n, M_PI);
  for (int i = 0; i < n; ++i) {
    const int p = s.node_parent[i];
    if (p >= 0 && s.node_parent[p] >= 0) (*bind)[i] = bind_angle(s, s.node_parent[p], p, i);
  }
  const std::vector<NodeCandidates>* cands = input.candidates;
  const std::vector<int> parent = s.node_parent;
  const CostOptions options = input.costs.options;
  mrf.ternary = [down, bind, cands, parent, options](int i, int ag, int ap, int a) {
    const int p = parent[i];
    // Direction p -> g is the reverse of g -> p.
    const double to_parent = (*down)[p](ag, ap) + M_PI;
    const double to_child = (*down)[i](ap, a);
    const double gamma = wrapped_difference(std::remainder(to_parent, 2 * M_PI),
                                            std::remainder(to_child, 2 * M_PI));
    const bool shared = shares_contour((*cands)[parent[p]].list[ag], (*cands)[p].list[ap],
                                       (*cands)[i].list[a]);
    return angle_cost(gamma, (*bind)[i], shared, options);
  };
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

Embedding embed_skeleton(const EmbeddingInput& input, const EmbeddingOptions& options,
                         const Deadline* deadline) {
  const GestureSkeleton& s = *input.skeleton;
  const auto& cand = *input.candidates;
  const TreeMrf mrf = matching_mrf(input, deadline);
  const double eps = input.costs.samples->epsilon;

  std::vector<int> terminals;
  for (int i = 1; i < s.nodes(); ++i)
    if (s.terminal(i)) terminals.push_back(i);
  // Per terminal: its best tangent locations, then -1 = occluded (grid locations only).
  std::vector<std::vector<int>> choices(terminals.size());
  std::vector<std::vector<double>> choice_cost(terminals.size());
  for (size_t t = 0; t < terminals.size(); ++t) {
    const NodeCandidates& nc = cand[terminals[t]];
    for (int k = 0; k < std::min(nc.grid_begin, options.terminal_choices); ++k) {
      choices[t].push_back(k);
      choice_cost[t].push_back(nc.list[k].unary);
    }
    choices[t].push_back(-1);
    choice_cost[t].push_back(1.0);
  }
  using Tuple = std::vector<int>;
  auto tuple_cost = [&](const Tuple& x) {
    double c = 0.0;
    for (size_t t = 0; t < x.size(); ++t) c += choice_cost[t][x[t]];
    return c;
  };
  auto terminals_overlap = [&](const Tuple& x) {
    for (size_t a = 0; a < x.size(); ++a)
      for (size_t b = a + 1; b < x.size(); ++b) {
        const int ca = choices[a][x[a]], cb = choices[b][x[b]];
        if (ca < 0 || cb < 0) continue;
        if ((cand[terminals[a]].list[ca].position - cand[terminals[b]].list[cb].position).norm() <
            2 * eps)
          return true;
      }
    return false;
  };
  using Entry = std::pair<double, Tuple>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  std::set<Tuple> seen;
  const Tuple first(terminals.size(), 0);
  queue.emplace(tuple_cost(first), first);
  seen.insert(first);
  std::vector<Tuple> deferred;

  Embedding best;
  best.energy = kInf;
  bool best_ok = false;
  int tried = 0;
  auto try_tuple = [&](const Tuple& x) {
    std::vector<std::vector<int>> allowed(s.nodes());
    for (size_t t = 0; t < x.size(); ++t) {
      const int c = choices[t][x[t]];
      const NodeCandidates& nc = cand[terminals[t]];
      if (c >= 0) allowed[terminals[t]] = {c};
      else
        for (int k = nc.grid_begin; k < static_cast<int>(nc.list.size()); ++k)
          allowed[terminals[t]].push_back(k);
    }
    const MrfSolution sol = solve_tree_mrf(mrf, allowed, deadline);
    ++tried;
    if (!std::isfinite(sol.energy)) return;
    Embedding e;
    for (int i = 0; i < s.nodes(); ++i) e.joints.push_back(cand[i].list[sol.labels[i]]);
    e.energy = sol.energy;
    evaluate_global(input, options, e);
    const bool ok = e.coverage >= options.min_coverage && e.overlaps == 0;
    if ((ok && !best_ok) || (ok == best_ok && e.score() < best.score())) {
      best = std::move(e);
      best_ok = ok;
    }
  };
  // The unrestricted minimum of E_match first (every terminal free), then the assignments.
  try_tuple(Tuple{});
  while (!queue.empty() && tried < options.max_assignments) {
    Tuple x = queue.top().second;
    queue.pop();
    for (size_t t = 0; t < x.size(); ++t) {
      if (x[t] + 1 >= static_cast<int>(choices[t].size())) continue;
      Tuple y = x;
      ++y[t];
      if (seen.insert(y).second) queue.emplace(tuple_cost(y), y);
    }
    if (terminals_overlap(x)) {
      deferred.push_back(std::move(x));
      continue;
    }
    try_tuple(x);
  }
  for (size_t k = 0; k < deferred.size() && tried < options.max_assignments; ++k)
    try_tuple(deferred[k]);
  if (!std::isfinite(best.energy))
    throw Unsolvable("/drawing", "no embedding of the skeleton on the drawing satisfies the "
                                 "contour orientation constraints");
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
