// core/canvas/canvas_connectivity.h — how the parts' ring sequences join at the skeleton's
// joints (thesis 4.4.2, Fig. 4.12–4.13): continuous parts are fused by a quad strip,
// the others end in caps; one-sided continuity asks for persistence (4.4.3, eq. 4.8).
#pragma once
#include <vector>

#include "core/canvas/curve_skeleton.h"
#include "core/canvas/part_segmentation.h"
#include "core/canvas/skeleton.h"

namespace sketchlift::canvas {

struct ConnectivityOptions {
  /// A contour turning more than this (degrees) where two parts' outlines meet is a cusp:
  /// the parts are not continuous there (Fig. 4.13 c). Ours.
  double cusp_degrees = 40.0;
  /// The turning at a boundary is measured over +- this fraction of the bbox diagonal. Ours.
  double cusp_window = 0.01;
  double gestalt_degrees = 18.0;  ///< Gestalt-continuous outlines (thesis 4.3) also join parts
  /// Parts are fused only when their trajectory normals at the joint agree this much
  /// (cosine); a strip between rings facing apart would fold. Ours.
  double min_fuse_cosine = 0.5;
};

/// How many sides of a pair of parts continue into each other across a joint.
enum class Continuity { none = 0, one_side = 1, both_sides = 2 };

/// A pair of parts meeting at a joint.
struct JointLink {
  int joint = -1;
  int a = -1, b = -1;          ///< bones; a ends at the joint (its tail) or starts there
  Continuity continuity = Continuity::none;
  bool fused = false;          ///< a quad strip joins a's last ring to b's first ring
  int ring_a = -1, ring_b = -1;///< the trajectories adjacent across the joint
  int offset = 0;              ///< ring index k of a meets index k + offset of b
};

struct CanvasConnectivity {
  int ring_vertices = 30;
  std::vector<JointLink> links;
  std::vector<bool> cap_head, cap_tail;  ///< per bone: its first / last ring is capped
};

/// Decides continuity for every pair of parts at every joint from the segmentation: the
/// two parts' outlines meet along one stroke without a cusp, or their ends are Gestalt
/// continuous; counts the sides. Parent-child pairs that continue are fused (at most one
/// child per parent end, the most continuous); everything else is capped.
/// \pre ring_vertices >= 4.
CanvasConnectivity canvas_connectivity(const Drawing& drawing, const Skeleton& skeleton,
                                       const PartSegmentation& segmentation,
                                       const CurveSkeleton& curve_skeleton, int ring_vertices,
                                       const ConnectivityOptions& options = {});

}  // namespace sketchlift::canvas
