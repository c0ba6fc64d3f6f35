// core/canvas/canvas_connectivity.cpp — thesis 4.4.2.
#include "core/canvas/canvas_connectivity.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "core/geometry/polyline2.h"
#include "core/sketch/gestalt_continuity.h"

namespace sketchlift::canvas {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Unordered bone pair -> sides on which their outlines continue into each other.
using SideSets = std::map<std::pair<int, int>, std::set<int>>;

std::pair<int, int> key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

int side_code(Side s) { return s == Side::left ? 0 : s == Side::right ? 1 : 2; }

/// Boundaries along one stroke between two bones that are not cusps.
void smooth_boundaries(const PartSegmentation& seg, const Drawing& drawing, int i, double window,
                       double cusp_radians, SideSets& out) {
  const StrokeLabels& st = seg.strokes[i];
  const int n = static_cast<int>(st.bone.size());
  const bool closed = drawing.closed[i];
  const std::vector<double> arc = geometry::arc_lengths(drawing.strokes[i], closed);
  for (int k = 0; k + 1 < n || (closed && k < n); ++k) {
    const int k2 = (k + 1) % n;
    if (st.bone[k] == st.bone[k2]) continue;
    const double s = st.samples.s[k];
    const Vec2 before = geometry::tangent_at(drawing.strokes[i], arc, s - window, closed);
    const Vec2 after = geometry::tangent_at(drawing.strokes[i], arc, s + window, closed);
    if (geometry::angle_between(before, after) > cusp_radians) continue;
    std::set<int>& sides = out[key(st.bone[k], st.bone[k2])];
    sides.insert(side_code(st.side[k]));
  }
}

/// Gestalt bridges between stroke ends outlining two different bones.
void gestalt_links(const PartSegmentation& seg, const Drawing& drawing, double degrees,
                   SideSets& out) {
  sketch::GestaltOptions o;
  o.max_angle_degrees = degrees;
  for (const sketch::GestaltBridge& g : sketch::gestalt_bridges(drawing, o)) {
    auto end_label = [&](const sketch::StrokeEnd& e, Side& side) {
      const StrokeLabels& st = seg.strokes[e.stroke];
      const int k = e.at_end ? static_cast<int>(st.bone.size()) - 1 : 0;
      side = st.side[k];
      return st.bone[k];
    };
    Side sa, sb;
    const int a = end_label(g.a, sa), b = end_label(g.b, sb);
    if (a != b) out[key(a, b)].insert(side_code(sa));
  }
}

/// Ring index offset of b that best matches ring a (smallest summed vertex distance on
/// ideal circles).
int best_offset(const Trajectory& ta, const Trajectory& tb, int r) {
  auto ideal = [r](const Trajectory& t, int k) {
    const Vec3 u = silhouette_direction(t.normal);
    const Vec3 w = t.normal.cross(u);
    const double th = 2 * kPi * k / r;
    return Vec3(t.origin + t.radius * (std::cos(th) * u + std::sin(th) * w));
  };
  int best = 0;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int off = 0; off < r; ++off) {
    double cost = 0;
    for (int k = 0; k < r; ++k) cost += (ideal(ta, k) - ideal(tb, (k + off) % r)).squaredNorm();
    if (cost < best_cost - 1e-12) best_cost = cost, best = off;
  }
  return best;
}

}  // namespace

CanvasConnectivity canvas_connectivity(const Drawing& drawing, const Skeleton& skeleton,
                                       const PartSegmentation& segmentation,
                                       const CurveSkeleton& curve, int ring_vertices,
                                       const ConnectivityOptions& options) {
  const Rect2 box = bounding_box(drawing);
  const double diagonal = std::max(std::hypot(box.width, box.height), 1e-9);
  SideSets sides;
  for (int i = 0; i < static_cast<int>(drawing.strokes.size()); ++i)
    smooth_boundaries(segmentation, drawing, i, options.cusp_window * diagonal,
                      options.cusp_degrees * kPi / 180, sides);
  gestalt_links(segmentation, drawing, options.gestalt_degrees, sides);

  CanvasConnectivity out;
  out.ring_vertices = ring_vertices;
  out.cap_head.assign(skeleton.bone_count(), true);
  out.cap_tail.assign(skeleton.bone_count(), true);
  for (int j = 0; j < skeleton.joint_count(); ++j) {
    std::vector<int> incident;  // bones at joint j: the parent bone first, then children
    const int parent_bone = skeleton.bone_of_child[j];
    if (parent_bone >= 0) incident.push_back(parent_bone);
    for (int c : skeleton.children[j]) incident.push_back(skeleton.bone_of_child[c]);
    std::vector<JointLink> at_joint;
    for (std::size_t x = 0; x < incident.size(); ++x)
      for (std::size_t y = x + 1; y < incident.size(); ++y) {
        JointLink l;
        l.joint = j;
        l.a = incident[x];
        l.b = incident[y];
        const auto it = sides.find(key(l.a, l.b));
        const int count = it == sides.end() ? 0 : static_cast<int>(std::min<std::size_t>(2, it->second.size()));
        l.continuity = static_cast<Continuity>(count);
        // The rings next to the joint: a's last (when a ends here) or first, b's first.
        const bool a_ends_here = l.a == parent_bone;
        l.ring_a = a_ends_here ? curve.first[l.a] + curve.count[l.a] - 1 : curve.first[l.a];
        l.ring_b = curve.first[l.b];
        at_joint.push_back(l);
      }
    // Fuse the parent bone with its most continuous child whose rings face the same way.
    JointLink* best = nullptr;
    for (JointLink& l : at_joint) {
      if (l.a != parent_bone || l.continuity == Continuity::none) continue;
      const Trajectory& ta = curve.trajectories[l.ring_a];
      const Trajectory& tb = curve.trajectories[l.ring_b];
      if (ta.normal.dot(tb.normal) < options.min_fuse_cosine) continue;
      if ((tb.origin - ta.origin).dot(ta.normal + tb.normal) <= 0) continue;
      if (!best || l.continuity > best->continuity) best = &l;
    }
    if (best) {
      best->fused = true;
      best->offset = best_offset(curve.trajectories[best->ring_a], curve.trajectories[best->ring_b],
                                 ring_vertices);
      out.cap_tail[best->a] = false;
      out.cap_head[best->b] = false;
    }
    out.links.insert(out.links.end(), at_joint.begin(), at_joint.end());
  }
  return out;
}

}  // namespace sketchlift::canvas
