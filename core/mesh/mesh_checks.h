// core/mesh/mesh_checks.h — is a face mesh one consistently oriented, crack-free surface?
#pragma once
#include <vector>

#include "core/mesh/poly_mesh.h"

namespace sketchlift {

struct MeshCheckOptions {
  /// Two vertices closer than this (times the bounding-box diagonal) count as coincident.
  double coincident_tolerance = 1e-9;
  /// A boundary vertex within this fraction of a boundary edge's length from the edge's
  /// interior (and not one of its end points) is a T-junction. Loose on purpose: the two
  /// samplings of one curved input curve lie on it, not on each other's chords.
  double t_junction_tolerance = 0.05;
};

struct MeshCheck {
  int edges = 0;                ///< distinct undirected edges
  int boundary_edges = 0;       ///< used by exactly one face
  int non_manifold_edges = 0;   ///< used by more than two faces
  int misoriented_edges = 0;    ///< used by two faces walking it the same way
  int degenerate_faces = 0;     ///< fewer than 3 vertices, a repeated or out-of-range index
  int boundary_loops = 0;       ///< connected components of the boundary edges
  int t_junctions = 0;          ///< boundary vertices lying inside another boundary edge
  std::vector<int> t_junction_vertices;  ///< those vertices, ascending
  int coincident_vertices = 0;  ///< boundary vertices within tolerance of another one (unwelded)
  int unreferenced_vertices = 0;
  /// Edge-manifold and consistently oriented: every interior edge has exactly 2 faces with
  /// opposite orientation.
  bool oriented_manifold = false;
  /// oriented_manifold, no degenerate faces, no T-junctions and no coincident (unwelded)
  /// vertices: the only boundary left is the network's open boundary.
  bool watertight = false;
};

/// Topological and geometric checks of `mesh`. O(E log E) plus a spatial hash for the
/// T-junction test. Deterministic.
MeshCheck check_mesh(const PolyMesh& mesh, const MeshCheckOptions& options = {});

struct WeldedMesh {
  PolyMesh mesh;
  std::vector<int> remap;  ///< remap[old vertex] = new vertex
};

/// Merges vertices closer than `tolerance` (absolute) into the lowest-indexed one, keeps the
/// first-seen order of the survivors, and drops unreferenced vertices.
WeldedMesh weld_vertices(const PolyMesh& mesh, double tolerance);

}  // namespace sketchlift
