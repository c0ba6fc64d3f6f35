#include "api/pose_from_gesture_endpoint.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "api/base64_decode.h"
#include "api/errors.h"
#include "api/gesture_diagnostics_svg.h"
#include "api/gltf_reader.h"
#include "api/gltf_writer.h"
#include "api/memory_estimate.h"
#include "api/mesh_json.h"
#include "api/multipart.h"
#include "api/strokes_json.h"
#include "api/svg_reader.h"
#include "core/deadline.h"
#include "core/gesture/pose_from_gesture.h"

namespace sketchlift::api {
namespace {

using json = nlohmann::json;
using ojson = nlohmann::ordered_json;

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::string media(std::string_view content_type) {
  std::string m = lower(content_type.substr(0, content_type.find(';')));
  while (!m.empty() && m.back() == ' ') m.pop_back();
  while (!m.empty() && m.front() == ' ') m.erase(m.begin());
  return m;
}

void only_keys(const json& object, const std::string& pointer,
               std::initializer_list<const char*> accepted) {
  if (!object.is_object()) throw InvalidInput(pointer.empty() ? "" : pointer, "must be an object");
  for (const auto& [key, value] : object.items()) {
    bool ok = false;
    std::string list;
    for (const char* a : accepted) {
      ok = ok || key == a;
      list += (list.empty() ? "" : ", ") + std::string(a);
    }
    if (!ok) throw InvalidInput(pointer + "/" + key, "unknown member \"" + key + "\" (accepted: " + list + ")");
  }
}

Drawing read_svg_drawing(std::string_view svg, const std::string& pointer, const Limits& limits) {
  SvgReadOptions o;
  o.pointer = pointer;
  return read_svg(svg, o, limits);
}

void read_drawing_json(const json& d, const Limits& limits, PoseRequest& r) {
  only_keys(d, "/drawing", {"svg", "strokes"});
  const bool svg = d.contains("svg"), strokes = d.contains("strokes");
  if (svg == strokes)
    throw InvalidInput("/drawing", "drawing needs exactly one of \"svg\" or \"strokes\"");
  if (svg) {
    if (!d["svg"].is_string()) throw InvalidInput("/drawing/svg", "must be a string (an SVG document)");
    r.drawing = read_svg_drawing(d["svg"].get<std::string>(), "/drawing/svg", limits);
  } else {
    r.drawing = read_strokes_json(d, limits, "/drawing");
  }
}

void read_rig_json(const json& rig, PoseRequest& r) {
  only_keys(rig, "/rig", {"glb_base64", "gltf"});
  const bool glb = rig.contains("glb_base64"), gltf = rig.contains("gltf");
  if (glb == gltf) throw InvalidInput("/rig", "rig needs exactly one of \"glb_base64\" or \"gltf\"");
  if (glb) {
    if (!rig["glb_base64"].is_string()) throw InvalidInput("/rig/glb_base64", "must be a base64 string");
    r.rig_bytes = base64_decode(rig["glb_base64"].get<std::string>(), "/rig/glb_base64");
    r.rig_is_glb = true;
  } else {
    if (!rig["gltf"].is_object()) throw InvalidInput("/rig/gltf", "must be a glTF JSON object");
    r.rig_bytes = rig["gltf"].dump();
    r.rig_is_glb = false;
  }
}

void read_options_json(const json& body, PoseRequest& r) {
  if (body.contains("camera")) {
    const json& c = body["camera"];
    only_keys(c, "/camera", {"scale"});
    if (c.contains("scale")) {
      if (!c["scale"].is_number() || !std::isfinite(c["scale"].get<double>()) || c["scale"].get<double>() <= 0)
        throw InvalidInput("/camera/scale", "camera.scale must be a finite number > 0");
      r.scale = c["scale"].get<double>();
    }
  }
  if (body.contains("options")) {
    const json& o = body["options"];
    only_keys(o, "/options", {"candidates", "max_seconds", "seed"});
    if (o.contains("candidates")) {
      if (!o["candidates"].is_number_integer() || o["candidates"].get<long long>() < 1 ||
          o["candidates"].get<long long>() > 10)
        throw InvalidInput("/options/candidates", "candidates must be an integer from 1 to 10");
      r.candidates = o["candidates"].get<int>();
    }
    if (o.contains("max_seconds")) {
      if (!o["max_seconds"].is_number() || !std::isfinite(o["max_seconds"].get<double>()) ||
          o["max_seconds"].get<double>() <= 0)
        throw InvalidInput("/options/max_seconds", "max_seconds must be a finite number > 0");
      r.max_seconds = o["max_seconds"].get<double>();
    }
    if (o.contains("seed")) {
      if (!o["seed"].is_number_integer() || o["seed"].get<long long>() < 0 ||
          o["seed"].get<long long>() > 4294967295LL)
        throw InvalidInput("/options/seed", "seed must be an integer from 0 to 4294967295");
      r.seed = static_cast<std::uint32_t>(o["seed"].get<long long>());
    }
  }
}

PoseRequest parse_json_request(std::string_view body, const Limits& limits) {
  json j;
  try {
    j = json::parse(body.begin(), body.end());
  } catch (const json::parse_error& e) {
    throw ParseError("", std::string("malformed JSON: ") + e.what());
  } catch (const json::exception& e) {
    throw InvalidInput("", std::string("unreadable JSON value: ") + e.what());
  }
  only_keys(j, "", {"rig", "drawing", "camera", "options"});
  if (!j.contains("rig")) throw InvalidInput("/rig", "rig is required");
  if (!j.contains("drawing")) throw InvalidInput("/drawing", "drawing is required");
  PoseRequest r;
  read_rig_json(j["rig"], r);
  read_drawing_json(j["drawing"], limits, r);
  read_options_json(j, r);
  return r;
}

PoseRequest parse_multipart_request(std::string_view body, std::string_view content_type,
                                    const Limits& limits) {
  PoseRequest r;
  bool rig = false, drawing = false;
  for (const MultipartPart& p : parse_multipart(body, multipart_boundary(content_type))) {
    if (p.name == "rig") {
      r.rig_bytes = std::string(p.body);
      r.rig_is_glb = !(p.body.size() > 0 && (p.body.front() == '{' || p.body.front() == ' '));
      rig = true;
    } else if (p.name == "drawing") {
      r.drawing = read_svg_drawing(p.body, "/drawing", limits);
      drawing = true;
    } else {
      throw InvalidInput("/" + p.name, "unknown multipart part \"" + p.name +
                                           "\" (accepted: rig, drawing)");
    }
  }
  if (!rig) throw InvalidInput("/rig", "the multipart body has no \"rig\" part (a GLB)");
  if (!drawing) throw InvalidInput("/drawing", "the multipart body has no \"drawing\" part (an SVG)");
  return r;
}

ojson vec(const auto& v) {
  ojson a = ojson::array();
  for (int k = 0; k < v.size(); ++k) a.push_back(number_json(v[k]));
  return a;
}

/// Per skin joint: name, node, node-local rotation/translation, drawing-frame position.
ojson joints_json(const GltfRigNodes& nodes, const gesture::Pose3d& pose) {
  ojson out = ojson::array();
  const rig::Rig& rig = nodes.rig;
  for (size_t j = 0; j < rig.joints.size(); ++j) {
    const Eigen::Matrix4d node_local = nodes.joint_offset[j].inverse() * pose.local[j].matrix();
    const rig::Transform t = decompose_transform(node_local, "/joints/" + std::to_string(j));
    ojson e;
    e["name"] = rig.joints[j].name;
    e["node"] = rig.joints[j].node;
    const Eigen::Quaterniond q = t.rotation.normalized();
    e["rotation"] = vec(Eigen::Vector4d(q.x(), q.y(), q.z(), q.w()));
    e["translation"] = vec(t.translation);
    e["position"] = vec(pose.positions[j]);
    out.push_back(std::move(e));
  }
  return out;
}

std::string response_json(const GltfRigNodes& nodes, const Drawing& drawing,
                          const gesture::PoseFromGesture& r, double solve_ms, bool diagnostics) {
  const gesture::PoseCandidate& best = r.candidates.front();
  ojson out;
  out["joints"] = joints_json(nodes, best.pose);
  ojson embedding = ojson::array();
  for (int n = 0; n < r.skeleton.nodes(); ++n) {
    ojson e;
    e["name"] = nodes.rig.joints[r.skeleton.node_joint[n]].name;
    e["position"] = vec(best.embedding.joints[n].position);
    embedding.push_back(std::move(e));
  }
  out["embedding_2d"] = std::move(embedding);
  const Eigen::Matrix4d m = best.pose.view.matrix();
  ojson view = ojson::array();
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row) view.push_back(number_json(m(row, c)));
  out["view_from_model"] = std::move(view);
  out["camera"]["scale"] = number_json(r.scale);
  out["camera"]["estimated"] = r.scale_estimated;
  ojson candidates = ojson::array();
  for (const gesture::PoseCandidate& c : r.candidates) {
    ojson e;
    e["joints"] = joints_json(nodes, c.pose);
    e["score"] = number_json(c.score);
    e["facing"] = number_json(c.facing);
    candidates.push_back(std::move(e));
  }
  out["candidates"] = std::move(candidates);
  ojson stats;
  stats["coverage"] = number_json(best.embedding.coverage);
  stats["overlaps"] = best.embedding.overlaps;
  stats["assignments_tried"] = best.embedding.assignments_tried;
  stats["joints"] = nodes.rig.joints.size();
  stats["embedded_joints"] = r.skeleton.nodes();
  stats["samples"] = r.samples;
  stats["bridges"] = r.bridges;
  stats["t_junctions"] = r.t_junctions;
  stats["depth_orders"] = best.pose.orders;
  stats["depth_orders_violated"] = best.pose.orders_violated;
  stats["solve_ms"] = number_json(std::round(solve_ms * 10) / 10);
  ojson stages;
  for (const auto& [name, s] : r.stage_seconds) stages[name] = number_json(std::round(s * 1e4) / 10);
  stats["stages_ms"] = std::move(stages);
  out["stats"] = std::move(stats);
  if (diagnostics) out["diagnostics"]["svg"] = gesture_diagnostics_svg(drawing, nodes.rig, r);
  return out.dump();
}

}  // namespace

