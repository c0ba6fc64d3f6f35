// core/quad/stable_matching.cpp — Irving's stable roommates (thesis 3.2.1).
#include "core/quad/stable_matching.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <string>

#include "core/errors.h"

namespace sketchlift::quad {
namespace {

/// The reduced preference table of Irving's algorithm: pref[i] in order, alive[i][j] marks
/// pairs still possible (always symmetric).
class Table {
 public:
  explicit Table(std::vector<std::vector<int>> pref)
      : pref_(std::move(pref)), n_(static_cast<int>(pref_.size())),
        alive_(n_, std::vector<char>(n_, 0)) {
    for (int i = 0; i < n_; ++i)
      for (int j : pref_[i]) alive_[i][j] = 1;
    // A pair is possible only if both list each other.
    for (int i = 0; i < n_; ++i)
      for (int j = 0; j < n_; ++j)
        if (alive_[i][j] != alive_[j][i]) alive_[i][j] = alive_[j][i] = 0;
  }
  int size() const { return n_; }
  bool alive(int a, int b) const { return alive_[a][b] != 0; }
  void remove(int a, int b) { alive_[a][b] = alive_[b][a] = 0; }
  /// k-th alive entry of i's list (0 = first), -1 if none.
  int nth(int i, int k) const {
    for (int j : pref_[i])
      if (alive_[i][j] && k-- == 0) return j;
    return -1;
  }
  int last(int i) const {
    for (auto it = pref_[i].rbegin(); it != pref_[i].rend(); ++it)
      if (alive_[i][*it]) return *it;
    return -1;
  }
  int count(int i) const {
    int c = 0;
    for (int j : pref_[i]) c += alive_[i][j];
    return c;
  }
  /// Alive entries of i's list after `after`, in order.
  std::vector<int> successors(int i, int after) const {
    std::vector<int> out;
    bool past = false;
    for (int j : pref_[i]) {
      if (past && alive_[i][j]) out.push_back(j);
      if (j == after) past = true;
    }
    return out;
  }

