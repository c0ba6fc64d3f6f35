// core/gesture/tree_mrf.cpp
#include "core/gesture/tree_mrf.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/deadline.h"
#include "core/errors.h"

namespace sketchlift::gesture {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

using Tables = MrfCache::Tables;

/// The upward pass. Indices are into `allowed`. message[c](a, b): least energy of the
/// subtree of c with c's parent at a and c at b (a = 0 for the root); kept for the root and
/// the node whose min-marginals are asked. tables[c]: what child c adds to its parent i's
/// message, min over c's labels of message[c](b, k) + ternary with i's parent at a and i at
/// b, and the minimising k.
struct UpPass {
  std::vector<std::vector<int>> allowed;
  std::vector<std::vector<int>> children;
  std::vector<Eigen::MatrixXd> message;
  std::vector<std::shared_ptr<const Tables>> tables;
};

/// One finite label of a scanned node: its subtree (or outside) energy, the direction and
/// contour the triplet cost reads (AngleTriplets), its index into `allowed`.
struct Entry {
  double value;
  double angle;
  int contour;
  int index;
};

/// Sorts the entries by (value, index) for scan. With `bounded` (the triplet costs lie in
/// [0, 1], AngleTriplets) the entries above the least value + 1 are dropped first: the best
/// sum is at most the least value + 1, so scan stops before any of them.
void sort_entries(std::vector<Entry>& e, bool bounded) {
  if (bounded && !e.empty()) {
    double least = e[0].value;
    for (const Entry& x : e) least = std::min(least, x.value);
    const double reach = least + 1.0;
    e.erase(std::remove_if(e.begin(), e.end(), [&](const Entry& x) { return x.value > reach; }),
            e.end());
  }
  std::sort(e.begin(), e.end(), [](const Entry& x, const Entry& y) {
    return x.value < y.value || (x.value == y.value && x.index < y.index);
  });
}

/// min over entries of value + cost(entry), entries by increasing value: as cost >= 0 the
/// scan stops at the first value above the best sum. Ties go to the lowest index.
template <class Cost>
void scan(const std::vector<Entry>& entries, const Cost& cost, double& best, int& best_k) {
  best = kInf;
  best_k = 0;
  for (const Entry& en : entries) {
    if (en.value > best) break;
    const double e = en.value + cost(en);
    if (e < best || (e == best && en.index < best_k)) {
      best = e;
      best_k = en.index;
    }
  }
}

/// C_n's cost of the bend between the bone directions `u` and `v` (atan2 angles, or such an
/// angle + pi; either order gives the same number, |u - v| being exact): the angle gamma in
/// [0, pi] between them against the preferred `bind`, with width `sigma`.
double bend_cost(double u, double v, double bind, double sigma) {
  // Both in [-pi, 2 pi]: their difference is within 3 pi of 0.
  double gamma = std::abs(u - v);
  if (gamma > 2 * M_PI) gamma -= 2 * M_PI;
  if (gamma > M_PI) gamma = 2 * M_PI - gamma;
  const double d = gamma - bind;
  return 1.0 - std::exp(-d * d / (2 * sigma * sigma));
}

/// AngleTriplets' cost between a fixed bone direction (`query`) and the entry's, by the
/// same bend_cost as AngleTriplets::operator().
struct AngleCost {
  double query = 0.0;
  int mid = -1;         ///< contour of the middle joint's label
  bool shared = false;  ///< the fixed outer joint's contour equals mid (>= 0)
  double bind = 0.0, sigma_shared = 0.0, sigma_other = 0.0;
  double operator()(const Entry& en) const {
    return bend_cost(query, en.angle, bind, shared && en.contour == mid ? sigma_shared : sigma_other);
  }
};

/// message[c] from c's unary and pairwise costs and its children's tables.
Eigen::MatrixXd message_of(const TreeMrf& mrf, const UpPass& u, int c) {
  const int i = mrf.parent[c];
  const int ki = i < 0 ? 1 : static_cast<int>(u.allowed[i].size());
  const int kc = static_cast<int>(u.allowed[c].size());
  Eigen::MatrixXd m(ki, kc);
  for (int a = 0; a < ki; ++a)
    for (int b = 0; b < kc; ++b) {
      const int lb = u.allowed[c][b];
      m(a, b) = mrf.unary[c][lb] + (i < 0 ? 0.0 : mrf.pairwise[c](u.allowed[i][a], lb));
    }
  for (int d : u.children[c]) m += u.tables[d]->contribution;
  return m;
}

/// The tables of child c (parent i, grandparent p) from message[c].
std::shared_ptr<const Tables> child_tables(const TreeMrf& mrf, const UpPass& u, int c,
                                           const Eigen::MatrixXd& message) {
  const int i = mrf.parent[c], p = mrf.parent[i];
  const auto& allowed = u.allowed;
  const int kp = p < 0 ? 1 : static_cast<int>(allowed[p].size());
  const int ki = static_cast<int>(allowed[i].size());
  const int kc = static_cast<int>(allowed[c].size());
  const AngleTriplets* angles = mrf.angles.get();
  const bool triplet = p >= 0 && (angles || mrf.ternary);
  auto t = std::make_shared<Tables>();
  t->contribution.resize(kp, ki);
  t->best_child.resize(kp, ki);
  std::vector<Entry> entries;
  entries.reserve(kc);
  for (int b = 0; b < ki; ++b) {
    const int lb = allowed[i][b];
    entries.clear();
    for (int k = 0; k < kc; ++k) {
      const double v = message(b, k);
      if (!(v < kInf)) continue;
      const int lk = allowed[c][k];
      entries.push_back({v, angles ? angles->direction[c](lb, lk) : 0.0,
                         angles ? angles->contour[c][lk] : -1, k});
    }
    sort_entries(entries, angles != nullptr);
    double best = kInf;
    int best_k = 0;
    if (!triplet) {
      if (!entries.empty()) { best = entries[0].value; best_k = entries[0].index; }
      for (int a = 0; a < kp; ++a) {
        t->contribution(a, b) = best;
        t->best_child(a, b) = best_k;
      }
      continue;
    }
    AngleCost cost;
    if (angles) {
      cost.mid = angles->contour[i][lb];
      cost.bind = angles->bind[c];
      cost.sigma_shared = angles->sigma_shared;
      cost.sigma_other = angles->sigma_other;
    }
    for (int a = 0; a < kp; ++a) {
      const int la = allowed[p][a];
      if (angles) {
        cost.query = angles->direction[i](la, lb) + M_PI;
        cost.shared = cost.mid >= 0 && angles->contour[p][la] == cost.mid;
        scan(entries, cost, best, best_k);
      } else {
        scan(entries, [&](const Entry& en) { return mrf.ternary(c, la, lb, allowed[c][en.index]); },
             best, best_k);
      }
      t->contribution(a, b) = best;
      t->best_child(a, b) = best_k;
    }
  }
  return t;
}

/// The cache key of child c: the allowed labels (as given) of c's subtree, parent and
/// grandparent.
std::vector<int> cache_key(const TreeMrf& mrf, const std::vector<std::vector<int>>& allowed_in,
                           const std::vector<int>& subtree, int c) {
  std::vector<int> key;
  auto add = [&](int v) {
    key.push_back(v);
    if (v >= static_cast<int>(allowed_in.size())) {
      key.push_back(0);
      return;
    }
    key.push_back(static_cast<int>(allowed_in[v].size()));
    key.insert(key.end(), allowed_in[v].begin(), allowed_in[v].end());
  };
  const int i = mrf.parent[c];
  add(i);
  if (mrf.parent[i] >= 0) add(mrf.parent[i]);
  for (int v : subtree) add(v);
  return key;
}

UpPass up_pass(const TreeMrf& mrf, const std::vector<std::vector<int>>& allowed_in,
               const Deadline* deadline, MrfCache* cache, int keep_message) {
  const int n = static_cast<int>(mrf.parent.size());
  UpPass u;
  u.allowed = allowed_in;
  u.allowed.resize(n);
  for (int i = 0; i < n; ++i) {
    if (!u.allowed[i].empty()) continue;
    for (int a = 0; a < static_cast<int>(mrf.unary[i].size()); ++a) u.allowed[i].push_back(a);
  }
  for (int i = 0; i < n; ++i)
    if (u.allowed[i].empty())
      throw Unsolvable("", "tree MRF node " + std::to_string(i) + " has no labels");
  u.children.resize(n);
  for (int i = 1; i < n; ++i) u.children[mrf.parent[i]].push_back(i);
  u.message.resize(n);
  u.tables.resize(n);
  std::vector<std::vector<int>> subtree(cache ? n : 0);
  if (cache) cache->begin_pass(&mrf);
  for (int c = n - 1; c >= 1; --c) {
    if (deadline) deadline->check("pose-from-gesture: tree dynamic program");
    std::vector<int> key;
    if (cache) {
      subtree[c].push_back(c);
      for (int d : u.children[c]) subtree[c].insert(subtree[c].end(), subtree[d].begin(), subtree[d].end());
      key = cache_key(mrf, allowed_in, subtree[c], c);
      if (auto t = cache->find(c, key)) {
        u.tables[c] = std::move(t);
        ++cache->hits;
        if (c == keep_message) u.message[c] = message_of(mrf, u, c);
        continue;
      }
      ++cache->misses;
    }
    Eigen::MatrixXd m = message_of(mrf, u, c);
    u.tables[c] = child_tables(mrf, u, c, m);
    if (cache) cache->store(c, std::move(key), u.tables[c]);
    if (c == keep_message) u.message[c] = std::move(m);
  }
  u.message[0] = message_of(mrf, u, 0);
  if (cache) cache->end_pass();
  return u;
}

/// Labels (indices into allowed) of every node not yet set (-1), parents first, from the
/// upward pass' argmins.
void backtrack(const TreeMrf& mrf, const UpPass& u, std::vector<int>& index) {
  for (int i = 1; i < static_cast<int>(index.size()); ++i) {
    if (index[i] >= 0) continue;
    const int p = mrf.parent[i];
    const int a = mrf.parent[p] < 0 ? 0 : index[mrf.parent[p]];
    index[i] = u.tables[i]->best_child(a, index[p]);
  }
}

std::vector<int> to_labels(const UpPass& u, const std::vector<int>& index) {
  std::vector<int> out(index.size());
  for (size_t i = 0; i < index.size(); ++i) out[i] = u.allowed[i][index[i]];
  return out;
}

/// outside[k] of node_min_marginals for the path step p -> i (grandparent g): per (a, b),
/// the least over g's labels x of inner(x, a) + ternary(i, x, a, b), and the minimising x.
void outside_step(const TreeMrf& mrf, const UpPass& u, int i, const Eigen::MatrixXd& inner,
                  Eigen::MatrixXd& o, Eigen::MatrixXi& arg) {
  const int p = mrf.parent[i], g = mrf.parent[p];
  const int kg = static_cast<int>(inner.rows());
  const int kp = static_cast<int>(u.allowed[p].size());
  const int ki = static_cast<int>(u.allowed[i].size());
  const AngleTriplets* angles = mrf.angles.get();
  const bool triplet = g >= 0 && (angles || mrf.ternary);
  o.resize(kp, ki);
  arg = Eigen::MatrixXi::Zero(kp, ki);
  std::vector<Entry> entries;
  entries.reserve(kg);
  for (int a = 0; a < kp; ++a) {
    const int la = u.allowed[p][a];
    entries.clear();
    for (int x = 0; x < kg; ++x) {
      const double v = inner(x, a);
      if (!(v < kInf)) continue;
      const bool data = angles && g >= 0;
      const int lx = g >= 0 ? u.allowed[g][x] : 0;
      entries.push_back({v, data ? angles->direction[p](lx, la) + M_PI : 0.0,
                         data ? angles->contour[g][lx] : -1, x});
    }
    sort_entries(entries, angles != nullptr);
    AngleCost cost;
    if (angles && triplet) {
      cost.mid = angles->contour[p][la];
      cost.bind = angles->bind[i];
      cost.sigma_shared = angles->sigma_shared;
      cost.sigma_other = angles->sigma_other;
    }
    for (int b = 0; b < ki; ++b) {
      const int lb = u.allowed[i][b];
      double best = kInf;
      int best_g = 0;
      if (!triplet) {
        if (!entries.empty()) { best = entries[0].value; best_g = entries[0].index; }
      } else if (angles) {
        cost.query = angles->direction[i](la, lb);
        cost.shared = cost.mid >= 0 && angles->contour[i][lb] == cost.mid;
        scan(entries, cost, best, best_g);
      } else {
        scan(entries,
             [&](const Entry& en) { return mrf.ternary(i, u.allowed[g][en.index], la, lb); },
             best, best_g);
      }
      o(a, b) = best;
      arg(a, b) = best_g;
    }
  }
}

}  // namespace

