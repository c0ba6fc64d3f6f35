// tests/api/gesture_requests.h — pose-from-gesture request bodies built from the shared rigs
// and ground-truth drawings (core/contour/character_drawing.h), for api and server tests.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "api/contour_render.h"
#include "api/gltf_reader.h"
#include "api/gltf_writer.h"
#include "core/rig/joint_roles.h"
#include "core/rig/pose_library.h"
#include "tests/api/rig_files.h"

namespace sketchlift::testing {

/// The GLB's JSON with its BIN chunk moved into buffers[0].uri as a data: URI.
inline nlohmann::json glb_to_gltf(const std::string& glb) {
  const api::GlbChunks chunks = api::split_glb(glb);
  nlohmann::json doc = nlohmann::json::parse(chunks.json);
  const std::size_t length = doc["buffers"][0]["byteLength"];
  doc["buffers"][0]["uri"] =
      "data:application/octet-stream;base64," + api::base64_encode(chunks.bin.substr(0, length));
  return doc;
}

/// A ground-truth drawing: the rig in a library pose, seen from yaw_offset degrees around
/// its front, 600 units tall; with the posed joints in the drawing frame and the scale.
struct DrawnPose {
  std::string svg;
  std::vector<Vec3> joints;
  double scale = 1.0;
  double height = 1.0;  ///< character height in drawing units (posed joints along up)
};

inline DrawnPose drawn_pose(const rig::Rig& rig, const std::string& pose_name,
                            double yaw_offset = 0.0, double pitch = 5.0) {
  const rig::JointRoles roles = rig::find_joint_roles(rig);
  const double yaw = std::atan2(roles.forward.x(), roles.forward.z()) * 180.0 / M_PI;
  contour::CharacterDrawingOptions o;
  o.view = {yaw + yaw_offset, pitch, 0};
  o.fit.height_px = 600;
  o.contours.chains.min_length = 2.0;
  o.contours.chains.smoothing_iterations = 1;
  const rig::Pose pose = rig::library_pose(rig, pose_name);
  const api::ContourRender r = api::render_contours(rig, pose, o);
  const contour::CharacterDrawing d = contour::draw_character(rig, pose, o);
  DrawnPose out;
  out.svg = r.svg;
  out.joints = d.joints;
  out.scale = d.fit.view.scale;
  double lo = 1e300, hi = -1e300;
  for (const Vec3& p : d.joints) { lo = std::min(lo, p.y()); hi = std::max(hi, p.y()); }
  out.height = hi - lo;
  return out;
}

/// {"rig": {"glb_base64": ...}, "drawing": {"svg": ...}}.
inline nlohmann::json pose_request(const std::string& glb, const std::string& svg) {
  nlohmann::json body;
  body["rig"]["glb_base64"] = api::base64_encode(glb);
  body["drawing"]["svg"] = svg;
  return body;
}

/// A multipart/form-data body with parts rig (GLB) and drawing (SVG).
inline std::string multipart_body(const std::string& glb, const std::string& svg,
                                  const std::string& boundary) {
  std::string b;
  b += "--" + boundary + "\r\nContent-Disposition: form-data; name=\"rig\"; filename=\"rig.glb\"\r\n"
       "Content-Type: model/gltf-binary\r\n\r\n" + glb + "\r\n";
  b += "--" + boundary + "\r\nContent-Disposition: form-data; name=\"drawing\"; filename=\"d.svg\"\r\n"
       "Content-Type: image/svg+xml\r\n\r\n" + svg + "\r\n";
  return b + "--" + boundary + "--\r\n";
}

/// RiggedFigure's glTF with one leg's joint node moved to the scene root: two skin trees.
inline nlohmann::json gltf_with_two_skin_trees() {
  nlohmann::json doc = glb_to_gltf(shared_rig_bytes("RiggedFigure.glb"));
  const auto& joints = doc["skins"][0]["joints"];
  for (auto& node : doc["nodes"]) {
    if (!node.contains("children")) continue;
    auto& children = node["children"];
    for (std::size_t k = 0; k < children.size(); ++k) {
      const int child = children[k];
      bool child_is_joint = false, node_is_joint = false;
      for (const auto& j : joints) child_is_joint = child_is_joint || j == child;
      for (std::size_t j = 0; j < joints.size(); ++j)
        node_is_joint = node_is_joint || &doc["nodes"][joints[j].get<int>()] == &node;
      if (child_is_joint && node_is_joint) {
        children.erase(k);
        if (children.empty()) node.erase("children");
        doc["scenes"][0]["nodes"].push_back(child);
        return doc;
      }
    }
  }
  return doc;
}

}  // namespace sketchlift::testing
