// core/canvas/part_segmentation.h — which part of which stroke outlines which bone
// (thesis 4.3, "Part Segmentation", Fig. 4.7–4.10).
#pragma once
#include <vector>

#include "core/canvas/skeleton.h"
#include "core/geometry/polyline2.h"
#include "core/sketch/drawing.h"

namespace sketchlift {
class Deadline;
}

namespace sketchlift::canvas {

/// Which side of its bone a contour sample outlines, walking the bone parent -> child on
/// the page: left (the walker's left hand), right, or the tip beyond a terminal joint.
enum class Side { left, right, tip };

struct SegmentationOptions {
  double mini_bone_fraction = 0.1;   ///< mini-bones are 1/10 of the shortest bone (thesis 4.3)
  double gestalt_degrees = 18.0;     ///< continuation test, both angles (thesis 4.3, ref. [55])
  /// Mini-bones are never shorter than this fraction of the drawing's bbox diagonal, so a
  /// tiny control bone cannot multiply the work. Ours.
  double min_mini_bone = 0.002;
  /// Strokes are sampled every this fraction of the bbox diagonal. Ours.
  double sample_spacing = 0.002;
  /// Joint rays reach this fraction of the bbox diagonal; a stroke farther from every bone
  /// than this cannot be claimed. Ours.
  double ray_reach = 0.3;
  /// A T-junction within this many mini-bone lengths of both ray hits is "immediately
  /// next to" them (scenario C). Ours.
  double t_junction_reach = 2.0;
  /// Segment boundaries slide to the strongest curvature extremum within this fraction of
  /// the shorter adjacent bone's 2D length (Fig. 4.7 f). Ours.
  double slide_fraction = 0.2;
  /// A ray hit farther than this multiple of its bone's mean hit distance is ignored (the
  /// ray left the part through an occluded gap). Ours.
  double plausible_factor = 2.5;
  /// A disassociated hit forbids its bone +- this fraction of the bbox diagonal of contour
  /// around it (the taboo list's "segment"). Ours.
  double taboo_fraction = 0.03;
  /// A ray crossing another bone or its bone's other joint ray before its contour turns in
  /// steps of this many degrees (thesis 4.3 "rotation of crossing rays"). Ours.
  double rotation_step_degrees = 5.0;
  double max_rotation_degrees = 60.0;  ///< ... at most this far. Ours.
  int max_restarts = 100;            ///< taboo-list restarts before giving up on consistency. Ours.
};

/// One stroke, sampled, with the bone each sample outlines.
struct StrokeLabels {
  geometry::Sampled samples;  ///< geometry::resample of the stroke
  std::vector<int> bone;      ///< per sample: bone index (Skeleton::bones)
  std::vector<Side> side;
  double length = 0.0;        ///< arc length of the stroke (closing edge included)
};

/// A maximal run of one stroke outlining one bone on one side (API.md `segmentation`).
struct ContourPiece {
  int stroke = -1;
  double from = 0.0, to = 0.0;  ///< arc-length fractions of the stroke, from < to
  int bone = -1;
  Side side = Side::left;
};

struct PartSegmentation {
  std::vector<StrokeLabels> strokes;
  std::vector<ContourPiece> pieces;  ///< by stroke, then along it
  int mini_bones = 0;
  int restarts = 0;                  ///< taboo restarts taken (thesis Fig. 4.9 b–e)
  int t_snaps = 0;                   ///< scenario C snaps to a T-junction
  int rotated_rays = 0;              ///< rays rotated off a crossing (Fig. 4.7 e), last pass
  int gestalt_rejections = 0;        ///< scenario D/E assignments found discontinuous
  int filled_samples = 0;            ///< unmapped samples split between neighbours
  int slid_boundaries = 0;           ///< boundaries moved to a curvature extremum
  double sample_spacing = 0.0;       ///< drawing units
};

/// Near-to-far mini-bone traversal with joint bisector rays (internal ones rotated over the
/// end thirds of each bone; a ray crossing another bone or its bone's other joint ray
/// before its contour rotated away from that joint), each ray taking the first contour not
/// mapped to a shallower bone; scenario A–E consistency (T-junction snapping, 18-degree Gestalt test) with a
/// taboo list and restart; unmapped runs split between their mapped neighbours; boundaries
/// slid to curvature extrema. Deterministic. Cost O(restarts * mini-bones * ray cost +
/// samples) with a segment index.
/// Throws InvalidInput("/drawing/strokes/<i>") for a stroke no bone can claim (farther
/// than ray_reach from every bone), DeadlineExceeded.
PartSegmentation segment_parts(const Drawing& drawing, const Skeleton& skeleton,
                               const SegmentationOptions& options = {},
                               const Deadline* deadline = nullptr);

/// The bone outlined at arc length `s` of stroke `stroke` (its nearest sample).
int bone_at(const PartSegmentation& segmentation, int stroke, double s);

/// "left", "right", "tip".
const char* side_name(Side side);

}  // namespace sketchlift::canvas
