// core/eval/mesh_distance.h — two-sided Chamfer and Hausdorff distance between surfaces
// (ground-truth comparison of thesis 4.5.2), as fractions of the reference's bbox diagonal.
#pragma once
#include <cstdint>

#include "core/mesh/triangle_mesh.h"

namespace sketchlift::eval {

struct MeshDistanceOptions {
  /// Area-uniform surface samples drawn on each mesh (in addition to all its vertices).
  int samples = 20000;
  std::uint64_t seed = 1;  ///< fixed seed: same meshes, same numbers
};

struct MeshDistance {
  double chamfer = 0.0;    ///< (mean d(a, B) + mean d(b, A)) / 2, over the samples / diagonal
  double hausdorff = 0.0;  ///< max(max d(a, B), max d(b, A)) / diagonal
  double mean_a_to_b = 0.0, mean_b_to_a = 0.0;  ///< one-sided means / diagonal
  double max_a_to_b = 0.0, max_b_to_a = 0.0;    ///< one-sided maxima / diagonal
  double diagonal = 0.0;   ///< bounding-box diagonal of `reference` (model units)
};

/// Point-to-triangle distances from samples of each surface to the other (the CGAL AABB tree
/// of core/eval/triangle_aabb_tree.h). Degenerate triangles are
/// skipped. Throws InvalidInput for empty meshes, bad indices or non-finite vertices.
MeshDistance mesh_distance(const TriangleMesh& a, const TriangleMesh& reference,
                           const MeshDistanceOptions& options = {});

}  // namespace sketchlift::eval
