#include "core/quad/interior_loops.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <string>

#include "core/errors.h"
#include "core/mesh/mesh_checks.h"
#include "core/mesh/quad_quality.h"
#include "core/quad/closed_curve.h"
#include "core/quad/corners.h"

namespace sketchlift::quad {
namespace {

/// Added to a pinned bridge side's cost with any segment but its twin (hole_aware_costs).
constexpr double kPinned = 1e3;
/// Added to the cost of a pair whose strip would cross a hole (hole_aware_costs).
constexpr double kThroughHole = 10;
/// Added to the cost of a pair of two outer-loop segments (hole_aware_costs).
constexpr double kOuterToOuter = 10;
/// Added to the cost of a pair of an outer segment and a hole segment of another cell
/// (hole_aware_costs).
constexpr double kOtherCell = 10;

Vec3 vector_area(const Polyline3& p) {
  Vec3 a = Vec3::Zero();
  for (size_t k = 0; k < p.size(); ++k) a += p[k].cross(p[(k + 1) % p.size()]);
  return 0.5 * a;
}

double loop_length(const Polyline3& p) {
  double len = 0;
  for (size_t k = 0; k < p.size(); ++k) len += (p[(k + 1) % p.size()] - p[k]).norm();
  return len;
}

/// The corner window is a fraction of the loop's length; a bridged loop is longer than the
/// face's outer loop (bridges twice, holes), which would suppress corners near bridge ends.
/// Keep the window that of the outer loop.
SegmentationOptions outer_scaled(SegmentationOptions o, double outer_len, double loop_len) {
  if (loop_len > 0) o.corners.window *= outer_len / loop_len;
  return o;
}

double diagonal(const Polyline3& p) {
  Vec3 lo = p.front(), hi = p.front();
  for (const Vec3& x : p) { lo = lo.cwiseMin(x); hi = hi.cwiseMax(x); }
  return (hi - lo).norm();
}

/// Segment of every sample (by arc length), -1 for excluded samples.
std::vector<int> sample_segments(const ClosedCurve& c, const Segmentation& seg, size_t samples) {
  std::vector<int> out(samples, -1);
  const double len = c.length();
  for (size_t k = 0; k < samples; ++k) {
    const double s = c.arc[k];
    for (int i = 0; i < seg.size(); ++i) {
      double d = s - seg.start(i);
      while (d < 0) d += len;
      if (d < seg.length_of(i, len)) { out[k] = i; break; }
    }
  }
  return out;
}

struct LoopShapes {
  ClosedCurve curve;
  Segmentation seg;
  std::vector<SegmentShape> shapes;
  std::vector<Vec3> directions;
  std::vector<int> sample_segment;
};

LoopShapes loop_shapes(const Polyline3& loop, const std::vector<int>& joins, bool flip,
                       const SegmentationOptions& so, const InteriorLoopOptions& o) {
  LoopShapes s;
  s.curve = make_closed_curve(loop);
  s.seg = initial_segmentation(s.curve, joins, so);
  s.shapes = segment_shapes(s.curve, s.seg, o.cost);
  s.directions = initial_bridge_directions(s.shapes, o.cost);
  // A hole's own "inside" is the face's outside: its bridges point away from it.
  if (flip) {
    for (Vec3& d : s.directions) d = -d;
    for (SegmentShape& sh : s.shapes) sh.normal = -sh.normal;
  }
  s.sample_segment = sample_segments(s.curve, s.seg, loop.size());
  return s;
}

/// 2D coordinates in the plane across `normal`.
struct PlaneFrame {
  Vec3 u, v;
  explicit PlaneFrame(const Vec3& normal) {
    const Vec3 n = normal.normalized();
    u = n.unitOrthogonal();
    v = n.cross(u);
  }
  Vec2 operator()(const Vec3& x) const { return {x.dot(u), x.dot(v)}; }
};

/// A hole lies on its face: no hole sample is farther from the outer loop's mean plane than
/// the outer loop itself reaches, plus half the outer loop's bounding-box diagonal (a dome's
/// hole may rise above its rim; a hole floating beside the face may not).
void check_hole_on_face(const Polyline3& outer, const Polyline3& hole, const std::string& where,
                        int hole_cycle, int outer_cycle) {
  const Vec3 normal = vector_area(outer);
  if (!(normal.norm() > 0)) return;  // a degenerate outer loop fails elsewhere
  const Vec3 n = normal.normalized();
  Vec3 centre = Vec3::Zero();
  for (const Vec3& x : outer) centre += x;
  centre /= static_cast<double>(outer.size());
  double reach = 0;
  for (const Vec3& x : outer) reach = std::max(reach, std::abs(n.dot(x - centre)));
  const double allowed = reach + 0.5 * diagonal(outer);
  for (const Vec3& x : hole) {
    const double off = std::abs(n.dot(x - centre));
    if (off > allowed)
      throw InvalidInput(where, "cycle " + std::to_string(hole_cycle) + " lies " + std::to_string(off) +
                                    " off the plane of its outer cycle " + std::to_string(outer_cycle) +
                                    " (at most " + std::to_string(allowed) + "): a hole must lie on its face");
  }
}

/// Even-odd point in polygon (2D).
bool inside(const Vec2& p, const std::vector<Vec2>& poly) {
  bool in = false;
  for (size_t k = 0, j = poly.size() - 1; k < poly.size(); j = k++) {
    const Vec2& a = poly[k];
    const Vec2& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

std::vector<Vec2> flat_polygon(const Polyline3& p, const PlaneFrame& flat) {
  std::vector<Vec2> out;
  for (const Vec3& x : p) out.push_back(flat(x));
  return out;
}

/// Distance from x to the closed polyline p.
double distance_to_polyline(const Vec3& x, const Polyline3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < p.size(); ++k) {
    const Vec3& a = p[k];
    const Vec3& b = p[(k + 1) % p.size()];
    const double l2 = (b - a).squaredNorm();
    const double t = l2 > 0 ? std::clamp((x - a).dot(b - a) / l2, 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * (b - a) - x).norm());
  }
  return best;
}

struct BridgeEnds { size_t p = 0, q = 0; double d2 = 0; };

/// The shortest straight segment between the samples of segment bi of `loop` (bridge
/// samples excluded) and segment bj of `hole` (its corners excluded, `hole_corner`); among
/// near-equal ones the one nearest both segments' middles. d2 = inf when a segment has no
/// usable sample. A bridge ending at a hole's corner would add a break to the outer side
/// only: the ring's segment count comes out odd (a square between two others, bridged at
/// its corner: 31 segments, no perfect matching).
BridgeEnds shortest_bridge(const LoopShapes& a, const LoopShapes& b, const Polyline3& loop,
                           const Polyline3& hole, const std::vector<char>& on_bridge,
                           const std::vector<char>& hole_corner, int bi, int bj) {
  size_t pa = 0, pb = 0;
  double d2 = std::numeric_limits<double>::infinity();
  for (size_t p = 0; p < loop.size(); ++p) {
    if (a.sample_segment[p] != bi || on_bridge[p]) continue;
    for (size_t q = 0; q < hole.size(); ++q) {
      if (b.sample_segment[q] != bj || hole_corner[q]) continue;
      const double d = (loop[p] - hole[q]).squaredNorm();
      if (d < d2 - 1e-24) { d2 = d; pa = p; pb = q; }
    }
  }
  if (!std::isfinite(d2)) return {0, 0, d2};
  auto off = [](const LoopShapes& l, int seg, size_t k) {
    const double len = l.curve.length();
    double d = l.curve.arc[k] - (l.seg.start(seg) + 0.5 * l.seg.length_of(seg, len));
    while (d < -0.5 * len) d += len;
    while (d > 0.5 * len) d -= len;
    return std::abs(d);
  };
  double best_off = std::numeric_limits<double>::infinity();
  const double limit = d2 * (1 + 1e-9) + 1e-24;
  for (size_t p = 0; p < loop.size(); ++p) {
    if (a.sample_segment[p] != bi || on_bridge[p]) continue;
    for (size_t q = 0; q < hole.size(); ++q) {
      if (b.sample_segment[q] != bj || hole_corner[q] || (loop[p] - hole[q]).squaredNorm() > limit) continue;
      const double o = off(a, bi, p) + off(b, bj, q);
      if (o < best_off - 1e-12) { best_off = o; pa = p; pb = q; }
    }
  }
  return {pa, pb, (loop[pa] - hole[pb]).squaredNorm()};
}

/// True when the open 2D segments p0-p1 and q0-q1 cross or touch (collinear overlap too).
bool segments_meet(const Vec2& p0, const Vec2& p1, const Vec2& q0, const Vec2& q1) {
  auto orient = [](const Vec2& a, const Vec2& b, const Vec2& c) {
    return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
  };
  const double d1 = orient(q0, q1, p0), d2 = orient(q0, q1, p1);
  const double d3 = orient(p0, p1, q0), d4 = orient(p0, p1, q1);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  // Collinear within rounding: the loops lie in tilted planes, so a bridge running along a
  // hole's side (the middle of three squares bridged from below, along the square's side)
  // gives orientations of ~1e-16, not 0. Collinear: |orient| <= 1e-9 x the squared extent.
  const double tol = 1e-9 * std::max((p1 - p0).squaredNorm(), (q1 - q0).squaredNorm());
  auto on = [tol](const Vec2& a, const Vec2& b, const Vec2& c, double o) {
    return std::abs(o) <= tol && std::min(a.x(), b.x()) <= c.x() && c.x() <= std::max(a.x(), b.x()) &&
           std::min(a.y(), b.y()) <= c.y() && c.y() <= std::max(a.y(), b.y());
  };
  return on(q0, q1, p0, d1) || on(q0, q1, p1, d2) || on(p0, p1, q0, d3) || on(p0, p1, q1, d4);
}

/// Does the straight bridge a-b (shrunk by 1e-6 at both ends) meet an edge of a loop,
/// seen along the outer loop's normal?
bool bridge_crosses(const Vec3& a, const Vec3& b, const std::vector<const Polyline3*>& loops, const Vec3& normal) {
  const Vec3 n = normal.normalized();
  Vec3 u = n.unitOrthogonal();
  const Vec3 v = n.cross(u);
  auto flat = [&](const Vec3& x) { return Vec2(x.dot(u), x.dot(v)); };
  const Vec3 a1 = a + 1e-6 * (b - a), b1 = b - 1e-6 * (b - a);
  const Vec2 p0 = flat(a1), p1 = flat(b1);
  for (const Polyline3* l : loops)
    for (size_t k = 0; k < l->size(); ++k)
      if (segments_meet(p0, p1, flat((*l)[k]), flat((*l)[(k + 1) % l->size()]))) return true;
  return false;
}

/// The costs of the bridged cycle's segments, made aware of the holes (thesis 3.4 "proceeds
/// as usual on the resulting single cycle"; the cycle alone does not know where the holes are).
/// - Pinned bridge: the two sides of a bridge are one curve of the face, walked once each
///   way, so a poly-chord entering through one side leaves through the other (after welding
///   it is a ring round the hole). Their c_ij means nothing (coincident segments facing away
///   from each other), so they get cost 0 between them and kPinned added to every other
///   cost of theirs: each is the other's first choice and everyone's last, so every stable
///   matching pairs them and the rest is matched on its own costs.
/// - Through a hole: a pair whose strip of quads would have to cross a hole (the straight
///   line between the two segments' middle points meets a hole's edge) gets kThroughHole
///   added, above any real c_ij (< 1 + pi w_b), so it is taken only when nothing else is left
///   and refinement cuts segments to avoid it. A hole's own segments facing each other
///   across it meet no edge; their line's middle point lies inside the hole, which counts too.
/// - Outer to outer: a face with holes is laid out as rings (docs/design/quad_holes.md): every
///   poly-chord but the bridges' joins a hole to the outer loop or to another hole. A pair of
///   two outer-loop segments (middle points on `outer`) gets kOuterToOuter added, so it is
///   taken only when nothing else is left. Without it the matching runs rows of quads past
///   the holes (two parallel outer sides have the lowest c_ij), leaving the hole pieces next
///   to a bridge to pair with each other across it (two holes in a rectangle folded so).
/// Segments are recognised by their end and middle points, which survive refinement (the
/// sides are locked), snapping and sub-cycle splits. Deterministic.
std::function<void(const std::vector<SegmentShape>&, Eigen::MatrixXd&)> hole_aware_costs(
    const std::vector<std::array<Vec3, 2>>& bridges, const std::vector<Polyline3>& holes, const Polyline3& outer,
    const Vec3& normal, double tolerance) {
  return [=](const std::vector<SegmentShape>& shapes, Eigen::MatrixXd& cost) {
    const int n = static_cast<int>(shapes.size());
    auto find = [&](const Vec3& from, const Vec3& to) {
      for (int k = 0; k < n; ++k)
        if ((shapes[static_cast<size_t>(k)].start - from).norm() <= tolerance &&
            (shapes[static_cast<size_t>(k)].end - to).norm() <= tolerance)
          return k;
      return -1;
    };
    std::vector<char> pinned(static_cast<size_t>(n), 0);
    std::vector<std::array<int, 2>> twins;
    for (const auto& br : bridges) {
      const int a = find(br[0], br[1]), b = find(br[1], br[0]);
      if (a < 0 || b < 0) continue;  // a sub-cycle holding one side only
      pinned[static_cast<size_t>(a)] = pinned[static_cast<size_t>(b)] = 1;
      twins.push_back({a, b});
    }
    std::vector<const Polyline3*> loops;
    for (const Polyline3& h : holes) loops.push_back(&h);
    // Two segments of one hole facing each other across it meet no edge: their line runs
    // inside the hole. Its middle point tells.
    const PlaneFrame flat(normal);
    std::vector<std::vector<Vec2>> flat_holes;
    for (const Polyline3& h : holes) flat_holes.push_back(flat_polygon(h, flat));
    auto inside_a_hole = [&](const Vec3& x) {
      for (const auto& h : flat_holes)
        if (inside(flat(x), h)) return true;
      return false;
    };
    auto middle = [&](int k) {
      const Polyline3& p = shapes[static_cast<size_t>(k)].samples;
      return p[p.size() / 2];
    };
    std::vector<char> on_outer(static_cast<size_t>(n), 0);
    for (int k = 0; k < n; ++k) on_outer[static_cast<size_t>(k)] = distance_to_polyline(middle(k), outer) <= 1e3 * tolerance;
    // Cell of every segment: the hole nearest its middle point (a hole's own segments: that
    // hole). One hole: every segment in cell 0.
    std::vector<int> cell(static_cast<size_t>(n), 0);
    if (holes.size() > 1)
      for (int k = 0; k < n; ++k) {
        double best = std::numeric_limits<double>::infinity();
        for (size_t h = 0; h < holes.size(); ++h) {
          const double d = distance_to_polyline(middle(k), holes[h]);
          if (d < best) { best = d; cell[static_cast<size_t>(k)] = static_cast<int>(h); }
        }
      }
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        if (pinned[static_cast<size_t>(i)] || pinned[static_cast<size_t>(j)]) continue;
        if (on_outer[static_cast<size_t>(i)] && on_outer[static_cast<size_t>(j)])
          cost(i, j) = cost(j, i) = kOuterToOuter + cost(i, j);
        if (bridge_crosses(middle(i), middle(j), loops, normal) || inside_a_hole(0.5 * (middle(i) + middle(j))))
          cost(i, j) = cost(j, i) = kThroughHole + cost(i, j);
        // An outer segment and a hole segment of different cells: the strip would run past
        // the outer segment's own hole, across that hole's ring.
        if (on_outer[static_cast<size_t>(i)] != on_outer[static_cast<size_t>(j)] &&
            cell[static_cast<size_t>(i)] != cell[static_cast<size_t>(j)])
          cost(i, j) = cost(j, i) = kOtherCell + cost(i, j);
      }
    for (const auto& [a, b] : twins) {
      for (int k = 0; k < n; ++k) {
        if (k == a || k == b) continue;
        for (int s : {a, b}) cost(s, k) = cost(k, s) = kPinned + cost(s, k);
      }
      cost(a, b) = cost(b, a) = 0;
    }
  };
}

/// Where the face parts between the rings of holes `a` and `b` on the outer loop, near its
/// sample `near` (where the nearest hole changes): the ray from the middle of the two holes'
/// closest samples (near-ties averaged), across the line joining them, meets the outer loop
/// there (the designer's cut through the gap). Two squares on a diagonal: the nearest-hole
/// change is at x = 1.27 on the top side, left of the first square's right side, and the
/// strip between the squares got a reflex corner (84 quads folded); the gap's ray gives 2.5.
/// Returned: the outer sample nearest the hit, of the two rays the one nearer `near`; `near`
/// itself when a ray meets a hole first or no ray meets the outer loop. O(|a| |b| + |outer|).
int gap_cut(const Polyline3& outer, const Polyline3& a, const Polyline3& b, int near) {
  const PlaneFrame flat(vector_area(outer));
  double best = std::numeric_limits<double>::infinity();
  for (const Vec3& x : a)
    for (const Vec3& y : b) best = std::min(best, (x - y).squaredNorm());
  Vec2 mid = Vec2::Zero(), dir = Vec2::Zero();
  int ties = 0;
  for (const Vec3& x : a)
    for (const Vec3& y : b)
      if ((x - y).squaredNorm() <= best * (1 + 1e-9)) {
        mid += 0.5 * (flat(x) + flat(y));
        dir += flat(y) - flat(x);
        ++ties;
      }
  if (ties == 0 || !(dir.norm() > 0)) return near;
  mid /= ties;
  const Vec2 across = Vec2(-dir.y(), dir.x()).normalized();
  auto first_hit = [&](const Polyline3& loop, const Vec2& d) {
    double t_best = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < loop.size(); ++k) {
      const Vec2 p = flat(loop[k]), q = flat(loop[(k + 1) % loop.size()]);
      const Vec2 e = q - p;
      const double den = d.x() * e.y() - d.y() * e.x();
      if (std::abs(den) < 1e-14 * e.norm()) continue;
      const Vec2 w = p - mid;
      const double t = (w.x() * e.y() - w.y() * e.x()) / den;
      const double u = (w.x() * d.y() - w.y() * d.x()) / den;
      if (u >= 0 && u <= 1 && t > 0) t_best = std::min(t_best, t);
    }
    return t_best;
  };
  int out = near;
  double out_d = std::numeric_limits<double>::infinity();
  for (const Vec2& d : {across, Vec2(-across)}) {
    const double t = first_hit(outer, d);
    if (!std::isfinite(t) || first_hit(a, d) < t || first_hit(b, d) < t) continue;
    const Vec2 hit = mid + t * d;
    size_t k_best = 0;
    for (size_t k = 1; k < outer.size(); ++k)
      if ((flat(outer[k]) - hit).squaredNorm() < (flat(outer[k_best]) - hit).squaredNorm()) k_best = k;
    const double dn = (flat(outer[k_best]) - flat(outer[static_cast<size_t>(near)])).norm();
    if (dn < out_d) { out_d = dn; out = static_cast<int>(k_best); }
  }
  return out;
}

