// core/eval/curve_coverage.cpp — point-to-mesh distances through a CGAL AABB tree.
#include "core/eval/curve_coverage.h"

#include <Eigen/Geometry>

#include "core/eval/triangle_aabb_tree.h"

namespace sketchlift::eval {
namespace {

using aabb::point;
using aabb::Tree;
using aabb::Triangle;

/// The mesh's faces as non-degenerate triangles (a quad a, b, c, d as abc and acd).
std::vector<Triangle> triangles(const PolyMesh& mesh) {
  std::vector<Triangle> out;
  for (const std::vector<int>& f : mesh.faces) {
    for (size_t k = 1; k + 1 < f.size(); ++k)
      aabb::push_triangle(out, mesh.vertices[static_cast<size_t>(f[0])], mesh.vertices[static_cast<size_t>(f[k])],
                          mesh.vertices[static_cast<size_t>(f[k + 1])]);
  }
  return out;
}

}  // namespace

CurveCoverage curve_coverage(const std::vector<Polyline3>& curves, const PolyMesh& mesh,
                             const CurveCoverageOptions& options) {
  CurveCoverage out;
  Eigen::AlignedBox3d box;
  for (const Polyline3& c : curves)
    for (const Vec3& p : c) box.extend(p);
  if (box.isEmpty()) return out;
  out.diagonal = box.diagonal().norm();
  for (const Polyline3& c : curves) out.samples += static_cast<int>(c.size());
  const std::vector<Triangle> tris = triangles(mesh);
  if (tris.empty() || out.samples == 0) return out;
  Tree tree(tris.begin(), tris.end());
  tree.accelerate_distance_queries();
  const double limit = options.tolerance * out.diagonal;
  const double limit2 = limit * limit;
  for (const Polyline3& c : curves)
    for (const Vec3& p : c)
      if (tree.squared_distance(point(p)) <= limit2) ++out.covered;
  out.share = static_cast<double>(out.covered) / out.samples;
  return out;
}

}  // namespace sketchlift::eval
