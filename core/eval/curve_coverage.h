// core/eval/curve_coverage.h — how much of a curve network a mesh surfaces (issue 11's
// headline measure for /v1/quadrangulate).
#pragma once
#include <vector>

#include "core/geometry/types.h"
#include "core/mesh/poly_mesh.h"

namespace sketchlift::eval {

struct CurveCoverageOptions {
  /// A curve sample is covered when the mesh passes within this fraction of the curves'
  /// bounding-box diagonal (Ours: 0.5 %, the measure).
  double tolerance = 0.005;
};

struct CurveCoverage {
  int samples = 0;          ///< curve points measured (every point of every curve)
  int covered = 0;          ///< of them, those within the tolerance of the mesh
  double share = 0.0;       ///< covered / samples (0 without samples)
  double diagonal = 0.0;    ///< bounding-box diagonal of the curves (model units)
};

/// The share of the curves' points that lie within `tolerance` x diagonal of the surface of
/// `mesh` (quads split into two triangles along their 0-2 diagonal; point-to-triangle
/// distances through a CGAL AABB tree). An empty mesh covers nothing.
/// O((P + F) log F) for P points and F faces.
CurveCoverage curve_coverage(const std::vector<Polyline3>& curves, const PolyMesh& mesh,
                             const CurveCoverageOptions& options = {});

}  // namespace sketchlift::eval
