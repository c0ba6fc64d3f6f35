// core/contour/contour_visibility.cpp
#include "core/contour/contour_visibility.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/deadline.h"

namespace sketchlift::contour {
namespace {

/// Triangles bucketed by the grid cells their 2D bounding boxes overlap (CSR layout).
class TriangleGrid {
 public:
  TriangleGrid(const TriangleMesh& mesh, const std::vector<char>& usable) {
    lo_ = Vec2::Constant(std::numeric_limits<double>::infinity());
    Vec2 hi = -lo_;
    for (const Vec3& p : mesh.vertices) {
      lo_ = lo_.cwiseMin(p.head<2>());
      hi = hi.cwiseMax(p.head<2>());
    }
    const int nt = static_cast<int>(mesh.triangles.size());
    double mean = 0.0;
    int used = 0;
    for (int t = 0; t < nt; ++t) {
      if (!usable[t]) continue;
      const auto [a, b] = box(mesh, t);
      mean += (b - a).maxCoeff();
      ++used;
    }
    const Vec2 size = (hi - lo_).cwiseMax(1e-12);
    cell_ = used > 0 ? std::max(mean / used, 1e-12) : size.maxCoeff();
    cell_ = std::max(cell_, size.maxCoeff() / 1024.0);
    nx_ = std::max(1, static_cast<int>(std::ceil(size.x() / cell_)));
    ny_ = std::max(1, static_cast<int>(std::ceil(size.y() / cell_)));
    start_.assign(static_cast<size_t>(nx_) * ny_ + 1, 0);
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<int> fill;
      if (pass == 1) {
        for (size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
        items_.resize(start_.back());
        fill.assign(start_.begin(), start_.end() - 1);
      }
      for (int t = 0; t < nt; ++t) {
        if (!usable[t]) continue;
        const auto [a, b] = box(mesh, t);
        const auto [x0, y0] = cell(a);
        const auto [x1, y1] = cell(b);
        for (int y = y0; y <= y1; ++y)
          for (int x = x0; x <= x1; ++x) {
            const size_t c = static_cast<size_t>(y) * nx_ + x;
            if (pass == 0)
              ++start_[c + 1];
            else
              items_[fill[c]++] = t;
          }
      }
    }
  }

  std::pair<int, int> cell(const Vec2& p) const {
    const int x = std::clamp(static_cast<int>(std::floor((p.x() - lo_.x()) / cell_)), 0, nx_ - 1);
    const int y = std::clamp(static_cast<int>(std::floor((p.y() - lo_.y()) / cell_)), 0, ny_ - 1);
    return {x, y};
  }

  template <class F>
  void for_each_in_box(const Vec2& a, const Vec2& b, F&& f) const {
    const auto [x0, y0] = cell(a);
    const auto [x1, y1] = cell(b);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const size_t c = static_cast<size_t>(y) * nx_ + x;
        for (int k = start_[c]; k < start_[c + 1]; ++k) f(items_[k]);
      }
  }

  static std::pair<Vec2, Vec2> box(const TriangleMesh& mesh, int t) {
    const auto& f = mesh.triangles[t];
    Vec2 a = mesh.vertices[f[0]].head<2>(), b = a;
    for (int k = 1; k < 3; ++k) {
      a = a.cwiseMin(mesh.vertices[f[k]].head<2>());
      b = b.cwiseMax(mesh.vertices[f[k]].head<2>());
    }
    return {a, b};
  }

 private:
  Vec2 lo_;
  double cell_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<int> start_;
  std::vector<int> items_;
};

double cross2(const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); }

/// Restricts [lo, hi] to where g0 + t (g1 - g0) >= 0.
void clip_nonnegative(double g0, double g1, double& lo, double& hi) {
  if (g0 >= 0.0 && g1 >= 0.0) return;
  if (g0 < 0.0 && g1 < 0.0) {
    hi = lo - 1.0;
    return;
  }
  const double t = g0 / (g0 - g1);
  if (g0 < 0.0)
    lo = std::max(lo, t);
  else
    hi = std::min(hi, t);
}

}  // namespace

