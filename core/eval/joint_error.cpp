// core/eval/joint_error.cpp
#include "core/eval/joint_error.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"

namespace sketchlift::eval {

JointError joint_error(const std::vector<Vec3>& estimate, const std::vector<Vec3>& reference,
                       double height, const JointErrorOptions& options) {
  if (estimate.size() != reference.size())
    throw InvalidInput("/joints", "estimate has " + std::to_string(estimate.size()) +
                                      " joints, reference " + std::to_string(reference.size()));
  if (estimate.empty()) throw InvalidInput("/joints", "no joints to compare");
  if (!std::isfinite(height) || height <= 0.0)
    throw InvalidInput("/height", "character height must be positive");
  Vec3 ce = Vec3::Zero(), cr = Vec3::Zero();
  for (size_t j = 0; j < estimate.size(); ++j) {
    if (!estimate[j].allFinite() || !reference[j].allFinite())
      throw InvalidInput("/joints/" + std::to_string(j), "joint position is not finite");
    ce += estimate[j];
    cr += reference[j];
  }
  const double n = static_cast<double>(estimate.size());
  JointError out;
  if (options.align_translation) out.translation = (cr - ce) / n;
  double sum = 0.0;
  for (size_t j = 0; j < estimate.size(); ++j) {
    const double d = (estimate[j] + out.translation - reference[j]).norm() / height;
    out.per_joint.push_back(d);
    sum += d;
    out.max = std::max(out.max, d);
  }
  out.mean = sum / n;
  return out;
}

double character_height(const std::vector<Vec3>& points, const Vec3& up) {
  if (!(up.norm() > 0.0)) throw InvalidInput("/up", "up direction must not be zero");
  const Vec3 u = up.normalized();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Vec3& p : points) {
    lo = std::min(lo, p.dot(u));
    hi = std::max(hi, p.dot(u));
  }
  return points.empty() ? 0.0 : hi - lo;
}

}  // namespace sketchlift::eval