 private:
  std::vector<std::vector<int>> pref_;
  int n_;
  std::vector<std::vector<char>> alive_;
};

StableMatching solve(Table table) {
  const int n = table.size();
  StableMatching result;
  result.partner.assign(n, -1);
  std::vector<char> left_out(n, 0);

  // Phase 1: proposals. holder[j] is the proposer j holds; proposes_to[i] whom i proposes to.
  std::vector<int> holder(n, -1), proposes_to(n, -1);
  std::deque<int> free;
  for (int i = 0; i < n; ++i) free.push_back(i);
  auto drop_pair = [&](int a, int b) {
    table.remove(a, b);
    if (holder[a] == b) { holder[a] = -1; proposes_to[b] = -1; free.push_back(b); }
    if (holder[b] == a) { holder[b] = -1; proposes_to[a] = -1; free.push_back(a); }
  };
  while (!free.empty()) {
    const int i = free.front();
    free.pop_front();
    if (left_out[i] || proposes_to[i] != -1) continue;
    const int j = table.nth(i, 0);
    if (j < 0) {  // rejected by everyone: left out (the odd one, thesis 3.2.1)
      left_out[i] = 1;
      for (int k = 0; k < n; ++k)
        if (table.alive(i, k)) drop_pair(i, k);
      continue;
    }
    const int old = holder[j];
    proposes_to[i] = j;
    holder[j] = i;
    if (old >= 0 && old != i) { proposes_to[old] = -1; free.push_back(old); }
    for (int x : table.successors(j, i)) drop_pair(j, x);
  }

  // Phase 2: eliminate rotations until every list holds one entry.
  for (;;) {
    int start = -1;
    for (int i = 0; i < n; ++i)
      if (!left_out[i] && table.count(i) >= 2) { start = i; break; }
    if (start < 0) break;
    std::vector<int> ps{start};
    std::vector<int> pos(n, -1);
    pos[start] = 0;
    int cycle_from = -1;
    for (;;) {
      const int q = table.nth(ps.back(), 1);
      const int p = table.last(q);
      if (pos[p] >= 0) { cycle_from = pos[p]; break; }
      pos[p] = static_cast<int>(ps.size());
      ps.push_back(p);
    }
    const std::vector<int> x(ps.begin() + cycle_from, ps.end());
    const int r = static_cast<int>(x.size());
    std::vector<int> y(r), y_next(r);
    for (int k = 0; k < r; ++k) { y[k] = table.nth(x[k], 0); y_next[k] = table.nth(x[k], 1); }
    if (r % 2 == 1) {
      bool odd_party = true;
      for (int k = 0; k < r && odd_party; ++k) odd_party = x[k] == y[(k + (r + 1) / 2) % r];
      if (odd_party) { result.odd_party = x; break; }
    }
    for (int k = 0; k < r; ++k)
      for (int z : table.successors(y_next[k], x[k])) table.remove(y_next[k], z);
    bool emptied = false;
    for (int i = 0; i < n; ++i)
      if (!left_out[i] && table.count(i) == 0) emptied = true;
    if (emptied) { result.odd_party = x; break; }
  }

  for (int i = 0; i < n; ++i) {
    if (left_out[i] || table.count(i) != 1) continue;
    const int j = table.nth(i, 0);
    if (table.count(j) == 1 && table.nth(j, 0) == i) result.partner[i] = j;
  }
  return result;
}

}  // namespace

StableMatching stable_matching(const Eigen::MatrixXd& cost, const StableMatchingOptions& options) {
  const int n = static_cast<int>(cost.rows());
  if (cost.cols() != n) throw InvalidInput("/cost", "cost matrix is not square");
  const double tol = options.tie_tolerance > 0 ? options.tie_tolerance : 1e-300;
  auto key = [&](double c) -> long long {
    if (!std::isfinite(c) || c / tol > 9e18) return std::numeric_limits<long long>::max();
    if (c / tol < -9e18) return std::numeric_limits<long long>::min();
    return std::llround(c / tol);
  };
  std::vector<std::vector<int>> pref(n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j)
      if (j != i) pref[i].push_back(j);
    std::sort(pref[i].begin(), pref[i].end(), [&](int a, int b) {
      const long long ka = key(cost(i, a)), kb = key(cost(i, b));
      if (ka != kb) return ka < kb;
      if (!options.cyclic_ties) return a < b;
      return (a - i + n) % n < (b - i + n) % n;
    });
  }
  return solve(Table(std::move(pref)));
}

StableMatching stable_matching(const std::vector<std::vector<int>>& preferences) {
  const int n = static_cast<int>(preferences.size());
  for (int i = 0; i < n; ++i) {
    std::vector<char> seen(n, 0);
    const auto& p = preferences[i];
    bool ok = static_cast<int>(p.size()) == n - 1;
    for (int j : p) {
      if (!ok) break;
      ok = j >= 0 && j < n && j != i && !seen[j];
      if (ok) seen[j] = 1;
    }
    if (!ok)
      throw InvalidInput("/preferences/" + std::to_string(i),
                         "preference list must name every other participant exactly once");
  }
  return solve(Table(preferences));
}

double matching_cost_squared_mean(const Eigen::MatrixXd& cost, const std::vector<int>& partner) {
  const int n = static_cast<int>(partner.size());
  if (n < 2) return 0;
  double sum = 0;
  for (int i = 0; i < n; ++i)
    if (partner[i] >= 0) sum += cost(i, partner[i]) * cost(i, partner[i]);
  return sum / (2.0 * (n / 2));
}

double matching_cost_mean(const Eigen::MatrixXd& cost, const std::vector<int>& partner) {
  double sum = 0;
  int count = 0;
  for (std::size_t i = 0; i < partner.size(); ++i)
    if (partner[i] >= 0) { sum += cost(i, partner[i]); ++count; }
  return count ? sum / count : 0;
}

double matching_cost_worst(const Eigen::MatrixXd& cost, const std::vector<int>& partner) {
  double worst = 0;
  for (std::size_t i = 0; i < partner.size(); ++i)
    if (partner[i] >= 0) worst = std::max(worst, cost(i, partner[i]));
  return worst;
}

}  // namespace sketchlift::quad
