// core/mesh/quad_quality.h — scaled Jacobian of quads (thesis 3.2.2 uses it to rank layouts).
#pragma once
#include <array>
#include <vector>

#include "core/mesh/poly_mesh.h"

namespace sketchlift {

/// Scaled Jacobian at each corner of the quad (p0, p1, p2, p3), in that order: at corner k,
/// ((p[k+1]-p[k]) x (p[k-1]-p[k])) . n / (|p[k+1]-p[k]| |p[k-1]-p[k]|), with n the unit
/// normal (p2-p0) x (p3-p1) of the quad. 1 for a rectangle, <= 0 for a folded or reflex
/// corner; 0 when an edge or the normal is degenerate. Knupp's quality measure [19].
std::array<double, 4> scaled_jacobians(const Vec3& p0, const Vec3& p1, const Vec3& p2,
                                       const Vec3& p3);

struct QuadQuality {
  std::vector<double> face_min;  ///< per face: min over its corners (NaN for non-quads)
  double min = 1;                ///< min over all quad corners (1 when there are no quads)
  double mean = 1;               ///< mean of face_min over quads
  int quads = 0;
};

/// Scaled Jacobians of every quad face of `mesh`. O(faces).
QuadQuality quad_quality(const PolyMesh& mesh);

/// Per face of `mesh`: 1 when it folds, else 0. A face folds when its scaled Jacobian is
/// <= 0 (quads), or when it shares an edge with a face of the same group whose normal
/// ((p2-p0) x (p3-p1) for quads, (p1-p0) x (p2-p0) for triangles) points the opposite way:
/// an overlap the scaled Jacobian misses, since it measures each quad against its own
/// normal. `group` has one entry per face (e.g. its cycle); faces of different groups may
/// meet at any angle (a sharp crease between two cycles is not a fold). O(faces log faces).
std::vector<char> folded_faces(const PolyMesh& mesh, const std::vector<int>& group);

}  // namespace sketchlift
