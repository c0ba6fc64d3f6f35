// core/canvas/canvas_skin.h — linear-blend skin weights of a canvas: each part follows the
// joint at its bone's start, blending with the neighbouring part's joint near each end.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/canvas/skeleton.h"

namespace sketchlift::canvas {

struct SkinOptions {
  /// Fraction of a bone at each end over which its vertices blend toward the joint driving
  /// the part beyond (weights 1/2 - 1/2 exactly at the joint). Ours.
  double blend = 0.2;
};

/// Up to four influences per vertex (glTF JOINTS_0 / WEIGHTS_0): joint indices into the
/// skeleton, weights >= 0 summing to 1.
struct CanvasSkin {
  std::vector<Eigen::Vector4i> joints;
  std::vector<Eigen::Vector4d> weights;
};

/// A vertex of bone (p -> c) at axial position a in [0, 1] is driven by joint p (rotating p
/// turns the bone); within `blend` of the child end it blends toward c (when c drives other
/// bones), within `blend` of the parent end toward p's parent. Continuous across a joint.
CanvasSkin canvas_skin(const Skeleton& skeleton, const std::vector<int>& vertex_bone,
                       const std::vector<Vec2>& uv, const SkinOptions& options = {});

}  // namespace sketchlift::canvas
