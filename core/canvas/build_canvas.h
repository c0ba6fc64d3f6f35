// core/canvas/build_canvas.h — the build-canvas pipeline (thesis chapter 4): part
// segmentation, curve skeleton, connectivity, surfacing, skin.
#pragma once
#include <functional>
#include <string_view>
#include <utility>
#include <vector>

#include "core/canvas/canvas_connectivity.h"
#include "core/canvas/canvas_skin.h"
#include "core/canvas/canvas_surfacing.h"
#include "core/canvas/curve_skeleton.h"
#include "core/canvas/part_segmentation.h"
#include "core/canvas/skeleton.h"
#include "core/deadline.h"

namespace sketchlift::canvas {

struct CanvasOptions {
  int ring_vertices = 30;  ///< vertices per trajectory (thesis 4.6)
  /// Joint pairs (indices) whose parts get matching shapes (thesis 4.6 "Global Symmetry"):
  /// the radii of corresponding trajectories of the bones ending at the two joints are
  /// averaged before surfacing.
  std::vector<std::pair<int, int>> symmetric;
  SegmentationOptions segmentation;
  CurveSkeletonOptions curve_skeleton;
  ConnectivityOptions connectivity;
  SurfacingOptions surfacing;
  SkinOptions skin;
  /// Called once per stage with its wall time in seconds (for metrics); may be empty.
  std::function<void(std::string_view stage, double seconds)> on_stage;
};

struct StageTimes {
  double segmentation_ms = 0, curve_skeleton_ms = 0, surfacing_ms = 0, total_ms = 0;
};

/// The rigged canvas, in the drawing frame.
struct Canvas {
  CanvasMesh mesh;            ///< mesh, per-vertex bone and (angle, axial)
  CanvasSkin skin;
  PartSegmentation segmentation;
  CurveSkeleton curve_skeleton;
  CanvasConnectivity connectivity;
  SurfacedRings rings;        ///< solver sizes and time of the surfacing QP
  StageTimes times;
};

/// Runs every stage on a validated skeleton (make_skeleton). Throws InvalidInput (a
/// skeleton off the drawing, a stroke no bone claims, ring_vertices out of [8, 240]),
/// Unsolvable (a QP without a solution), DeadlineExceeded.
Canvas build_canvas(const Drawing& drawing, const Skeleton& skeleton, const CanvasOptions& options,
                    const Deadline& deadline);

}  // namespace sketchlift::canvas
