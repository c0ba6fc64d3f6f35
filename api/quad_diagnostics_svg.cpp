#include "api/quad_diagnostics_svg.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "api/svg_text.h"

namespace sketchlift::api {
namespace {

using svg::num;

/// Pair colours (ColorBrewer-like qualitative palette), cycled.
constexpr std::array<const char*, 10> kPalette = {"#e41a1c", "#377eb8", "#4daf4a", "#984ea3",
                                                  "#ff7f00", "#a65628", "#f781bf", "#17becf",
                                                  "#bcbd22", "#7f7f7f"};

/// Best-fit plane of a point set: origin and two in-plane axes (largest variance first).
/// Axes are oriented so that the loop walks counter-clockwise in (u, v) and the first axis'
/// largest coordinate is positive (deterministic signs).
struct Plane {
  Vec3 origin = Vec3::Zero();
  Vec3 u = Vec3::UnitX(), v = Vec3::UnitY();
  Vec2 project(const Vec3& p) const { return {(p - origin).dot(u), (p - origin).dot(v)}; }
};

Plane best_fit_plane(const Polyline3& loop) {
  Plane pl;
  if (loop.empty()) return pl;
  for (const Vec3& p : loop) pl.origin += p;
  pl.origin /= static_cast<double>(loop.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Vec3& p : loop) cov += (p - pl.origin) * (p - pl.origin).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);  // ascending eigenvalues
  Vec3 u = es.eigenvectors().col(2), v = es.eigenvectors().col(1);
  int big = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(u[k]) > std::abs(u[big]) + 1e-12) big = k;
  if (u[big] < 0) u = -u;
  Vec3 area = Vec3::Zero();  // vector area: the walk's right-hand normal
  for (size_t k = 0; k < loop.size(); ++k) area += loop[k].cross(loop[(k + 1) % loop.size()]);
  if (u.cross(v).dot(area) < 0) v = -v;
  pl.u = u;
  pl.v = v;
  return pl;
}

/// Points of the closed loop from sample a to sample b (inclusive, forward, wrapping).
Polyline3 loop_piece(const Polyline3& loop, int a, int b) {
  Polyline3 out;
  const int n = static_cast<int>(loop.size());
  int k = a;
  out.push_back(loop[static_cast<size_t>(k)]);
  do {
    k = (k + 1) % n;
    out.push_back(loop[static_cast<size_t>(k)]);
  } while (k != b);
  return out;
}

/// The point half-way along a polyline in arc length.
Vec3 arc_midpoint(const Polyline3& p) {
  double len = 0;
  for (size_t k = 1; k < p.size(); ++k) len += (p[k] - p[k - 1]).norm();
  double s = 0;
  for (size_t k = 1; k < p.size(); ++k) {
    const double l = (p[k] - p[k - 1]).norm();
    if (s + l >= 0.5 * len && l > 0) return p[k - 1] + (p[k] - p[k - 1]) * ((0.5 * len - s) / l);
    s += l;
  }
  return p.front();
}

/// The border of patch p as a closed ring of mesh vertex ids (the grid's outer iso-lines).
std::vector<int> patch_ring(const quad::Patch& p, const PolyMesh& mesh) {
  const int nu = p.grid[0], nv = p.grid[1];
  std::vector<int> ring;
  if (p.transition || nu < 1 || nv < 1 || p.first_face < 0 ||
      static_cast<size_t>(p.first_face) + static_cast<size_t>(nu) * static_cast<size_t>(nv) > mesh.faces.size())
    return ring;
  auto face = [&](int i, int j) -> const std::vector<int>& {
    return mesh.faces[static_cast<size_t>(p.first_face + j * nu + i)];
  };
  for (int i = 0; i < nu; ++i) ring.push_back(face(i, 0)[0]);
  for (int j = 0; j < nv; ++j) ring.push_back(face(nu - 1, j)[1]);
  for (int i = nu - 1; i >= 0; --i) ring.push_back(face(i, nv - 1)[2]);
  for (int j = nv - 1; j >= 0; --j) ring.push_back(face(0, j)[3]);
  return ring;
}

struct Panel {
  Plane plane;
  double scale = 1, x0 = 0, y0 = 0, offset = 0, size = 400, margin = 24;
  Vec2 map(const Vec3& p) const {
    const Vec2 q = plane.project(p);
    // y up in the plane, down in SVG.
    return {offset + margin + (q.x() - x0) * scale, size - margin - (q.y() - y0) * scale};
  }
  std::string pt(const Vec3& p) const {
    const Vec2 q = map(p);
    return num(q.x()) + "," + num(q.y());
  }
  std::string path(const Polyline3& line, bool closed) const {
    std::string d;
    for (size_t k = 0; k < line.size(); ++k) d += (k ? " L" : "M") + pt(line[k]);
    if (closed) d += " Z";
    return d;
  }
};

}  // namespace

