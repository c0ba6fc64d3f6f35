// core/geometry/exact_rescale.h — bring inputs of extreme size to unit size by a power of
// two, which is exact in floating point, so that scale-free algorithms with absolute
// thresholds (1e-12 and the like) and squared lengths neither underflow nor overflow.
#pragma once
#include <cmath>
#include <vector>

#include "core/geometry/types.h"

namespace sketchlift::geometry {

/// The exponent k such that x * 2^-k brings the largest absolute coordinate `extent` near 1,
/// or 0 when `extent` is already within [2^-20, 2^20] (ordinary inputs stay bit-identical)
/// or is 0 or not finite (left for validation to refuse).
inline int rescale_exponent(double extent) {
  if (!(extent > 0) || !std::isfinite(extent)) return 0;
  if (extent >= std::ldexp(1.0, -20) && extent <= std::ldexp(1.0, 20)) return 0;
  return std::ilogb(extent);
}

/// Largest absolute coordinate of the points of `lines` (no squares: never overflows).
inline double max_abs_coordinate(const std::vector<Polyline3>& lines) {
  double m = 0;
  for (const auto& line : lines)
    for (const Vec3& p : line) m = std::max(m, p.cwiseAbs().maxCoeff());
  return m;
}

/// p * 2^k, exactly (barring underflow of tiny components).
inline Vec3 scaled(const Vec3& p, int k) {
  return {std::ldexp(p.x(), k), std::ldexp(p.y(), k), std::ldexp(p.z(), k)};
}

}  // namespace sketchlift::geometry
