// core/contour/contour_chains.cpp
#include "core/contour/contour_chains.h"

#include <algorithm>

#include "core/errors.h"

namespace sketchlift::contour {
namespace {

void smooth(ContourPolyline& line, int iterations, double w) {
  const int n = static_cast<int>(line.points.size());
  if (n < 3) return;
  std::vector<Vec3> next = line.points;
  for (int it = 0; it < iterations; ++it) {
    for (int i = 0; i < n; ++i) {
      if (!line.closed && (i == 0 || i == n - 1)) continue;
      const Vec3& prev = line.points[(i + n - 1) % n];
      const Vec3& succ = line.points[(i + 1) % n];
      next[i] = (1.0 - w) * line.points[i] + w * 0.5 * (prev + succ);
    }
    line.points.swap(next);
    next = line.points;
  }
}

}  // namespace

double length_2d(const ContourPolyline& line) {
  double len = 0.0;
  const size_t n = line.points.size();
  for (size_t i = 1; i < n; ++i) len += (line.points[i] - line.points[i - 1]).head<2>().norm();
  if (line.closed && n > 2) len += (line.points[0] - line.points[n - 1]).head<2>().norm();
  return len;
}

std::vector<ContourPolyline> chain_contours(const TriangleMesh& mesh,
                                            const std::vector<ContourEdge>& edges,
                                            const std::vector<EdgeVisibility>& visibility,
                                            const ChainOptions& options) {
  if (visibility.size() != edges.size())
    throw InvalidInput("/visibility", "one visibility record per contour edge is required");
  const int nv = static_cast<int>(mesh.vertices.size());
  // Nodes: mesh vertices keep their index; interior interval ends get nv, nv+1, ...
  std::vector<Vec3> extra;
  struct Piece {
    int u, v;
  };
  std::vector<Piece> pieces;
  auto node_pos = [&](int id) -> const Vec3& {
    return id < nv ? mesh.vertices[id] : extra[id - nv];
  };
  for (size_t e = 0; e < edges.size(); ++e) {
    const Vec3& A = mesh.vertices[edges[e].a];
    const Vec3& B = mesh.vertices[edges[e].b];
    for (const auto& [t0, t1] : visibility[e].visible) {
      if (!(t1 > t0)) continue;
      int u, v;
      if (t0 <= options.vertex_snap) {
        u = edges[e].a;
      } else {
        u = nv + static_cast<int>(extra.size());
        extra.push_back(A + t0 * (B - A));
      }
      if (t1 >= 1.0 - options.vertex_snap) {
        v = edges[e].b;
      } else {
        v = nv + static_cast<int>(extra.size());
        extra.push_back(A + t1 * (B - A));
      }
      pieces.push_back({u, v});
    }
  }
  const int nn = nv + static_cast<int>(extra.size());
  std::vector<std::vector<int>> incident(nn);
  for (size_t p = 0; p < pieces.size(); ++p) {
    incident[pieces[p].u].push_back(static_cast<int>(p));
    incident[pieces[p].v].push_back(static_cast<int>(p));
  }
  std::vector<char> used(pieces.size(), 0);
  std::vector<ContourPolyline> lines;

  auto walk = [&](int start_node, int first_piece) {
    ContourPolyline line;
    line.points.push_back(node_pos(start_node));
    int node = start_node, piece = first_piece;
    while (true) {
      used[piece] = 1;
      node = pieces[piece].u == node ? pieces[piece].v : pieces[piece].u;
      if (node == start_node) {
        line.closed = true;
        break;
      }
      line.points.push_back(node_pos(node));
      if (incident[node].size() != 2) break;
      const int next = incident[node][0] == piece ? incident[node][1] : incident[node][0];
      if (used[next]) break;
      piece = next;
    }
    lines.push_back(std::move(line));
  };
  for (int n = 0; n < nn; ++n) {
    if (incident[n].empty() || incident[n].size() == 2) continue;
    for (int p : incident[n])
      if (!used[p]) walk(n, p);
  }
  for (size_t p = 0; p < pieces.size(); ++p)
    if (!used[p]) walk(pieces[p].u, static_cast<int>(p));

  std::vector<ContourPolyline> out;
  for (auto& line : lines) {
    if (options.smoothing_iterations > 0)
      smooth(line, options.smoothing_iterations, options.smoothing_weight);
    if (length_2d(line) < options.min_length || line.points.size() < 2) continue;
    out.push_back(std::move(line));
  }
  return out;
}

}  // namespace sketchlift::contour