std::string quad_diagnostics_svg(const quad::Quadrangulation& q, const QuadDiagnosticsSvgOptions& options) {
  const double size = options.panel_size > 0 ? options.panel_size : 400;
  const double margin = std::clamp(options.margin, 0.0, 0.4 * size);
  const size_t n_cycles = q.cycles.size();
  const double width = size * static_cast<double>(std::max<size_t>(1, n_cycles));
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(width) + "\" height=\"" +
                    num(size) + "\" viewBox=\"0 0 " + num(width) + " " + num(size) + "\">";
  svg += "<rect class=\"background\" x=\"0\" y=\"0\" width=\"" + num(width) + "\" height=\"" + num(size) +
         "\" fill=\"#ffffff\"/>";
  for (size_t c = 0; c < n_cycles; ++c) {
    const quad::CycleReport& cyc = q.cycles[c];
    Panel panel;
    panel.plane = best_fit_plane(cyc.boundary);
    panel.offset = size * static_cast<double>(c);
    panel.size = size;
    panel.margin = margin;
    // Faces of this cycle's patches, and the extent of everything drawn.
    std::vector<const quad::Patch*> patches;
    for (const quad::Patch& p : q.patches)
      if (p.cycle == static_cast<int>(c)) patches.push_back(&p);
    std::set<std::pair<int, int>> edges;
    for (const quad::Patch* p : patches) {
      const size_t count = static_cast<size_t>(std::max(0, p->face_count));
      for (size_t f = static_cast<size_t>(std::max(0, p->first_face));
           f < std::min(q.mesh.faces.size(), static_cast<size_t>(std::max(0, p->first_face)) + count); ++f) {
        const auto& face = q.mesh.faces[f];
        for (size_t k = 0; k < face.size(); ++k) {
          const int a = face[k], b = face[(k + 1) % face.size()];
          edges.insert({std::min(a, b), std::max(a, b)});
        }
      }
    }
    double lo_x = std::numeric_limits<double>::infinity(), lo_y = lo_x, hi_x = -lo_x, hi_y = -lo_x;
    auto extend = [&](const Vec3& p) {
      const Vec2 v = panel.plane.project(p);
      lo_x = std::min(lo_x, v.x()); hi_x = std::max(hi_x, v.x());
      lo_y = std::min(lo_y, v.y()); hi_y = std::max(hi_y, v.y());
    };
    for (const Vec3& p : cyc.boundary) extend(p);
    for (const auto& e : edges) {
      extend(q.mesh.vertices[static_cast<size_t>(e.first)]);
      extend(q.mesh.vertices[static_cast<size_t>(e.second)]);
    }
    if (!(hi_x >= lo_x)) lo_x = hi_x = lo_y = hi_y = 0;
    const double extent = std::max({hi_x - lo_x, hi_y - lo_y, 1e-12});
    panel.scale = (size - 2 * margin) / extent;
    // Centre the drawing in the panel.
    panel.x0 = lo_x - 0.5 * (extent - (hi_x - lo_x));
    panel.y0 = lo_y - 0.5 * (extent - (hi_y - lo_y));

    svg += "<g class=\"cycle\" id=\"cycle-" + std::to_string(c) + "\">";
    svg += "<text class=\"title\" x=\"" + num(panel.offset + 6) + "\" y=\"16\" font-family=\"sans-serif\" "
           "font-size=\"12\">cycle " + std::to_string(c) + ": " + std::to_string(cyc.segments) +
           " segments, " + std::to_string(cyc.pairs.size()) + " pairs, " + std::to_string(cyc.patches) +
           " patches, cost " + num(cyc.matching_cost) + (cyc.surfaced ? "" : ", not surfaced: " + cyc.reason) +
           "</text>";
    // Dense mesh.
    if (!edges.empty()) {
      std::string d;
      for (const auto& e : edges) {
        d += (d.empty() ? "M" : " M") + panel.pt(q.mesh.vertices[static_cast<size_t>(e.first)]) + " L" +
             panel.pt(q.mesh.vertices[static_cast<size_t>(e.second)]);
      }
      svg += "<path class=\"mesh\" d=\"" + d + "\" fill=\"none\" stroke=\"#c8c8c8\" stroke-width=\"0.5\"/>";
    }
    // Coarse layout: patch borders.
    for (size_t k = 0; k < patches.size(); ++k) {
      const std::vector<int> ring = patch_ring(*patches[k], q.mesh);
      if (ring.empty()) continue;
      Polyline3 line;
      for (int v : ring) line.push_back(q.mesh.vertices[static_cast<size_t>(v)]);
      svg += "<path class=\"patch\" d=\"" + panel.path(line, true) +
             "\" fill=\"none\" stroke=\"#303080\" stroke-width=\"1.5\"/>";
    }
    // Segments, coloured by pair, and the pair links.
    const int n_seg = static_cast<int>(cyc.segment_breaks.size());
    const int n_pts = static_cast<int>(cyc.boundary.size());
    std::vector<int> pair_of(static_cast<size_t>(n_seg), -1);
    for (size_t p = 0; p < cyc.pairs.size(); ++p)
      for (int s : cyc.pairs[p])
        if (s >= 0 && s < n_seg) pair_of[static_cast<size_t>(s)] = static_cast<int>(p);
    auto valid = [&](int k) { return k >= 0 && k < n_pts; };
    std::vector<Vec3> mid(static_cast<size_t>(n_seg), Vec3::Zero());
    for (int s = 0; s < n_seg; ++s) {
      const int a = cyc.segment_breaks[static_cast<size_t>(s)];
      const int b = cyc.segment_breaks[static_cast<size_t>((s + 1) % n_seg)];
      if (!valid(a) || !valid(b)) continue;
      const Polyline3 piece = loop_piece(cyc.boundary, a, b);
      mid[static_cast<size_t>(s)] = arc_midpoint(piece);
      const int p = pair_of[static_cast<size_t>(s)];
      const char* colour = p < 0 ? "#000000" : kPalette[static_cast<size_t>(p) % kPalette.size()];
      svg += "<path class=\"segment\" data-segment=\"" + std::to_string(s) + "\" d=\"" + panel.path(piece, false) +
             "\" fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"4\" stroke-opacity=\"0.6\"/>";
    }
    for (size_t p = 0; p < cyc.pairs.size(); ++p) {
      const int i = cyc.pairs[p][0], j = cyc.pairs[p][1];
      if (i < 0 || j < 0 || i >= n_seg || j >= n_seg) continue;
      const Vec2 a = panel.map(mid[static_cast<size_t>(i)]), b = panel.map(mid[static_cast<size_t>(j)]);
      svg += "<line class=\"pair\" data-pair=\"" + std::to_string(i) + "," + std::to_string(j) + "\" x1=\"" +
             num(a.x()) + "\" y1=\"" + num(a.y()) + "\" x2=\"" + num(b.x()) + "\" y2=\"" + num(b.y()) +
             "\" stroke=\"" + kPalette[p % kPalette.size()] + "\" stroke-width=\"1.5\" stroke-dasharray=\"6 3\"/>";
    }
    // Boundary and segment breaks.
    if (!cyc.boundary.empty())
      svg += "<path class=\"boundary\" d=\"" + panel.path(cyc.boundary, true) +
             "\" fill=\"none\" stroke=\"#000000\" stroke-width=\"1\"/>";
    for (int s = 0; s < n_seg; ++s) {
      const int v = s < static_cast<int>(cyc.segment_vertices.size()) ? cyc.segment_vertices[static_cast<size_t>(s)] : -1;
      const int k = cyc.segment_breaks[static_cast<size_t>(s)];
      Vec3 at;
      if (v >= 0 && static_cast<size_t>(v) < q.mesh.vertices.size()) at = q.mesh.vertices[static_cast<size_t>(v)];
      else if (valid(k)) at = cyc.boundary[static_cast<size_t>(k)];
      else continue;
      const Vec2 p = panel.map(at);
      svg += "<circle class=\"break\" data-segment=\"" + std::to_string(s) + "\" cx=\"" + num(p.x()) + "\" cy=\"" +
             num(p.y()) + "\" r=\"4\" fill=\"#000000\"/>";
      svg += "<text class=\"label\" x=\"" + num(p.x() + 6) + "\" y=\"" + num(p.y() - 6) +
             "\" font-family=\"sans-serif\" font-size=\"11\">" + std::to_string(s) + "</text>";
    }
    svg += "</g>";
  }
  svg += "</svg>";
  return svg;
}

}  // namespace sketchlift::api
