// core/quad/interior_vertices.cpp — eq. 3.1, Coons u-isolines (thesis 3.2.2) and the
// boundary's quadric (docs/design/quad_interior_geometry.md).
#include "core/quad/interior_vertices.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>

namespace sketchlift::quad {
namespace {

std::vector<double> cumulative(const Polyline3& line) {
  std::vector<double> arc(line.size(), 0.0);
  for (size_t k = 1; k < line.size(); ++k) arc[k] = arc[k - 1] + (line[k] - line[k - 1]).norm();
  return arc;
}

Vec3 at_arc(const Polyline3& line, const std::vector<double>& arc, double t) {
  if (line.size() == 1 || !(arc.back() > 0)) return line.front();
  const double s = std::clamp(t, 0.0, 1.0) * arc.back();
  size_t k = static_cast<size_t>(std::upper_bound(arc.begin(), arc.end(), s) - arc.begin());
  k = std::clamp<size_t>(k, 1, line.size() - 1);
  const double seg = arc[k] - arc[k - 1];
  const double w = seg > 0 ? (s - arc[k - 1]) / seg : 0.0;
  return (1 - w) * line[k - 1] + w * line[k];
}

/// A polyline with its arc table, evaluated by arc-length fraction.
struct Curve {
  Polyline3 pts;
  std::vector<double> arc;
  explicit Curve(Polyline3 p) : pts(std::move(p)), arc(cumulative(pts)) {}
  Vec3 operator()(double t) const { return at_arc(pts, arc, t); }
  double length() const { return arc.back(); }
};

void append(Polyline3& to, const Polyline3& piece) {
  for (size_t k = 0; k < piece.size(); ++k)
    if (!(k == 0 && !to.empty())) to.push_back(piece[k]);
}

using Monomials = Eigen::Matrix<double, 10, 1>;

Monomials monomials(const Vec3& y) {
  Monomials m;
  m << y.x() * y.x(), y.y() * y.y(), y.z() * y.z(), y.x() * y.y(), y.x() * y.z(), y.y() * y.z(), y.x(), y.y(),
      y.z(), 1.0;
  return m;
}

double q_value(const Monomials& q, const Vec3& y) { return q.dot(monomials(y)); }

Vec3 q_gradient(const Monomials& q, const Vec3& y) {
  return Vec3(2 * q[0] * y.x() + q[3] * y.y() + q[4] * y.z() + q[6],
              2 * q[1] * y.y() + q[3] * y.x() + q[5] * y.z() + q[7],
              2 * q[2] * y.z() + q[4] * y.x() + q[5] * y.y() + q[8]);
}

struct Residuals {
  double max = 0;  ///< largest first-order distance |Q| / |grad Q| of the samples from Q = 0
  double rms = 0;  ///< root mean square of the same
};

Residuals residuals(const Monomials& q, const std::vector<Vec3>& ys) {
  Residuals r;
  for (const Vec3& y : ys) {
    const double g = q_gradient(q, y).norm();
    const double v = std::abs(q_value(q, y));
    const double d = g > 0 ? v / g : (v > 0 ? 1e300 : 0.0);
    r.max = std::max(r.max, d);
    r.rms += d * d;
  }
  r.rms = std::sqrt(r.rms / static_cast<double>(ys.size()));
  return r;
}

/// Right singular vectors of the weighted monomial matrix (rows w_k m(y_k)), smallest last.
/// Reduced by QR to its 10 x 10 triangle first (same singular vectors, without squaring the
/// condition number as the normal equations would).
Eigen::Matrix<double, 10, 10> smallest_singular_vectors(const std::vector<Vec3>& ys, const std::vector<double>& w) {
  Eigen::MatrixXd D(static_cast<Eigen::Index>(ys.size()), 10);
  for (size_t k = 0; k < ys.size(); ++k) D.row(static_cast<Eigen::Index>(k)) = w[k] * monomials(ys[k]).transpose();
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(D);
  const Eigen::Matrix<double, 10, 10> R = qr.matrixQR().topRows(10).triangularView<Eigen::Upper>();
  const Eigen::JacobiSVD<Eigen::Matrix<double, 10, 10>> svd(R, Eigen::ComputeFullV);
  return svd.matrixV();
}

struct FamilyFit {
  Monomials best, next;  ///< the smallest and second smallest weighted singular vectors
};

/// Least-squares quadric of the family q = B c (B: 10 x k, unit c), refitted `reweightings`
/// times with each sample weighted by 1 / |grad Q| of the previous fit. The algebraic fit
/// favours quadrics whose gradient is small on the samples (|Q| small without the distance
/// being small); the weights make it minimise first-order distances instead.
FamilyFit fit_family(const std::vector<Vec3>& ys, const Eigen::Matrix<double, 10, Eigen::Dynamic>& B, int reweightings) {
  const Eigen::Index k = B.cols();
  std::vector<double> w(ys.size(), 1.0);
  FamilyFit f;
  for (int it = 0; it <= reweightings; ++it) {
    Eigen::MatrixXd D(static_cast<Eigen::Index>(ys.size()), k);
    for (size_t j = 0; j < ys.size(); ++j)
      D.row(static_cast<Eigen::Index>(j)) = w[j] * (monomials(ys[j]).transpose() * B);
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(D);
    const Eigen::MatrixXd R = qr.matrixQR().topRows(k).triangularView<Eigen::Upper>();
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(R, Eigen::ComputeFullV);
    f.best = (B * svd.matrixV().col(k - 1)).normalized();
    f.next = (B * svd.matrixV().col(k - 2)).normalized();
    double mean = 0;
    for (size_t j = 0; j < ys.size(); ++j) mean += w[j] = q_gradient(f.best, ys[j]).norm();
    mean /= static_cast<double>(ys.size());
    if (!(mean > 0)) break;
    for (double& x : w) x = 1 / std::max(x, 1e-3 * mean);
  }
  return f;
}

/// RMS distance of centred samples from their least-squares plane.
double plane_rms(const std::vector<Vec3>& ys) {
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  Vec3 m = Vec3::Zero();
  for (const Vec3& y : ys) m += y;
  m /= static_cast<double>(ys.size());
  for (const Vec3& y : ys) c += (y - m) * (y - m).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(c);
  return std::sqrt(std::max(eig.eigenvalues()[0], 0.0) / static_cast<double>(ys.size()));
}

}  // namespace

double BoundaryQuadric::value(const Vec3& x) const { return q_value(q, (x - centre) / radius); }

Vec3 BoundaryQuadric::gradient(const Vec3& x) const { return q_gradient(q, (x - centre) / radius); }

BoundaryQuadric boundary_quadric(const std::vector<Polyline3>& curves, const InteriorVertexOptions& options) {
  BoundaryQuadric out;
  std::vector<Vec3> ys;
  for (const auto& c : curves) ys.insert(ys.end(), c.begin(), c.end());
  if (ys.size() < 10) return out;
  for (const Vec3& p : ys) out.centre += p;
  out.centre /= static_cast<double>(ys.size());
  double r = 0;
  for (const Vec3& p : ys) r = std::max(r, (p - out.centre).norm());
  if (!(r > 0)) return out;
  out.radius = r;
  for (Vec3& y : ys) y = (y - out.centre) / r;
  const Eigen::Matrix<double, 10, 10> V = smallest_singular_vectors(ys, std::vector<double>(ys.size(), 1.0));
  out.q = V.col(9);
  Residuals best = residuals(out.q, ys), next = residuals(V.col(8), ys);
  out.residual = best.max;
  out.rms = best.rms;
  out.runner_up = next.max;
  out.runner_up_rms = next.rms;
  out.plane_rms = plane_rms(ys);
  // Quadrics q + e q8 still fit within the residual for |e| up to about residual / runner_up:
  // that is how far (in radii) the data leaves the surface open. 1e-12: the rounding floor.
  out.exact = out.residual <= options.quadric_tolerance &&
              std::max(out.residual, 1e-12) <= options.quadric_uncertainty * out.runner_up;
  out.found = out.exact;
  if (out.exact || options.quadric_noise_ratio <= 0) return out;
  // Sketched boundaries: general quadrics first, then spheres (4 coefficients fewer: a
  // nearly planar piece leaves a general quadric undetermined but not its sphere).
  Eigen::Matrix<double, 10, Eigen::Dynamic> sphere = Eigen::Matrix<double, 10, Eigen::Dynamic>::Zero(10, 5);
  sphere(0, 0) = sphere(1, 0) = sphere(2, 0) = 1;
  for (int k = 0; k < 4; ++k) sphere(6 + k, 1 + k) = 1;
  const std::array<Eigen::Matrix<double, 10, Eigen::Dynamic>, 2> families{
      Eigen::Matrix<double, 10, Eigen::Dynamic>(Eigen::Matrix<double, 10, 10>::Identity()), sphere};
  for (const auto& family : families) {
    const FamilyFit f = fit_family(ys, family, options.quadric_reweightings);
    const Residuals wbest = residuals(f.best, ys), wnext = residuals(f.next, ys);
    // Accepted when it explains the boundary's departure from its plane up to noise (rms
    // against plane_rms), no sample is far off it, and it is well determined (the best
    // quadric of the family orthogonal to it is much farther: rms against runner_up_rms).
    const bool approximate = std::max(wbest.rms, 1e-12) <= options.quadric_noise_ratio * out.plane_rms &&
                             wbest.max <= options.quadric_noise_tolerance &&
                             std::max(wbest.rms, 1e-12) <= options.quadric_noise_uncertainty * wnext.rms;
    if (!approximate) continue;
    out.q = f.best;
    out.residual = wbest.max;
    out.rms = wbest.rms;
    out.runner_up = wnext.max;
    out.runner_up_rms = wnext.rms;
    out.found = true;
    return out;
  }
  return out;
}

std::optional<Vec3> project_to_quadric(const BoundaryQuadric& quadric, const Vec3& p, double max_move) {
  const Vec3 y0 = (p - quadric.centre) / quadric.radius;
  Vec3 y = y0;
  for (int it = 0; it < 40; ++it) {
    const Vec3 g = q_gradient(quadric.q, y);
    const double gg = g.squaredNorm();
    if (!(gg > 0)) return std::nullopt;
    const double v = q_value(quadric.q, y);
    if (std::abs(v) <= 1e-14 * std::sqrt(gg)) {
      if ((y - y0).norm() > max_move) return std::nullopt;
      return quadric.centre + quadric.radius * y;
    }
    y -= (v / gg) * g;
    if ((y - y0).norm() > 2 * max_move) return std::nullopt;
  }
  return std::nullopt;
}

Vec3 polyline_at(const Polyline3& line, double t) { return at_arc(line, cumulative(line), t); }

std::vector<Vec3> interior_vertex_positions(const PolychordLayout& layout,
                                            const std::vector<Vec3>& boundary,
                                            const InteriorVertexOptions& options,
                                            const Deadline& deadline) {
  const int n = layout.segments;
  std::vector<Vec3> x(static_cast<size_t>(layout.vertices), Vec3::Zero());
  Vec3 centre = Vec3::Zero();
  double size = 0;
  for (int k = 0; k < n; ++k) { x[k] = boundary[k]; centre += boundary[k]; }
  centre /= n;
  for (int k = 0; k < n; ++k) size = std::max(size, (boundary[k] - centre).norm());
  for (int v = n; v < layout.vertices; ++v) x[v] = centre;
  if (layout.vertices == n) return x;

  // Uniform (Tutte) start: every interior vertex at the mean of its edge neighbours.
  std::vector<std::vector<int>> nbr(static_cast<size_t>(layout.vertices));
  for (const auto& e : layout.edges) { nbr[e.from].push_back(e.to); nbr[e.to].push_back(e.from); }
  for (int it = 0; it < 200; ++it) {
    for (int v = n; v < layout.vertices; ++v) {
      Vec3 s = Vec3::Zero();
      for (int u : nbr[v]) s += x[u];
      if (!nbr[v].empty()) x[v] = s / static_cast<double>(nbr[v].size());
    }
  }
  // Eq. 3.1 fixed point (Gauss-Seidel in vertex order).
  struct Incidence { int q, k; };
  std::vector<std::vector<Incidence>> around(static_cast<size_t>(layout.vertices));
  for (int q = 0; q < static_cast<int>(layout.quads.size()); ++q)
    for (int k = 0; k < 4; ++k) around[layout.quads[q].corners[k]].push_back({q, k});
  const double eps = 1e-12 * std::max(size, 1e-300) * std::max(size, 1e-300);
  for (int it = 0; it < options.max_iterations; ++it) {
    if (it % 16 == 0) deadline.check("layout");
    double moved = 0;
    for (int v = n; v < layout.vertices; ++v) {
      Vec3 num = Vec3::Zero();
      double den = 0;
      for (const auto& [q, k] : around[v]) {
        const auto& c = layout.quads[q].corners;
        const Vec3& ea = x[c[(k + 1) % 4]];
        const Vec3& cc = x[c[(k + 2) % 4]];
        const Vec3& eb = x[c[(k + 3) % 4]];
        const double a = (ea - cc).norm() * (cc - eb).norm() + eps;
        num += (ea + eb - cc) / a;
        den += 1 / a;
      }
      if (!(den > 0)) continue;
      const Vec3 g = num / den;
      moved = std::max(moved, (g - x[v]).norm());
      x[v] = g;
    }
    if (moved <= options.tolerance * size) break;
  }
  return x;
}

std::vector<Polyline3> interior_edge_curves(const PolychordLayout& layout,
                                            const std::vector<Vec3>& vertices,
                                            const std::vector<Polyline3>& segment_curves,
                                            int samples) {
  samples = std::max(samples, 2);
  const size_t ne = layout.edges.size();
  // The straight-line network: boundary edges are the input, interior ones straight.
  std::vector<Polyline3> base(ne);
  for (size_t e = 0; e < ne; ++e) {
    const auto& ed = layout.edges[e];
    if (ed.segment >= 0) {
      base[e] = segment_curves[static_cast<size_t>(ed.segment)];
    } else {
      base[e] = {vertices[ed.from], vertices[ed.to]};
    }
  }
  std::vector<Polyline3> out = base;
  auto oriented = [&](int e, int from) {
    Polyline3 p = base[e];
    if (layout.edges[e].from != from) std::reverse(p.begin(), p.end());
    return p;
  };
  for (const auto& chord : layout.chords) {
    const int m = static_cast<int>(chord.quads.size());
    if (m < 2) continue;
    std::vector<int> left(m + 1), right(m + 1);
    for (int k = 0; k <= m; ++k) {
      const auto& ed = layout.edges[chord.edges[k]];
      left[k] = chord.left_is_from[k] ? ed.from : ed.to;
      right[k] = chord.left_is_from[k] ? ed.to : ed.from;
    }
    // Rails: in quad k, the side joining left[k] -> left[k+1] (and right[k] -> right[k+1]).
    Polyline3 L, R;
    std::vector<double> jl{0}, jr{0};
    for (int k = 0; k < m; ++k) {
      const auto& q = layout.quads[chord.quads[k]];
      int sl = -1, sr = -1;
      for (int s = 0; s < 4; ++s) {
        const auto& ed = layout.edges[q.sides[s]];
        if (ed.chord == layout.edges[chord.edges[0]].chord) continue;
        const bool lhs = (ed.from == left[k] && ed.to == left[k + 1]) || (ed.to == left[k] && ed.from == left[k + 1]);
        const bool rhs = (ed.from == right[k] && ed.to == right[k + 1]) || (ed.to == right[k] && ed.from == right[k + 1]);
        if (lhs && sl < 0) sl = q.sides[s];
        else if (rhs && sr < 0) sr = q.sides[s];
      }
      if (sl < 0 || sr < 0) { L.clear(); break; }
      append(L, oriented(sl, left[k]));
      append(R, oriented(sr, right[k]));
      jl.push_back(cumulative(L).back());
      jr.push_back(cumulative(R).back());
    }
    if (L.empty()) continue;
    const Curve B(oriented(chord.edges[0], left[0])), T(oriented(chord.edges[m], left[m]));
    const Curve Lc(L), Rc(R);
    const Vec3 c00 = vertices[left[0]], c01 = vertices[right[0]];
    const Vec3 c10 = vertices[left[m]], c11 = vertices[right[m]];
    for (int k = 1; k < m; ++k) {
      const double uL = Lc.length() > 0 ? jl[k] / Lc.length() : double(k) / m;
      const double uR = Rc.length() > 0 ? jr[k] / Rc.length() : double(k) / m;
      Polyline3 curve(static_cast<size_t>(samples));
      for (int s = 0; s < samples; ++s) {
        const double v = double(s) / (samples - 1);
        const double u = (1 - v) * uL + v * uR;
        curve[s] = (1 - u) * B(v) + u * T(v) + (1 - v) * Lc(u) + v * Rc(u) -
                   ((1 - u) * (1 - v) * c00 + (1 - u) * v * c01 + u * (1 - v) * c10 + u * v * c11);
      }
      curve.front() = vertices[left[k]];
      curve.back() = vertices[right[k]];
      const int e = chord.edges[k];
      if (layout.edges[e].from != left[k]) std::reverse(curve.begin(), curve.end());
      out[e] = std::move(curve);
    }
  }
  // Interior edges not rebuilt (chords of one quad have none) stay straight, resampled.
  for (size_t e = 0; e < ne; ++e)
    if (layout.edges[e].segment < 0 && out[e].size() == 2) {
      Polyline3 p(static_cast<size_t>(samples));
      for (int s = 0; s < samples; ++s) p[s] = out[e][0] + (out[e][1] - out[e][0]) * (double(s) / (samples - 1));
      out[e] = std::move(p);
    }
  return out;
}

InteriorGeometry interior_geometry(const PolychordLayout& layout, const std::vector<Vec3>& vertices,
                                   const std::vector<Polyline3>& segment_curves,
                                   const InteriorVertexOptions& options, int samples) {
  InteriorGeometry out;
  auto thesis = [&]() {
    out.vertices = vertices;
    out.curves = interior_edge_curves(layout, vertices, segment_curves, samples);
    out.on_quadric = false;
    return out;
  };
  const bool has_interior = std::any_of(layout.edges.begin(), layout.edges.end(),
                                        [](const PolychordLayout::Edge& e) { return e.segment < 0; });
  if (!options.follow_boundary_quadric || !has_interior) return thesis();
  const BoundaryQuadric quadric = boundary_quadric(segment_curves, options);
  if (!quadric.found) return thesis();
  const std::vector<Polyline3> thesis_curves =
      quadric.exact ? std::vector<Polyline3>{} : interior_edge_curves(layout, vertices, segment_curves, samples);
  std::vector<Vec3> x = vertices;
  for (int v = layout.segments; v < layout.vertices; ++v) {
    const auto p = project_to_quadric(quadric, x[static_cast<size_t>(v)], options.quadric_max_move);
    if (!p) return thesis();
    x[static_cast<size_t>(v)] = *p;
  }
  // A sketched boundary is off its least-squares quadric by its noise: a curve ending at
  // a corner takes the corner's offset from the quadric, fading out along the curve, so
  // that it meets the corner without a kink (exact fits: offsets at the rounding level).
  std::vector<Vec3> off(static_cast<size_t>(layout.vertices), Vec3::Zero());
  for (int v = 0; v < layout.segments; ++v) {
    const auto p = project_to_quadric(quadric, x[static_cast<size_t>(v)], options.quadric_max_move);
    if (!p) return thesis();
    off[static_cast<size_t>(v)] = x[static_cast<size_t>(v)] - *p;
  }
  std::vector<Polyline3> curves = interior_edge_curves(layout, x, segment_curves, samples);
  for (size_t e = 0; e < layout.edges.size(); ++e) {
    const auto& ed = layout.edges[e];
    if (ed.segment >= 0) continue;
    Polyline3& c = curves[e];
    const Vec3 a = off[static_cast<size_t>(ed.from)], b = off[static_cast<size_t>(ed.to)];
    for (size_t k = 1; k + 1 < c.size(); ++k) {
      const auto p = project_to_quadric(quadric, c[k], options.quadric_max_move);
      if (!p) return thesis();
      const double t = double(k) / double(c.size() - 1);
      c[k] = *p + (1 - t) * a + t * b;
    }
    c.front() = x[static_cast<size_t>(ed.from)];
    c.back() = x[static_cast<size_t>(ed.to)];
  }
  // A correction no larger than the boundary's own scatter about the quadric cannot be
  // told from noise: an approximate fit must move some interior point farther than that.
  if (!quadric.exact) {
    double moved = 0;
    for (int v = layout.segments; v < layout.vertices; ++v)
      moved = std::max(moved, (x[static_cast<size_t>(v)] - vertices[static_cast<size_t>(v)]).norm());
    for (size_t e = 0; e < layout.edges.size(); ++e)
      if (layout.edges[e].segment < 0)
        for (size_t k = 0; k < curves[e].size(); ++k) moved = std::max(moved, (curves[e][k] - thesis_curves[e][k]).norm());
    if (!(moved > options.quadric_noise_significance * quadric.residual * quadric.radius)) return thesis();
  }
  if (!layout.quads.empty()) {
    const double before = layout_quality(layout, vertices).min, after = layout_quality(layout, x).min;
    if (before > 0 && !(after > 0)) return thesis();
    // An approximate fit must also keep most of the coarse layout's quality.
    if (!quadric.exact && after < options.quadric_noise_quality * before) return thesis();
  }
  out.vertices = std::move(x);
  out.curves = std::move(curves);
  out.on_quadric = true;
  return out;
}

}  // namespace sketchlift::quad
