// IpBuilder and solve_ip(): the one translation unit that includes CBC, Cgl, Osi and Clp.
#include "core/solve/integer_program.h"

#include <CbcHeuristic.hpp>
#include <CbcModel.hpp>
#include <CglClique.hpp>
#include <CglGomory.hpp>
#include <CglKnapsackCover.hpp>
#include <CglMixedIntegerRounding2.hpp>
#include <CglProbing.hpp>
#include <CoinPackedMatrix.hpp>
#include <OsiClpSolverInterface.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/deadline.h"
#include "core/errors.h"
#include "core/solve/bounds.h"

namespace sketchlift::solve {
namespace {

/// CBC spells "no bound" as +-COIN_DBL_MAX.
std::vector<double> coin_bounds(const Eigen::VectorXd& v, double infinity) {
  std::vector<double> out(static_cast<size_t>(v.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i) out[static_cast<size_t>(i)] = std::clamp(v[i], -infinity, infinity);
  return out;
}

/// The program loaded into a Clp solver interface, integer columns marked, output silenced.
void load(const IntegerProgram& ip, OsiClpSolverInterface& solver) {
  const double inf = solver.getInfinity();
  std::vector<int> row_index, col_index;
  std::vector<double> value;
  for (int c = 0; c < ip.rows.outerSize(); ++c) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(ip.rows, c); it; ++it) {
      row_index.push_back(static_cast<int>(it.row()));
      col_index.push_back(static_cast<int>(it.col()));
      value.push_back(it.value());
    }
  }
  CoinPackedMatrix matrix(true, row_index.data(), col_index.data(), value.data(),
                          static_cast<CoinBigIndex>(value.size()));
  matrix.setDimensions(static_cast<int>(ip.rows.rows()), ip.variables());
  const std::vector<double> col_lo = coin_bounds(ip.lower, inf), col_hi = coin_bounds(ip.upper, inf);
  const std::vector<double> row_lo = coin_bounds(ip.row_lower, inf), row_hi = coin_bounds(ip.row_upper, inf);
  solver.loadProblem(matrix, col_lo.data(), col_hi.data(), ip.cost.data(), row_lo.data(), row_hi.data());
  for (int j = 0; j < ip.variables(); ++j)
    if (ip.integer[static_cast<size_t>(j)]) solver.setInteger(j);
  solver.messageHandler()->setLogLevel(0);
  solver.setHintParam(OsiDoReducePrint, true, OsiHintTry);
}

void check_sizes(const IntegerProgram& ip) {
  const Eigen::Index n = ip.cost.size(), m = ip.rows.rows();
  if (ip.lower.size() != n || ip.upper.size() != n || static_cast<Eigen::Index>(ip.integer.size()) != n ||
      ip.rows.cols() != n || ip.row_lower.size() != m || ip.row_upper.size() != m) {
    throw std::invalid_argument("solve_ip: sizes of the integer program disagree");
  }
}

}  // namespace

double IntegerProgram::max_violation(const Eigen::VectorXd& x) const {
  double v = 0.0;
  if (rows.rows() > 0) {
    const Eigen::VectorXd ax = rows * x;
    for (Eigen::Index i = 0; i < ax.size(); ++i) v = std::max(v, range_violation(ax[i], row_lower[i], row_upper[i]));
  }
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    v = std::max(v, range_violation(x[j], lower[j], upper[j]));
    if (integer[static_cast<size_t>(j)]) v = std::max(v, std::abs(x[j] - std::round(x[j])));
  }
  return v;
}

int IpBuilder::add_variable(double lower, double upper, double cost, bool integer) {
  cost_.push_back(cost);
  lower_.push_back(lower);
  upper_.push_back(upper);
  integer_.push_back(integer ? 1 : 0);
  return static_cast<int>(cost_.size()) - 1;
}

void IpBuilder::add_row(const LinearTerms& terms, double lower, double upper) {
  const int row = static_cast<int>(row_lower_.size());
  for (const auto& [j, a] : terms) {
    if (j < 0 || j >= variables()) throw std::invalid_argument("IpBuilder::add_row: variable index out of range");
    rows_.emplace_back(row, j, a);
  }
  row_lower_.push_back(lower);
  row_upper_.push_back(upper);
}

