// core/canvas/curve_skeleton.cpp — thesis 4.4.1.
#include "core/canvas/curve_skeleton.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/deadline.h"
#include "core/errors.h"
#include "core/geometry/polyline2.h"
#include "core/geometry/segment_index2.h"
#include "core/solve/quadratic_program.h"

namespace sketchlift::canvas {
namespace {

Vec3 bone_direction(const Skeleton& s, int b) { return (s.tail(b) - s.head(b)).normalized(); }

bool valence_two(const Skeleton& s, int joint) {
  return s.parents[joint] >= 0 && s.children[joint].size() == 1;
}

/// The bone's direction turned toward the bisector of the two bone directions at a
/// valence-two joint within `blend` of it (so adjacent trajectories across the joint
/// share a plane there and do not cross).
Vec3 trajectory_normal(const Skeleton& s, int b, double axial, double blend) {
  const Vec3 d = bone_direction(s, b);
  const int child = s.bones[b].child, parent = s.bones[b].parent;
  if (axial > 1 - blend && axial <= 1 && valence_two(s, child)) {
    const Vec3 m = d + bone_direction(s, s.bone_of_child[s.children[child][0]]);
    if (m.norm() > 1e-6) {
      const double w = std::min(1.0, (axial - (1 - blend)) / blend);
      return ((1 - w) * d + w * m.normalized()).normalized();
    }
  }
  if (axial < blend && axial >= 0 && valence_two(s, parent)) {
    const Vec3 m = d + bone_direction(s, s.bone_of_child[parent]);
    if (m.norm() > 1e-6) {
      const double w = std::min(1.0, (blend - axial) / blend);
      return ((1 - w) * d + w * m.normalized()).normalized();
    }
  }
  return d;
}

double trajectory_spacing(const Skeleton& s, const CurveSkeletonOptions& o, double diagonal) {
  double shortest = std::numeric_limits<double>::infinity();
  for (int b = 0; b < s.bone_count(); ++b) shortest = std::min(shortest, s.length(b));
  const double spacing = std::min(shortest / o.trajectories_on_shortest_bone, o.max_spacing * diagonal);
  return std::max(spacing, o.min_spacing * diagonal);
}

/// Distance along the 2D ray from `from` in direction `dir` to the first contour of bone
/// `b` (or of any bone when b has none there), or 0.
double distance_to_tip(const geometry::SegmentIndex2& index, const PartSegmentation& seg,
                       const Vec2& from, const Vec2& dir, int b, double reach) {
  double any = 0.0;
  for (const geometry::PolylineHit& h : index.ray_hits(from, dir, reach)) {
    if (bone_at(seg, h.polyline, h.s) == b) return h.t;
    if (any == 0.0) any = h.t;
  }
  return any;
}

/// Trajectories of one bone along it, plus the continuation past a terminal end until
/// the projection meets the drawn contour (thesis 4.4.1, first paragraph).
std::vector<Trajectory> bone_trajectories(const Skeleton& s, int b, double spacing,
                                          const CurveSkeletonOptions& o,
                                          const geometry::SegmentIndex2& index,
                                          const PartSegmentation& seg, double diagonal, double& tip,
                                          double& head_tip) {
  tip = -1.0;
  head_tip = -1.0;
  const double length = s.length(b);
  const int n = std::max(1, static_cast<int>(std::lround(length / spacing)));
  const Vec3 head = s.head(b), tail = s.tail(b), d = bone_direction(s, b);
  auto make = [&](double axial) {
    Trajectory t;
    t.bone = b;
    t.axial = axial;
    t.initial = head + axial * (tail - head);
    t.origin = t.initial;
    t.normal = trajectory_normal(s, b, axial, o.joint_blend);
    return t;
  };
  auto extension = [&](const Vec3& from, const Vec3& dir3) {
    const Vec2 d2 = dir3.head<2>();
    const double q = d2.norm();
    if (q < 0.2) return 0;
    const double dist = distance_to_tip(index, seg, from.head<2>(), d2 / q, b, 2 * o.ray_reach * diagonal);
    return std::min(64, static_cast<int>(std::floor(dist / (spacing * q))));
  };
  std::vector<Trajectory> out;
  const int parent = s.bones[b].parent, child = s.bones[b].child;
  if (s.parents[parent] < 0 && s.children[parent].size() == 1) {
    const int m = extension(head, -d);
    for (int j = m; j >= 1; --j) out.push_back(make(-(j - 0.5) * spacing / length));
    const double q = d.head<2>().norm();
    if (q >= 0.2) {
      const double dist = distance_to_tip(index, seg, head.head<2>(), -d.head<2>() / q, b, 2 * o.ray_reach * diagonal);
      if (dist > 0) head_tip = dist / q + out.front().axial * length;
    }
  }
  for (int k = 0; k < n; ++k) out.push_back(make((k + 0.5) / n));
  if (s.children[child].empty()) {
    const int m = extension(tail, d);
    for (int j = 1; j <= m; ++j) out.push_back(make(1 + (j - 0.5) * spacing / length));
    const double q = d.head<2>().norm();
    if (q >= 0.2) {
      const double dist = distance_to_tip(index, seg, tail.head<2>(), d.head<2>() / q, b, 2 * o.ray_reach * diagonal);
      if (dist > 0) tip = dist / q - (out.back().axial - 1) * length;
    }
  }
  return out;
}

bool bones_share_valence_two_joint(const Skeleton& s, int a, int b) {
  const Bone& x = s.bones[a];
  const Bone& y = s.bones[b];
  if (x.child == y.parent) return valence_two(s, x.child);
  if (y.child == x.parent) return valence_two(s, y.child);
  return false;
}

/// Rays along +-i from the trajectory's straight-skeleton point to the first contour
/// outlining its bone (or the bone across a valence-two joint): the image-space contour
/// points of 4.4.1 "Contour-Skeleton Matching". Returns the 2D outward contour normals.
std::array<Vec2, 2> match_contours(Trajectory& t, const Skeleton& s,
                                   const geometry::SegmentIndex2& index,
                                   const PartSegmentation& seg, double reach) {
  std::array<Vec2, 2> normals = {Vec2::Zero(), Vec2::Zero()};
  const Vec2 p = t.initial.head<2>();
  const Vec2 i = silhouette_direction(t.normal).head<2>();
  for (int side = 0; side < 2; ++side) {
    const Vec2 dir = side == 0 ? i : Vec2(-i);
    for (const geometry::PolylineHit& h : index.ray_hits(p, dir, reach)) {
      const int owner = bone_at(seg, h.polyline, h.s);
      if (owner != t.bone && !bones_share_valence_two_joint(s, owner, t.bone)) continue;
      t.has_contour[side] = true;
      t.contour[side] = Vec3(h.point.x(), h.point.y(), t.initial.z());
      t.contour_stroke[side] = h.polyline;
      const Vec2 tangent = geometry::tangent_at(index.lines()[h.polyline], index.arcs()[h.polyline],
                                                h.s, index.closed()[h.polyline]);
      Vec2 normal(-tangent.y(), tangent.x());
      if (normal.dot(dir) < 0) normal = -normal;
      normals[side] = normal;
      break;
    }
  }
  return normals;
}

/// Drops contour matches farther from their trajectory than `factor` times the median
/// match distance of the bone: a ray that crossed the part's interior to another piece of
/// its outline (a shoulder's ray reaching the armpit). Ours.
void drop_outlying_matches(CurveSkeleton& c, const Skeleton& s, double factor) {
  for (int b = 0; b < s.bone_count(); ++b) {
    std::vector<double> d;
    for (int k = 0; k < c.count[b]; ++k) {
      const Trajectory& t = c.trajectories[c.first[b] + k];
      for (int side = 0; side < 2; ++side)
        if (t.has_contour[side]) d.push_back((t.contour[side] - t.initial).head<2>().norm());
    }
    if (d.size() < 3) continue;
    std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
    const double limit = factor * d[d.size() / 2];
    for (int k = 0; k < c.count[b]; ++k) {
      Trajectory& t = c.trajectories[c.first[b] + k];
      for (int side = 0; side < 2; ++side)
        if (t.has_contour[side] && (t.contour[side] - t.initial).head<2>().norm() > limit)
          t.has_contour[side] = false;
    }
  }
}

/// Index pairs of trajectories adjacent along the curve skeleton: consecutive on a bone,
/// and the last of a bone with the first of its child across a valence-two joint.
std::vector<std::pair<int, int>> adjacent_pairs(const Skeleton& s, const CurveSkeleton& c) {
  std::vector<std::pair<int, int>> out;
  for (int b = 0; b < s.bone_count(); ++b) {
    for (int k = 0; k + 1 < c.count[b]; ++k) out.push_back({c.first[b] + k, c.first[b] + k + 1});
    const int child = s.bones[b].child;
    if (valence_two(s, child)) {
      const int next = s.bone_of_child[s.children[child][0]];
      out.push_back({c.first[b] + c.count[b] - 1, c.first[next]});
    }
  }
  return out;
}

/// The QP of eq. 4.5 with 4.2 and the orientation inequalities; updates origins and
/// contour depths.
void solve_curve_skeleton(CurveSkeleton& c, const Skeleton& s,
                          const std::vector<std::array<Vec2, 2>>& contour_normals,
                          const CurveSkeletonOptions& o, const Deadline* deadline) {
  const int n_traj = static_cast<int>(c.trajectories.size());
  std::vector<std::array<int, 2>> zvar(n_traj, {-1, -1});
  int n = 3 * n_traj;
  for (int t = 0; t < n_traj; ++t)
    for (int side = 0; side < 2; ++side)
      if (c.trajectories[t].has_contour[side]) zvar[t][side] = n++;
  solve::QpBuilder qp(n);
  auto ox = [](int t, int k) { return 3 * t + k; };
  Eigen::VectorXd initial(n);
  for (int t = 0; t < n_traj; ++t) {
    const Trajectory& tr = c.trajectories[t];
    for (int k = 0; k < 3; ++k) initial[ox(t, k)] = tr.initial[k];
    for (int side = 0; side < 2; ++side)
      if (zvar[t][side] >= 0) initial[zvar[t][side]] = tr.initial.z();
  }
  for (int t = 0; t < n_traj; ++t) {
    const Trajectory& tr = c.trajectories[t];
    const Vec3 i = silhouette_direction(tr.normal);
    // Es, mirror symmetry: (cL - o).i + (cR - o).i = 0.
    if (tr.has_contour[0] && tr.has_contour[1])
      qp.add_squared({{ox(t, 0), -2 * i.x()}, {ox(t, 1), -2 * i.y()}},
                     -(tr.contour[0].dot(i) + tr.contour[1].dot(i)));
    for (int side = 0; side < 2; ++side) {
      if (!tr.has_contour[side]) continue;
      const Vec3& cp = tr.contour[side];
      const int z = zvar[t][side];
      // Es, front/back symmetry: n_c . (n x (c - o)) = (c - o) . (n_c x n).
      const Vec3 nc(contour_normals[t][side].x(), contour_normals[t][side].y(), 0.0);
      const Vec3 g = nc.cross(tr.normal);
      qp.add_squared({{z, g.z()}, {ox(t, 0), -g.x()}, {ox(t, 1), -g.y()}, {ox(t, 2), -g.z()}},
                     -(g.x() * cp.x() + g.y() * cp.y()));
      // 4.2, planarity: (c - o) . n = 0.
      const Vec3& nn = tr.normal;
      qp.add_equality({{z, nn.z()}, {ox(t, 0), -nn.x()}, {ox(t, 1), -nn.y()}, {ox(t, 2), -nn.z()}},
                      -(nn.x() * cp.x() + nn.y() * cp.y()));
    }
    // Ec at the joints (the trajectories nearest each joint), and a weak anchor elsewhere.
    const bool at_joint = t == c.first[tr.bone] || t == c.first[tr.bone] + c.count[tr.bone] - 1;
    const double w = at_joint ? 1.0 : o.anchor_weight;
    for (int k = 0; k < 3; ++k) qp.add_squared({{ox(t, k), 1.0}}, tr.initial[k], w);
  }
  for (const auto& [a, b] : adjacent_pairs(s, c)) {
    const Trajectory& ta = c.trajectories[a];
    const Trajectory& tb = c.trajectories[b];
    const Vec3 m = 0.5 * (ta.normal + tb.normal);
    // Es, origin alignment: (o_b - o_a) x m = 0, three components.
    for (int k = 0; k < 3; ++k) {
      const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
      qp.add_squared({{ox(b, k1), m[k2]}, {ox(a, k1), -m[k2]}, {ox(b, k2), -m[k1]}, {ox(a, k2), m[k1]}});
    }
    // Orientation: (o_b - o_a) . (n_a + n_b) > 0, kept at a tenth of its initial value.
    const double start = (tb.initial - ta.initial).dot(2 * m);
    if (start > 0) {
      solve::LinearTerms terms;
      for (int k = 0; k < 3; ++k) {
        terms.push_back({ox(b, k), 2 * m[k]});
        terms.push_back({ox(a, k), -2 * m[k]});
      }
      qp.add_inequality(terms, 0.1 * start);
    }
    // Ez: depth change along a contour curve between consecutive contour points.
    for (int side = 0; side < 2; ++side)
      if (ta.has_contour[side] && tb.has_contour[side] && ta.contour_stroke[side] == tb.contour_stroke[side])
        qp.add_squared({{zvar[b][side], 1.0}, {zvar[a][side], -1.0}}, 0.0, o.depth_weight);
  }
  const solve::QuadraticProgram program = qp.build();
  c.variables = program.variables();
  c.equalities = static_cast<int>(program.equality_rhs.size());
  c.inequalities = static_cast<int>(program.inequality_lower.size());
  const auto start = std::chrono::steady_clock::now();
  const solve::QpSolution sol = solve::solve_qp(program, {}, deadline, &initial);
  c.solver_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  c.solver_iterations = sol.iterations;
  for (int t = 0; t < n_traj; ++t) {
    Trajectory& tr = c.trajectories[t];
    tr.origin = Vec3(sol.x[ox(t, 0)], sol.x[ox(t, 1)], sol.x[ox(t, 2)]);
    for (int side = 0; side < 2; ++side)
      if (zvar[t][side] >= 0) tr.contour[side].z() = sol.x[zvar[t][side]];
  }
}

/// r_t = mean distance from the origin to its contour points; trajectories without any
/// take the radii on either side along their bone (linear between two, the one alone at an
/// end; radii filled earlier along the bone count), bones without any half the median
/// radius of the character.
void assign_radii(CurveSkeleton& c, const Skeleton& s) {
  std::vector<double> known;
  for (Trajectory& t : c.trajectories) {
    double sum = 0;
    int k = 0;
    for (int side = 0; side < 2; ++side)
      if (t.has_contour[side]) sum += (t.contour[side] - t.origin).norm(), ++k;
    t.radius = k > 0 ? sum / k : -1.0;
    if (k > 0) known.push_back(t.radius);
  }
  double fallback = 0.0;
  if (!known.empty()) {
    std::nth_element(known.begin(), known.begin() + known.size() / 2, known.end());
    fallback = 0.5 * known[known.size() / 2];
  }
  for (int b = 0; b < s.bone_count(); ++b) {
    const int f = c.first[b], n = c.count[b];
    for (int k = 0; k < n; ++k) {
      Trajectory& t = c.trajectories[f + k];
      if (t.radius >= 0) continue;
      int lo = k - 1, hi = k + 1;
      while (lo >= 0 && c.trajectories[f + lo].radius < 0) --lo;
      while (hi < n && c.trajectories[f + hi].radius < 0) ++hi;
      const bool has_lo = lo >= 0, has_hi = hi < n;
      if (has_lo && has_hi) {
        const double w = double(k - lo) / (hi - lo);
        t.radius = (1 - w) * c.trajectories[f + lo].radius + w * c.trajectories[f + hi].radius;
      } else if (has_lo || has_hi) {
        t.radius = c.trajectories[f + (has_lo ? lo : hi)].radius;
      } else {
        t.radius = fallback > 0 ? fallback : 0.05 * s.length(b);
      }
    }
  }
}

}  // namespace

Vec3 silhouette_direction(const Vec3& normal) {
  Vec3 i = normal.cross(Vec3::UnitZ());
  if (i.norm() < 1e-6) i = normal.cross(Vec3::UnitY());
  return i.normalized();
}

CurveSkeleton compute_curve_skeleton(const Drawing& drawing, const Skeleton& skeleton,
                                     const PartSegmentation& segmentation,
                                     const CurveSkeletonOptions& options, const Deadline* deadline) {
  const Rect2 box = bounding_box(drawing);
  const double diagonal = std::max(std::hypot(box.width, box.height), 1e-9);
  const geometry::SegmentIndex2 index(drawing.strokes, drawing.closed);
  CurveSkeleton c;
  c.spacing = trajectory_spacing(skeleton, options, diagonal);
  for (int b = 0; b < skeleton.bone_count(); ++b) {
    c.first.push_back(static_cast<int>(c.trajectories.size()));
    double tip = -1.0, head_tip = -1.0;
    std::vector<Trajectory> ts =
        bone_trajectories(skeleton, b, c.spacing, options, index, segmentation, diagonal, tip, head_tip);
    c.tip_distance.push_back(tip);
    c.head_tip_distance.push_back(head_tip);
    c.count.push_back(static_cast<int>(ts.size()));
    c.trajectories.insert(c.trajectories.end(), ts.begin(), ts.end());
  }
  std::vector<std::array<Vec2, 2>> normals;
  normals.reserve(c.trajectories.size());
  for (Trajectory& t : c.trajectories) {
    if (deadline) deadline->check("curve skeleton");
    normals.push_back(match_contours(t, skeleton, index, segmentation, options.ray_reach * diagonal));
  }
  drop_outlying_matches(c, skeleton, options.outlier_factor);
  solve_curve_skeleton(c, skeleton, normals, options, deadline);
  assign_radii(c, skeleton);
  return c;
}

}  // namespace sketchlift::canvas
