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

void append_mesh_json(std::string& out, const PolyMesh& mesh) {
  // ~12 characters per coordinate and ~8 per index: reserve once.
  out.reserve(out.size() + 32 + mesh.vertices.size() * 40 + mesh.faces.size() * 36);
  char buf[16];
  out += "{\"vertices\":[";
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3& v = mesh.vertices[i];
    out += i ? ",[" : "[";
    out += format_number(v.x());
    out += ',';
    out += format_number(v.y());
    out += ',';
    out += format_number(v.z());
    out += ']';
  }
  out += "],\"faces\":[";
  for (size_t i = 0; i < mesh.faces.size(); ++i) {
    out += i ? ",[" : "[";
    for (size_t k = 0; k < mesh.faces[i].size(); ++k) {
      if (k) out += ',';
      out.append(buf, std::to_chars(buf, buf + sizeof buf, mesh.faces[i][k]).ptr);
    }
    out += ']';
  }
  out += "]}";
}

}  // namespace sketchlift::api
