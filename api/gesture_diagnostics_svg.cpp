#include "api/gesture_diagnostics_svg.h"

#include <algorithm>
#include <cstdio>

#include "api/svg_text.h"

namespace sketchlift::api {
namespace {

using svg::num;
using svg::escape;

std::string points(const Polyline2& line) {
  std::string out;
  for (const Vec2& p : line) out += (out.empty() ? "" : " ") + num(p.x()) + "," + num(p.y());
  return out;
}

const char* colour(int k) {
  static const char* kPalette[] = {"#e6194b", "#3cb44b", "#4363d8", "#f58231", "#911eb4",
                                   "#42d4f4", "#f032e6", "#9a6324", "#469990", "#808000"};
  return kPalette[k % 10];
}

}  // namespace

std::string gesture_diagnostics_svg(const Drawing& drawing, const rig::Rig& rig,
                                    const gesture::PoseFromGesture& result) {
  const Rect2 box = bounding_box(drawing);
  const double pad = 0.05 * std::max(box.width, box.height) + 1.0;
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"" + num(box.x - pad) +
                    " " + num(box.y - pad) + " " + num(box.width + 2 * pad) + " " +
                    num(box.height + 2 * pad) + "\">\n";
  for (size_t s = 0; s < drawing.strokes.size(); ++s)
    svg += std::string("<") + (drawing.closed[s] ? "polygon" : "polyline") +
           " class=\"stroke\" fill=\"none\" stroke=\"#999\" stroke-width=\"1\" points=\"" +
           points(drawing.strokes[s]) + "\"/>\n";
  const gesture::GestureSkeleton& sk = result.skeleton;
  const auto& joints = result.candidates.front().embedding.joints;
  for (int n = 1; n < sk.nodes(); ++n) {
    if (result.bone_contours[n].size() < 2) continue;
    svg += std::string("<polyline class=\"match\" fill=\"none\" stroke-width=\"3\" stroke=\"") +
           colour(n) + "\" stroke-opacity=\"0.6\" points=\"" + points(result.bone_contours[n]) +
           "\"/>\n";
  }
  for (int n = 1; n < sk.nodes(); ++n) {
    const Vec2 a = joints[sk.node_parent[n]].position, b = joints[n].position;
    svg += std::string("<line class=\"bone\" stroke-width=\"2\" stroke=\"") + colour(n) +
           "\" x1=\"" + num(a.x()) + "\" y1=\"" + num(a.y()) + "\" x2=\"" + num(b.x()) +
           "\" y2=\"" + num(b.y()) + "\"/>\n";
  }
  for (int n = 0; n < sk.nodes(); ++n) {
    const gesture::Candidate& c = joints[n];
    svg += "<circle class=\"joint\" fill=\"none\" stroke=\"#000\" stroke-width=\"1\" cx=\"" +
           num(c.position.x()) + "\" cy=\"" + num(c.position.y()) + "\" r=\"" + num(c.radius) +
           "\"><title>" + escape(rig.joints[sk.node_joint[n]].name) + "</title></circle>\n";
  }
  return svg + "</svg>\n";
}

}  // namespace sketchlift::api
