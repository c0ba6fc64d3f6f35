// api/contour_render.cpp
#include "api/contour_render.h"

#include "api/pose_json.h"
#include "api/skeleton_json.h"

namespace sketchlift::api {

nlohmann::json contour_render_json(const rig::Rig& rig, const contour::CharacterDrawing& d,
                                   const contour::ViewAngles& view, const rig::Pose* pose) {
  nlohmann::json out = skeleton_json(rig, d.joints);
  out["view"] = {{"yaw", view.yaw_deg}, {"pitch", view.pitch_deg}, {"roll", view.roll_deg}};
  out["camera"] = {{"scale", d.fit.view.scale}};
  const Eigen::Matrix4d m = d.fit.view.matrix();
  nlohmann::json mat = nlohmann::json::array();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) mat.push_back(m(r, c) == 0.0 ? 0.0 : m(r, c));
  out["view_from_model"] = std::move(mat);
  out["page"] = {{"width", d.fit.width}, {"height", d.fit.height}};
  if (pose) out["pose"] = write_pose_json(*pose, rig);
  return out;
}

ContourRender render_contours(const rig::Rig& rig, const rig::Pose& pose,
                              const contour::CharacterDrawingOptions& options,
                              const ContourSvgOptions& svg) {
  const contour::CharacterDrawing d = contour::draw_character(rig, pose, options);
  ContourRender out;
  out.svg = contour_svg(d.drawing.polylines, d.fit.width, d.fit.height, svg);
  out.json = contour_render_json(rig, d, options.view, &pose);
  return out;
}

}  // namespace sketchlift::api
