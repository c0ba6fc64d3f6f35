#include "api/curves_request.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "api/errors.h"
#include "api/obj_polylines.h"
#include "core/errors.h"

namespace sketchlift::api {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxCollected = 20;

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return std::string(s.substr(b, e - b + 1));
}

/// JSON pointer escaping of one reference token (RFC 6901).
std::string escape_token(std::string_view token) {
  std::string out;
  for (char c : token) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

std::string type_name(const json& j) {
  switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::string: return "a string";
    case json::value_t::array: return "an array";
    case json::value_t::object: return "an object";
    default: return "a number";
  }
}

/// Collects located problems; throws them together as one InvalidInput.
class Problems {
 public:
  void add(std::string pointer, std::string message, std::string detail = {}) {
    if (details_.empty()) first_detail_ = detail.empty() ? message : detail;
    details_.push_back(1);
    if (where_.size() < kMaxCollected) where_.push_back({std::move(pointer), std::move(message)});
  }
  bool full() const { return where_.size() >= kMaxCollected; }
  bool empty() const { return where_.empty(); }
  void throw_if_any() {
    if (where_.empty()) return;
    std::string detail = first_detail_;
    if (details_.size() > 1)
      detail += " (and " + std::to_string(details_.size() - 1) + " more problem" +
                (details_.size() > 2 ? "s" : "") + ")";
    throw InvalidInput(detail, where_);
  }

 private:
  std::vector<ProblemLocation> where_;
  std::vector<char> details_;
  std::string first_detail_;
};

/// Path tracking for nlohmann's parser callback, so a number that overflows a double
/// (1e400, which JSON allows but no double holds) is reported at its JSON pointer.
class PathTracker {
 public:
  void on_event(json::parse_event_t event, const json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
        element_starts();
        frames_.push_back({false, -1, {}});
        break;
      case json::parse_event_t::array_start:
        element_starts();
        frames_.push_back({true, -1, {}});
        break;
      case json::parse_event_t::key:
        if (!frames_.empty() && parsed.is_string()) frames_.back().key = parsed.get<std::string>();
        break;
      case json::parse_event_t::value:
        element_starts();
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!frames_.empty()) frames_.pop_back();
        break;
    }
  }
  /// Pointer of the value being parsed next (the one that failed).
  std::string failing_pointer() const {
    std::string out;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      const bool last = i + 1 == frames_.size();
      if (f.is_array) out += "/" + std::to_string(last ? f.index + 1 : f.index);
      else out += "/" + escape_token(f.key);
    }
    return out;
  }

 private:
  struct Frame {
    bool is_array;
    long index;
    std::string key;
  };
  void element_starts() {
    if (!frames_.empty() && frames_.back().is_array) ++frames_.back().index;
  }
  std::vector<Frame> frames_;
};

json parse_json(std::string_view body) {
  PathTracker tracker;
  try {
    return json::parse(body.begin(), body.end(),
                       [&tracker](int, json::parse_event_t event, json& parsed) {
                         tracker.on_event(event, parsed);
                         return true;
                       });
  } catch (const json::parse_error& e) {
    // e.byte counts bytes read (1-based position of the offending byte; size + 1 at the end).
    std::string what = e.what();
    const auto colon = what.find(": ");
    const auto reason = colon == std::string::npos ? what : what.substr(colon + 2);
    const std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;
    throw ParseError("", "malformed JSON at byte offset " + std::to_string(offset) + ": " + reason);
  } catch (const json::out_of_range& e) {
    // Thrown for numbers outside the range of a double (e.g. 1e400).
    throw InvalidInput(tracker.failing_pointer(),
                       "number out of range (not a finite double)");
  } catch (const json::exception& e) {
    throw ParseError("", std::string("malformed JSON: ") + e.what());
  }
}

bool finite_number(const json& j, double& out) {
  if (!j.is_number()) return false;
  out = j.get<double>();
  return std::isfinite(out);
}

