// core/canvas/canvas_surfacing.cpp — thesis 4.4.3.
#include "core/canvas/canvas_surfacing.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/deadline.h"
#include "core/errors.h"
#include "core/solve/sparse_interior_point.h"
#include "core/solve/quadratic_program.h"

namespace sketchlift::canvas {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// A ring's plane frame and where its variables start: h at base, then (a_k, b_k).
struct RingFrame {
  Vec3 o, n, u, w;
  double r = 0.0;
  int base = 0;
};

RingFrame frame_of(const Trajectory& t, int base) {
  RingFrame f;
  f.o = t.origin;
  f.n = t.normal;
  f.u = silhouette_direction(t.normal);
  f.w = f.n.cross(f.u);
  f.r = t.radius;
  f.base = base;
  return f;
}

double angle_of(int k, int ring) { return 2 * kPi * k / ring; }

Vec3 ideal(const RingFrame& f, int k, int ring) {
  const double th = angle_of(k, ring);
  return f.o + f.r * (std::cos(th) * f.u + std::sin(th) * f.w);
}

/// A linear expression: terms . x + constant.
struct Affine {
  solve::LinearTerms terms;
  double constant = 0.0;
  void add(const Affine& e, double m) {
    for (const auto& [i, c] : e.terms) terms.push_back({i, m * c});
    constant += m * e.constant;
  }
};

/// Coordinate c of vertex k of a ring: o_c + h n_c + a_k u_c + b_k w_c.
Affine coord(const RingFrame& f, int k, int c) {
  Affine e;
  e.terms = {{f.base, f.n[c]}, {f.base + 1 + 2 * k, f.u[c]}, {f.base + 2 + 2 * k, f.w[c]}};
  e.constant = f.o[c];
  return e;
}

/// The terms with repeated variables merged (sorted by variable), zeros dropped.
solve::LinearTerms merged(solve::LinearTerms terms) {
  std::sort(terms.begin(), terms.end());
  solve::LinearTerms out;
  for (const auto& [i, c] : terms) {
    if (!out.empty() && out.back().first == i)
      out.back().second += c;
    else
      out.push_back({i, c});
  }
  out.erase(std::remove_if(out.begin(), out.end(), [](const auto& t) { return std::abs(t.second) < 1e-15; }),
            out.end());
  return out;
}

void add_squared(solve::QpBuilder& qp, const Affine& e, double weight = 1.0) {
  qp.add_squared(merged(e.terms), -e.constant, weight);
}

/// Ec (eq. 4.6) in the ring's plane: a_k - (a_{k-1} + a_{k+1}) / 2 = delta_k . u, same for b.
void add_circularity(solve::QpBuilder& qp, const RingFrame& f, int ring, double weight) {
  const double scale = f.r * (1 - std::cos(2 * kPi / ring));
  for (int k = 0; k < ring; ++k) {
    const int km = (k + ring - 1) % ring, kp = (k + 1) % ring;
    const double th = angle_of(k, ring);
    for (int comp = 0; comp < 2; ++comp) {
      const int off = 1 + comp;
      qp.add_squared({{f.base + off + 2 * k, 1.0}, {f.base + off + 2 * km, -0.5}, {f.base + off + 2 * kp, -0.5}},
                     scale * (comp == 0 ? std::cos(th) : std::sin(th)), weight);
    }
  }
}

/// The neighbour ring moved onto this ring's axis by the shortest rotation (M_{t',t}).
RingFrame aligned(const RingFrame& self, const RingFrame& other) {
  const Eigen::Matrix3d q = Eigen::Quaterniond::FromTwoVectors(other.n, self.n).toRotationMatrix();
  RingFrame m = other;
  m.o = self.o;
  m.n = q * other.n;
  m.u = q * other.u;
  m.w = q * other.w;
  return m;
}

/// Ep (eq. 4.7): d_k = v_k - M v'_k turns with the angle: d_k - R(-2 pi / n) d_{k+1} = 0.
void add_profile(solve::QpBuilder& qp, const RingFrame& t, const RingFrame& other, int ring, int offset) {
  const RingFrame m = aligned(t, other);
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(-2 * kPi / ring, t.n).toRotationMatrix();
  auto d = [&](int k, int c) {
    Affine e = coord(t, k, c);
    Affine o = coord(m, (k + offset) % ring, c);
    // coord(m, ...) carries o_t as constant: M v' = o_t + Q (v' - o').
    o.constant = t.o[c];
    e.add(o, -1.0);
    return e;
  };
  for (int k = 0; k < ring; ++k) {
    const int k1 = (k + 1) % ring;
    for (int c = 0; c < 3; ++c) {
      Affine r = d(k, c);
      for (int e = 0; e < 3; ++e)
        if (std::abs(rot(c, e)) > 1e-14) r.add(d(k1, e), -rot(c, e));
      add_squared(qp, r);
    }
  }
}

/// Ed (eq. 4.8): each vertex of the smaller ring keeps the depth of the image-space closest
/// vertex of the larger ring (closest on the ideal circles, fixed).
void add_persistence(solve::QpBuilder& qp, const RingFrame& a, const RingFrame& b, int ring) {
  const RingFrame& small = a.r <= b.r ? a : b;
  const RingFrame& large = a.r <= b.r ? b : a;
  for (int i = 0; i < ring; ++i) {
    const Vec2 p = ideal(small, i, ring).head<2>();
    int best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (int j = 0; j < ring; ++j) {
      const double dd = (ideal(large, j, ring).head<2>() - p).squaredNorm();
      if (dd < best_d) best_d = dd, best = j;
    }
    Affine e = coord(small, i, 2);
    e.add(coord(large, best, 2), -1.0);
    add_squared(qp, e);
  }
}

/// Fig. 4.15: vertex k of ring `self` lies between the plane through its ideal position and
/// the plane through the neighbour's ideal position carried along the axis, both normal to
/// the ideal profile direction.
struct RangeConstraint {
  solve::LinearTerms terms;
  double lower = 0.0, upper = 0.0;
};

void add_slope_range(std::vector<RangeConstraint>& out, const RingFrame& self, const RingFrame& other, int ring,
                     int skip_a, int skip_b, double range_opening) {
  for (int k = 0; k < ring; ++k) {
    if (k == skip_a || k == skip_b) continue;
    const Vec3 vs = ideal(self, k, ring), vo = ideal(other, k, ring);
    const Vec3 g = vs - vo;
    if (g.norm() < 1e-12) continue;
    const Vec3 p = vo + self.o - other.o;
    double lo = g.dot(p), hi = g.dot(vs);
    if (lo > hi) std::swap(lo, hi);
    // Where the two radii nearly agree the range closes to a point; keep it open by a
    // fraction of the profile step so it never acts as an equality. Ours.
    const double open = range_opening * g.squaredNorm();
    if (hi - lo < 2 * open) {
      const double mid = 0.5 * (lo + hi);
      lo = mid - open, hi = mid + open;
    }
    Affine e;
    for (int c = 0; c < 3; ++c) e.add(coord(self, k, c), g[c]);
    out.push_back({merged(e.terms), lo - e.constant, hi - e.constant});
  }
}

/// Neighbour lists of the ring vertices (along rings, along parts, across fused joints).
std::vector<std::vector<int>> ring_adjacency(const CurveSkeleton& curve, const CanvasConnectivity& cn,
                                             const Skeleton& s) {
  const int ring = cn.ring_vertices;
  std::vector<std::vector<int>> adj(curve.trajectories.size() * ring);
  auto link = [&](int a, int b) {
    adj[a].push_back(b);
    adj[b].push_back(a);
  };
  for (std::size_t t = 0; t < curve.trajectories.size(); ++t)
    for (int k = 0; k < ring; ++k) link(t * ring + k, t * ring + (k + 1) % ring);
  for (int b = 0; b < s.bone_count(); ++b)
    for (int i = 0; i + 1 < curve.count[b]; ++i)
      for (int k = 0; k < ring; ++k) link((curve.first[b] + i) * ring + k, (curve.first[b] + i + 1) * ring + k);
  for (const JointLink& l : cn.links)
    if (l.fused)
      for (int k = 0; k < ring; ++k) link(l.ring_a * ring + k, l.ring_b * ring + (k + l.offset) % ring);
  return adj;
}

void smooth(std::vector<Vec3>& v, const std::vector<Vec3>& solved, const std::vector<bool>& hold,
            const std::vector<std::vector<int>>& adj, const SurfacingOptions& o) {
  for (int it = 0; it < o.smoothing_iterations; ++it) {
    std::vector<Vec3> next = v;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (adj[i].empty()) continue;
      Vec3 avg = Vec3::Zero();
      for (int j : adj[i]) avg += v[j];
      avg /= static_cast<double>(adj[i].size());
      next[i] = v[i] + o.smoothing_step * (avg - v[i]);
      if (hold[i]) next[i] = (1 - o.contour_hold) * next[i] + o.contour_hold * solved[i];
    }
    v.swap(next);
  }
}

