// core/geometry/loop_area.h — the vector area of a closed 3D polyline.
#pragma once

#include <Eigen/Geometry>

#include "core/geometry/types.h"

namespace sketchlift {

/// Half the sum of (p_k - c) x (p_k+1 - c) about the centroid c of the closed loop `points`
/// (the last point joins the first): for a planar loop its area times the normal about
/// which it runs counter-clockwise; zero for a loop that runs back along itself.
inline Vec3 loop_vector_area(const Polyline3& points) {
  if (points.empty()) return Vec3::Zero();
  Vec3 centre = Vec3::Zero();
  for (const Vec3& p : points) centre += p;
  centre /= static_cast<double>(points.size());
  Vec3 a = Vec3::Zero();
  for (size_t k = 0; k < points.size(); ++k)
    a += (points[k] - centre).cross(points[(k + 1) % points.size()] - centre);
  return 0.5 * a;
}

}  // namespace sketchlift