void read_options(const json& options, CurvesRequest& request, Problems& problems) {
  if (!options.is_object()) {
    problems.add("/options", "options must be an object, got " + type_name(options));
    return;
  }
  for (const auto& [key, value] : options.items()) {
    const std::string pointer = "/options/" + escape_token(key);
    double x = 0;
    if (key == "edge_length") {
      if (!finite_number(value, x) || x <= 0)
        problems.add(pointer, "edge_length must be a finite number > 0");
      else
        request.options.edge_length = x;
    } else if (key == "max_seconds") {
      if (!finite_number(value, x) || x <= 0)
        problems.add(pointer, "max_seconds must be a finite number > 0");
      else
        request.max_seconds = x;
    } else if (key == "seed") {
      if (value.is_number_integer())
        request.seed = value.get<std::int64_t>();
      else if (value.is_number_unsigned())
        problems.add(pointer, "seed must be an integer in [-2^63, 2^63)");
      else
        problems.add(pointer, "seed must be an integer, got " + type_name(value));
    } else {
      problems.add(pointer, "unknown option \"" + key +
                                "\" (accepted: edge_length, max_seconds, seed)");
    }
  }
}

void read_curves(const json& curves, const Limits& limits, CurvesRequest& request,
                 Problems& problems) {
  if (!curves.is_array()) {
    problems.add("/curves", "curves must be an array, got " + type_name(curves));
    return;
  }
  if (curves.empty()) {
    problems.add("/curves", "curves must not be empty");
    return;
  }
  if (curves.size() > limits.max_curves)
    throw TooLarge("/curves", "the network has " + std::to_string(curves.size()) +
                                  " curves; the limit is " + std::to_string(limits.max_curves));
  std::size_t total_points = 0;
  for (const auto& c : curves)
    if (c.is_object() && c.contains("points") && c["points"].is_array())
      total_points += c["points"].size();
  if (total_points > limits.max_points)
    throw TooLarge("/curves", "the curves have " + std::to_string(total_points) +
                                  " points in total; the limit is " +
                                  std::to_string(limits.max_points));

  std::map<std::string, std::size_t> seen;
  request.network.curves.reserve(curves.size());
  for (std::size_t i = 0; i < curves.size() && !problems.full(); ++i) {
    const std::string at = "/curves/" + std::to_string(i);
    const json& c = curves[i];
    quad::Curve curve;
    curve.id = std::to_string(i);
    if (!c.is_object()) {
      problems.add(at, "a curve must be an object {\"id\", \"points\"}, got " + type_name(c));
      continue;
    }
    for (const auto& [key, value] : c.items()) {
      if (key != "id" && key != "points")
        problems.add(at + "/" + escape_token(key),
                     "unknown curve field \"" + key + "\" (accepted: id, points)");
    }
    if (c.contains("id")) {
      const json& id = c["id"];
      if (!id.is_string()) {
        problems.add(at + "/id", "id must be a string, got " + type_name(id));
      } else if (id.get_ref<const std::string&>().empty()) {
        problems.add(at + "/id", "id must not be empty");
      } else if (id.get_ref<const std::string&>()[0] == '-') {
        problems.add(at + "/id", "id must not start with \"-\" (that marks a reversed curve in cycles)");
      } else {
        curve.id = id.get<std::string>();
      }
    }
    if (auto [it, fresh] = seen.emplace(curve.id, i); !fresh) {
      problems.add(at + (c.contains("id") ? "/id" : ""),
                   "duplicate curve id \"" + curve.id + "\"",
                   "curves " + std::to_string(it->second) + " and " + std::to_string(i) +
                       " share the id \"" + curve.id + "\"");
    }
    if (!c.contains("points")) {
      problems.add(at, "a curve needs \"points\"");
      continue;
    }
    const json& pts = c["points"];
    if (!pts.is_array()) {
      problems.add(at + "/points", "points must be an array, got " + type_name(pts));
      continue;
    }
    if (pts.size() < 2) {
      problems.add(at + "/points", "a curve needs at least 2 points, got " +
                                       std::to_string(pts.size()));
      continue;
    }
    curve.points.reserve(pts.size());
    for (std::size_t k = 0; k < pts.size() && !problems.full(); ++k) {
      const std::string pat = at + "/points/" + std::to_string(k);
      const json& p = pts[k];
      if (!p.is_array() || p.size() != 3) {
        problems.add(pat, "a point must be an array of 3 numbers [x, y, z]");
        continue;
      }
      Vec3 v;
      bool ok = true;
      for (int d = 0; d < 3; ++d) {
        double x = 0;
        if (!finite_number(p[d], x)) {
          problems.add(pat + "/" + std::to_string(d),
                       p[d].is_number() ? "coordinate is not finite"
                                        : "coordinate must be a number, got " + type_name(p[d]));
          ok = false;
        }
        v[d] = x;
      }
      if (ok) curve.points.push_back(v);
    }
    request.network.curves.push_back(std::move(curve));
  }
}

