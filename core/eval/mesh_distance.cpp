// core/eval/mesh_distance.cpp — the CGAL translation unit of core/eval.
#include "core/eval/mesh_distance.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <string>

#include "core/errors.h"
#include "core/eval/triangle_aabb_tree.h"

namespace sketchlift::eval {
namespace {

using aabb::point;
using aabb::Tree;
using aabb::Triangle;

void validate(const TriangleMesh& m, const char* which) {
  if (m.triangles.empty())
    throw InvalidInput(std::string("/") + which, "mesh has no triangles");
  const int n = static_cast<int>(m.vertices.size());
  for (size_t v = 0; v < m.vertices.size(); ++v)
    if (!m.vertices[v].allFinite())
      throw InvalidInput(std::string("/") + which + "/vertices/" + std::to_string(v),
                         "vertex is not finite");
  for (size_t t = 0; t < m.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      if (m.triangles[t][k] < 0 || m.triangles[t][k] >= n)
        throw InvalidInput(std::string("/") + which + "/triangles/" + std::to_string(t),
                           "vertex index out of range");
}

std::vector<Triangle> cgal_triangles(const TriangleMesh& m) {
  std::vector<Triangle> out;
  for (const auto& t : m.triangles) {
    aabb::push_triangle(out, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]);
  }
  return out;
}

/// Uniform double in [0, 1) from 53 bits of a 64-bit Mersenne twister (portable, unlike
/// std::uniform_real_distribution).
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// All vertices plus `count` area-uniform surface points.
std::vector<Vec3> samples(const TriangleMesh& m, int count, std::uint64_t seed) {
  std::vector<Vec3> out(m.vertices.begin(), m.vertices.end());
  std::vector<double> cumulative;
  double total = 0.0;
  for (const auto& t : m.triangles) {
    total += 0.5 * (m.vertices[t[1]] - m.vertices[t[0]])
                       .cross(m.vertices[t[2]] - m.vertices[t[0]])
                       .norm();
    cumulative.push_back(total);
  }
  if (!(total > 0.0)) return out;
  std::mt19937_64 rng(seed);
  for (int s = 0; s < count; ++s) {
    const double pick = unit(rng) * total;
    const size_t t = std::min<size_t>(
        std::upper_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin(),
        m.triangles.size() - 1);
    double u = unit(rng), v = unit(rng);
    if (u + v > 1.0) {
      u = 1.0 - u;
      v = 1.0 - v;
    }
    const auto& f = m.triangles[t];
    out.push_back(m.vertices[f[0]] + u * (m.vertices[f[1]] - m.vertices[f[0]]) +
                  v * (m.vertices[f[2]] - m.vertices[f[0]]));
  }
  return out;
}

struct OneSided {
  double mean = 0.0, max = 0.0;
};

OneSided one_sided(const std::vector<Vec3>& from, const std::vector<Triangle>& to) {
  Tree tree(to.begin(), to.end());
  tree.accelerate_distance_queries();
  OneSided r;
  for (const Vec3& p : from) {
    const double d = std::sqrt(tree.squared_distance(point(p)));
    r.mean += d;
    r.max = std::max(r.max, d);
  }
  r.mean /= static_cast<double>(from.size());
  return r;
}

}  // namespace

MeshDistance mesh_distance(const TriangleMesh& a, const TriangleMesh& reference,
                           const MeshDistanceOptions& options) {
  validate(a, "a");
  validate(reference, "reference");
  if (options.samples < 0) throw InvalidInput("/samples", "sample count must be >= 0");
  const std::vector<Triangle> ta = cgal_triangles(a), tb = cgal_triangles(reference);
  if (ta.empty() || tb.empty())
    throw InvalidInput("/mesh", "every triangle of a mesh is degenerate");
  Vec3 lo = reference.vertices[reference.triangles[0][0]], hi = lo;
  for (const auto& t : reference.triangles)
    for (int k = 0; k < 3; ++k) {
      lo = lo.cwiseMin(reference.vertices[t[k]]);
      hi = hi.cwiseMax(reference.vertices[t[k]]);
    }
  MeshDistance out;
  out.diagonal = (hi - lo).norm();
  if (!(out.diagonal > 0.0)) throw InvalidInput("/reference", "reference mesh has no extent");
  const OneSided ab = one_sided(samples(a, options.samples, options.seed), tb);
  const OneSided ba = one_sided(samples(reference, options.samples, options.seed + 1), ta);
  out.mean_a_to_b = ab.mean / out.diagonal;
  out.mean_b_to_a = ba.mean / out.diagonal;
  out.max_a_to_b = ab.max / out.diagonal;
  out.max_b_to_a = ba.max / out.diagonal;
  out.chamfer = 0.5 * (out.mean_a_to_b + out.mean_b_to_a);
  out.hausdorff = std::max(out.max_a_to_b, out.max_b_to_a);
  return out;
}

}  // namespace sketchlift::eval