int opposite(int ring) { return ring / 2; }

double violation(const RangeConstraint& c, const Eigen::VectorXd& x) {
  double v = 0;
  for (const auto& [i, a] : c.terms) v += a * x[i];
  return std::max(c.lower - v, v - c.upper);
}

/// The QP with the range constraints, by constraint generation: solve with the working
/// set (first none), add every range the answer violates or nearly reaches, repeat, for at
/// most `o.range_rounds` rounds after the first solve. When an answer satisfies every
/// left-out range it is the full program's optimum; when the rounds run out first, the
/// ranges it still violates are reported (SurfacedRings::max_range_violation). Only the
/// binding ranges ever reach the interior-point solver. Ours (the thesis hands all of them
/// to its QP package).
solve::QpSolution solve_with_ranges(const solve::QpBuilder& base, const std::vector<RangeConstraint>& ranges,
                                    const Eigen::VectorXd& initial, const SurfacingOptions& o,
                                    const Deadline* deadline, SurfacedRings& out) {
  // A range joins the working set once the answer comes within a quarter of its width of
  // a bound, so that one interior-point round usually settles all of them.
  std::vector<bool> working(ranges.size(), false);
  // The objective and the equalities are assembled once; each round replaces only the
  // inequality rows (the working set).
  solve::QuadraticProgram program = base.build();
  solve::QpBuilder rows(program.variables());
  solve::QpSolution sol;
  for (int round = 0;; ++round) {
    if (round > 0) {
      solve::QuadraticProgram working_rows = rows.build();
      program.inequality = std::move(working_rows.inequality);
      program.inequality_lower = std::move(working_rows.inequality_lower);
      program.inequality_upper = std::move(working_rows.inequality_upper);
    }
    out.variables = program.variables();
    out.equalities = static_cast<int>(program.equality_rhs.size());
    if (o.solver == SurfacingOptions::Solver::sparse_interior_point) {
      // Each round starts at the previous round's optimum (the first at the program's
      // optimum without ranges, which the solver finds itself).
      const Eigen::VectorXd previous = sol.x;
      sol = solve::solve_qp_sparse_interior_point(program, o.interior_point, deadline,
                                                  previous.size() ? &previous : nullptr);
    } else {
      solve::QpOptions qo;
      qo.tolerance = 1e-6;
      sol = solve::solve_qp(program, qo, deadline, &initial);
    }
    out.solver_iterations += std::max(1, sol.iterations);
    out.solver_rounds = round + 1;
    int added = 0;
    for (std::size_t c = 0; c < ranges.size(); ++c)
      if (!working[c] && violation(ranges[c], sol.x) > -0.25 * (ranges[c].upper - ranges[c].lower)) {
        working[c] = true;
        rows.add_inequality(ranges[c].terms, ranges[c].lower, ranges[c].upper);
        ++added;
      }
    out.active_ranges += added;
    if (added == 0 || round >= o.range_rounds) {
      return sol;
    }
  }
}

}  // namespace

