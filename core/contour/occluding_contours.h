// core/contour/occluding_contours.h — occluding contour and boundary edges of a triangle
// mesh under an orthographic view along +z (drawing frame, API.md).
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace sketchlift::contour {

/// A mesh whose vertices at the same position (within a tolerance) were merged.
struct WeldedMesh {
  TriangleMesh mesh;        ///< merged vertices; triangles that collapsed are dropped
  std::vector<int> welded;  ///< welded[v] = index in mesh.vertices of input vertex v
};

/// Merges vertices closer than `tolerance` (absolute; <= 0: 1e-7 of the bounding-box
/// diagonal) so that seams split for normals/UVs (the rig meshes, see data/rigs/README.md)
/// become shared edges. Deterministic: the lowest input index represents a cluster.
/// Triangles with two equal welded corners are dropped. Throws InvalidInput("/mesh/...")
/// for non-finite vertices or out-of-range indices.
WeldedMesh weld_by_position(const TriangleMesh& mesh, double tolerance = 0.0);

enum class ContourKind {
  Occluding,  ///< between a front-facing and a back-facing triangle
  Boundary,   ///< an edge of exactly one triangle (open boundary)
};

/// One contour edge between mesh vertices a and b.
struct ContourEdge {
  int a = -1;
  int b = -1;
  ContourKind kind = ContourKind::Occluding;
  int face0 = -1;  ///< the first incident triangle (front-facing one for Occluding)
  int face1 = -1;  ///< the second incident triangle, -1 for Boundary
};

/// Contour edges of `mesh` (already in the drawing frame, welded) seen along +z.
/// A triangle is front-facing when its counter-clockwise normal has n.z < 0 (points toward
/// the viewer at -z); n.z >= 0 counts as back-facing. An edge with exactly one triangle is
/// a Boundary edge; an edge with two or more (non-manifold) triangles is Occluding when
/// they include both facings (face0/face1 = the lowest-index front and back triangle).
/// Edges are listed by (min vertex, max vertex) ascending: deterministic.
std::vector<ContourEdge> occluding_contours(const TriangleMesh& mesh);

}  // namespace sketchlift::contour
