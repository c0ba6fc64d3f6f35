// core/eval/curve_coverage.cpp — point-to-mesh distances through a CGAL AABB tree.
#include "core/eval/curve_coverage.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <Eigen/Geometry>

namespace sketchlift::eval {
namespace {

using K = CGAL::Simple_cartesian<double>;
using Triangle = K::Triangle_3;
using Iterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<K, Iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

K::Point_3 point(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

/// The mesh's faces as non-degenerate triangles (a quad a, b, c, d as abc and acd).
std::vector<Triangle> triangles(const PolyMesh& mesh) {
  std::vector<Triangle> out;
  for (const std::vector<int>& f : mesh.faces) {
    for (size_t k = 1; k + 1 < f.size(); ++k) {
      const Triangle t(point(mesh.vertices[static_cast<size_t>(f[0])]), point(mesh.vertices[static_cast<size_t>(f[k])]),
                       point(mesh.vertices[static_cast<size_t>(f[k + 1])]));
      if (!t.is_degenerate()) out.push_back(t);
    }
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
