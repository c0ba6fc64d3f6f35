#include "api/mesh_json.h"

#include <charconv>
#include <cmath>
#include <system_error>

namespace sketchlift::api {

double short_number(double x) {
  if (!std::isfinite(x)) return x;
  if (x == 0) return 0.0;  // also turns -0 into 0
  char buf[40];
  const auto end = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 9).ptr;
  double y = 0;
  std::from_chars(buf, end, y);
  return y;
}

std::string format_number(double x) {
  const double y = short_number(x);
  return nlohmann::json(y).dump();
}

nlohmann::ordered_json mesh_json(const PolyMesh& mesh) {
  nlohmann::ordered_json vertices = nlohmann::ordered_json::array();
  for (const Vec3& v : mesh.vertices)
    vertices.push_back({short_number(v.x()), short_number(v.y()), short_number(v.z())});
  nlohmann::ordered_json faces = nlohmann::ordered_json::array();
  for (const auto& f : mesh.faces) faces.push_back(f);
  nlohmann::ordered_json out;
  out["vertices"] = std::move(vertices);
  out["faces"] = std::move(faces);
  return out;
}

}  // namespace sketchlift::api
