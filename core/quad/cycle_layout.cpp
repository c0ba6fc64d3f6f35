// core/quad/cycle_layout.cpp — thesis 3.2 end to end for one cycle.
#include "core/quad/cycle_layout.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>

#include "core/errors.h"
#include "core/mesh/mesh_checks.h"
#include "core/mesh/quad_quality.h"
#include "core/quad/coons_patch.h"

namespace sketchlift::quad {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

/// Candidate circle placements of the chord end points (one per segment): by arc length of
/// the segment midpoints, and by their polar angle about the centroid in the loop's plane
/// when that runs monotonically round. Each with two tiny deterministic perturbations so
/// that three chords never meet in a point; the perturbation sign picks which way such a
/// triple resolves (thesis Fig. 3.9).
std::vector<std::vector<double>> placements(const ClosedCurve& c, const Segmentation& s) {
  const int n = s.size();
  const double len = c.length();
  std::vector<double> mids(n);
  for (int k = 0; k < n; ++k) mids[k] = 0.5 * (s.start(k) + s.end(k, len));
  std::vector<std::vector<double>> bases;
  {
    std::vector<double> a(n);
    for (int k = 0; k < n; ++k) a[k] = kTwoPi * mids[k] / len;
    bases.push_back(a);
  }
  {
    const Vec3 normal = c.area_normal();
    const Vec3 ex = normal.unitOrthogonal(), ey = normal.cross(ex);
    Vec3 centre = Vec3::Zero();
    for (int k = 0; k < n; ++k) centre += c.at(mids[k]);
    centre /= n;
    std::vector<double> a(n);
    bool monotone = true;
    for (int k = 0; k < n; ++k) {
      const Vec3 d = c.at(mids[k]) - centre;
      a[k] = std::atan2(d.dot(ey), d.dot(ex));
      if (k > 0) {
        while (a[k] <= a[k - 1]) a[k] += kTwoPi;
        if (a[k] - a[0] >= kTwoPi) monotone = false;
      }
    }
    if (monotone) {
      const double a0 = a[0];
      for (double& x : a) x -= a0;
      bases.push_back(a);
    }
  }
  std::vector<std::vector<double>> out;
  for (const auto& b : bases)
    for (double sign : {1.0, -1.0}) {
      std::vector<double> a = b;
      for (int k = 0; k < n; ++k) {
        const double next = k + 1 < n ? b[k + 1] : b[0] + kTwoPi;
        const double prev = k > 0 ? b[k - 1] : b[n - 1] - kTwoPi;
        const double room = std::min(next - b[k], b[k] - prev);
        a[k] = b[k] + sign * 0.05 * room * std::sin(2.4 * k + 0.7);
      }
      out.push_back(a);
    }
  return out;
}

double min_jacobian(const PolychordLayout& l, const std::vector<Vec3>& x, double* mean) {
  double lo = 1, sum = 0;
  for (const auto& q : l.quads) {
    const auto j = scaled_jacobians(x[q.corners[0]], x[q.corners[1]], x[q.corners[2]], x[q.corners[3]]);
    const double m = *std::min_element(j.begin(), j.end());
    lo = std::min(lo, m);
    sum += m;
  }
  if (mean) *mean = l.quads.empty() ? 0 : sum / l.quads.size();
  return lo;
}

/// Layout of a connected matching.
std::optional<CycleLayout> connected_layout(const ClosedCurve& curve, const MatchedSegmentation& m,
                                            const CycleLayoutOptions& options,
                                            const Deadline& deadline) {
  const Segmentation& seg = m.segmentation;
  const int n = seg.size();
  const double len = curve.length();
  std::vector<Vec3> corners(n);
  std::vector<Polyline3> segment_curves(n);
  for (int k = 0; k < n; ++k) {
    corners[k] = curve.at(seg.start(k));
    segment_curves[k] = curve.piece(seg.start(k), seg.end(k, len));
  }
  std::optional<PolychordLayout> best;
  std::vector<Vec3> best_x;
  double best_min = -2, best_mean = -2;
  for (const auto& angles : placements(curve, seg)) {
    deadline.check("layout");
    PolychordLayout l = polychord_layout(m.partner, angles);
    if (l.quads.empty()) continue;
    std::vector<Vec3> x = interior_vertex_positions(l, corners, options.interior, deadline);
    double mean = 0;
    const double lo = min_jacobian(l, x, &mean);
    if (!best || lo > best_min + 1e-9 || (lo > best_min - 1e-9 && mean > best_mean + 1e-9)) {
      best = std::move(l);
      best_x = std::move(x);
      best_min = lo;
      best_mean = mean;
    }
  }
  if (!best) return std::nullopt;
  CycleLayout out;
  out.boundary = curve;
  out.segmentation = seg;
  for (int i = 0; i < n; ++i)
    if (m.partner[i] > i) out.pairs.push_back({i, m.partner[i]});
  out.matching_cost = matching_cost_mean(m.cost, m.partner);
  out.matching_cost_squared = m.average;
  out.vertices = best_x;
  out.curves = interior_edge_curves(*best, best_x, segment_curves, options.curve_samples);
  for (const auto& e : best->edges) {
    out.curve_ends.push_back({e.from, e.to});
    out.curve_segment.push_back(e.segment);
    out.curve_chord.push_back(e.chord);
  }
  out.chords = static_cast<int>(best->chords.size());
  for (const auto& q : best->quads) {
    LayoutPatch p;
    p.corners = q.corners;
    p.sides = q.sides;
    p.reversed = q.reversed;
    p.chords = q.chords;
    out.patches.push_back(p);
  }
  for (int v : best->interior_valence) out.irregular_vertices += v != 4;
  out.min_scaled_jacobian = best_min;
  return out;
}

Polyline3 resample(const Polyline3& line, int intervals) {
  Polyline3 out(static_cast<size_t>(intervals + 1));
  for (int k = 0; k <= intervals; ++k) out[k] = polyline_at(line, double(k) / intervals);
  out.front() = line.front();
  out.back() = line.back();
  return out;
}

}  // namespace

