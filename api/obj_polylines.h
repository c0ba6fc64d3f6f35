// api/obj_polylines.h — Wavefront OBJ polylines in (`v` + `l` records), OBJ meshes out.
// Design notes: docs/design/networks.md.
#pragma once
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "api/request_context.h"
#include "core/geometry/types.h"
#include "core/mesh/poly_mesh.h"

namespace sketchlift::api {

/// The polylines of an OBJ file: its points and segments, and the segments chained into
/// maximal polylines that run between junctions (points of degree != 2) and open ends.
struct ObjPolylines {
  std::vector<Vec3> points;                   ///< every `v` record, in file order
  std::vector<std::array<int, 2>> segments;   ///< 0-based point pairs of every `l` record
  std::vector<Polyline3> chains;              ///< closed chains repeat their first point last
  int junctions = 0;                          ///< points of degree >= 3
  int open_ends = 0;                          ///< points of degree 1
};

/// Reads `v x y z [w]` and `l i j k ...` records (indices 1-based, negative = relative to the
/// last `v` so far, as the OBJ spec says; `l` entries may be `i/t`). Comments, blank lines and
/// the records `vn vt vp g o s usemtl mtllib cstype deg` are ignored; `f`/`p`/curve-surface
/// records are rejected (InvalidInput "/line/N": the endpoint surfaces polylines, not meshes).
/// Segments are deduplicated (i-j equals j-i), zero-length ones (i-i) dropped; chains are
/// traced in point order, so the result is deterministic.
/// Errors: unreadable numbers/indices -> ParseError at "/line/N" (1-based line);
/// out-of-range or non-finite values -> InvalidInput at "/line/N"; more than
/// limits.max_points points or limits.max_curves chains -> TooLarge.
ObjPolylines read_obj_polylines(std::string_view text, const Limits& limits);

/// Writes a mesh as OBJ: one `v x y z` per vertex (numbers as in mesh_json.h), then one
/// `f a b c [d]` per face (1-based; quads stay quads). Deterministic.
std::string write_obj_mesh(const PolyMesh& mesh);

}  // namespace sketchlift::api
