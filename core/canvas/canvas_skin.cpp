// core/canvas/canvas_skin.cpp
#include "core/canvas/canvas_skin.h"

#include <algorithm>

namespace sketchlift::canvas {

CanvasSkin canvas_skin(const Skeleton& s, const std::vector<int>& vertex_bone,
                       const std::vector<Vec2>& uv, const SkinOptions& o) {
  CanvasSkin out;
  out.joints.resize(vertex_bone.size());
  out.weights.resize(vertex_bone.size());
  const double beta = std::clamp(o.blend, 1e-6, 0.5);
  for (std::size_t v = 0; v < vertex_bone.size(); ++v) {
    const Bone& bone = s.bones[vertex_bone[v]];
    const double a = std::clamp(uv[v].y(), 0.0, 1.0);
    double w_child = 0, w_grand = 0;
    if (!s.children[bone.child].empty() && a > 1 - beta) w_child = 0.5 * (a - (1 - beta)) / beta;
    const int grand = s.parents[bone.parent];
    if (grand >= 0 && a < beta) w_grand = 0.5 * (beta - a) / beta;
    Eigen::Vector4i j(bone.parent, 0, 0, 0);
    Eigen::Vector4d w(1 - w_child - w_grand, 0, 0, 0);
    int slot = 1;
    if (w_child > 0) j[slot] = bone.child, w[slot++] = w_child;
    if (w_grand > 0) j[slot] = grand, w[slot++] = w_grand;
    out.joints[v] = j;
    out.weights[v] = w / w.sum();
  }
  return out;
}

}  // namespace sketchlift::canvas