Polyline3 CycleLayout::side(int p, int k) const {
  const LayoutPatch& patch = patches[static_cast<size_t>(p)];
  Polyline3 c = curves[static_cast<size_t>(patch.sides[k])];
  if (patch.reversed[k]) std::reverse(c.begin(), c.end());
  return c;
}

CycleLayout cycle_layout(const Polyline3& loop, const std::vector<int>& joins,
                         const CycleLayoutOptions& options, const Deadline& deadline) {
  const ClosedCurve curve = make_closed_curve(loop);
  const std::vector<int> j = curve.size() == static_cast<int>(loop.size()) ? joins : std::vector<int>{};
  const Segmentation initial = initial_segmentation(curve, j, options.segmentation);
  const Refinement r = refine_segmentation(curve, initial, options.refinement, deadline);
  const MatchedSegmentation& m = r.result;
  for (int p : m.partner)
    if (p < 0)
      throw Unsolvable("/cycles", "no perfect stable matching of the cycle's segments was found");
  if (!polychord_graph_connected(m.partner))
    throw Unsolvable("/cycles", "the cycle's poly-chord graph is disconnected (sub-cycle splitting not supported)");
  std::optional<CycleLayout> out = connected_layout(curve, m, options, deadline);
  if (!out) throw Unsolvable("/cycles", "no valid quad layout for the cycle's segment pairs");
  return std::move(*out);
}

std::vector<int> chord_intervals(const CycleLayout& layout, double edge_length) {
  std::vector<int> n(static_cast<size_t>(layout.chords), 1);
  for (size_t e = 0; e < layout.curves.size(); ++e) {
    double len = 0;
    const Polyline3& c = layout.curves[e];
    for (size_t k = 1; k < c.size(); ++k) len += (c[k] - c[k - 1]).norm();
    const int want = edge_length > 0 ? static_cast<int>(std::ceil(len / edge_length - 1e-9)) : 1;
    n[layout.curve_chord[e]] = std::max(n[layout.curve_chord[e]], std::max(1, want));
  }
  return n;
}

PolyMesh mesh_cycle_layout(const CycleLayout& layout, const std::vector<int>& intervals) {
  // Sample each curve once so both patches along it share identical points.
  std::vector<Polyline3> sampled(layout.curves.size());
  for (size_t e = 0; e < layout.curves.size(); ++e)
    sampled[e] = resample(layout.curves[e], intervals[layout.curve_chord[e]]);
  PolyMesh mesh;
  double size = 0;
  for (const Vec3& v : layout.vertices) size = std::max(size, v.cwiseAbs().maxCoeff());
  for (const LayoutPatch& p : layout.patches) {
    CoonsBoundary b;
    for (int k = 0; k < 4; ++k) {
      b.sides[k] = sampled[p.sides[k]];
      if (p.reversed[k]) std::reverse(b.sides[k].begin(), b.sides[k].end());
    }
    const CoonsGrid g = coons_patch(b);
    const int base = static_cast<int>(mesh.vertices.size());
    mesh.vertices.insert(mesh.vertices.end(), g.points.begin(), g.points.end());
    for (int jj = 0; jj < g.nv; ++jj)
      for (int i = 0; i < g.nu; ++i) {
        auto id = [&](int a, int bb) { return base + bb * (g.nu + 1) + a; };
        mesh.faces.push_back({id(i, jj), id(i + 1, jj), id(i + 1, jj + 1), id(i, jj + 1)});
      }
  }
  return weld_vertices(mesh, 1e-9 * std::max(size, 1e-300)).mesh;
}

}  // namespace sketchlift::quad
