#include "core/mesh/mesh_checks.h"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <limits>
#include <numeric>
#include <unordered_map>

#include "core/union_find.h"

namespace sketchlift {
namespace {

double diagonal(const std::vector<Vec3>& v) {
  if (v.empty()) return 0;
  Vec3 lo = v[0], hi = v[0];
  for (const Vec3& p : v) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

/// Pairs (i, j), i < j, of points within `tol`, found by a sweep along x. Deterministic.
template <class F>
void for_close_pairs(const std::vector<Vec3>& v, double tol, F&& f) {
  std::vector<int> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const double xa = v[static_cast<size_t>(a)].x(), xb = v[static_cast<size_t>(b)].x();
    return xa != xb ? xa < xb : a < b;
  });
  for (size_t a = 0; a < order.size(); ++a) {
    const Vec3& p = v[static_cast<size_t>(order[a])];
    for (size_t b = a + 1; b < order.size(); ++b) {
      const Vec3& q = v[static_cast<size_t>(order[b])];
      if (q.x() - p.x() > tol) break;
      if ((q - p).norm() <= tol) f(std::min(order[a], order[b]), std::max(order[a], order[b]));
    }
  }
}

}  // namespace

MeshCheck check_mesh(const PolyMesh& mesh, const MeshCheckOptions& options) {
  MeshCheck r;
  const int nv = static_cast<int>(mesh.vertices.size());
  // Directed edge records: (lo << 33) | (hi << 1) | forward, sorted by undirected key.
  std::vector<std::uint64_t> rec;
  std::vector<char> used(static_cast<size_t>(nv), 0);
  for (const auto& face : mesh.faces) {
    bool bad = face.size() < 3;
    for (size_t k = 0; k < face.size() && !bad; ++k) {
      if (face[k] < 0 || face[k] >= nv) bad = true;
      for (size_t l = k + 1; l < face.size() && !bad; ++l) bad = face[k] == face[l];
    }
    if (bad) {
      ++r.degenerate_faces;
      continue;
    }
    for (size_t k = 0; k < face.size(); ++k) {
      const int a = face[k], b = face[(k + 1) % face.size()];
      used[static_cast<size_t>(a)] = 1;
      const auto lo = static_cast<std::uint64_t>(std::min(a, b)), hi = static_cast<std::uint64_t>(std::max(a, b));
      rec.push_back((lo << 33) | (hi << 1) | (a < b ? 1u : 0u));
    }
  }
  // Bucket by the low vertex (counting sort), then sort each small bucket: O(E).
  {
    std::vector<std::uint32_t> start(static_cast<size_t>(nv) + 1, 0);
    for (std::uint64_t e : rec) ++start[static_cast<size_t>(e >> 33) + 1];
    for (size_t v = 0; v < static_cast<size_t>(nv); ++v) start[v + 1] += start[v];
    std::vector<std::uint64_t> sorted(rec.size());
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::uint64_t e : rec) sorted[fill[static_cast<size_t>(e >> 33)]++] = e;
    for (size_t v = 0; v < static_cast<size_t>(nv); ++v) std::sort(sorted.begin() + start[v], sorted.begin() + start[v + 1]);
    rec.swap(sorted);
  }
  std::vector<std::pair<int, int>> boundary;  // directed as the face walks it
  for (size_t i = 0; i < rec.size();) {
    size_t j = i;
    while (j < rec.size() && (rec[j] >> 1) == (rec[i] >> 1)) ++j;
    ++r.edges;
    const size_t uses = j - i;
    if (uses == 1) {
      ++r.boundary_edges;
      const int lo = static_cast<int>(rec[i] >> 33), hi = static_cast<int>((rec[i] >> 1) & 0xffffffffu);
      const bool fwd = rec[i] & 1u;
      boundary.emplace_back(fwd ? lo : hi, fwd ? hi : lo);
    } else if (uses == 2) {
      if ((rec[i] & 1u) == (rec[i + 1] & 1u)) ++r.misoriented_edges;
    } else {
      ++r.non_manifold_edges;
    }
    i = j;
  }
  for (int v = 0; v < nv; ++v) r.unreferenced_vertices += used[static_cast<size_t>(v)] ? 0 : 1;

  // Boundary loops: components of the boundary edge graph.
  {
    UnionFind uf(static_cast<size_t>(nv));
    std::vector<char> on(static_cast<size_t>(nv), 0);
    for (const auto& [a, b] : boundary) {
      on[static_cast<size_t>(a)] = on[static_cast<size_t>(b)] = 1;
      uf.unite(a, b);
    }
    for (int v = 0; v < nv; ++v) r.boundary_loops += (on[static_cast<size_t>(v)] && uf.find(v) == v) ? 1 : 0;
  }

  const double diag = diagonal(mesh.vertices);
  const double tol = options.coincident_tolerance * diag;
  {
    // Unwelded copies show up on the boundary (an interior duplicate would be a fold,
    // which the scaled Jacobian reports), so only boundary vertices are compared.
    std::vector<int> ids;
    for (const auto& [a, b] : boundary) ids.push_back(a), ids.push_back(b);
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    std::vector<Vec3> pts;
    for (int v : ids) pts.push_back(mesh.vertices[static_cast<size_t>(v)]);
    std::vector<char> dup(ids.size(), 0);
    for_close_pairs(pts, tol, [&](int, int j) { dup[static_cast<size_t>(j)] = 1; });
    r.coincident_vertices = static_cast<int>(std::count(dup.begin(), dup.end(), 1));
  }

  // T-junctions: boundary vertices inside other boundary edges (spatial hash on the edges).
  if (!boundary.empty()) {
    double mean_len = 0;
    for (const auto& [a, b] : boundary) {
      mean_len += (mesh.vertices[static_cast<size_t>(a)] - mesh.vertices[static_cast<size_t>(b)]).norm();
    }
    mean_len /= static_cast<double>(boundary.size());
    const double cell = std::max(mean_len, std::max(diag, 1e-300) * 1e-6);
    auto key = [&](long long x, long long y, long long z) {
      return (x * 73856093LL) ^ (y * 19349663LL) ^ (z * 83492791LL);
    };
    auto idx = [&](double c) { return static_cast<long long>(std::floor(c / cell)); };
    std::unordered_map<long long, std::vector<int>> grid;
    for (size_t e = 0; e < boundary.size(); ++e) {
      const Vec3& p = mesh.vertices[static_cast<size_t>(boundary[e].first)];
      const Vec3& q = mesh.vertices[static_cast<size_t>(boundary[e].second)];
      const double pad = options.t_junction_tolerance * (p - q).norm() + tol;
      const Vec3 lo = p.cwiseMin(q) - Vec3::Constant(pad), hi = p.cwiseMax(q) + Vec3::Constant(pad);
      const long long cells = (idx(hi.x()) - idx(lo.x()) + 1) * (idx(hi.y()) - idx(lo.y()) + 1) *
                              (idx(hi.z()) - idx(lo.z()) + 1);
      if (cells > 4096) continue;  // a huge edge next to tiny ones: skip rather than blow up
      for (long long x = idx(lo.x()); x <= idx(hi.x()); ++x)
        for (long long y = idx(lo.y()); y <= idx(hi.y()); ++y)
          for (long long z = idx(lo.z()); z <= idx(hi.z()); ++z) grid[key(x, y, z)].push_back(static_cast<int>(e));
    }
    std::vector<char> on(static_cast<size_t>(nv), 0);
    for (const auto& [a, b] : boundary) on[static_cast<size_t>(a)] = on[static_cast<size_t>(b)] = 1;
    for (int v = 0; v < nv; ++v) {
      if (!on[static_cast<size_t>(v)]) continue;
      const Vec3& x = mesh.vertices[static_cast<size_t>(v)];
      const auto it = grid.find(key(idx(x.x()), idx(x.y()), idx(x.z())));
      if (it == grid.end()) continue;
      for (int e : it->second) {
        const auto [a, b] = boundary[static_cast<size_t>(e)];
        if (a == v || b == v) continue;
        const Vec3& p = mesh.vertices[static_cast<size_t>(a)];
        const Vec3& q = mesh.vertices[static_cast<size_t>(b)];
        const Vec3 d = q - p;
        const double len2 = d.squaredNorm();
        if (!(len2 > 0)) continue;
        if ((x - p).norm() <= tol || (x - q).norm() <= tol) continue;  // coincident, not a T
        const double t = (x - p).dot(d) / len2;
        if (t <= 0 || t >= 1) continue;
        const double dist = (x - (p + t * d)).norm();
        if (dist <= options.t_junction_tolerance * std::sqrt(len2) + tol) {
          ++r.t_junctions;
          r.t_junction_vertices.push_back(v);
          break;
        }
      }
    }
  }
  r.oriented_manifold = r.non_manifold_edges == 0 && r.misoriented_edges == 0;
  r.watertight = r.oriented_manifold && r.degenerate_faces == 0 && r.t_junctions == 0 &&
                 r.coincident_vertices == 0;
  return r;
}

WeldedMesh weld_vertices(const PolyMesh& mesh, double tolerance) {
  const size_t nv = mesh.vertices.size();
  UnionFind uf(nv);
  for_close_pairs(mesh.vertices, tolerance, [&](int i, int j) { uf.unite(i, j); });
  WeldedMesh out;
  out.remap.assign(nv, -1);
  std::vector<int> root_new(nv, -1);
  for (const auto& face : mesh.faces) {
    std::vector<int> f;
    for (int v : face) {
      const size_t r = static_cast<size_t>(uf.find(v));
      if (root_new[r] < 0) {
        root_new[r] = static_cast<int>(out.mesh.vertices.size());
        out.mesh.vertices.push_back(mesh.vertices[r]);
      }
      f.push_back(root_new[r]);
    }
    out.mesh.faces.push_back(std::move(f));
  }
  for (size_t v = 0; v < nv; ++v) out.remap[v] = root_new[static_cast<size_t>(uf.find(static_cast<int>(v)))];
  return out;
}

}  // namespace sketchlift
