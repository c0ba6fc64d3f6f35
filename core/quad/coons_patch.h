// core/quad/coons_patch.h — a discrete Coons patch: the grid spanned by four sampled sides.
#pragma once
#include <array>
#include <vector>

#include "core/geometry/types.h"

namespace sketchlift::quad {

/// Four sides of a patch, walked around it: side k runs from corner k to corner k+1 (mod 4),
/// so side 0 = c0->c1 (u, v = 0), side 1 = c1->c2 (v, u = 1), side 2 = c2->c3 (u backwards,
/// v = 1), side 3 = c3->c0 (v backwards, u = 0). Opposite sides have equal sample counts and
/// consecutive sides share their end samples (the corners).
struct CoonsBoundary {
  std::array<Polyline3, 4> sides;
  /// Optional per-side parameters (strictly increasing from 0 to 1 along the side's own
  /// direction, one per sample), e.g. arc length along the input curve. Empty: the side's
  /// normalised chord length is used.
  std::array<std::vector<double>, 4> params;
};

/// (nu+1) x (nv+1) grid points; point (i, j) at index j * (nu + 1) + i.
struct CoonsGrid {
  int nu = 0;
  int nv = 0;
  std::vector<Vec3> points;
  const Vec3& at(int i, int j) const { return points[static_cast<size_t>(j * (nu + 1) + i)]; }
};

/// Discrete Coons patch (thesis 3.2.2 "Meshing"; Farin & Hansford's discrete Coons patch).
/// With bottom B_i = side0[i], top T_i = side2[nu-i], left L_j = side3[nv-j], right
/// R_j = side1[j] and their parameters b_i, t_i (u along bottom/top), l_j, r_j (v along
/// left/right), grid point (i, j) gets the parameters (u, v) where the u-isoline from
/// (b_i, 0) to (t_i, 1) crosses the v-isoline from (0, l_j) to (1, r_j):
///   u = (b_i + l_j (t_i - b_i)) / (1 - (t_i - b_i)(r_j - l_j)),   v = l_j + u (r_j - l_j),
/// and the position
///   P = (1-v) B_i + v T_i + (1-u) L_j + u R_j
///       - [(1-u)(1-v) c0 + u(1-v) c1 + u v c2 + (1-u) v c3].
/// Boundary grid points are the side samples themselves (exact). Uniform parameters reduce
/// this to the textbook bilinearly blended Coons patch, which reproduces bilinear surfaces.
/// O(nu nv). Throws std::invalid_argument when the counts do not fit.
CoonsGrid coons_patch(const CoonsBoundary& boundary);

}  // namespace sketchlift::quad
