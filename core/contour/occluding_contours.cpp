// core/contour/occluding_contours.cpp
#include "core/contour/occluding_contours.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <unordered_map>

#include "core/errors.h"

namespace sketchlift::contour {
namespace {

struct CellHash {
  size_t operator()(const Eigen::Vector3<long long>& c) const {
    size_t h = static_cast<size_t>(c.x()) * 73856093u;
    h ^= static_cast<size_t>(c.y()) * 19349663u;
    h ^= static_cast<size_t>(c.z()) * 83492791u;
    return h;
  }
};
struct CellEq {
  bool operator()(const Eigen::Vector3<long long>& a, const Eigen::Vector3<long long>& b) const {
    return a == b;
  }
};

}  // namespace

WeldedMesh weld_by_position(const TriangleMesh& mesh, double tolerance) {
  const int n = static_cast<int>(mesh.vertices.size());
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (int v = 0; v < n; ++v) {
    if (!mesh.vertices[v].allFinite())
      throw InvalidInput("/mesh/vertices/" + std::to_string(v), "vertex is not finite");
    lo = lo.cwiseMin(mesh.vertices[v]);
    hi = hi.cwiseMax(mesh.vertices[v]);
  }
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      if (mesh.triangles[t][k] < 0 || mesh.triangles[t][k] >= n)
        throw InvalidInput("/mesh/triangles/" + std::to_string(t), "vertex index out of range");
  WeldedMesh out;
  out.welded.assign(n, -1);
  if (n == 0) return out;
  const double diag = (hi - lo).norm();
  double tol = tolerance > 0.0 ? tolerance : 1e-7 * diag;
  if (!(tol > 0.0)) tol = 1e-12;
  std::unordered_map<Eigen::Vector3<long long>, std::vector<int>, CellHash, CellEq> grid;
  grid.reserve(static_cast<size_t>(n) * 2);
  auto cell_of = [&](const Vec3& p) {
    return Eigen::Vector3<long long>(static_cast<long long>(std::floor((p.x() - lo.x()) / tol)),
                                     static_cast<long long>(std::floor((p.y() - lo.y()) / tol)),
                                     static_cast<long long>(std::floor((p.z() - lo.z()) / tol)));
  };
  for (int v = 0; v < n; ++v) {
    const Vec3& p = mesh.vertices[v];
    const auto c = cell_of(p);
    int found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx)
      for (int dy = -1; dy <= 1 && found < 0; ++dy)
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          auto it = grid.find(c + Eigen::Vector3<long long>(dx, dy, dz));
          if (it == grid.end()) continue;
          for (int w : it->second)
            if ((out.mesh.vertices[w] - p).norm() <= tol) {
              found = w;
              break;
            }
        }
    if (found < 0) {
      found = static_cast<int>(out.mesh.vertices.size());
      out.mesh.vertices.push_back(p);
      grid[c].push_back(found);
    }
    out.welded[v] = found;
  }
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3i w(out.welded[t[0]], out.welded[t[1]], out.welded[t[2]]);
    if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2]) continue;
    out.mesh.triangles.push_back(w);
  }
  return out;
}

std::vector<ContourEdge> occluding_contours(const TriangleMesh& mesh) {
  const int nt = static_cast<int>(mesh.triangles.size());
  const int nv = static_cast<int>(mesh.vertices.size());
  std::vector<char> front(nt);
  for (int t = 0; t < nt; ++t) {
    const auto& f = mesh.triangles[t];
    for (int k = 0; k < 3; ++k)
      if (f[k] < 0 || f[k] >= nv)
        throw InvalidInput("/mesh/triangles/" + std::to_string(t), "vertex index out of range");
    const Vec3& a = mesh.vertices[f[0]];
    const Vec3& b = mesh.vertices[f[1]];
    const Vec3& c = mesh.vertices[f[2]];
    // z of (b-a) x (c-a): only the 2D part matters for facing along +z.
    const double nz = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
    front[t] = nz < 0.0;
  }
  // (min, max, triangle), sorted: edges grouped and in deterministic order.
  std::vector<std::tuple<int, int, int>> half;
  half.reserve(static_cast<size_t>(nt) * 3);
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const int u = mesh.triangles[t][k], v = mesh.triangles[t][(k + 1) % 3];
      half.emplace_back(std::min(u, v), std::max(u, v), t);
    }
  std::sort(half.begin(), half.end());
  std::vector<ContourEdge> out;
  for (size_t i = 0; i < half.size();) {
    size_t j = i;
    while (j < half.size() && std::get<0>(half[j]) == std::get<0>(half[i]) &&
           std::get<1>(half[j]) == std::get<1>(half[i]))
      ++j;
    ContourEdge e;
    e.a = std::get<0>(half[i]);
    e.b = std::get<1>(half[i]);
    if (j - i == 1) {
      e.kind = ContourKind::Boundary;
      e.face0 = std::get<2>(half[i]);
      out.push_back(e);
    } else {
      int f = -1, b = -1;
      for (size_t k = i; k < j; ++k) {
        const int t = std::get<2>(half[k]);
        if (front[t] && f < 0) f = t;
        if (!front[t] && b < 0) b = t;
      }
      if (f >= 0 && b >= 0) {
        e.kind = ContourKind::Occluding;
        e.face0 = f;
        e.face1 = b;
        out.push_back(e);
      }
    }
    i = j;
  }
  return out;
}

}  // namespace sketchlift::contour