/// Thesis 3.4 leaves the segmentation of the single cycle to 3.2.1, which gives a loop
/// without corners arbitrary breaks (curvature maximum, half-way round). For a hole that is
/// not where its breaks belong: the face round it is a ring of patches, each joining an outer
/// segment to the hole piece facing it, so the hole's breaks must be the images of the outer
/// loop's breaks (thesis 3.2.1's initial segmentation of `outer`: its corners, or the cuts of
/// a cornerless loop). Each is carried to the hole sample at the same polar angle about the
/// hole's area centroid (rays from the centre of a star-shaped hole meet neither each other
/// nor the hole again). With several holes each outer sample belongs to the cell of its
/// nearest hole; only the breaks of a hole's cell are carried to it, and where the cell
/// changes along the outer loop, moved to where the ray through the gap between the two
/// holes meets it (gap_cut), is a break too, carried to both holes (the face parts there
/// between the two rings; the hole pieces between those images face each other). Returned,
/// when some hole has no corners or the face has several holes: the pieces of `loop` (a
/// bridged cycle, sample ranges walked forward) of the outer loop between its breaks (the
/// cell changes included), and of every cornerless hole between the images, both cut at the
/// bridge ends, each to be one locked segment. Holes with corners keep their own breaks
/// (unlocked); an outer loop with fewer than 3 breaks has none to give. Without the locked
/// cell changes refinement cut the long sides of three squares in a row at 1.75 and 3.5
/// instead of 2.5 and 4.5 (110 quads folded).
/// Deterministic; O(samples x (outer + hole samples)).
std::vector<std::array<int, 2>> radial_hole_segments(const Polyline3& loop, const Polyline3& outer,
                                                     const std::vector<Polyline3>& holes,
                                                     const CornerOptions& corners, double tol) {
  std::vector<std::array<int, 2>> out;
  std::vector<char> cornerless(holes.size(), 0);
  for (size_t h = 0; h < holes.size(); ++h) cornerless[h] = find_corners(holes[h], {}, corners).samples.empty();
  if (holes.size() < 2 && std::find(cornerless.begin(), cornerless.end(), 1) == cornerless.end()) return out;
  // The outer loop's breaks of thesis 3.2.1, each on its nearest sample.
  std::vector<int> breaks;
  {
    const ClosedCurve oc_curve = make_closed_curve(outer);
    SegmentationOptions so;
    so.corners = corners;
    for (double b : initial_segmentation(oc_curve, {}, so).breaks) {
      const Vec3 x = oc_curve.at(b);
      size_t best = 0;
      for (size_t k = 1; k < outer.size(); ++k)
        if ((outer[k] - x).squaredNorm() < (outer[best] - x).squaredNorm()) best = k;
      breaks.push_back(static_cast<int>(best));
    }
  }
  if (breaks.size() < 3) return out;
  // Cells of the holes along the outer loop; a break belongs to the cells on both its sides.
  const size_t m = outer.size();
  std::vector<int> cell(m, 0);
  if (holes.size() > 1)
    for (size_t k = 0; k < m; ++k) {
      double best = std::numeric_limits<double>::infinity();
      for (size_t h = 0; h < holes.size(); ++h) {
        const double d = distance_to_polyline(outer[k], holes[h]);
        if (d < best) { best = d; cell[k] = static_cast<int>(h); }
      }
    }
  std::vector<std::array<int, 2>> owners;
  for (int k : breaks) owners.push_back({cell[static_cast<size_t>(k)], cell[static_cast<size_t>(k)]});
  for (size_t k = 0; k < m; ++k) {
    const int before = cell[(k + m - 1) % m];
    if (before != cell[k]) {
      breaks.push_back(gap_cut(outer, holes[static_cast<size_t>(before)], holes[static_cast<size_t>(cell[k])],
                               static_cast<int>(k)));
      owners.push_back({before, cell[k]});
    }
  }
  const int n = static_cast<int>(loop.size());
  auto matches = [&](const Vec3& x, const Polyline3& pts) {
    for (const Vec3& p : pts)
      if ((p - x).norm() <= tol) return true;
    return false;
  };
  // Every maximal run of `loop` samples on `on` (runs end at bridge ends) cut where a sample
  // is one of `cut_at`; a cut within two samples of one already made is dropped (no slivers).
  auto lock_runs = [&](const Polyline3& on, const Polyline3& cut_at) {
    std::vector<char> along(static_cast<size_t>(n)), cut(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) {
      along[static_cast<size_t>(k)] = matches(loop[static_cast<size_t>(k)], on);
      cut[static_cast<size_t>(k)] = matches(loop[static_cast<size_t>(k)], cut_at);
    }
    int start = 0;
    while (start < n && along[static_cast<size_t>(start)]) ++start;
    if (start == n) return;
    for (int s = 0; s < n; ++s) {
      const int k0 = (start + s) % n;
      if (along[static_cast<size_t>(k0)] || !along[static_cast<size_t>((k0 + 1) % n)]) continue;
      std::vector<int> run;
      for (int k = (k0 + 1) % n; along[static_cast<size_t>(k)] && static_cast<int>(run.size()) < n; k = (k + 1) % n)
        run.push_back(k);
      if (run.size() < 2) continue;  // a lone sample: no piece to lock
      std::vector<size_t> cuts = {0};
      for (size_t r = 1; r + 1 < run.size(); ++r)
        if (cut[static_cast<size_t>(run[r])] && r >= cuts.back() + 3 && r + 3 < run.size()) cuts.push_back(r);
      cuts.push_back(run.size() - 1);
      for (size_t k = 0; k + 1 < cuts.size(); ++k) out.push_back({run[cuts[k]], run[cuts[k + 1]]});
    }
  };
  Polyline3 break_points;
  for (int k : breaks) break_points.push_back(outer[static_cast<size_t>(k)]);
  lock_runs(outer, break_points);
  const PlaneFrame flat(vector_area(outer));
  for (size_t hi = 0; hi < holes.size(); ++hi) {
    if (!cornerless[hi]) continue;
    const Polyline3& hole = holes[hi];
    const std::vector<Vec2> h = flat_polygon(hole, flat);
    // Area centroid of the hole.
    double a = 0;
    Vec2 c = Vec2::Zero();
    for (size_t k = 0; k < h.size(); ++k) {
      const Vec2& p = h[k];
      const Vec2& q = h[(k + 1) % h.size()];
      const double w = p.x() * q.y() - q.x() * p.y();
      a += w;
      c += w * (p + q);
    }
    if (!(std::abs(a) > 0)) continue;
    c /= 3 * a;
    Polyline3 images;
    for (size_t b = 0; b < breaks.size(); ++b) {
      if (owners[b][0] != static_cast<int>(hi) && owners[b][1] != static_cast<int>(hi)) continue;
      const Vec2 d = flat(outer[static_cast<size_t>(breaks[b])]) - c;
      const double want = std::atan2(d.y(), d.x());
      size_t best = 0;
      double err = std::numeric_limits<double>::infinity();
      for (size_t q = 0; q < h.size(); ++q) {
        const Vec2 e = h[q] - c;
        double diff = std::abs(std::atan2(e.y(), e.x()) - want);
        diff = std::min(diff, 2 * std::numbers::pi - diff);
        if (diff < err - 1e-12) { err = diff; best = q; }
      }
      images.push_back(hole[best]);
    }
    lock_runs(hole, images);
  }
  return out;
}

}  // namespace

