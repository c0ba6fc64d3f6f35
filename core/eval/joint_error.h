// core/eval/joint_error.h — per-joint position error of a reconstructed pose (thesis 5.8
// ground-truth comparison), as a fraction of the character's height.
#pragma once
#include <vector>

#include "core/geometry/types.h"

namespace sketchlift::eval {

struct JointErrorOptions {
  /// Shift the estimate by the difference of the two centroids first (the least-squares
  /// translation): a pose read off a drawing has no absolute placement.
  bool align_translation = true;
};

struct JointError {
  double mean = 0.0;             ///< mean per-joint distance / height
  double max = 0.0;              ///< largest per-joint distance / height
  std::vector<double> per_joint; ///< distance / height, in joint order
  Vec3 translation = Vec3::Zero();  ///< the alignment added to the estimate
};

/// Mean per-joint position error between `estimate` and `reference` (same joint order,
/// same frame), divided by `height` (e.g. character_height of the reference).
/// Throws InvalidInput for different sizes, no joints, non-finite values or height <= 0.
JointError joint_error(const std::vector<Vec3>& estimate, const std::vector<Vec3>& reference,
                       double height, const JointErrorOptions& options = {});

/// Extent of `points` along `up` (need not be unit): max - min of p . up/|up|.
double character_height(const std::vector<Vec3>& points, const Vec3& up);

}  // namespace sketchlift::eval
