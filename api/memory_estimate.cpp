// api/memory_estimate.cpp
#include "api/memory_estimate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <set>
#include <tuple>

#include "api/errors.h"
#include "core/union_find.h"

namespace sketchlift::api {
namespace {

// Calibration (docs/design/memory.md; peak RSS of `sketchlift` over its idle 14 MB, on
// unit squares of 10k..1M quads): bytes per quad of the quadrangulation working set plus the
// encoded answer, per output format, and the fixed part of any solve.
constexpr double kSolveFixedBytes = 8e6;
double bytes_per_quad(OutputFormat format) {
  switch (format) {
    case OutputFormat::json: return 200;
    case OutputFormat::obj: return 240;
    case OutputFormat::glb: return 320;
    case OutputFormat::gltf: return 500;
  }
  return 500;
}
// build-canvas: the surfacing QP's sparse factorisation, per mesh vertex (CesiumMan contours,
// ring_vertices 8..60: 11..12 KB per vertex); glb/gltf answers add the skin attributes.
constexpr double kCanvasBytesPerVertex = 13e3;
// pose-from-gesture (CesiumMan, RiggedFigure, Fox on their contours: 5..12 MB): the rig read,
// posed and written again; label tables per joint and contour sample. options.candidates
// (1..10) changed the peak by under 0.3 MB, so it is not counted.
constexpr double kPoseRigCopies = 8;
constexpr double kPoseRigAnswerCopies = 2;
constexpr double kPoseBytesPerJointSample = 600;

double length(const Polyline3& p) {
  double l = 0;
  for (std::size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

std::string format_name(OutputFormat format) {
  switch (format) {
    case OutputFormat::json: return "json";
    case OutputFormat::obj: return "obj";
    case OutputFormat::glb: return "glb";
    case OutputFormat::gltf: return "gltf";
  }
  return "json";
}

std::string count_text(double n) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", n);
  return buf;
}

/// Bounding-box diagonal of every curve point.
double network_diagonal(const quad::CurveNetwork& network) {
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (const quad::Curve& c : network.curves)
    for (const Vec3& p : c.points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  return network.curves.empty() ? 0.0 : (hi - lo).norm();
}

/// Faces of a network whose cycles are to be found: the cycle rank E - V + C of its curve
/// graph (curve ends closer than `tolerance` are one junction), at least 1.
double found_faces(const quad::CurveNetwork& network, double tolerance) {
  std::map<std::tuple<long long, long long, long long>, int> junction;
  std::vector<std::array<int, 2>> ends;
  auto id = [&](const Vec3& p) {
    const auto key = std::make_tuple(std::llround(p.x() / tolerance), std::llround(p.y() / tolerance),
                                     std::llround(p.z() / tolerance));
    return junction.emplace(key, static_cast<int>(junction.size())).first->second;
  };
  for (const quad::Curve& c : network.curves)
    ends.push_back({id(c.points.front()), id(c.points.back())});
  UnionFind components(junction.size());
  std::size_t count = junction.size();
  for (const auto& e : ends) count -= components.unite(e[0], e[1]) ? 1 : 0;
  const double rank = static_cast<double>(ends.size()) - static_cast<double>(junction.size()) +
                      static_cast<double>(count);
  return std::max(1.0, rank);
}

}  // namespace

MemoryEstimate estimate_quadrangulate_memory(const CurvesRequest& request, OutputFormat format) {
  const quad::CurveNetwork& net = request.network;
  const double diagonal = network_diagonal(net);
  const bool given = request.options.edge_length > 0 && std::isfinite(request.options.edge_length);
  const double h = given ? request.options.edge_length : diagonal / 50.0;
  double quads = 0;
  if (h > 0 && std::isfinite(h)) {
    const double disc = 1.0 / (4 * std::numbers::pi * h * h);  // quads per squared perimeter
    if (!net.cycles.empty()) {
      std::set<int> hole_cycles;
      for (const auto& pair : net.holes) hole_cycles.insert(pair[1]);
      for (std::size_t c = 0; c < net.cycles.size(); ++c) {
        if (hole_cycles.count(static_cast<int>(c))) continue;
        double perimeter = 0;
        for (const quad::CurveRef& r : net.cycles[c])
          if (r.curve >= 0 && static_cast<std::size_t>(r.curve) < net.curves.size())
            perimeter += length(net.curves[static_cast<std::size_t>(r.curve)].points);
        quads += perimeter * perimeter * disc;
      }
    } else {
      double total = 0;
      for (const quad::Curve& c : net.curves) total += length(c.points);
      const double faces = found_faces(net, std::max(diagonal * 1e-6, 1e-300));
      // One face takes every curve once; more faces share the curves, each at most twice.
      const double per_face = faces > 1 ? 2 * total / faces : total;
      quads = faces * per_face * per_face * disc;
    }
  }
  MemoryEstimate e;
  e.bytes = kSolveFixedBytes + quads * bytes_per_quad(format);
  e.pointer = "/options/edge_length";  // the one knob of the quad count (API.md)
  e.driver = "about " + count_text(quads) + " quads at edge_length " + count_text(h) + ", " +
             format_name(format);
  return e;
}

MemoryEstimate estimate_canvas_memory(const CanvasRequest& request, OutputFormat format) {
  const canvas::Skeleton& s = request.skeleton;
  const canvas::CurveSkeletonOptions& o = request.options.curve_skeleton;
  const Rect2 box = bounding_box(request.drawing);
  const double diagonal = std::hypot(box.width, box.height);
  // Trajectory spacing as curve_skeleton.cpp sets it (thesis 4.6), then one trajectory per
  // spacing along every bone, plus the continuations past terminal joints (at most
  // 2 ray_reach diagonals each) and the dome caps' rings.
  double shortest = INFINITY;
  for (int b = 0; b < s.bone_count(); ++b) shortest = std::min(shortest, s.length(b));
  double spacing = std::min(shortest / o.trajectories_on_shortest_bone, o.max_spacing * diagonal);
  spacing = std::max(spacing, o.min_spacing * diagonal);
  double rings = 0;
  int leaves = 0;
  for (int b = 0; b < s.bone_count(); ++b) {
    rings += spacing > 0 ? std::max(1.0, std::round(s.length(b) / spacing)) : 1.0;
    if (s.children[static_cast<std::size_t>(s.bones[static_cast<std::size_t>(b)].child)].empty()) ++leaves;
  }
  const double reach = spacing > 0 ? std::min(64.0, 2 * o.ray_reach * diagonal / spacing) : 0.0;
  rings += (leaves + 1) * (reach / 2 + request.options.surfacing.cap_rings);
  const double vertices = rings * request.options.ring_vertices;
  const double per_vertex = kCanvasBytesPerVertex * (format == OutputFormat::gltf ? 1.1 : 1.0);
  MemoryEstimate e;
  e.bytes = kSolveFixedBytes + vertices * per_vertex;
  e.pointer = "/options/ring_vertices";
  e.driver = "about " + count_text(rings) + " rings of " + std::to_string(request.options.ring_vertices) +
             " vertices, a surfacing QP over " + count_text(vertices) + " vertices";
  return e;
}

MemoryEstimate estimate_pose_memory(const PoseRequest& request, const GltfRigNodes& rig,
                                    OutputFormat format) {
  // Contour samples: one per epsilon (2% of the drawing's diagonal, thesis 5.4) of stroke
  // length, plus the ends of every stroke.
  const Rect2 box = bounding_box(request.drawing);
  const double epsilon = 0.02 * std::hypot(box.width, box.height);
  double stroke_length = 0;
  for (const Polyline2& p : request.drawing.strokes)
    for (std::size_t i = 1; i < p.size(); ++i) stroke_length += (p[i] - p[i - 1]).norm();
  const double samples =
      (epsilon > 0 ? stroke_length / epsilon : 0.0) + 2.0 * static_cast<double>(request.drawing.strokes.size());
  const double joints = static_cast<double>(rig.rig.joints.size());
  const double rig_bytes = static_cast<double>(request.rig_bytes.size());
  const double copies = kPoseRigCopies + (format == OutputFormat::json ? 0.0 : kPoseRigAnswerCopies);
  const double rig_part = copies * rig_bytes;
  const double embedding_part = kPoseBytesPerJointSample * joints * samples;
  MemoryEstimate e;
  e.bytes = kSolveFixedBytes + rig_part + embedding_part;
  e.pointer = rig_part >= embedding_part ? "/rig" : "/drawing";
  e.driver = "a rig of " + count_text(rig_bytes) + " bytes with " + count_text(joints) + " joints, about " +
             count_text(samples) + " contour samples, " + std::to_string(request.candidates) +
             " candidates, " + format_name(format);
  return e;
}

void check_request_memory(const MemoryEstimate& estimate, std::size_t max_bytes) {
  if (max_bytes == 0 || estimate.bytes <= static_cast<double>(max_bytes)) return;
  throw TooLarge(estimate.pointer, "this request would need about " +
                                       count_text(estimate.bytes / 1048576.0) + " MiB (" + estimate.driver +
                                       "); the server allows " +
                                       count_text(static_cast<double>(max_bytes) / 1048576.0) +
                                       " MiB per request (--max-request-memory)");
}

}  // namespace sketchlift::api