namespace {

/// Thesis 3.4: the bridged loop so far (`out`, with `on_bridge` per sample) and `hole` made one
/// loop along the straight bridge from out.loop[pa] to hole[pb], of length `length` sampled at
/// about `step`: outer[pa ..] -> A -> bridge -> hole[pb ..] -> B -> bridge back. `hole_origin`
/// maps a hole sample to its (loop, sample) origin.
template <class HoleOrigin>
void splice_hole(BridgedLoop& out, std::vector<char>& on_bridge, const Polyline3& hole, size_t pa, size_t pb,
                 double length, double step, const HoleOrigin& hole_origin) {
  const Vec3 A = out.loop[pa], B = hole[pb];
  const int n = std::max(2, static_cast<int>(std::round(length / step)));
  Polyline3 bridge;  // interior samples A -> B
  for (int k = 1; k < n; ++k) bridge.push_back(A + (B - A) * (static_cast<double>(k) / n));

  // outer[pa ..] -> A -> bridge -> hole[pb ..] -> B -> bridge back.
  const size_t m = out.loop.size(), mh = hole.size();
  Polyline3 loop;
  std::vector<char> flag;
  std::vector<int> joins;
  std::vector<std::array<int, 2>> origin;
  for (size_t k = 0; k < m; ++k) {
    loop.push_back(out.loop[(pa + k) % m]);
    flag.push_back(on_bridge[(pa + k) % m]);
    origin.push_back(out.origin[(pa + k) % m]);
  }
  for (int j : out.joins) joins.push_back(static_cast<int>((static_cast<size_t>(j) + m - pa) % m));
  for (auto& side : out.bridge_sides)
    for (int& k : side) k = static_cast<int>((static_cast<size_t>(k) + m - pa) % m);
  joins.push_back(0);
  joins.push_back(static_cast<int>(loop.size()));
  loop.push_back(A);
  flag.push_back(1);
  origin.push_back(out.origin[pa]);
  for (const Vec3& x : bridge) { loop.push_back(x); flag.push_back(1); origin.push_back({-1, -1}); }
  joins.push_back(static_cast<int>(loop.size()));
  for (size_t k = 0; k < mh; ++k) {
    loop.push_back(hole[(pb + k) % mh]);
    flag.push_back(k == 0);
    origin.push_back(hole_origin((pb + k) % mh));
  }
  joins.push_back(static_cast<int>(loop.size()));
  loop.push_back(B);
  flag.push_back(1);
  origin.push_back(hole_origin(pb));
  for (auto it = bridge.rbegin(); it != bridge.rend(); ++it) { loop.push_back(*it); flag.push_back(1); origin.push_back({-1, -1}); }
  flag[0] = 1;
  const int hole_start = static_cast<int>(m) + n;
  const int back_start = hole_start + static_cast<int>(mh);
  out.bridge_sides.push_back({static_cast<int>(m), hole_start});
  out.bridge_sides.push_back({back_start, 0});
  std::sort(joins.begin(), joins.end());
  joins.erase(std::unique(joins.begin(), joins.end()), joins.end());
  out.loop = std::move(loop);
  out.origin = std::move(origin);
  on_bridge = std::move(flag);
  out.joins = std::move(joins);
  out.bridges.push_back({A, B});
  out.bridge_origins.push_back({out.origin[static_cast<size_t>(out.bridge_sides[out.bridge_sides.size() - 2][0])],
                                hole_origin(pb)});
}

}  // namespace

