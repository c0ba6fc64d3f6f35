// core/eval/fair_hole_filling.cpp — the CGAL hole-filling translation unit of core/eval.
#include "core/eval/fair_hole_filling.h"

// fair()'s default sparse solver is Eigen's SparseLU, which CGAL only offers with this macro
// (the CGAL::Eigen3_support target would define it; Eigen is already linked).
#ifndef CGAL_EIGEN3_ENABLED
#define CGAL_EIGEN3_ENABLED
#endif
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>
#include <vector>

#include "core/errors.h"

namespace sketchlift::eval {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

/// Which triangulation phase produced the patch. CGAL passes the visitor by value, so the
/// record lives behind a pointer.
struct PhaseRecord {
  bool planar_ok = false, quadratic_ok = false;
};
struct PhaseVisitor : PMP::Hole_filling::Default_visitor {
  PhaseRecord* record = nullptr;
  void end_planar_phase(bool ok) const { record->planar_ok = ok; }
  void end_quadratic_phase(bool ok) const { record->quadratic_ok = ok; }
};

/// The input without a repeated closing point, validated.
Polyline3 validated(const Polyline3& boundary, const FairHoleFillingOptions& o) {
  if (!(o.density_control_factor > 0.0) || !std::isfinite(o.density_control_factor))
    throw InvalidInput("/density_control_factor", "must be a positive finite number");
  if (o.fairing_continuity > 2)
    throw InvalidInput("/fairing_continuity", "must be 0, 1 or 2");
  if (!(o.planar_tolerance >= 0.0) || !std::isfinite(o.planar_tolerance))
    throw InvalidInput("/planar_tolerance", "must be a finite number >= 0");
  if (!(o.max_excursion > 0.0)) throw InvalidInput("/max_excursion", "must be > 0");
  for (size_t i = 0; i < boundary.size(); ++i)
    if (!boundary[i].allFinite())
      throw InvalidInput("/boundary/" + std::to_string(i), "point is not finite");
  Polyline3 loop = boundary;
  if (loop.size() > 1 && loop.front() == loop.back()) loop.pop_back();
  if (loop.size() < 3) throw InvalidInput("/boundary", "a closed boundary needs at least 3 points");
  for (size_t i = 0; i < loop.size(); ++i)
    if (loop[i] == loop[(i + 1) % loop.size()])
      throw InvalidInput("/boundary/" + std::to_string(i), "repeats the next point");
  return loop;
}

/// A Surface_mesh holding only the closed chain of boundary edges: both sides are border
/// cycles. Returns the halfedge v0 -> v1, whose cycle walks the input order.
Mesh::Halfedge_index boundary_only_mesh(const Polyline3& loop, Mesh& m) {
  const size_t n = loop.size();
  std::vector<Mesh::Vertex_index> v;
  for (const Vec3& p : loop) v.push_back(m.add_vertex(K::Point_3(p.x(), p.y(), p.z())));
  std::vector<Mesh::Halfedge_index> h;
  for (size_t i = 0; i < n; ++i) h.push_back(m.add_edge(v[i], v[(i + 1) % n]));
  for (size_t i = 0; i < n; ++i) {
    const size_t j = (i + 1) % n;
    m.set_face(h[i], Mesh::null_face());
    m.set_face(m.opposite(h[i]), Mesh::null_face());
    m.set_next(h[i], h[j]);                           // forward cycle
    m.set_next(m.opposite(h[j]), m.opposite(h[i]));   // backward cycle
    m.set_halfedge(v[i], m.opposite(h[i]));           // incoming, stays border after filling
  }
  return h[0];
}

struct Box {
  Vec3 lo, hi;
  double diagonal() const { return (hi - lo).norm(); }
  /// Distance from p to the box (0 inside).
  double distance(const Vec3& p) const {
    return (p - p.cwiseMax(lo).cwiseMin(hi)).norm();
  }
};

Box box(const Polyline3& loop) {
  Box b{loop.front(), loop.front()};
  for (const Vec3& p : loop) {
    b.lo = b.lo.cwiseMin(p);
    b.hi = b.hi.cwiseMax(p);
  }
  return b;
}

}  // namespace

FairHoleFilling fair_hole_filling(const Polyline3& boundary, const FairHoleFillingOptions& options) {
  const Polyline3 loop = validated(boundary, options);
  const Box bounds = box(loop);
  Mesh m;
  const Mesh::Halfedge_index border = boundary_only_mesh(loop, m);

  PhaseRecord record;
  PhaseVisitor visitor;
  visitor.record = &record;
  std::vector<Mesh::Face_index> faces;
  std::vector<Mesh::Vertex_index> interior;
  const auto result = PMP::triangulate_refine_and_fair_hole(
      m, border, std::back_inserter(faces), std::back_inserter(interior),
      CGAL::parameters::density_control_factor(options.density_control_factor)
          .fairing_continuity(options.fairing_continuity)
          .use_delaunay_triangulation(options.use_delaunay_3d)
          .use_2d_constrained_delaunay_triangulation(options.try_planar_cdt)
          .threshold_distance(options.planar_tolerance * bounds.diagonal())
          .visitor(visitor));
  if (faces.empty())
    throw Unsolvable("/boundary", "CGAL hole filling found no triangulation of the boundary");

  FairHoleFilling out;
  out.faired = std::get<0>(result);
  out.triangulation = record.planar_ok      ? HoleTriangulation::planar_cdt
                      : record.quadratic_ok ? HoleTriangulation::delaunay_3d
                                            : HoleTriangulation::cubic;
  // Nothing is removed, so vertex indices are dense: the boundary first, in input order.
  out.mesh.vertices.reserve(m.number_of_vertices());
  for (Mesh::Vertex_index v : m.vertices()) {
    const K::Point_3& p = m.point(v);
    out.mesh.vertices.emplace_back(p.x(), p.y(), p.z());
    out.excursion = std::max(out.excursion, bounds.distance(out.mesh.vertices.back()));
  }
  out.excursion /= bounds.diagonal();
  if (!(out.excursion <= options.max_excursion))
    throw Unsolvable("/boundary", "CGAL fairing diverged (a vertex lies " +
                                      std::to_string(out.excursion) +
                                      " boundary diagonals outside the boundary's box)");
  for (Mesh::Face_index f : m.faces()) {
    Eigen::Vector3i t;
    int k = 0;
    for (Mesh::Vertex_index v : CGAL::vertices_around_face(m.halfedge(f), m)) {
      if (k == 3) throw Unsolvable("/boundary", "CGAL hole filling produced a non-triangle face");
      t[k++] = static_cast<int>(static_cast<Mesh::size_type>(v));
    }
    if (k != 3) throw Unsolvable("/boundary", "CGAL hole filling produced a non-triangle face");
    out.mesh.triangles.push_back(t);
  }
  return out;
}

}  // namespace sketchlift::eval
