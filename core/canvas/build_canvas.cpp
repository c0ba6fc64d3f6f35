// core/canvas/build_canvas.cpp
#include "core/canvas/build_canvas.h"

#include <chrono>

#include "core/errors.h"

namespace sketchlift::canvas {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

/// Global symmetry: corresponding trajectories (same relative position along the bone) of
/// the bones ending at two paired joints share the mean of their radii.
void symmetrize_radii(CurveSkeleton& c, const Skeleton& s, const std::vector<std::pair<int, int>>& pairs) {
  for (const auto& [ja, jb] : pairs) {
    const int a = s.bone_of_child[ja], b = s.bone_of_child[jb];
    if (a < 0 || b < 0 || a == b) continue;
    const int na = c.count[a], nb = c.count[b];
    if (na == 0 || nb == 0) continue;
    std::vector<double> ra(na), rb(nb);
    auto sample = [&](int bone, int n, double f) {
      const double x = f * (n - 1);
      const int i = std::min(n - 1, static_cast<int>(x));
      const int i1 = std::min(n - 1, i + 1);
      const double w = x - i;
      return (1 - w) * c.trajectories[c.first[bone] + i].radius + w * c.trajectories[c.first[bone] + i1].radius;
    };
    for (int i = 0; i < na; ++i) ra[i] = 0.5 * (c.trajectories[c.first[a] + i].radius + sample(b, nb, na > 1 ? double(i) / (na - 1) : 0.0));
    for (int i = 0; i < nb; ++i) rb[i] = 0.5 * (c.trajectories[c.first[b] + i].radius + sample(a, na, nb > 1 ? double(i) / (nb - 1) : 0.0));
    for (int i = 0; i < na; ++i) c.trajectories[c.first[a] + i].radius = ra[i];
    for (int i = 0; i < nb; ++i) c.trajectories[c.first[b] + i].radius = rb[i];
  }
}

}  // namespace

Canvas build_canvas(const Drawing& drawing, const Skeleton& skeleton, const CanvasOptions& options,
                    const Deadline& deadline) {
  if (options.ring_vertices < 8 || options.ring_vertices > 240)
    throw InvalidInput("/options/ring_vertices", "ring_vertices must be between 8 and 240, got " +
                                                     std::to_string(options.ring_vertices));
  if (drawing.strokes.empty()) throw InvalidInput("/drawing", "the drawing has no strokes");
  check_skeleton_over_drawing(skeleton, drawing);
  auto report = [&](std::string_view stage, double ms) {
    if (options.on_stage) options.on_stage(stage, ms / 1000.0);
  };
  Canvas out;
  const auto t0 = Clock::now();
  out.segmentation = segment_parts(drawing, skeleton, options.segmentation, &deadline);
  out.times.segmentation_ms = ms_since(t0);
  report("segmentation", out.times.segmentation_ms);

  const auto t1 = Clock::now();
  out.curve_skeleton = compute_curve_skeleton(drawing, skeleton, out.segmentation, options.curve_skeleton, &deadline);
  symmetrize_radii(out.curve_skeleton, skeleton, options.symmetric);
  out.times.curve_skeleton_ms = ms_since(t1);
  report("curve_skeleton", out.times.curve_skeleton_ms);

  const auto t2 = Clock::now();
  out.connectivity = canvas_connectivity(drawing, skeleton, out.segmentation, out.curve_skeleton,
                                         options.ring_vertices, options.connectivity);
  out.rings = surface_rings(out.curve_skeleton, out.connectivity, skeleton, options.surfacing, &deadline);
  out.mesh = assemble_canvas_mesh(out.curve_skeleton, out.connectivity, skeleton, out.rings, options.surfacing);
  out.skin = canvas_skin(skeleton, out.mesh.bone, out.mesh.uv, options.skin);
  out.times.surfacing_ms = ms_since(t2);
  report("surfacing", out.times.surfacing_ms);
  out.times.total_ms = ms_since(t0);
  return out;
}

}  // namespace sketchlift::canvas