void read_cycles(const json& cycles, const Limits& limits, CurvesRequest& request,
                 Problems& problems) {
  if (!cycles.is_array()) {
    problems.add("/cycles", "cycles must be an array, got " + type_name(cycles));
    return;
  }
  if (cycles.size() > limits.max_cycles)
    throw TooLarge("/cycles", "the request has " + std::to_string(cycles.size()) +
                                  " cycles; the limit is " + std::to_string(limits.max_cycles));
  std::map<std::string, int> index;
  for (std::size_t i = 0; i < request.network.curves.size(); ++i)
    index.emplace(request.network.curves[i].id, static_cast<int>(i));
  for (std::size_t i = 0; i < cycles.size() && !problems.full(); ++i) {
    const std::string at = "/cycles/" + std::to_string(i);
    const json& cy = cycles[i];
    if (!cy.is_array()) {
      problems.add(at, "a cycle must be an array of curve ids, got " + type_name(cy));
      continue;
    }
    if (cy.empty()) {
      problems.add(at, "a cycle must name at least one curve");
      continue;
    }
    quad::Cycle cycle;
    for (std::size_t k = 0; k < cy.size(); ++k) {
      const std::string pat = at + "/" + std::to_string(k);
      if (!cy[k].is_string()) {
        problems.add(pat, "a cycle entry must be a curve id string, got " + type_name(cy[k]));
        continue;
      }
      std::string name = cy[k].get<std::string>();
      quad::CurveRef ref;
      if (!name.empty() && name[0] == '-') {
        ref.reversed = true;
        name.erase(0, 1);
      }
      const auto it = index.find(name);
      if (it == index.end()) {
        problems.add(pat, "unknown curve id \"" + name + "\"",
                     "cycle " + std::to_string(i) + " names curve \"" + name +
                         "\", which is not in curves");
        continue;
      }
      ref.curve = it->second;
      cycle.push_back(ref);
    }
    request.network.cycles.push_back(std::move(cycle));
  }
}

/// `holes`: [[outer_cycle, hole_cycle], ...], cycle indices into `cycles` (docs/design/quad_holes.md).
/// Geometry (a hole inside its outer face) is checked by core quadrangulate().
void read_holes(const json& holes, std::size_t n_cycles, CurvesRequest& request, Problems& problems) {
  if (!holes.is_array()) {
    problems.add("/holes", "holes must be an array of [outer_cycle, hole_cycle] pairs, got " + type_name(holes));
    return;
  }
  std::map<long long, std::size_t> hole_at;  // hole cycle -> first entry naming it
  for (std::size_t k = 0; k < holes.size() && !problems.full(); ++k) {
    const std::string at = "/holes/" + std::to_string(k);
    const json& h = holes[k];
    if (!h.is_array() || h.size() != 2) {
      problems.add(at, "a hole must be a pair [outer_cycle, hole_cycle] of cycle indices");
      continue;
    }
    std::array<long long, 2> idx{};
    bool ok = true;
    for (std::size_t e = 0; e < 2; ++e) {
      const std::string pat = at + "/" + std::to_string(e);
      if (!h[e].is_number_integer()) {
        problems.add(pat, "a cycle index must be an integer, got " + type_name(h[e]));
        ok = false;
        continue;
      }
      // Non-negative integers parse as unsigned (up to 2^64); negative ones as signed.
      const bool in_range = h[e].is_number_unsigned() ? h[e].get<std::uint64_t>() < n_cycles : false;
      idx[e] = in_range ? static_cast<long long>(h[e].get<std::uint64_t>()) : -1;
      if (!in_range) {
        problems.add(pat, "unknown cycle " + h[e].dump() + " (the request has " + std::to_string(n_cycles) +
                              " cycles)");
        ok = false;
      }
    }
    if (!ok) continue;
    if (idx[0] == idx[1]) {
      problems.add(at + "/1", "a cycle cannot be its own hole");
      continue;
    }
    if (auto [it, fresh] = hole_at.emplace(idx[1], k); !fresh) {
      problems.add(at + "/1", "cycle " + std::to_string(idx[1]) + " is already a hole (holes/" +
                                  std::to_string(it->second) + ")");
      continue;
    }
    request.network.holes.push_back({static_cast<int>(idx[0]), static_cast<int>(idx[1])});
  }
  for (std::size_t k = 0; k < holes.size() && !problems.full(); ++k) {
    const json& h = holes[k];
    if (!h.is_array() || h.size() != 2 || !h[0].is_number_unsigned() || h[0].get<std::uint64_t>() >= n_cycles)
      continue;
    const auto it = hole_at.find(static_cast<long long>(h[0].get<std::uint64_t>()));
    if (it != hole_at.end())
      problems.add("/holes/" + std::to_string(k) + "/0",
                   "cycle " + h[0].dump() + " is a hole (holes/" + std::to_string(it->second) +
                       ") and cannot have holes of its own");
  }
}

}  // namespace

