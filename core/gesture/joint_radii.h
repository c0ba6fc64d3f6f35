// core/gesture/joint_radii.h — the radius of the body around each joint, the radius of the
// circular contour arc a drawing shows there (thesis 5.5 "Initialization").
#pragma once
#include <vector>

#include "core/rig/rig.h"

namespace sketchlift::gesture {

struct JointRadiiOptions {
  /// Fraction of a joint's influenced vertices, nearest first, that form the sphere-fitting
  /// region around it. Ours (the thesis follows Thierry et al., who grow a region).
  double region_fraction = 0.3;
  /// Radius given to a joint that influences no vertex, as a fraction of its longest
  /// adjacent bone. Ours.
  double fallback_fraction = 0.15;
};

/// Range of plausible contour-arc radii of one joint (rig model units).
struct JointRadius {
  double radius = 0.0;   ///< best-fitting sphere radius (least squares, centre at the joint)
  double min = 0.0;      ///< PCA: smallest cross-section radius of the region
  double max = 0.0;      ///< PCA: largest cross-section radius of the region
};

/// Per joint (Rig::joints order): a sphere centred at the joint fitted to the bind-pose
/// skinned vertices nearest to it among those it influences (radius = RMS distance), and
/// PCA of that region for the range of radii (sqrt(2 lambda) of the two largest principal
/// variances about the joint, clamped around the fitted radius). O(vertices log vertices).
std::vector<JointRadius> joint_radii(const rig::Rig& rig, const JointRadiiOptions& options = {});

}  // namespace sketchlift::gesture
