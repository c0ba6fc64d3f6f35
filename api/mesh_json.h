// api/mesh_json.h — meshes as JSON, with short deterministic numbers.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "core/mesh/poly_mesh.h"

namespace sketchlift::api {

/// `x` rounded to 9 significant digits (-0 becomes 0), so that its JSON/OBJ text is at most
/// ~16 characters and identical on every run. Enough for coordinates (float32 round-trips at
/// 9 digits; 1e-9 relative is far below any sketch's precision). Non-finite x is returned as is.
double short_number(double x);

/// The shortest text that reads back as short_number(x): "0.5", "1e-07", "-3", "0"
/// (integral values print without a fraction). Used by the OBJ writer.
std::string format_number(double x);

/// short_number(x) as a JSON value: an integer when it is integral (prints "3", not "3.0"),
/// else a double (nlohmann prints the shortest round-trip text).
nlohmann::ordered_json number_json(double x);

/// Appends `{"vertices": [[x,y,z], ...], "faces": [[a,b,c,d], ...]}` (API.md mesh) to `out`,
/// keys in that order, coordinates as format_number text. Written directly rather than
/// through a JSON document: a mesh is most of a response, and a 250,000-quad one builds
/// several times faster this way (docs/design/networks.md).
void append_mesh_json(std::string& out, const PolyMesh& mesh);

}  // namespace sketchlift::api
