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
  double gap = std::numeric_limits<double>::infinity();     ///< |d - r(t)| of this bone
  /// the least gap of the competing bones that share no joint with this one
  double runner_up = std::numeric_limits<double>::infinity();
};

bool share_joint(const GestureSkeleton& s, int i, int k) {
  const int pi = s.node_parent[i], pk = s.node_parent[k];
  return i == k || pi == pk || pi == k || pk == i;
}

/// Per bone (by child node): the nearest point of the bone to p, its distance, and the gap
/// |d - r(t)| between p and the part's outline (r interpolated along the bone).
std::vector<BoneHit> bone_hits(const GestureSkeleton& s, const std::vector<Vec2>& x,
                               const std::vector<double>& radius, const Vec2& p) {
  std::vector<BoneHit> hits(s.nodes());
  for (int i = 1; i < s.nodes(); ++i) {
    const Vec2 a = x[s.node_parent[i]], b = x[i];
    const Vec2 ab = b - a;
    const double l2 = ab.squaredNorm();
    const double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
    const double d = (a + t * ab - p).norm();
    hits[i] = {i, t, d, std::abs(d - ((1 - t) * radius[s.node_parent[i]] + t * radius[i]))};
  }
  return hits;
}

/// The stem's part: the bone whose outline passes nearest the probe behind the stem's end;
/// runner_up is the smallest gap of the bones sharing no joint with it.
BoneHit stem_bone(const GestureSkeleton& s, const std::vector<BoneHit>& hits) {
  BoneHit best;
  for (int i = 1; i < s.nodes(); ++i)
    if (hits[i].gap < best.gap) best = hits[i];
  for (int i = 1; i < s.nodes() && best.child >= 0; ++i)
    if (!share_joint(s, i, best.child)) best.runner_up = std::min(best.runner_up, hits[i].gap);
  return best;
}

/// The bar's part: of the other bones whose part contains the probe just past the bar, the
/// one whose outline passes nearest; the stem's own bone when none does (intra-part).
BoneHit bar_bone(const GestureSkeleton& s, const std::vector<BoneHit>& hits,
                 const std::vector<double>& radius, const BoneHit& stem) {
  BoneHit best;
  for (int i = 1; i < s.nodes(); ++i) {
    const BoneHit& h = hits[i];
    const double r = (1 - h.t) * radius[s.node_parent[i]] + h.t * radius[i];
    if (i != stem.child && h.distance <= r && h.gap < best.gap) best = h;
  }
  for (int i = 1; i < s.nodes() && best.child >= 0; ++i) {
    const BoneHit& h = hits[i];
    const double r = (1 - h.t) * radius[s.node_parent[i]] + h.t * radius[i];
    if (i != stem.child && h.distance <= r && !share_joint(s, i, best.child))
      best.runner_up = std::min(best.runner_up, h.gap);
  }
  return best.child >= 0 ? best : hits[stem.child];
}

}  // namespace

std::vector<DepthOrder> depth_orders(const sketch::Junctions& junctions, const Drawing& drawing,
                                     const GestureSkeleton& s, const std::vector<Vec2>& x,
                                     const std::vector<double>& radius, double epsilon,
                                     const DepthOrderOptions& options) {
  std::vector<DepthOrder> out;
  if (s.nodes() < 2) return out;
  for (const sketch::TJunction& tj : junctions.t_junctions) {
    const Polyline2& stem = drawing.strokes[tj.stem.stroke];
    const sketch::EndFrame f = sketch::end_frame(stem, tj.stem.at_end, epsilon);
    const Vec2 probe_back = f.point - options.stem_probe * epsilon * f.outward;
    const Vec2 probe_front = tj.point + epsilon * f.outward;
    const BoneHit back = stem_bone(s, bone_hits(s, x, radius, probe_back));
    if (back.child < 0) continue;
    const BoneHit front = bar_bone(s, bone_hits(s, x, radius, probe_front), radius, back);
    // Outlines of two disjoint parts through a probe (mirror limbs overlapping in a side
    // view): which part the contour belongs to is not known, so neither is the order.
    if (back.runner_up - back.gap < options.ambiguity * epsilon ||
        front.runner_up - front.gap < options.ambiguity * epsilon)
      continue;
    auto r_of = [&](const BoneHit& h) {
      return (1 - h.t) * radius[s.node_parent[h.child]] + h.t * radius[h.child];
    };
    if (back.distance > options.max_bone_distance * r_of(back) + epsilon ||
        front.distance > options.max_bone_distance * r_of(front) + epsilon)
      continue;
    DepthOrder o;
    if (back.child == front.child) {
      // The end joint on the stem's side is behind the one on the bar's side.
      const int behind = back.t >= front.t ? back.child : s.node_parent[back.child];
      const int ahead = behind == back.child ? s.node_parent[back.child] : back.child;
      o.terms = {{behind, 1.0}, {ahead, -1.0}};
    } else {
      const int bp = s.node_parent[back.child], fp = s.node_parent[front.child];
      const bool adjacent = share_joint(s, back.child, front.child);
      o.terms = {{back.child, back.t}, {bp, 1 - back.t}, {front.child, -front.t}, {fp, -(1 - front.t)}};
      o.margin = adjacent ? 0.0 : options.disjoint_radii * (r_of(back) + r_of(front));
    }
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace sketchlift::gesture
