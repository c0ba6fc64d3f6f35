// tests/core/cycle_mesh_checks.h — the invariants every meshed cycle must meet (tests only).
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <utility>

#include "core/geometry/types.h"
#include "core/mesh/mesh_checks.h"
#include "core/mesh/poly_mesh.h"
#include "core/mesh/quad_quality.h"

namespace sketchlift::quad::test {

/// Distance from p to the closed polyline `loop` (last point joins the first).
inline double distance_to_loop(const Vec3& p, const Polyline3& loop) {
  double best = 1e300;
  for (size_t k = 0; k < loop.size(); ++k) {
    const Vec3& a = loop[k];
    const Vec3& b = loop[(k + 1) % loop.size()];
    const Vec3 d = b - a;
    const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * d - p).norm());
  }
  return best;
}

struct CycleMeshBoundary {
  std::set<int> vertices;  ///< mesh vertices on a boundary edge
  double length = 0;       ///< total length of the boundary edges
  double min_scaled_jacobian = 1;
};

/// Expects (gtest) what every meshed cycle must be: no quad with scaled Jacobian <= 0, an
/// oriented manifold with one boundary loop, no T-junction or unwelded vertex, and every
/// boundary vertex on `loop` within 1e-9 x `size`. Returns the boundary for more checks.
inline CycleMeshBoundary expect_valid_cycle_mesh(const PolyMesh& mesh, const Polyline3& loop,
                                                 double size) {
  CycleMeshBoundary out;
  out.min_scaled_jacobian = quad_quality(mesh).min;
  EXPECT_GT(out.min_scaled_jacobian, 0.0) << "inverted or degenerate quad";
  const MeshCheck mc = check_mesh(mesh);
  EXPECT_TRUE(mc.oriented_manifold);
  EXPECT_EQ(mc.boundary_loops, 1);
  EXPECT_EQ(mc.t_junctions, 0);
  EXPECT_EQ(mc.coincident_vertices, 0);
  std::map<std::pair<int, int>, int> uses;
  for (const auto& f : mesh.faces)
    for (size_t k = 0; k < f.size(); ++k) {
      const int a = f[k], b = f[(k + 1) % f.size()];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  for (const auto& [edge, count] : uses)
    if (count == 1) {
      out.vertices.insert(edge.first);
      out.vertices.insert(edge.second);
      out.length += (mesh.vertices[edge.first] - mesh.vertices[edge.second]).norm();
    }
  EXPECT_FALSE(out.vertices.empty());
  double off = 0;
  for (int v : out.vertices) off = std::max(off, distance_to_loop(mesh.vertices[v], loop));
  EXPECT_LT(off, 1e-9 * size) << "a boundary vertex is off the input loop";
  return out;
}

}  // namespace sketchlift::quad::test