std::vector<EdgeVisibility> contour_visibility(const TriangleMesh& mesh,
                                               const std::vector<ContourEdge>& edges,
                                               const VisibilityOptions& options,
                                               const Deadline* deadline) {
  std::vector<EdgeVisibility> out(edges.size());
  if (edges.empty()) return out;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Vec3& p : mesh.vertices) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double diag = std::max((hi - lo).norm(), 1e-300);
  const double eps = options.depth_epsilon * diag;
  const double min_area = 1e-14 * diag * diag;

  const int nt = static_cast<int>(mesh.triangles.size());
  std::vector<char> usable(nt);
  for (int t = 0; t < nt; ++t) {
    const auto& f = mesh.triangles[t];
    const Vec2 a = mesh.vertices[f[0]].head<2>(), b = mesh.vertices[f[1]].head<2>(),
               c = mesh.vertices[f[2]].head<2>();
    usable[t] = std::abs(cross2(b - a, c - a)) > min_area;
  }
  const TriangleGrid grid(mesh, usable);
  std::vector<int> stamp(nt, -1);
  std::vector<std::pair<double, double>> hidden;

  for (size_t e = 0; e < edges.size(); ++e) {
    if (deadline && e % 256 == 0) deadline->check("contour visibility");
    const ContourEdge& edge = edges[e];
    const Vec3& A = mesh.vertices[edge.a];
    const Vec3& B = mesh.vertices[edge.b];
    const Vec2 a2 = A.head<2>(), b2 = B.head<2>();
    hidden.clear();
    grid.for_each_in_box(a2.cwiseMin(b2), a2.cwiseMax(b2), [&](int t) {
      if (stamp[t] == static_cast<int>(e)) return;
      stamp[t] = static_cast<int>(e);
      const auto& f = mesh.triangles[t];
      if (t == edge.face0 || t == edge.face1) return;
      if (options.skip_one_ring && edge.kind == ContourKind::Occluding)
        for (int k = 0; k < 3; ++k)
          if (f[k] == edge.a || f[k] == edge.b) return;
      const Vec3& P0 = mesh.vertices[f[0]];
      const Vec3& P1 = mesh.vertices[f[1]];
      const Vec3& P2 = mesh.vertices[f[2]];
      const Vec2 p0 = P0.head<2>(), p1 = P1.head<2>(), p2 = P2.head<2>();
      const double area = cross2(p1 - p0, p2 - p0);
      double t0 = 0.0, t1 = 1.0;
      const Vec2* P[3] = {&p0, &p1, &p2};
      double bary_a[3], bary_b[3];
      for (int k = 0; k < 3 && t0 <= t1; ++k) {
        const Vec2& u = *P[(k + 1) % 3];
        const Vec2& v = *P[(k + 2) % 3];
        // barycentric weight of corner k (edge u-v opposite), scaled by 1/area
        const double ga = cross2(v - u, a2 - u) / area;
        const double gb = cross2(v - u, b2 - u) / area;
        bary_a[k] = ga;
        bary_b[k] = gb;
        clip_nonnegative(ga, gb, t0, t1);  // inside: every barycentric weight >= 0
      }
      if (!(t0 < t1)) return;
      const double za = bary_a[0] * P0.z() + bary_a[1] * P1.z() + bary_a[2] * P2.z();
      const double zb = bary_b[0] * P0.z() + bary_b[1] * P1.z() + bary_b[2] * P2.z();
      // occluded where edge depth exceeds triangle depth by more than eps
      clip_nonnegative(A.z() - za - eps, B.z() - zb - eps, t0, t1);
      if (t0 < t1) hidden.emplace_back(t0, t1);
    });
    std::sort(hidden.begin(), hidden.end());
    // Neighbouring occluders meet along shared edges; round-off leaves slivers there that
    // are not real gaps, so gaps below kGap (parameter units) are closed.
    constexpr double kGap = 1e-7;
    double cursor = 0.0;
    for (const auto& [h0, h1] : hidden) {
      if (h0 > cursor + kGap) out[e].visible.emplace_back(cursor, h0);
      cursor = std::max(cursor, h1);
    }
    if (cursor < 1.0 - kGap) out[e].visible.emplace_back(cursor, 1.0);
  }
  return out;
}

}  // namespace sketchlift::contour