BridgedLoop bridge_interior_loops(const Polyline3& outer, const std::vector<Polyline3>& holes,
                                  const InteriorLoopOptions& options) {
  if (outer.size() < 3) throw InvalidInput("/cycles", "the outer loop needs at least 3 points");
  const Vec3 normal = vector_area(outer);
  if (!(normal.norm() > 0)) throw InvalidInput("/cycles", "the outer loop encloses no area");
  const double diam = diagonal(outer);
  double step = options.bridge_step;
  if (!(step > 0)) {
    double len = 0;
    for (size_t k = 0; k < outer.size(); ++k) len += (outer[(k + 1) % outer.size()] - outer[k]).norm();
    step = len / static_cast<double>(outer.size());
  }
  BridgedLoop out;
  out.loop = outer;
  for (size_t k = 0; k < outer.size(); ++k) out.origin.push_back({0, static_cast<int>(k)});
  std::vector<char> on_bridge(outer.size(), 0);
  for (size_t h = 0; h < holes.size(); ++h) {
    const std::string where =
        h < options.hole_pointers.size() ? options.hole_pointers[h] : "/holes/" + std::to_string(h);
    Polyline3 hole = holes[h];
    if (hole.size() < 3) throw InvalidInput(where, "a hole needs at least 3 points");
    const Vec3 ha = vector_area(hole);
    if (!(ha.norm() > 0)) throw InvalidInput(where, "the hole encloses no area");
    const bool reversed = ha.dot(normal) > 0;
    if (reversed) std::reverse(hole.begin(), hole.end());  // opposite orientation
    auto hole_origin = [&](size_t q) {
      const int n = static_cast<int>(hole.size());
      return std::array<int, 2>{1 + static_cast<int>(h), reversed ? n - 1 - static_cast<int>(q) : static_cast<int>(q)};
    };

    const double outer_len = loop_length(outer);
    const LoopShapes a = loop_shapes(out.loop, out.joins, false,
                                     outer_scaled(options.segmentation, outer_len, loop_length(out.loop)), options);
    const LoopShapes b = loop_shapes(hole, {}, true, options.segmentation, options);
    // Hole samples a bridge may not end at: its corners and, since the bridged loop's corner
    // window (scaled to the outer loop's length) lets a join suppress a corner next to it,
    // every sample within that window of a corner (two squares on a diagonal: bridged one
    // sample off a corner, the corner vanished, 20 segments, an irregular vertex, 94 folds).
    std::vector<char> hole_corner(hole.size(), 0);
    {
      const ClosedCurve hc = make_closed_curve(hole);
      const double window = options.segmentation.corners.window * outer_len;
      for (int k : find_corners(hole, {}, options.segmentation.corners).samples)
        for (size_t q = 0; q < hole.size(); ++q) {
          double d = std::abs(hc.arc[q] - hc.arc[static_cast<size_t>(k)]);
          d = std::min(d, hc.length() - d);
          if (d <= window) hole_corner[q] = 1;
        }
    }
    std::vector<SegmentShape> shapes = a.shapes;
    shapes.insert(shapes.end(), b.shapes.begin(), b.shapes.end());
    std::vector<Vec3> dirs = a.directions;
    dirs.insert(dirs.end(), b.directions.begin(), b.directions.end());
    const Eigen::MatrixXd cost = matching_costs(shapes, dirs, diam, options.cost);
    const int na = a.seg.size(), nb = b.seg.size();
    // Segments of the loop so far that carry a bridge sample are not candidates.
    std::vector<char> excluded(static_cast<size_t>(na), 0);
    for (size_t k = 0; k < out.loop.size(); ++k)
      if (on_bridge[k] && a.sample_segment[k] >= 0) excluded[static_cast<size_t>(a.sample_segment[k])] = 1;
    // Candidate pairs by increasing cost (ties by index); the first whose bridge crosses no
    // loop (the face so far, this hole, the holes still to come) is taken.
    std::vector<std::array<int, 2>> candidates;
    for (int i = 0; i < na; ++i)
      if (!excluded[static_cast<size_t>(i)])
        for (int j = 0; j < nb; ++j) candidates.push_back({i, j});
    // The outer loop's segments come first: a hole bridged to the outer loop gets a ring of
    // its own (the two sides of a bridge are one poly-chord round everything behind it), a
    // hole bridged to an earlier hole would make that hole's ring run round both. Segments
    // of earlier holes are used only when no bridge to the outer loop crosses no loop.
    std::vector<char> on_outer(static_cast<size_t>(na), 1);
    for (size_t k = 0; k < out.loop.size(); ++k)
      if (a.sample_segment[k] >= 0 && out.origin[k][0] != 0) on_outer[static_cast<size_t>(a.sample_segment[k])] = 0;
    std::stable_sort(candidates.begin(), candidates.end(), [&](const auto& x, const auto& y) {
      if (on_outer[static_cast<size_t>(x[0])] != on_outer[static_cast<size_t>(y[0])])
        return on_outer[static_cast<size_t>(x[0])] > on_outer[static_cast<size_t>(y[0])];
      return cost(x[0], na + x[1]) < cost(y[0], na + y[1]) - 1e-12;
    });
    // With several holes a bridge from the outer loop starts in the hole's own cell (the outer
    // samples nearer to it than to any other hole): each ring lies in its cell, and a bridge
    // from another cell runs across that cell's ring (two squares on a diagonal: bridged from
    // the far sides, y = 1.5 and 2.5 right across the face, 485 quads folded). Bridges to
    // earlier holes and single holes are not restricted.
    auto in_own_cell = [&](const Vec3& x) {
      const double own = distance_to_polyline(x, holes[h]);
      for (size_t g = 0; g < holes.size(); ++g)
        if (g != h && distance_to_polyline(x, holes[g]) < own) return false;
      return true;
    };
    std::vector<const Polyline3*> obstacles = {&out.loop, &hole};
    for (size_t g = h + 1; g < holes.size(); ++g) obstacles.push_back(&holes[g]);
    int bi = -1;
    size_t pa = 0, pb = 0;
    double d2 = std::numeric_limits<double>::infinity();
    for (const auto& cand : candidates) {
      const auto [p, q, d] = shortest_bridge(a, b, out.loop, hole, on_bridge, hole_corner, cand[0], cand[1]);
      if (!std::isfinite(d) || bridge_crosses(out.loop[p], hole[q], obstacles, normal)) continue;
      if (out.origin[p][0] == 0 && !in_own_cell(out.loop[p])) continue;
      bi = cand[0]; pa = p; pb = q; d2 = d;
      break;
    }
    if (bi < 0) throw Unsolvable(where, "no straight bridge from this hole to the face crosses no other loop");
    if (!(std::sqrt(d2) > 1e-9 * diam)) throw InvalidInput(where, "the hole touches the loop it would be bridged to");
    splice_hole(out, on_bridge, hole, pa, pb, std::sqrt(d2), step, hole_origin);
  }
  return out;
}

