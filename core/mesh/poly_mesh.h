// core/mesh/poly_mesh.h — a face-list mesh with quads and/or triangles.
#pragma once
#include <vector>

#include "core/geometry/types.h"

namespace sketchlift {

/// Vertices plus faces as 0-based index lists (3 or 4 entries each), counter-clockwise as
/// seen from outside. Per-vertex attributes live in the result structs that need them.
struct PolyMesh {
  std::vector<Vec3> vertices;
  std::vector<std::vector<int>> faces;
};

}  // namespace sketchlift
