// core/geometry/types.h — the plain geometric types shared by every solver.
#pragma once
#include <Eigen/Core>
#include <vector>

namespace sketchlift {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
/// An ordered sequence of 3D points (open unless first == last).
using Polyline3 = std::vector<Vec3>;
/// An ordered sequence of 2D points in the drawing frame (x right, y down).
using Polyline2 = std::vector<Vec2>;

}  // namespace sketchlift