HoledMesh quadrangulate_with_holes(const Polyline3& outer, const std::vector<Polyline3>& holes,
                                   double edge_length, const InteriorLoopOptions& options,
                                   const Deadline& deadline) {
  HoledMesh out;
  out.bridged = bridge_interior_loops(outer, holes, options);
  CycleLayoutOptions lo;
  lo.segmentation = outer_scaled(options.segmentation, loop_length(outer), loop_length(out.bridged.loop));
  lo.error_pointer = "/holes";
  lo.locked_segments = out.bridged.bridge_sides;
  for (const auto& r : radial_hole_segments(out.bridged.loop, outer, holes, options.segmentation.corners,
                                            1e-9 * diagonal(outer)))
    lo.locked_segments.push_back(r);
  lo.refinement.adjust_costs =
      hole_aware_costs(out.bridged.bridges, holes, outer, vector_area(outer), 1e-9 * diagonal(outer));
  out.layout = cycle_layout(out.bridged.loop, out.bridged.joins, lo, deadline);
  const double diam = diagonal(outer);
  const double h = edge_length > 0 && std::isfinite(edge_length) ? edge_length : diam / 50.0;
  std::vector<int> intervals = chord_intervals(out.layout, h);
  // Both sides of a bridge must take one interval count so that their samples coincide
  // and weld. Pinned to each other, they are crossed by one poly-chord and get that for
  // free; a sub-cycle split may still have given them separate chords, then the larger count
  // is taken for both (a chord's count is free: raising one keeps every patch consistent).
  auto chord_of = [&](const Vec3& from, const Vec3& to) {
    const double tol = 1e-9 * diam;
    for (size_t e = 0; e < out.layout.curves.size(); ++e) {
      const Polyline3& c = out.layout.curves[e];
      if (out.layout.curve_segment[e] >= 0 && (c.front() - from).norm() <= tol && (c.back() - to).norm() <= tol)
        return out.layout.curve_chord[e];
    }
    throw Unsolvable("/holes", "a bridge did not stay one curve of the layout");
  };
  for (int pass = 0; pass < 2; ++pass)
    for (const auto& br : out.bridged.bridges) {
      const size_t c0 = static_cast<size_t>(chord_of(br[0], br[1]));
      const size_t c1 = static_cast<size_t>(chord_of(br[1], br[0]));
      if (pass == 1 && intervals[c0] != intervals[c1])
        throw Unsolvable("/holes", "the two sides of a bridge could not take one interval count");
      intervals[c0] = intervals[c1] = std::max(intervals[c0], intervals[c1]);
    }
  const PolyMesh mesh = mesh_cycle_layout(out.layout, intervals);
  out.mesh = weld_vertices(mesh, 1e-7 * diam).mesh;
  // Never hand back a folded or cracked answer.
  const MeshCheck check = check_mesh(out.mesh);
  const std::vector<char> folded = folded_faces(out.mesh, std::vector<int>(out.mesh.faces.size(), 0));
  const auto folds = std::count(folded.begin(), folded.end(), 1);
  if (!check.watertight || check.boundary_loops != 1 + static_cast<int>(holes.size()))
    throw Unsolvable("/holes", "the face with holes did not mesh into one welded surface with " +
                                   std::to_string(1 + holes.size()) + " boundary loops");
  if (folds > 0)
    throw Unsolvable("/holes", "the layout of the face with holes folds over itself (" + std::to_string(folds) +
                                   " quads fold); not supported for this face yet");
  return out;
}