CurvesBodyKind curves_body_kind(std::string_view content_type) {
  const std::string full = lower(content_type);
  const std::string type = trim(full.substr(0, full.find(';')));
  if (type.empty() || type == "application/json") return CurvesBodyKind::json;
  if (type.rfind("application/", 0) == 0 && type.size() > 5 &&
      type.compare(type.size() - 5, 5, "+json") == 0)
    return CurvesBodyKind::json;
  if (type == "model/obj") return CurvesBodyKind::obj;
  throw UnsupportedMediaType("POST /v1/quadrangulate accepts application/json or model/obj, got \"" +
                             std::string(content_type) + "\"");
}

CurvesRequest parse_curves_request(std::string_view body, const Limits& limits) {
  const json doc = parse_json(body);
  if (!doc.is_object())
    throw InvalidInput("", "the request must be a JSON object, got " + type_name(doc));
  CurvesRequest request;
  Problems problems;
  for (const auto& [key, value] : doc.items())
    if (key != "curves" && key != "cycles" && key != "holes" && key != "options")
      problems.add("/" + escape_token(key),
                   "unknown field \"" + key + "\" (accepted: curves, cycles, holes, options)");
  if (!doc.contains("curves"))
    problems.add("/curves", "the request needs \"curves\"");
  else
    read_curves(doc["curves"], limits, request, problems);
  // Cycles name curves by id; only check them against a complete curve list.
  if (doc.contains("cycles") && problems.empty())
    read_cycles(doc["cycles"], limits, request, problems);
  else if (doc.contains("cycles") && !doc["cycles"].is_array())
    problems.add("/cycles", "cycles must be an array, got " + type_name(doc["cycles"]));
  if (doc.contains("holes")) {
    if (!doc.contains("cycles"))
      problems.add("/holes", "holes name cycles by index: they need explicit \"cycles\"");
    else if (problems.empty())
      read_holes(doc["holes"], request.network.cycles.size(), request, problems);
  }
  if (doc.contains("options")) read_options(doc["options"], request, problems);
  problems.throw_if_any();
  return request;
}

CurvesRequest parse_curves_obj(std::string_view body, const Limits& limits) {
  ObjPolylines obj = read_obj_polylines(body, limits);
  if (obj.chains.empty())
    throw InvalidInput("", "the OBJ body has no polylines (l records)");
  CurvesRequest request;
  request.network.curves.reserve(obj.chains.size());
  for (std::size_t i = 0; i < obj.chains.size(); ++i)
    request.network.curves.push_back({std::to_string(i), std::move(obj.chains[i])});
  return request;
}

CurvesRequest parse_curves_body(std::string_view body, std::string_view content_type,
                                const Limits& limits) {
  return curves_body_kind(content_type) == CurvesBodyKind::obj ? parse_curves_obj(body, limits)
                                                               : parse_curves_request(body, limits);
}

}  // namespace sketchlift::api
