#include "core/quad/interval_assignment.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <stdexcept>

#include "core/union_find.h"

namespace sketchlift::quad {
namespace {

}  // namespace

IntervalAssignment assign_intervals(const std::vector<int>& minimum,
                                    const std::vector<double>& length,
                                    const std::vector<SumConstraint>& constraints,
                                    const IntervalOptions& options, const Deadline& deadline) {
  const size_t n = minimum.size();
  if (length.size() != n) throw std::invalid_argument("assign_intervals: length size mismatch");
  for (const SumConstraint& c : constraints) {
    for (const auto& side : c.sides) {
      for (int s : side) {
        if (s < 0 || static_cast<size_t>(s) >= n) {
          throw std::invalid_argument("assign_intervals: span index out of range");
        }
      }
    }
  }
  // (1) Single span = single span: the same class.
  UnionFind uf(n);
  for (const SumConstraint& c : constraints) {
    if (c.sides[0].size() == 1 && c.sides[1].size() == 1) uf.unite(c.sides[0][0], c.sides[1][0]);
  }
  std::vector<int> base_count(n, 0);
  std::vector<double> cls_length(n, 0.0);
  long long budget_base = 0;
  for (size_t s = 0; s < n; ++s) {
    const size_t r = static_cast<size_t>(uf.find(static_cast<int>(s)));
    base_count[r] = std::max({base_count[r], minimum[s], 1});
    cls_length[r] = std::max(cls_length[r], length[s]);
    budget_base += std::max(minimum[s], 1);
  }
  // Constraints over classes, as class -> multiplicity on each side.
  struct ClassConstraint {
    std::array<std::map<int, int>, 2> mult;
  };
  std::vector<ClassConstraint> cc(constraints.size());
  for (size_t k = 0; k < constraints.size(); ++k) {
    for (int side = 0; side < 2; ++side) {
      for (int s : constraints[k].sides[static_cast<size_t>(side)]) ++cc[k].mult[static_cast<size_t>(side)][uf.find(s)];
    }
  }
  std::vector<int> cls_count;
  auto sum = [&](const std::map<int, int>& m) {
    long long total = 0;
    for (const auto& [c, k] : m) total += static_cast<long long>(k) * cls_count[static_cast<size_t>(c)];
    return total;
  };

  // (2) Greedy raises, in constraint order, until a fixpoint or the budget is spent. When the
  // budget runs out (an infeasible cycle of constraints keeps raising), the constraints left
  // unequal are dropped and the greedy restarts from the minimums without them, so one
  // conflict does not inflate the whole network; dropped ones end up in `violated`.
  std::vector<char> active(cc.size(), 1);
  for (int round = 0; round < 4; ++round) {
    cls_count = base_count;
    long long budget = static_cast<long long>(options.max_growth * static_cast<double>(budget_base)) + 64;
    bool changed = true;
    while (changed && budget > 0) {
      deadline.check("layout");
      changed = false;
      for (size_t k = 0; k < cc.size() && budget > 0; ++k) {
        if (!active[k]) continue;
        for (;;) {
          const long long a = sum(cc[k].mult[0]), b = sum(cc[k].mult[1]);
          if (a == b) break;
          const size_t lo = a < b ? 0 : 1;
          const auto& small = cc[k].mult[lo];
          const auto& big = cc[k].mult[1 - lo];
          int best = -1;
          double best_ratio = -1;
          for (const auto& [c, m] : small) {
            const auto it = big.find(c);
            const int gain = m - (it == big.end() ? 0 : it->second);
            if (gain <= 0) continue;
            const double ratio = cls_length[static_cast<size_t>(c)] / cls_count[static_cast<size_t>(c)];
            if (ratio > best_ratio) {  // map order: ties go to the lowest class id
              best_ratio = ratio;
              best = c;
            }
          }
          if (best < 0 || budget <= 0) break;
          ++cls_count[static_cast<size_t>(best)];
          --budget;
          changed = true;
        }
      }
    }
    if (budget > 0) break;  // converged (possibly with unhelpable constraints left unequal)
    bool dropped = false;
    for (size_t k = 0; k < cc.size(); ++k) {
      if (active[k] && sum(cc[k].mult[0]) != sum(cc[k].mult[1])) {
        active[k] = 0;
        dropped = true;
      }
    }
    if (!dropped) break;
  }

  IntervalAssignment out;
  out.count.resize(n);
  for (size_t s = 0; s < n; ++s) out.count[s] = cls_count[static_cast<size_t>(uf.find(static_cast<int>(s)))];
  for (size_t k = 0; k < cc.size(); ++k) {
    if (sum(cc[k].mult[0]) != sum(cc[k].mult[1])) out.violated.push_back(static_cast<int>(k));
  }
  return out;
}

}  // namespace sketchlift::quad