solve::SparseInteriorPointOptions surfacing_interior_point() {
  solve::SparseInteriorPointOptions o;
  o.gap_tolerance = 1e-4;
  return o;
}

SurfacedRings surface_rings(const CurveSkeleton& curve, const CanvasConnectivity& cn,
                            const Skeleton& skeleton, const SurfacingOptions& o,
                            const Deadline* deadline) {
  const int ring = cn.ring_vertices;
  const int per = 2 * ring + 1;
  const int n_traj = static_cast<int>(curve.trajectories.size());
  std::vector<RingFrame> frames;
  frames.reserve(n_traj);
  double mean_r = 0;
  for (int t = 0; t < n_traj; ++t) {
    frames.push_back(frame_of(curve.trajectories[t], t * per));
    mean_r += curve.trajectories[t].radius;
  }
  mean_r /= std::max(1, n_traj);
  const double sigma = std::max(1e-12, o.sigma_fraction * mean_r);

  solve::QpBuilder qp(n_traj * per);
  Eigen::VectorXd initial = Eigen::VectorXd::Zero(n_traj * per);
  for (int t = 0; t < n_traj; ++t) {
    if (deadline && t % 256 == 0) deadline->check("surfacing");
    const RingFrame& f = frames[t];
    const Trajectory& tr = curve.trajectories[t];
    for (int k = 0; k < ring; ++k) {
      initial[f.base + 1 + 2 * k] = f.r * std::cos(angle_of(k, ring));
      initial[f.base + 2 + 2 * k] = f.r * std::sin(angle_of(k, ring));
    }
    // Weak pull toward the ideal circle: rings without contour points are otherwise free
    // to slide along their axis (h) where no slope range binds them.
    qp.add_squared({{f.base, 1.0}}, 0.0, o.anchor_weight);
    for (int k = 0; k < ring; ++k) {
      qp.add_squared({{f.base + 1 + 2 * k, 1.0}}, initial[f.base + 1 + 2 * k], o.anchor_weight);
      qp.add_squared({{f.base + 2 + 2 * k, 1.0}}, initial[f.base + 2 + 2 * k], o.anchor_weight);
    }
    const double rr = f.r / (2 * sigma);
    add_circularity(qp, f, ring, o.circularity_weight * std::exp(-rr * rr));
    // Conformity: the silhouette vertices project onto the matched contour points.
    for (int side = 0; side < 2; ++side) {
      if (!tr.has_contour[side]) continue;
      const int k = side == 0 ? 0 : opposite(ring);
      for (int c = 0; c < 2; ++c) {
        const Affine e = coord(f, k, c);
        qp.add_equality(e.terms, tr.contour[side][c] - e.constant);
      }
    }
  }
  std::vector<RangeConstraint> ranges;
  for (int b = 0; b < skeleton.bone_count(); ++b)
    for (int i = 0; i + 1 < curve.count[b]; ++i) {
      const int t0 = curve.first[b] + i, t1 = t0 + 1;
      add_profile(qp, frames[t0], frames[t1], ring, 0);
      if (o.slope_constraints) {
        auto skip = [&](int t, int side) {
          return curve.trajectories[t].has_contour[side] ? (side == 0 ? 0 : opposite(ring)) : -1;
        };
        add_slope_range(ranges, frames[t1], frames[t0], ring, skip(t1, 0), skip(t1, 1), o.range_opening);
        add_slope_range(ranges, frames[t0], frames[t1], ring, skip(t0, 0), skip(t0, 1), o.range_opening);
      }
    }
  for (const JointLink& l : cn.links) {
    if (!l.fused) continue;
    if (l.continuity == Continuity::both_sides)
      add_profile(qp, frames[l.ring_a], frames[l.ring_b], ring, l.offset);
    else
      add_persistence(qp, frames[l.ring_a], frames[l.ring_b], ring);
  }
  SurfacedRings out;
  out.inequalities = static_cast<int>(ranges.size());
  const auto start = std::chrono::steady_clock::now();
  const solve::QpSolution sol = solve_with_ranges(qp, ranges, initial, o, deadline, out);
  out.objective = sol.objective;
  for (const RangeConstraint& c : ranges)
    out.max_range_violation = std::max(out.max_range_violation, violation(c, sol.x));
  out.solver_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  std::vector<Vec3> solved(static_cast<std::size_t>(n_traj) * ring);
  std::vector<bool> hold(solved.size(), false);
  for (int t = 0; t < n_traj; ++t) {
    const RingFrame& f = frames[t];
    const double h = sol.x[f.base];
    for (int k = 0; k < ring; ++k)
      solved[t * ring + k] = f.o + h * f.n + sol.x[f.base + 1 + 2 * k] * f.u + sol.x[f.base + 2 + 2 * k] * f.w;
    for (int side = 0; side < 2; ++side)
      if (curve.trajectories[t].has_contour[side]) hold[t * ring + (side == 0 ? 0 : opposite(ring))] = true;
  }
  out.vertices = solved;
  smooth(out.vertices, solved, hold, ring_adjacency(curve, cn, skeleton), o);
  return out;
}