IntegerProgram IpBuilder::build() const {
  IntegerProgram ip;
  ip.cost = to_vector(cost_);
  ip.lower = to_vector(lower_);
  ip.upper = to_vector(upper_);
  ip.integer = integer_;
  ip.rows.resize(static_cast<Eigen::Index>(row_lower_.size()), variables());
  ip.rows.setFromTriplets(rows_.begin(), rows_.end());  // duplicates are summed
  ip.rows.makeCompressed();
  ip.row_lower = to_vector(row_lower_);
  ip.row_upper = to_vector(row_upper_);
  return ip;
}

IpSolution solve_ip(const IntegerProgram& ip, const IpOptions& options, const Deadline* deadline,
                    const Eigen::VectorXd* start) {
  check_sizes(ip);
  const int n = ip.variables();
  if (start && start->size() != n) throw std::invalid_argument("solve_ip: start has the wrong size");
  if (deadline) deadline->check("integer program");
  if (n == 0) return {};
  double seconds = options.max_seconds;
  if (deadline) seconds = std::min(seconds, deadline->remaining_seconds());

  OsiClpSolverInterface solver;
  load(ip, solver);
  CbcModel model(solver);
  model.setLogLevel(0);
  model.messageHandler()->setLogLevel(0);
  model.solver()->messageHandler()->setLogLevel(0);
  model.setNumberThreads(0);
  model.setNumberStrong(0);
  model.setMaximumNodes(options.max_nodes);
  model.setAllowableGap(options.absolute_gap);
  model.setUseElapsedTime(true);
  if (std::isfinite(seconds)) model.setMaximumSeconds(std::max(seconds, 1e-3));

  CglProbing probing;
  probing.setUsingObjective(1);
  probing.setMaxPass(1);
  probing.setMaxProbe(10);
  probing.setMaxLook(10);
  CglGomory gomory;
  gomory.setLimit(100);
  CglKnapsackCover knapsack;
  CglMixedIntegerRounding2 rounding_cuts;
  CglClique clique;
  clique.setStarCliqueReport(false);
  clique.setRowCliqueReport(false);
  model.addCutGenerator(&probing, -99, "Probing");
  model.addCutGenerator(&gomory, -99, "Gomory");
  model.addCutGenerator(&knapsack, -99, "Knapsack");
  model.addCutGenerator(&rounding_cuts, -99, "MixedIntegerRounding2");
  model.addCutGenerator(&clique, -99, "Clique");
  CbcRounding rounding(model);
  model.addHeuristic(&rounding);

  model.initialSolve();
  if (model.isInitialSolveProvenPrimalInfeasible()) throw Unsolvable("", "integer program: the constraints admit no solution");
  if (model.isInitialSolveProvenDualInfeasible()) throw Unsolvable("", "integer program: the objective is unbounded");
  if (start && ip.max_violation(*start) <= 1e-9) model.setBestSolution(start->data(), n, ip.objective(*start), true);
  model.branchAndBound();

  if (model.isProvenInfeasible()) throw Unsolvable("", "integer program: the constraints admit no integer solution");
  const double* best = model.bestSolution();
  if (!best) {
    if (model.isSecondsLimitReached()) throw DeadlineExceeded("the integer program ran out of time before a solution was found");
    throw Unsolvable("", "integer program: CBC found no solution (status " + std::to_string(model.status()) +
                             ", secondary " + std::to_string(model.secondaryStatus()) + ")");
  }
  IpSolution out;
  out.x = Eigen::Map<const Eigen::VectorXd>(best, n);
  for (int j = 0; j < n; ++j)
    if (ip.integer[static_cast<size_t>(j)]) out.x[j] = std::round(out.x[j]);
  out.objective = ip.objective(out.x);
  out.max_violation = ip.max_violation(out.x);
  out.status = model.isProvenOptimal() ? IpStatus::optimal : IpStatus::feasible;
  out.nodes = model.getNodeCount();
  out.out_of_time = out.status == IpStatus::feasible && model.isSecondsLimitReached();
  if (out.max_violation > 1e-6) {
    throw Unsolvable("", "integer program: CBC's solution violates a constraint by " + std::to_string(out.max_violation));
  }
  return out;
}

}  // namespace sketchlift::solve
