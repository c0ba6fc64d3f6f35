// core/mesh/triangle_mesh.h — an indexed triangle mesh (posed rig meshes, contour input).
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/geometry/types.h"

namespace sketchlift {

/// Vertices plus triangles as 0-based index triples, counter-clockwise seen from outside.
struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<Eigen::Vector3i> triangles;
};

}  // namespace sketchlift