CanvasMesh assemble_canvas_mesh(const CurveSkeleton& curve, const CanvasConnectivity& cn,
                                const Skeleton& skeleton, const SurfacedRings& rings,
                                const SurfacingOptions& o) {
  const int ring = cn.ring_vertices;
  CanvasMesh out;
  out.mesh.vertices = rings.vertices;
  const std::size_t n_ring_vertices = rings.vertices.size();
  out.bone.resize(n_ring_vertices);
  out.uv.resize(n_ring_vertices);
  out.contour.assign(n_ring_vertices, false);
  for (std::size_t t = 0; t < curve.trajectories.size(); ++t) {
    const Trajectory& tr = curve.trajectories[t];
    for (int k = 0; k < ring; ++k) {
      out.bone[t * ring + k] = tr.bone;
      out.uv[t * ring + k] = Vec2(double(k) / ring, std::clamp(tr.axial, 0.0, 1.0));
    }
    if (tr.has_contour[0]) out.contour[t * ring] = true;
    if (tr.has_contour[1]) out.contour[t * ring + opposite(ring)] = true;
  }
  auto& faces = out.mesh.faces;
  // Strip from ring t0 to ring t1 (t1 further along the normal): (t0,k) (t0,k+1) (t1,k'+1) (t1,k').
  auto strip = [&](int t0, int t1, int offset) {
    for (int k = 0; k < ring; ++k) {
      const int k1 = (k + 1) % ring;
      faces.push_back({t0 * ring + k, t0 * ring + k1, t1 * ring + (k1 + offset) % ring,
                       t1 * ring + (k + offset) % ring});
    }
  };
  for (int b = 0; b < skeleton.bone_count(); ++b)
    for (int i = 0; i + 1 < curve.count[b]; ++i) strip(curve.first[b] + i, curve.first[b] + i + 1, 0);
  for (const JointLink& l : cn.links)
    if (l.fused) strip(l.ring_a, l.ring_b, l.offset);
  // Dome caps: rings shrinking toward the ring's centre as cos(phi) while rising sin(phi)
  // times the height along the outward axis, so the cap meets the part tangentially. The
  // height is the ring's radius, but no more than the way left to a drawn tip.
  auto cap = [&](int t, bool outward_along_normal, double max_height) {
    const Trajectory& tr = curve.trajectories[t];
    Vec3 centre = Vec3::Zero();
    for (int k = 0; k < ring; ++k) centre += rings.vertices[t * ring + k];
    centre /= ring;
    double radius = 0;
    for (int k = 0; k < ring; ++k) radius += (rings.vertices[t * ring + k] - centre).norm();
    radius /= ring;
    const Vec3 axis = outward_along_normal ? tr.normal : Vec3(-tr.normal);
    const double height = max_height >= 0 ? std::min(radius, max_height) : radius;
    const double axial = outward_along_normal ? 1.0 : 0.0;
    int previous = t * ring;  // first vertex of the previous ring
    for (int j = 1; j <= o.cap_rings; ++j) {
      const double phi = 0.5 * kPi * j / (o.cap_rings + 1);
      const int start = static_cast<int>(out.mesh.vertices.size());
      for (int k = 0; k < ring; ++k) {
        const Vec3 v = rings.vertices[t * ring + k];
        out.mesh.vertices.push_back(centre + std::cos(phi) * (v - centre) + height * std::sin(phi) * axis);
        out.bone.push_back(tr.bone);
        out.uv.push_back(Vec2(double(k) / ring, axial));
        out.contour.push_back(false);
      }
      for (int k = 0; k < ring; ++k) {
        const int k1 = (k + 1) % ring;
        if (outward_along_normal)
          faces.push_back({previous + k, previous + k1, start + k1, start + k});
        else
          faces.push_back({previous + k1, previous + k, start + k, start + k1});
      }
      previous = start;
    }
    const int tip = static_cast<int>(out.mesh.vertices.size());
    out.mesh.vertices.push_back(centre + height * axis);
    out.bone.push_back(tr.bone);
    out.uv.push_back(Vec2(0.0, axial));
    out.contour.push_back(false);
    for (int k = 0; k < ring; ++k) {
      const int k1 = (k + 1) % ring;
      if (outward_along_normal)
        faces.push_back({previous + k, previous + k1, tip});
      else
        faces.push_back({previous + k1, previous + k, tip});
    }
  };
  for (int b = 0; b < skeleton.bone_count(); ++b) {
    if (curve.count[b] == 0) continue;
    if (cn.cap_head[b]) cap(curve.first[b], false, curve.head_tip_distance[b]);
    if (cn.cap_tail[b]) cap(curve.first[b] + curve.count[b] - 1, true, curve.tip_distance[b]);
  }
  return out;
}

}  // namespace sketchlift::canvas
