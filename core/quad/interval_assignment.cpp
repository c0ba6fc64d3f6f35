#include "core/quad/interval_assignment.h"

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>

#include "core/errors.h"
#include "core/solve/integer_program.h"
#include "core/union_find.h"

namespace sketchlift::quad {
namespace {

/// The greedy of assign_intervals() (steps 1 and 2): counts per span.
std::vector<int> greedy_intervals(const std::vector<int>& minimum, const std::vector<double>& length,
                                  const std::vector<SumConstraint>& constraints,
                                  const IntervalOptions& options, const Deadline& deadline) {
  const size_t n = minimum.size();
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

  std::vector<int> count(n);
  for (size_t s = 0; s < n; ++s) count[s] = cls_count[static_cast<size_t>(uf.find(static_cast<int>(s)))];
  return count;
}

void check_indices(size_t n, const std::vector<double>& length, const std::vector<SumConstraint>& constraints) {
  if (length.size() != n) throw std::invalid_argument("assign_intervals: length size mismatch");
  for (const SumConstraint& c : constraints) {
    for (const auto& side : c.sides) {
      for (int s : side) {
        if (s < 0 || static_cast<size_t>(s) >= n) throw std::invalid_argument("assign_intervals: span index out of range");
      }
    }
  }
}

/// sides[0] - sides[1] at `count`.
long long difference(const SumConstraint& c, const std::vector<int>& count) {
  long long d = 0;
  for (int s : c.sides[0]) d += count[static_cast<size_t>(s)];
  for (int s : c.sides[1]) d -= count[static_cast<size_t>(s)];
  return d;
}

/// One connected system: constraints sharing spans, directly or through others.
struct ConstraintSystem {
  std::vector<int> spans;        ///< ascending
  std::vector<int> constraints;  ///< ascending
};

/// The connected systems of `constraints` over spans, in order of their first constraint.
/// Spans in no constraint belong to none. O(total side length).
std::vector<ConstraintSystem> constraint_systems(size_t n, const std::vector<SumConstraint>& constraints) {
  UnionFind uf(n);
  std::vector<char> used(n, 0);
  for (const SumConstraint& c : constraints) {
    int first = -1;
    for (const auto& side : c.sides) {
      for (int s : side) {
        used[static_cast<size_t>(s)] = 1;
        if (first < 0) first = s;
        uf.unite(first, s);
      }
    }
  }
  std::map<int, size_t> system_of_root;  // root span -> index into out
  std::vector<ConstraintSystem> out;
  for (size_t k = 0; k < constraints.size(); ++k) {
    const SumConstraint& c = constraints[k];
    const int any = !c.sides[0].empty() ? c.sides[0][0] : !c.sides[1].empty() ? c.sides[1][0] : -1;
    if (any < 0) continue;  // both sides empty: trivially equal
    const auto [it, fresh] = system_of_root.try_emplace(uf.find(any), out.size());
    if (fresh) out.emplace_back();
    out[it->second].constraints.push_back(static_cast<int>(k));
  }
  for (size_t s = 0; s < n; ++s) {
    if (used[s]) out[system_of_root.at(uf.find(static_cast<int>(s)))].spans.push_back(static_cast<int>(s));
  }
  return out;
}

/// The thesis' integer program restricted to one system, solved by CBC from `count` (the
/// greedy's counts, a feasible start). Writes the solution's counts into `count`; returns
/// whether CBC proved it optimal. `even`: every mismatch is an even count. Throws what solve_ip() throws, and DeadlineExceeded when
/// the time limit, not the node limit, stopped CBC.
bool solve_system(const ConstraintSystem& system, const std::vector<int>& lo,
                  const std::vector<SumConstraint>& constraints, const IntervalOptions& options,
                  double seconds, bool even, std::vector<int>& count) {
  // Every count stays below (1 + max_growth) x the largest minimum of its system, plus 8,
  // and above what the greedy gave it; the tighter the bound, the tighter the "unequal" rows.
  int largest = 1;
  for (int s : system.spans) largest = std::max({largest, lo[static_cast<size_t>(s)], count[static_cast<size_t>(s)]});
  const int upper = static_cast<int>(std::min(
      (1.0 + options.max_growth) * static_cast<double>(largest) + 8.0, static_cast<double>(std::numeric_limits<int>::max() / 64)));
  solve::IpBuilder b;
  std::map<int, int> var;  // span -> variable
  std::vector<double> start;
  for (int s : system.spans) {
    const double m = lo[static_cast<size_t>(s)];
    var[s] = b.add_variable(m, std::max<double>(upper, m), 1.0 / m, true);
    start.push_back(count[static_cast<size_t>(s)]);
  }
  for (int k : system.constraints) {
    std::map<int, double> coef;  // a span on both sides cancels
    for (int s : constraints[static_cast<size_t>(k)].sides[0]) coef[var.at(s)] += 1.0;
    for (int s : constraints[static_cast<size_t>(k)].sides[1]) coef[var.at(s)] -= 1.0;
    solve::LinearTerms row;
    double reach = 0.0;  // bound on |sides[0] - sides[1]|, in units of `upper`
    for (const auto& [j, a] : coef) {
      if (a != 0.0) row.push_back({j, a});
      reach += std::abs(a);
    }
    const double d = static_cast<double>(difference(constraints[static_cast<size_t>(k)], count));
    // sides[0] - sides[1] + over - under = 0; the slacks are integral at every vertex.
    const int over = b.add_variable(0.0, std::numeric_limits<double>::infinity(), 1.0, false);
    const int under = b.add_variable(0.0, std::numeric_limits<double>::infinity(), 1.0, false);
    if (even) {  // sides[0] - sides[1] = 2 y, y integer
      solve::LinearTerms parity(row.begin(), row.end());
      const double reach_count = static_cast<double>(upper) * std::max(reach, 1.0);
      const int y = b.add_variable(-reach_count, reach_count, 0.0, true);
      parity.push_back({y, -2.0});
      b.add_equality(parity, 0.0);
      start.resize(static_cast<size_t>(y) + 1, 0.0);
      start[static_cast<size_t>(y)] = d / 2;  // not integral when d is odd: CBC then starts without it
    }
    row.push_back({over, 1.0});
    row.push_back({under, -1.0});
    b.add_equality(row, 0.0);
    // over + under <= big * unequal: a mismatch of any size makes the constraint unequal.
    const double big = static_cast<double>(upper) * std::max(reach, 1.0);
    const int unequal = b.add_variable(0.0, 1.0, options.mismatch_weight, true);
    b.add_row({{over, 1.0}, {under, 1.0}, {unequal, -big}}, -std::numeric_limits<double>::infinity(), 0.0);
    start.resize(static_cast<size_t>(unequal) + 1, 0.0);
    start[static_cast<size_t>(over)] = std::max(0.0, -d);
    start[static_cast<size_t>(under)] = std::max(0.0, d);
    start[static_cast<size_t>(unequal)] = d != 0.0 ? 1.0 : 0.0;
  }
  const solve::IntegerProgram ip = b.build();
  solve::IpOptions o;
  o.max_seconds = seconds;
  o.max_nodes = options.solver_nodes;
  const Eigen::VectorXd x0 = Eigen::Map<const Eigen::VectorXd>(start.data(), static_cast<Eigen::Index>(start.size()));
  const solve::IpSolution sol = solve::solve_ip(ip, o, nullptr, &x0);
  if (sol.out_of_time) {
    throw DeadlineExceeded("interval assignment: CBC's time limit (" + std::to_string(seconds) +
                           " s) ran out after " + std::to_string(sol.nodes) + " of its " +
                           std::to_string(options.solver_nodes) + " nodes");
  }
  for (int s : system.spans) count[static_cast<size_t>(s)] = static_cast<int>(sol.x[var.at(s)]);
  return sol.status == solve::IpStatus::optimal;
}

}  // namespace

double interval_cost(const std::vector<int>& minimum, const std::vector<SumConstraint>& constraints,
                     const std::vector<int>& count, double mismatch_weight) {
  double cost = 0.0;
  for (const SumConstraint& c : constraints) {
    const long long d = std::llabs(difference(c, count));
    cost += (d != 0 ? mismatch_weight : 0.0) + static_cast<double>(d);
  }
  for (size_t s = 0; s < minimum.size(); ++s) {
    const int m = std::max(minimum[s], 1);
    cost += static_cast<double>(count[s] - m) / m;
  }
  return cost;
}

IntervalAssignment assign_intervals(const std::vector<int>& minimum,
                                    const std::vector<double>& length,
                                    const std::vector<SumConstraint>& constraints,
                                    const IntervalOptions& options, const Deadline& deadline) {
  const size_t n = minimum.size();
  check_indices(n, length, constraints);
  IntervalAssignment out;
  out.count = greedy_intervals(minimum, length, constraints, options, deadline);
  out.method = IntervalMethod::greedy;
  if (options.use_solver) {
    const double budget = std::min(options.solver_seconds, deadline.remaining_seconds());
    std::vector<int> lo(n);
    for (size_t s = 0; s < n; ++s) lo[s] = std::max(minimum[s], 1);
    const Deadline::Clock::time_point begin = Deadline::Clock::now();
    bool all_optimal = true, all_solved = true;
    for (const ConstraintSystem& system : constraint_systems(n, constraints)) {
      deadline.check("interval assignment");
      const double spent = std::chrono::duration<double>(Deadline::Clock::now() - begin).count();
      if (spent >= budget) {
        throw DeadlineExceeded("interval assignment: CBC's time limit (" + std::to_string(budget) +
                               " s) ran out before every system was solved");
      }
      std::vector<int> count = out.count;
      try {
        all_optimal &= solve_system(system, lo, constraints, options, budget - spent, false, count);
      } catch (const DeadlineExceeded&) {
        throw;
      } catch (const Error&) {  // CBC failed: this system keeps the greedy
        all_solved = false;
        continue;
      }
      for (int s : system.spans) out.count[static_cast<size_t>(s)] = count[static_cast<size_t>(s)];
      const bool odd = std::any_of(system.constraints.begin(), system.constraints.end(), [&](int k) {
        return difference(constraints[static_cast<size_t>(k)], out.count) % 2 != 0;
      });
      if (!options.even_mismatch || !odd) continue;
      const double spent_even = std::chrono::duration<double>(Deadline::Clock::now() - begin).count();
      try {
        const bool optimal = solve_system(system, lo, constraints, options, budget - spent_even, true, count);
        all_optimal &= optimal;
      } catch (const DeadlineExceeded&) {
        throw;
      } catch (const Error&) {  // CBC failed: this system keeps the odd mismatches
        all_solved = false;
        continue;
      }
      for (int s : system.spans) out.count[static_cast<size_t>(s)] = count[static_cast<size_t>(s)];
    }
    out.method = all_solved && all_optimal ? IntervalMethod::optimal : IntervalMethod::limited;
  }
  for (size_t k = 0; k < constraints.size(); ++k)
    if (difference(constraints[k], out.count) != 0) out.violated.push_back(static_cast<int>(k));
  out.cost = interval_cost(minimum, constraints, out.count, options.mismatch_weight);
  return out;
}

}  // namespace sketchlift::quad