double AngleTriplets::operator()(const std::vector<int>& parent, int i, int ag, int ap,
                                 int a) const {
  const int p = parent[i];
  // Direction p -> g is the reverse of g -> p.
  const double to_parent = direction[p](ag, ap) + M_PI;
  const double to_child = direction[i](ap, a);
  const int c = contour[p][ap];
  const bool shared = c >= 0 && contour[parent[p]][ag] == c && contour[i][a] == c;
  return bend_cost(to_parent, to_child, bind[i], shared ? sigma_shared : sigma_other);
}

void MrfCache::begin_pass(const TreeMrf* mrf) {
  if (mrf != mrf_) current_.clear();
  mrf_ = mrf;
  previous_ = std::move(current_);
  current_.clear();
}

std::shared_ptr<const MrfCache::Tables> MrfCache::find(int node, const Key& key) {
  auto k = std::pair<int, Key>(node, key);
  if (const auto it = current_.find(k); it != current_.end()) return it->second;
  const auto it = previous_.find(k);
  if (it == previous_.end()) return nullptr;
  auto t = it->second;
  current_.emplace(std::move(k), t);
  return t;
}

void MrfCache::store(int node, Key key, std::shared_ptr<const Tables> tables) {
  current_.emplace(std::pair<int, Key>(node, std::move(key)), std::move(tables));
}

