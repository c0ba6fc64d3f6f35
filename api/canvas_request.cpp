// api/canvas_request.cpp
#include "api/canvas_request.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "api/errors.h"
#include "api/strokes_json.h"
#include "api/svg_reader.h"
#include "core/errors.h"

namespace sketchlift::api {
namespace {

using json = nlohmann::json;

std::string type_name(const json& j) { return j.type_name(); }

json parse_body(std::string_view body) {
  try {
    return json::parse(body.begin(), body.end());
  } catch (const json::parse_error& e) {
    const std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;
    throw ParseError("", "malformed JSON at byte offset " + std::to_string(offset));
  } catch (const json::out_of_range&) {
    throw InvalidInput("", "a number is out of range (not a finite double)");
  } catch (const json::exception& e) {
    throw ParseError("", std::string("malformed JSON: ") + e.what());
  }
}

void only_keys(const json& object, const std::string& pointer,
               std::initializer_list<const char*> accepted) {
  for (const auto& item : object.items()) {
    const std::string& key = item.key();
    if (std::any_of(accepted.begin(), accepted.end(), [&](const char* a) { return key == a; }))
      continue;
    std::string list;
    for (const char* a : accepted) list += (list.empty() ? "" : ", ") + std::string(a);
    throw InvalidInput(pointer + "/" + key, "unknown field \"" + key + "\" (accepted: " + list + ")");
  }
}

Drawing read_drawing(const json& d, const Limits& limits) {
  if (!d.is_object()) throw InvalidInput("/drawing", "drawing must be an object, got " + type_name(d));
  only_keys(d, "/drawing", {"svg", "strokes"});
  const bool svg = d.contains("svg"), strokes = d.contains("strokes");
  if (svg == strokes)
    throw InvalidInput("/drawing", "drawing needs exactly one of \"svg\" or \"strokes\"");
  Drawing out;
  if (svg) {
    if (!d["svg"].is_string())
      throw InvalidInput("/drawing/svg", "svg must be a string holding an SVG document, got " + type_name(d["svg"]));
    SvgReadOptions o;
    o.pointer = "/drawing/svg";
    out = read_svg(d["svg"].get_ref<const std::string&>(), o, limits);
  } else {
    out = read_strokes_json(d, limits, "/drawing");
  }
  if (out.strokes.empty()) throw InvalidInput("/drawing", "the drawing has no strokes");
  return out;
}

std::vector<canvas::JointInput> read_joints(const json& s, const Limits& limits) {
  if (!s.is_object()) throw InvalidInput("/skeleton", "skeleton must be an object, got " + type_name(s));
  only_keys(s, "/skeleton", {"joints"});
  if (!s.contains("joints")) throw InvalidInput("/skeleton/joints", "skeleton needs \"joints\"");
  const json& joints = s["joints"];
  if (!joints.is_array())
    throw InvalidInput("/skeleton/joints", "joints must be an array, got " + type_name(joints));
  if (joints.size() > limits.max_joints)
    throw TooLarge("/skeleton/joints", std::to_string(joints.size()) + " joints, more than the limit of " +
                                           std::to_string(limits.max_joints));
  std::vector<canvas::JointInput> out;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const std::string at = "/skeleton/joints/" + std::to_string(i);
    const json& j = joints[i];
    if (!j.is_object()) throw InvalidInput(at, "a joint must be an object, got " + type_name(j));
    only_keys(j, at, {"name", "parent", "position"});
    canvas::JointInput in;
    if (!j.contains("name") || !j["name"].is_string())
      throw InvalidInput(at + "/name", "a joint needs a string \"name\"");
    in.name = j["name"].get<std::string>();
    if (j.contains("parent") && !j["parent"].is_null()) {
      if (!j["parent"].is_string())
        throw InvalidInput(at + "/parent", "parent must be a joint name or null, got " + type_name(j["parent"]));
      in.parent = j["parent"].get<std::string>();
      in.has_parent = true;
    }
    if (!j.contains("position") || !j["position"].is_array() || j["position"].size() != 3)
      throw InvalidInput(at + "/position", "a joint needs \"position\": [x, y, z]");
    for (int k = 0; k < 3; ++k) {
      const json& v = j["position"][k];
      if (!v.is_number())
        throw InvalidInput(at + "/position/" + std::to_string(k), "a coordinate must be a number, got " + type_name(v));
      in.position[k] = v.get<double>();
      if (!std::isfinite(in.position[k]))
        throw InvalidInput(at + "/position/" + std::to_string(k), "a coordinate must be finite");
    }
    out.push_back(std::move(in));
  }
  return out;
}

void read_options(const json& o, CanvasRequest& r) {
  if (!o.is_object()) throw InvalidInput("/options", "options must be an object, got " + type_name(o));
  only_keys(o, "/options", {"ring_vertices", "symmetric", "max_seconds", "seed"});
  if (o.contains("ring_vertices")) {
    const json& v = o["ring_vertices"];
    if (!v.is_number_integer() || v.get<std::int64_t>() < 8 || v.get<std::int64_t>() > 240)
      throw InvalidInput("/options/ring_vertices", "ring_vertices must be an integer from 8 to 240");
    r.options.ring_vertices = static_cast<int>(v.get<std::int64_t>());
  }
  if (o.contains("max_seconds")) {
    const json& v = o["max_seconds"];
    if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() <= 0)
      throw InvalidInput("/options/max_seconds", "max_seconds must be a finite number > 0");
    r.max_seconds = v.get<double>();
  }
  if (o.contains("seed")) {
    const json& v = o["seed"];
    if (!v.is_number_integer() || (v.is_number_unsigned() && v.get<std::uint64_t>() > INT64_MAX))
      throw InvalidInput("/options/seed", "seed must be an integer in [-2^63, 2^63)");
    r.seed = v.get<std::int64_t>();
  }
  if (o.contains("symmetric")) {
    const json& v = o["symmetric"];
    if (!v.is_array()) throw InvalidInput("/options/symmetric", "symmetric must be an array of [joint, joint] pairs");
    std::map<std::string, int> index;
    for (int j = 0; j < r.skeleton.joint_count(); ++j) index[r.skeleton.names[j]] = j;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string at = "/options/symmetric/" + std::to_string(i);
      if (!v[i].is_array() || v[i].size() != 2)
        throw InvalidInput(at, "a symmetric pair must be an array of two joint names");
      int ids[2];
      for (int k = 0; k < 2; ++k) {
        const json& name = v[i][k];
        const auto it = name.is_string() ? index.find(name.get<std::string>()) : index.end();
        if (it == index.end())
          throw InvalidInput(at + "/" + std::to_string(k), "not a joint name of the skeleton: " + name.dump());
        ids[k] = it->second;
      }
      if (ids[0] == ids[1]) throw InvalidInput(at, "a joint cannot be symmetric to itself");
      r.options.symmetric.push_back({ids[0], ids[1]});
    }
  }
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

