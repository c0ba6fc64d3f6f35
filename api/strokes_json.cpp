// api/strokes_json.cpp — {"strokes": [[[x, y], ...], ...]} -> Drawing, with validation.
#include "api/strokes_json.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "api/errors.h"
#include "core/errors.h"

namespace sketchlift::api {
namespace {

const char* type_name(const nlohmann::json& v) { return v.type_name(); }

}  // namespace

Drawing read_strokes_json(const nlohmann::json& drawing, const Limits& limits,
                          const std::string& pointer) {
  if (!drawing.is_object())
    throw InvalidInput(pointer, std::string("drawing must be an object, got ") + type_name(drawing));
  const std::string at = pointer + "/strokes";
  const auto it = drawing.find("strokes");
  if (it == drawing.end()) throw InvalidInput(at, "strokes is required");
  const nlohmann::json& strokes = *it;
  if (!strokes.is_array())
    throw InvalidInput(at, std::string("strokes must be an array, got ") + type_name(strokes));
  if (strokes.empty()) throw InvalidInput(at, "strokes must hold at least one stroke");
  if (strokes.size() > limits.max_strokes)
    throw TooLarge(at, std::to_string(strokes.size()) + " strokes, more than the limit of " +
                           std::to_string(limits.max_strokes));
  std::size_t total = 0;
  for (const nlohmann::json& s : strokes)
    if (s.is_array()) total += s.size();
  if (total > limits.max_points)
    throw TooLarge(at, std::to_string(total) + " points, more than the limit of " +
                           std::to_string(limits.max_points));

  Drawing out;
  out.strokes.reserve(strokes.size());
  out.closed.reserve(strokes.size());
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    const nlohmann::json& s = strokes[i];
    const std::string si = at + "/" + std::to_string(i);
    if (!s.is_array())
      throw InvalidInput(si, std::string("a stroke must be an array of [x, y] points, got ") + type_name(s));
    Polyline2 line;
    line.reserve(s.size());
    for (std::size_t j = 0; j < s.size(); ++j) {
      const nlohmann::json& p = s[j];
      const std::string sj = si + "/" + std::to_string(j);
      if (!p.is_array() || p.size() != 2)
        throw InvalidInput(sj, p.is_array() ? "a point must have exactly 2 coordinates, got " + std::to_string(p.size())
                                            : std::string("a point must be an array [x, y], got ") + type_name(p));
      Vec2 q;
      for (std::size_t k = 0; k < 2; ++k) {
        if (!p[k].is_number())
          throw InvalidInput(sj + "/" + std::to_string(k), std::string("a coordinate must be a number, got ") + type_name(p[k]));
        q[static_cast<Eigen::Index>(k)] = p[k].get<double>();
        if (!std::isfinite(q[static_cast<Eigen::Index>(k)]))
          throw InvalidInput(sj + "/" + std::to_string(k), "a coordinate must be finite");
      }
      if (line.empty() || line.back() != q) line.push_back(q);
    }
    bool closed = false;
    if (line.size() >= 3 && line.front() == line.back()) {
      line.pop_back();
      closed = true;
    }
    if (line.size() < 2)
      throw InvalidInput(si, "a stroke needs at least 2 distinct points, got " + std::to_string(line.size()));
    out.strokes.push_back(std::move(line));
    out.closed.push_back(closed);
  }
  return out;
}

}  // namespace sketchlift::api