PoseRequest parse_pose_request(std::string_view body, std::string_view content_type,
                               const Limits& limits) {
  const std::string m = media(content_type);
  if (m.empty() || m == "application/json" || (m.starts_with("application/") && m.ends_with("+json")))
    return parse_json_request(body, limits);
  if (m == "multipart/form-data") return parse_multipart_request(body, content_type, limits);
  throw UnsupportedMediaType("pose-from-gesture accepts application/json or multipart/form-data, not " +
                             std::string(content_type));
}

Encoded pose_from_gesture_endpoint(std::string_view body, std::string_view content_type,
                                   const RequestContext& context) {
  if (context.format == OutputFormat::obj)
    throw InvalidInput("/format", "pose-from-gesture answers json, glb or gltf, not obj");
  PoseRequest request = parse_pose_request(body, content_type, context.limits);
  const GltfRigNodes nodes = read_rig_nodes(request.rig_bytes, request.rig_is_glb, context.limits);
  check_request_memory(estimate_pose_memory(request, nodes, context.format),
                       context.limits.max_request_memory);
  const double seconds = context.deadline_seconds(request.max_seconds);
  const Deadline deadline(seconds, context.cancel);

  gesture::PoseFromGestureOptions options;
  options.scale = request.scale;
  options.candidates = request.candidates;
  options.refine.seed = request.seed;
  options.on_stage = context.on_stage;
  const auto start = std::chrono::steady_clock::now();
  const gesture::PoseFromGesture result =
      gesture::pose_from_gesture(nodes.rig, request.drawing, options, deadline);
  const double solve_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  Encoded out;
  out.content_type = std::string(media_type(context.format));
  if (context.format == OutputFormat::json) {
    out.body = response_json(nodes, request.drawing, result, solve_ms, context.diagnostics_svg);
  } else {
    GltfWriteOptions w;
    w.binary = context.format == OutputFormat::glb;
    out.body = write_posed_rig(request.rig_bytes, request.rig_is_glb,
                               result.candidates.front().pose.local, w);
  }
  return out;
}

}  // namespace sketchlift::api