namespace {

Vec3 ref_start(const CurveNetwork& net, const CurveRef& r) {
  const Polyline3& p = net.curves[static_cast<size_t>(r.curve)].points;
  return r.reversed ? p.back() : p.front();
}

/// `cycle` rotated to start with the (non-bridge) step that starts at `at`.
Cycle rotated_to(const CurveNetwork& net, const std::vector<char>& is_bridge, const Cycle& cycle, const Vec3& at,
                 double tol) {
  for (size_t k = 0; k < cycle.size(); ++k) {
    if (is_bridge[static_cast<size_t>(cycle[k].curve)] || (ref_start(net, cycle[k]) - at).norm() > tol) continue;
    Cycle out(cycle.begin() + static_cast<long>(k), cycle.end());
    out.insert(out.end(), cycle.begin(), cycle.begin() + static_cast<long>(k));
    return out;
  }
  throw Unsolvable("/holes", "a bridge end is not a curve join of its cycle");
}

/// The pointer of entry e (0 outer, 1 hole) of the k-th listed hole.
std::string hole_at(size_t k, int e) { return "/holes/" + std::to_string(k) + "/" + std::to_string(e); }

/// Per cycle: the cycles listed as its holes, and where it is itself listed as a hole (-1 if not).
struct HoleLists {
  std::vector<std::vector<int>> holes_of;
  std::vector<int> listed_at;
};

/// Thesis 3.4, input check: every listed hole names two known cycles, is no one's hole twice,
/// shares no curve with its face, lies inside it without touching it, and neither lies inside
/// another hole of that face nor around one. Marks `is_hole`.
HoleLists list_holes(const CurveNetwork& network, const std::vector<CycleBoundary>& boundary,
                     std::vector<char>& is_hole) {
  const int n = static_cast<int>(network.cycles.size());
  HoleLists lists{std::vector<std::vector<int>>(static_cast<size_t>(n)), std::vector<int>(static_cast<size_t>(n), -1)};
  auto& holes_of = lists.holes_of;
  auto& listed_at = lists.listed_at;
  for (size_t k = 0; k < network.holes.size(); ++k) {
    const auto [o, h] = network.holes[k];
    if (o < 0 || o >= n) throw InvalidInput(hole_at(k, 0), "unknown cycle " + std::to_string(o));
    if (h < 0 || h >= n) throw InvalidInput(hole_at(k, 1), "unknown cycle " + std::to_string(h));
    if (o == h) throw InvalidInput(hole_at(k, 1), "a cycle cannot be its own hole");
    if (listed_at[static_cast<size_t>(h)] >= 0)
      throw InvalidInput(hole_at(k, 1), "cycle " + std::to_string(h) + " is already a hole (holes/" +
                                       std::to_string(listed_at[static_cast<size_t>(h)]) + ")");
    listed_at[static_cast<size_t>(h)] = static_cast<int>(k);
    is_hole[static_cast<size_t>(h)] = 1;
    holes_of[static_cast<size_t>(o)].push_back(h);
  }
  for (size_t k = 0; k < network.holes.size(); ++k) {
    const auto [o, h] = network.holes[k];
    if (is_hole[static_cast<size_t>(o)])
      throw InvalidInput(hole_at(k, 0), "cycle " + std::to_string(o) + " is a hole and cannot have holes of its own");
    for (const CurveRef& a : network.cycles[static_cast<size_t>(h)])
      for (const CurveRef& b : network.cycles[static_cast<size_t>(o)])
        if (a.curve == b.curve)
          throw InvalidInput(hole_at(k, 1), "the hole shares a curve with its outer cycle (a hole must lie inside the face)");
    // Inside the outer face, and neither inside another hole of it nor around one.
    const PlaneFrame flat(vector_area(boundary[static_cast<size_t>(o)].points));
    auto flat_loop = [&](int c) {
      std::vector<Vec2> p;
      for (const Vec3& x : boundary[static_cast<size_t>(c)].points) p.push_back(flat(x));
      return p;
    };
    const std::vector<Vec2> outer = flat_loop(o), hole = flat_loop(h);
    for (const Vec2& x : hole)
      if (!inside(x, outer))
        throw InvalidInput(hole_at(k, 1), "cycle " + std::to_string(h) + " is not inside its outer cycle " + std::to_string(o));
    check_hole_on_face(boundary[static_cast<size_t>(o)].points, boundary[static_cast<size_t>(h)].points,
                       hole_at(k, 1), h, o);
    // A hole touching its outer loop or another hole (a sample of one within 1e-6 of the
    // face's diagonal of a sample of the other) would make the bridged cycle visit a point
    // twice more than its bridges do.
    {
      const double tol = 1e-6 * diagonal(boundary[static_cast<size_t>(o)].points);
      std::vector<std::pair<Vec3, int>> pts;
      for (const Vec3& x : boundary[static_cast<size_t>(h)].points) pts.emplace_back(x, 0);
      for (const Vec3& x : boundary[static_cast<size_t>(o)].points) pts.emplace_back(x, 1);
      for (int g : holes_of[static_cast<size_t>(o)])
        if (g != h)
          for (const Vec3& x : boundary[static_cast<size_t>(g)].points) pts.emplace_back(x, 1);
      std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) {
        return a.first.x() != b.first.x() ? a.first.x() < b.first.x() : a.second < b.second;
      });
      for (size_t i = 0; i < pts.size(); ++i)
        for (size_t j = i + 1; j < pts.size() && pts[j].first.x() - pts[i].first.x() <= tol; ++j)
          if (pts[i].second != pts[j].second && (pts[i].first - pts[j].first).norm() <= tol)
            throw InvalidInput(hole_at(k, 1), "cycle " + std::to_string(h) + " touches its outer cycle " +
                                             std::to_string(o) + " or another of its holes");
    }
    for (int g : holes_of[static_cast<size_t>(o)]) {
      if (g == h) continue;
      const std::vector<Vec2> other = flat_loop(g);
      if (inside(hole.front(), other) || inside(other.front(), hole))
        throw InvalidInput(hole_at(k, 1), "holes " + std::to_string(h) + " and " + std::to_string(g) + " of cycle " +
                                         std::to_string(o) + " lie inside one another");
    }
  }
  return lists;
}