void check_canvas_media_type(std::string_view content_type) {
  std::string type = lower(content_type.substr(0, content_type.find(';')));
  type.erase(0, type.find_first_not_of(" \t"));
  type.erase(type.find_last_not_of(" \t") + 1);
  if (type.empty() || type == "application/json") return;
  if (type.rfind("application/", 0) == 0 && type.size() > 5 && type.compare(type.size() - 5, 5, "+json") == 0)
    return;
  throw UnsupportedMediaType("POST /v1/build-canvas accepts application/json, got \"" +
                             std::string(content_type) + "\"");
}

CanvasRequest parse_canvas_request(std::string_view body, const Limits& limits) {
  const json doc = parse_body(body);
  if (!doc.is_object()) throw InvalidInput("", "the request must be a JSON object, got " + type_name(doc));
  only_keys(doc, "", {"drawing", "skeleton", "options"});
  if (!doc.contains("drawing")) throw InvalidInput("/drawing", "the request needs \"drawing\"");
  if (!doc.contains("skeleton")) throw InvalidInput("/skeleton", "the request needs \"skeleton\"");
  CanvasRequest r;
  // Counts first (413 before any geometry is judged), then the drawing, then the tree.
  const std::vector<canvas::JointInput> joints = read_joints(doc["skeleton"], limits);
  r.drawing = read_drawing(doc["drawing"], limits);
  r.skeleton = canvas::make_skeleton(joints);
  if (doc.contains("options")) read_options(doc["options"], r);
  return r;
}

}  // namespace sketchlift::api
