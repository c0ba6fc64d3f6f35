// api/canvas_diagnostics_svg.cpp
#include "api/canvas_diagnostics_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "api/svg_text.h"

namespace sketchlift::api {
namespace {

using svg::num;
using svg::escape;
std::string bone_colour(int bone) { return svg::hue_colour(bone); }

}  // namespace

std::string canvas_diagnostics_svg(const Drawing& drawing, const canvas::Skeleton& s,
                                   const canvas::Canvas& c) {
  const Rect2 box = bounding_box(drawing);
  const double pad = 0.05 * std::max(box.width, box.height);
  const double stroke_w = std::max(0.5, 0.004 * std::hypot(box.width, box.height));
  std::string out = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"" + num(box.x - pad) + " " +
                    num(box.y - pad) + " " + num(box.width + 2 * pad) + " " + num(box.height + 2 * pad) +
                    "\" fill=\"none\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n";
  // Each piece: the samples of its run, in the bone's colour.
  for (std::size_t i = 0; i < c.segmentation.strokes.size(); ++i) {
    const canvas::StrokeLabels& st = c.segmentation.strokes[i];
    const int n = static_cast<int>(st.bone.size());
    int start = 0;
    for (int k = 1; k <= n; ++k) {
      if (k < n && st.bone[k] == st.bone[start] && st.side[k] == st.side[start]) continue;
      const int bone = st.bone[start];
      out += "<polyline class=\"piece\" data-stroke=\"" + std::to_string(i) + "\" data-bone=\"" +
             escape(s.names[s.bones[bone].parent] + ">" + s.names[s.bones[bone].child]) +
             "\" data-side=\"" + canvas::side_name(st.side[start]) + "\" stroke=\"" + bone_colour(bone) +
             "\" stroke-width=\"" + num(2 * stroke_w) + "\" points=\"";
      for (int q = std::max(0, start - 1); q < std::min(n, k + 1); ++q)
        out += num(st.samples.points[q].x()) + "," + num(st.samples.points[q].y()) + " ";
      out += "\"/>\n";
      start = k;
    }
  }
  for (int b = 0; b < s.bone_count(); ++b) {
    const Vec3 h = s.head(b), t = s.tail(b);
    out += "<line class=\"bone\" stroke=\"" + bone_colour(b) + "\" stroke-width=\"" + num(stroke_w) +
           "\" stroke-dasharray=\"" + num(3 * stroke_w) + "\" x1=\"" + num(h.x()) + "\" y1=\"" + num(h.y()) +
           "\" x2=\"" + num(t.x()) + "\" y2=\"" + num(t.y()) + "\"/>\n";
    out += "<polyline class=\"curve-skeleton\" stroke=\"" + bone_colour(b) + "\" stroke-width=\"" +
           num(0.5 * stroke_w) + "\" points=\"";
    for (int k = 0; k < c.curve_skeleton.count[b]; ++k) {
      const Vec3& o = c.curve_skeleton.trajectories[c.curve_skeleton.first[b] + k].origin;
      out += num(o.x()) + "," + num(o.y()) + " ";
    }
    out += "\"/>\n";
  }
  for (int j = 0; j < s.joint_count(); ++j)
    out += "<circle class=\"joint\" fill=\"black\" stroke=\"none\" r=\"" + num(1.5 * stroke_w) + "\" cx=\"" +
           num(s.positions[j].x()) + "\" cy=\"" + num(s.positions[j].y()) + "\"><title>" +
           escape(s.names[j]) + "</title></circle>\n";
  out += "</svg>\n";
  return out;
}

}  // namespace sketchlift::api
