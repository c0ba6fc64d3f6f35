#include "api/mesh_json.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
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
  if (!std::isfinite(y)) return y != y ? "nan" : (y > 0 ? "inf" : "-inf");
  char buf[40];
  const auto end = std::to_chars(buf, buf + sizeof buf, y).ptr;  // shortest round trip
  return std::string(buf, end);
}

nlohmann::ordered_json number_json(double x) {
  const double y = short_number(x);
  if (std::isfinite(y) && std::abs(y) < 9007199254740992.0 && y == std::trunc(y))
    return static_cast<std::int64_t>(y);
  return y;
}

nlohmann::ordered_json mesh_json(const PolyMesh& mesh) {
  nlohmann::ordered_json vertices = nlohmann::ordered_json::array();
  for (const Vec3& v : mesh.vertices)
    vertices.push_back({number_json(v.x()), number_json(v.y()), number_json(v.z())});
  nlohmann::ordered_json faces = nlohmann::ordered_json::array();
  for (const auto& f : mesh.faces) faces.push_back(f);
  nlohmann::ordered_json out;
  out["vertices"] = std::move(vertices);
  out["faces"] = std::move(faces);
  return out;
}

}  // namespace sketchlift::api
