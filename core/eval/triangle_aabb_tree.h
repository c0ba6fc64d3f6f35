// core/eval/triangle_aabb_tree.h — the CGAL AABB tree over triangles that core/eval's distance
// measures share. Private to core/eval: include it only from its CGAL translation units.
#pragma once

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <vector>

#include "core/geometry/types.h"

namespace sketchlift::eval::aabb {

using K = CGAL::Simple_cartesian<double>;
using Triangle = K::Triangle_3;
using Iterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<K, Iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

inline K::Point_3 point(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

/// Appends triangle abc to `out` unless it is degenerate (CGAL's tree cannot hold those).
inline void push_triangle(std::vector<Triangle>& out, const Vec3& a, const Vec3& b, const Vec3& c) {
  Triangle t(point(a), point(b), point(c));
  if (!t.is_degenerate()) out.push_back(t);
}

}  // namespace sketchlift::eval::aabb