/// One face with holes and its bridged loop.
struct FaceBridges {
  int outer;
  BridgedLoop loop;
};

/// Thesis 3.4: every face with holes bridged into one loop (bridge_interior_loops); `cuts`
/// gets, per curve, the inner points where a bridge ends, `out` the per-face bridge data.
std::vector<FaceBridges> bridge_faces(const CurveNetwork& network, const std::vector<CycleBoundary>& boundary,
                                      const InteriorLoopOptions& options, const HoleLists& lists,
                                      std::vector<std::vector<int>>& cuts, BridgedNetwork& out) {
  const int n = static_cast<int>(network.cycles.size());
  const auto& holes_of = lists.holes_of;
  const auto& listed_at = lists.listed_at;
  std::vector<FaceBridges> faces;
  for (int o = 0; o < n; ++o) {
    const auto& hs = holes_of[static_cast<size_t>(o)];
    if (hs.empty()) continue;
    std::vector<Polyline3> hole_loops;
    InteriorLoopOptions face_options = options;
    face_options.hole_pointers.clear();
    for (int h : hs) {
      hole_loops.push_back(boundary[static_cast<size_t>(h)].points);
      face_options.hole_pointers.push_back(hole_at(static_cast<size_t>(listed_at[static_cast<size_t>(h)]), 1));
    }
    BridgedLoop bl = bridge_interior_loops(boundary[static_cast<size_t>(o)].points, hole_loops, face_options);
    for (const auto& ends : bl.bridge_origins)
      for (const auto& [loop, sample] : ends) {
        const CycleBoundary& b = boundary[static_cast<size_t>(loop == 0 ? o : hs[static_cast<size_t>(loop - 1)])];
        const int curve = b.curve[static_cast<size_t>(sample)], point = b.curve_point[static_cast<size_t>(sample)];
        const int last = static_cast<int>(network.curves[static_cast<size_t>(curve)].points.size()) - 1;
        if (point > 0 && point < last) cuts[static_cast<size_t>(curve)].push_back(point);
      }
    out.has_holes[static_cast<size_t>(o)] = 1;
    out.bridges[static_cast<size_t>(o)] = bl.bridges;
    out.hole_points[static_cast<size_t>(o)] = hole_loops;
    out.outer_length[static_cast<size_t>(o)] = boundary[static_cast<size_t>(o)].length;
    out.outer_points[static_cast<size_t>(o)] = boundary[static_cast<size_t>(o)].points;
    faces.push_back({o, std::move(bl)});
  }
  return faces;
}