MrfSolution solve_tree_mrf(const TreeMrf& mrf, const std::vector<std::vector<int>>& allowed,
                           const Deadline* deadline, MrfCache* cache) {
  const UpPass u = up_pass(mrf, allowed, deadline, cache, -1);
  const int n = static_cast<int>(mrf.parent.size());
  std::vector<int> index(n, -1);
  MrfSolution out;
  int root_best = 0;
  out.energy = u.message[0](0, 0);
  for (int b = 1; b < u.message[0].cols(); ++b)
    if (u.message[0](0, b) < out.energy) { out.energy = u.message[0](0, b); root_best = b; }
  index[0] = root_best;
  backtrack(mrf, u, index);
  out.labels = to_labels(u, index);
  return out;
}

NodeMarginals node_min_marginals(const TreeMrf& mrf, int node,
                                 const std::vector<std::vector<int>>& allowed,
                                 const Deadline* deadline, MrfCache* cache) {
  UpPass u = up_pass(mrf, allowed, deadline, cache, node);
  const int n = static_cast<int>(mrf.parent.size());
  NodeMarginals out;
  out.labels = u.allowed[node];
  std::vector<int> path;  // root .. node
  for (int v = node; v >= 0; v = mrf.parent[v]) path.push_back(v);
  std::reverse(path.begin(), path.end());
  const int kn = static_cast<int>(u.allowed[node].size());
  std::vector<int> via(kn, 0);  // per label of node: its parent's label index
  // outside[k](a, b): least energy of every term outside message[path[k]], with the parent
  // at a and path[k] at b; up_arg[k](a, b) the grandparent's label index attaining it.
  std::vector<Eigen::MatrixXd> outside(path.size());
  std::vector<Eigen::MatrixXi> up_arg(path.size());
  for (size_t k = 1; k < path.size(); ++k) {
    if (deadline) deadline->check("pose-from-gesture: tree dynamic program");
    const int i = path[k], p = path[k - 1], g = mrf.parent[p];
    const int kg = g < 0 ? 1 : static_cast<int>(u.allowed[g].size());
    const int kp = static_cast<int>(u.allowed[p].size());
    // inner(a_g, a_p): everything but i's subtree and i's own triplet, given (g, p).
    Eigen::MatrixXd inner(kg, kp);
    for (int x = 0; x < kg; ++x)
      for (int a = 0; a < kp; ++a)
        inner(x, a) = mrf.unary[p][u.allowed[p][a]] +
                      (g < 0 ? 0.0 : mrf.pairwise[p](u.allowed[g][x], u.allowed[p][a]));
    for (int s : u.children[p])
      if (s != i) inner += u.tables[s]->contribution;
    if (k >= 2) inner += outside[k - 1];
    outside_step(mrf, u, i, inner, outside[k], up_arg[k]);
  }
  out.energy.assign(kn, kInf);
  if (path.size() == 1) {
    for (int b = 0; b < kn; ++b) out.energy[b] = u.message[node](0, b);
  } else {
    const Eigen::MatrixXd total = outside.back() + u.message[node];
    for (int b = 0; b < kn; ++b)
      for (int a = 0; a < total.rows(); ++a)
        if (total(a, b) < out.energy[b]) { out.energy[b] = total(a, b); via[b] = a; }
  }
  auto shared = std::make_shared<UpPass>(std::move(u));
  const TreeMrf* m = &mrf;
  out.labelling = [shared, m, path, via, up_arg, n](int b) {
    std::vector<int> index(n, -1);
    const size_t last = path.size() - 1;
    index[path[last]] = b;
    if (last >= 1) index[path[last - 1]] = via[b];
    for (size_t k = last; k >= 2; --k)
      index[path[k - 2]] = up_arg[k](index[path[k - 1]], index[path[k]]);
    backtrack(*m, *shared, index);
    return to_labels(*shared, index);
  };
  return out;
}

double mrf_energy(const TreeMrf& mrf, const std::vector<int>& labels) {
  double e = 0.0;
  const int n = static_cast<int>(mrf.parent.size());
  for (int i = 0; i < n; ++i) {
    e += mrf.unary[i][labels[i]];
    const int p = mrf.parent[i];
    if (p < 0) continue;
    e += mrf.pairwise[i](labels[p], labels[i]);
    if (mrf.parent[p] >= 0 && mrf.ternary) e += mrf.ternary(i, labels[mrf.parent[p]], labels[p], labels[i]);
  }
  return e;
}

}  // namespace sketchlift::gesture
