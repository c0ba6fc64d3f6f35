// core/solve/bounds.h — small pieces both solver adapters (quadratic_program.cpp,
// integer_program.cpp) share when they build programs and check answers.
#pragma once
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

namespace sketchlift::solve {

/// A std::vector as an Eigen vector (a copy).
inline Eigen::VectorXd to_vector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

/// How far `value` lies outside [lo, hi] (0 inside); an infinite bound never binds.
inline double range_violation(double value, double lo, double hi) {
  double v = 0.0;
  if (std::isfinite(lo)) v = std::max(v, lo - value);
  if (std::isfinite(hi)) v = std::max(v, value - hi);
  return v;
}

}  // namespace sketchlift::solve
