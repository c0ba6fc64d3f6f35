// core/gesture/depth_order.cpp
#include "core/gesture/depth_order.h"

#include <algorithm>
#include <limits>

#include "core/sketch/gestalt_continuity.h"

namespace sketchlift::gesture {
namespace {

struct BoneHit {
  int child = -1;    ///< bone (parent(child), child), -1 when none
  double t = 0.0;    ///< 0 at the parent, 1 at the child
  double distance = std::numeric_limits<double>::infinity();
};

BoneHit nearest_bone(const GestureSkeleton& s, const std::vector<Vec2>& x, const Vec2& p) {
  BoneHit best;
  for (int i = 1; i < s.nodes(); ++i) {
    const Vec2 a = x[s.node_parent[i]], b = x[i];
    const Vec2 ab = b - a;
    const double l2 = ab.squaredNorm();
    const double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
    const double d = (a + t * ab - p).norm();
    if (d < best.distance) best = {i, t, d};
  }
  return best;
}

}  // namespace

std::vector<DepthOrder> depth_orders(const sketch::Junctions& junctions, const Drawing& drawing,
                                     const GestureSkeleton& s, const std::vector<Vec2>& x,
                                     const std::vector<double>& radius, double epsilon,
                                     const DepthOrderOptions& options) {
  std::vector<DepthOrder> out;
  for (const sketch::TJunction& tj : junctions.t_junctions) {
    const Polyline2& stem = drawing.strokes[tj.stem.stroke];
    const sketch::EndFrame f = sketch::end_frame(stem, tj.stem.at_end, epsilon);
    const Vec2 probe_back = f.point - options.stem_probe * epsilon * f.outward;
    const Vec2 probe_front = tj.point + epsilon * f.outward;
    const BoneHit back = nearest_bone(s, x, probe_back);
    const BoneHit front = nearest_bone(s, x, probe_front);
    if (back.child < 0 || front.child < 0) continue;
    auto r_of = [&](const BoneHit& h) {
      return (1 - h.t) * radius[s.node_parent[h.child]] + h.t * radius[h.child];
    };
    if (back.distance > options.max_bone_distance * r_of(back) + epsilon ||
        front.distance > options.max_bone_distance * r_of(front) + epsilon)
      continue;
    DepthOrder o;
    if (back.child == front.child) {
      const int near = back.t >= 0.5 ? back.child : s.node_parent[back.child];
      const int far = near == back.child ? s.node_parent[back.child] : back.child;
      o.terms = {{near, 1.0}, {far, -1.0}};
    } else {
      const int bp = s.node_parent[back.child], fp = s.node_parent[front.child];
      const bool adjacent = bp == fp || bp == front.child || fp == back.child;
      o.terms = {{back.child, back.t}, {bp, 1 - back.t}, {front.child, -front.t}, {fp, -(1 - front.t)}};
      o.margin = adjacent ? 0.0 : r_of(back) + r_of(front);
    }
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace sketchlift::gesture
