// api/canvas_json.cpp
#include "api/canvas_json.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "api/mesh_json.h"

namespace sketchlift::api {
namespace {

using ojson = nlohmann::ordered_json;

ojson bone_names(const canvas::Skeleton& s, int bone) {
  return ojson::array({s.names[s.bones[bone].parent], s.names[s.bones[bone].child]});
}

void append_ints(std::string& out, const std::vector<int>& v) {
  out += '[';
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) out += ',';
    out += std::to_string(v[i]);
  }
  out += ']';
}

void append_uv(std::string& out, const std::vector<Vec2>& uv) {
  out += '[';
  for (std::size_t i = 0; i < uv.size(); ++i) {
    if (i) out += ',';
    out += '[' + format_number(uv[i].x()) + ',' + format_number(uv[i].y()) + ']';
  }
  out += ']';
}

ojson skin_json(const canvas::Canvas& c, const canvas::Skeleton& s) {
  ojson skin;
  skin["joints"] = s.names;
  ojson indices = ojson::array(), weights = ojson::array();
  for (std::size_t v = 0; v < c.skin.joints.size(); ++v) {
    indices.push_back({c.skin.joints[v][0], c.skin.joints[v][1], c.skin.joints[v][2], c.skin.joints[v][3]});
    ojson w = ojson::array();
    for (int k = 0; k < 4; ++k) w.push_back(number_json(c.skin.weights[v][k]));
    weights.push_back(std::move(w));
  }
  skin["indices"] = std::move(indices);
  skin["weights"] = std::move(weights);
  return skin;
}

ojson segmentation_json(const canvas::Canvas& c, const canvas::Skeleton& s) {
  ojson out = ojson::array();
  for (const canvas::ContourPiece& p : c.segmentation.pieces) {
    ojson e;
    e["stroke"] = p.stroke;
    e["from"] = number_json(p.from);
    e["to"] = number_json(p.to);
    e["bone"] = bone_names(s, p.bone);
    e["side"] = canvas::side_name(p.side);
    out.push_back(std::move(e));
  }
  return out;
}

ojson curve_skeleton_json(const canvas::Canvas& c, const canvas::Skeleton& s) {
  ojson out = ojson::array();
  for (int b = 0; b < s.bone_count(); ++b) {
    ojson e;
    e["bone"] = bone_names(s, b);
    ojson points = ojson::array();
    for (int k = 0; k < c.curve_skeleton.count[b]; ++k) {
      const Vec3& o = c.curve_skeleton.trajectories[c.curve_skeleton.first[b] + k].origin;
      points.push_back({number_json(o.x()), number_json(o.y()), number_json(o.z())});
    }
    e["points"] = std::move(points);
    out.push_back(std::move(e));
  }
  return out;
}

ojson stats_json(const canvas::Canvas& c, const canvas::Skeleton& s, double solve_ms) {
  ojson st;
  st["vertices"] = c.mesh.mesh.vertices.size();
  st["faces"] = c.mesh.mesh.faces.size();
  st["bones"] = s.bone_count();
  st["trajectories"] = c.curve_skeleton.trajectories.size();
  st["ring_vertices"] = c.connectivity.ring_vertices;
  int fused = 0;
  for (const auto& l : c.connectivity.links) fused += l.fused ? 1 : 0;
  st["fused_joints"] = fused;
  st["segmentation_restarts"] = c.segmentation.restarts;
  st["qp"] = {{"skeleton_variables", c.curve_skeleton.variables},
              {"skeleton_iterations", c.curve_skeleton.solver_iterations},
              {"surface_variables", c.rings.variables},
              {"surface_inequalities", c.rings.inequalities},
              {"surface_iterations", c.rings.solver_iterations}};
  auto ms = [](double x) { return number_json(std::round(x * 10) / 10); };
  st["stage_ms"] = {{"segmentation", ms(c.times.segmentation_ms)},
                    {"curve_skeleton", ms(c.times.curve_skeleton_ms)},
                    {"surfacing", ms(c.times.surfacing_ms)}};
  st["solve_ms"] = ms(solve_ms);
  return st;
}

}  // namespace

std::string canvas_response_json(const canvas::Canvas& c, const canvas::Skeleton& s, double solve_ms,
                                 const std::string& diagnostics_svg) {
  std::string text = "{\"mesh\":";
  append_mesh_json(text, c.mesh.mesh);
  text.pop_back();  // reopen the mesh object for its per-vertex attributes
  text += ",\"bone\":";
  append_ints(text, c.mesh.bone);
  text += ",\"uv\":";
  append_uv(text, c.mesh.uv);
  text += '}';
  ojson rest;
  rest["skin"] = skin_json(c, s);
  rest["segmentation"] = segmentation_json(c, s);
  rest["curve_skeleton"] = curve_skeleton_json(c, s);
  rest["stats"] = stats_json(c, s, solve_ms);
  if (!diagnostics_svg.empty()) rest["diagnostics"]["svg"] = diagnostics_svg;
  text += ',';
  text += std::string_view(rest.dump()).substr(1);
  return text;
}

GltfSkinOutput canvas_gltf_skin(const canvas::Canvas& c, const canvas::Skeleton& s) {
  GltfSkinOutput out;
  out.joint_names = s.names;
  out.parents = s.parents;
  out.bind_world = bind_world_from_positions(s.positions);
  out.joints = c.skin.joints;
  out.weights = c.skin.weights;
  return out;
}

}  // namespace sketchlift::api