/// Curves cut at `cuts`: piece 0 keeps the index, the others are appended to out.network;
/// its cycles walk the pieces.
void cut_curves(const CurveNetwork& network, std::vector<std::vector<int>>& cuts, BridgedNetwork& out) {
  CurveNetwork& net = out.network;
  std::vector<std::vector<int>> pieces(network.curves.size());
  for (size_t c = 0; c < network.curves.size(); ++c) {
    pieces[c] = {static_cast<int>(c)};
    auto& cut = cuts[c];
    if (cut.empty()) continue;
    std::sort(cut.begin(), cut.end());
    cut.erase(std::unique(cut.begin(), cut.end()), cut.end());
    const Polyline3 all = network.curves[c].points;
    cut.push_back(static_cast<int>(all.size()) - 1);
    int from = 0;
    for (size_t k = 0; k < cut.size(); ++k) {
      Curve piece{network.curves[c].id + (k == 0 ? "" : "~" + std::to_string(k)),
                  Polyline3(all.begin() + from, all.begin() + cut[k] + 1)};
      if (k == 0) {
        net.curves[c] = std::move(piece);
      } else {
        pieces[c].push_back(static_cast<int>(net.curves.size()));
        net.curves.push_back(std::move(piece));
        out.is_bridge.push_back(0);
      }
      from = cut[k];
    }
  }
  for (Cycle& cycle : net.cycles) {
    Cycle walked;
    for (const CurveRef& r : cycle) {
      const auto& p = pieces[static_cast<size_t>(r.curve)];
      if (!r.reversed)
        for (int c : p) walked.push_back({c, false});
      else
        for (auto it = p.rbegin(); it != p.rend(); ++it) walked.push_back({*it, true});
    }
    cycle = std::move(walked);
  }
}

/// Thesis 3.4: each bridge becomes a curve of out.network, and each face's cycle walks its
/// outer loop, then every bridge out, round its hole and back.
void add_bridge_curves(const std::vector<FaceBridges>& faces, const std::vector<CycleBoundary>& boundary,
                       const std::vector<std::vector<int>>& holes_of, BridgedNetwork& out) {
  CurveNetwork& net = out.network;
  for (const FaceBridges& f : faces) {
    const double tol = 1e-9 * diagonal(boundary[static_cast<size_t>(f.outer)].points);
    const Vec3 normal = vector_area(boundary[static_cast<size_t>(f.outer)].points);
    const auto& hs = holes_of[static_cast<size_t>(f.outer)];
    Cycle cycle = net.cycles[static_cast<size_t>(f.outer)];
    for (size_t h = 0; h < hs.size(); ++h) {
      const auto& side = f.loop.bridge_sides[2 * h];
      // The bridge's samples A..B (side 0 runs A -> B; later bridges never rotate into it).
      Polyline3 pts;
      for (int k = side[0];; k = (k + 1) % static_cast<int>(f.loop.loop.size())) {
        pts.push_back(f.loop.loop[static_cast<size_t>(k)]);
        if (k == side[1]) break;
      }
      const int curve = static_cast<int>(net.curves.size());
      net.curves.push_back({"bridge " + std::to_string(f.outer) + "." + std::to_string(h), pts});
      out.is_bridge.push_back(1);
      Cycle hole = net.cycles[static_cast<size_t>(hs[h])];
      if (vector_area(boundary[static_cast<size_t>(hs[h])].points).dot(normal) > 0) {
        std::reverse(hole.begin(), hole.end());
        for (CurveRef& r : hole) r.reversed = !r.reversed;
      }
      Cycle next = rotated_to(net, out.is_bridge, cycle, pts.front(), tol);
      next.push_back({curve, false});
      for (const CurveRef& r : rotated_to(net, out.is_bridge, hole, pts.back(), tol)) next.push_back(r);
      next.push_back({curve, true});
      cycle = std::move(next);
    }
    net.cycles[static_cast<size_t>(f.outer)] = std::move(cycle);
  }
}

}  // namespace

BridgedNetwork bridge_network_holes(const CurveNetwork& network, const std::vector<CycleBoundary>& boundary,
                                    const InteriorLoopOptions& options) {
  const int n = static_cast<int>(network.cycles.size());
  BridgedNetwork out;
  out.is_hole.assign(static_cast<size_t>(n), 0);
  out.has_holes.assign(static_cast<size_t>(n), 0);
  out.is_bridge.assign(network.curves.size(), 0);
  out.bridges.resize(static_cast<size_t>(n));
  out.hole_points.resize(static_cast<size_t>(n));
  out.outer_length.assign(static_cast<size_t>(n), 0);
  out.outer_points.resize(static_cast<size_t>(n));
  if (network.holes.empty()) return out;  // `network` left empty: nothing to rewrite
  out.network = network;
  const HoleLists lists = list_holes(network, boundary, out.is_hole);
  // Bridge every face; collect where curves must be cut and the bridge polylines.
  std::vector<std::vector<int>> cuts(network.curves.size());
  const std::vector<FaceBridges> faces = bridge_faces(network, boundary, options, lists, cuts, out);
  cut_curves(network, cuts, out);
  add_bridge_curves(faces, boundary, lists.holes_of, out);
  return out;
}

void add_hole_layout_options(const BridgedNetwork& bridged, int cycle, const CycleBoundary& boundary,
                             CycleLayoutOptions& options) {
  const size_t c = static_cast<size_t>(cycle);
  const Cycle& refs = bridged.network.cycles[c];
  const int steps = static_cast<int>(boundary.step_start.size());
  for (int s = 0; s < steps; ++s)
    if (bridged.is_bridge[static_cast<size_t>(refs[static_cast<size_t>(s)].curve)])
      options.locked_segments.push_back(
          {boundary.step_start[static_cast<size_t>(s)], boundary.step_start[static_cast<size_t>((s + 1) % steps)]});
  for (const auto& r : radial_hole_segments(boundary.points, bridged.outer_points[c], bridged.hole_points[c],
                                            options.segmentation.corners, 1e-9 * diagonal(boundary.points)))
    options.locked_segments.push_back(r);
  options.segmentation = outer_scaled(options.segmentation, bridged.outer_length[c], boundary.length);
  options.refinement.adjust_costs = hole_aware_costs(bridged.bridges[c], bridged.hole_points[c], bridged.outer_points[c],
                                                     vector_area(boundary.points), 1e-9 * diagonal(boundary.points));
}

std::array<int, 2> boundary_piece_range(const CycleBoundary& boundary, int from, int to, double length) {
  const Polyline3& p = boundary.points;
  std::vector<int> fs, ts;
  for (size_t k = 0; k < p.size(); ++k) {
    if (p[k] == p[static_cast<size_t>(from)]) fs.push_back(static_cast<int>(k));
    if (p[k] == p[static_cast<size_t>(to)]) ts.push_back(static_cast<int>(k));
  }
  std::array<int, 2> best{from, to};
  double err = std::numeric_limits<double>::infinity();
  for (int f : fs)
    for (int t : ts) {
      double d = boundary.arc[static_cast<size_t>(t)] - boundary.arc[static_cast<size_t>(f)];
      if (d <= 0) d += boundary.length;
      if (std::abs(d - length) < err - 1e-12) { err = std::abs(d - length); best = {f, t}; }
    }
  return best;
}

}  // namespace sketchlift::quad
