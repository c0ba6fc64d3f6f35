// core/gesture/depth_order.h — depth-order constraints read from the drawing's T-junctions
// (thesis 5.7 "Joint Ordering", eq. 5.8): the part whose contour is the stem of a T lies
// behind the part whose contour is the bar.
#pragma once
#include <utility>
#include <vector>

#include "core/geometry/types.h"
#include "core/gesture/gesture_skeleton.h"
#include "core/sketch/junctions.h"

namespace sketchlift::gesture {

/// sum_k coefficient_k * z(node_k) >= margin, z = drawing-frame depth (away from the viewer).
struct DepthOrder {
  std::vector<std::pair<int, double>> terms;  ///< (node, coefficient)
  double margin = 0.0;
};

struct DepthOrderOptions {
  /// The stem's part is looked up this many epsilon back along the stem from its end. Ours.
  double stem_probe = 2.0;
  /// T-junctions whose stem or bar lies farther than this many joint radii (+ epsilon)
  /// from every bone are not used. Ours.
  double max_bone_distance = 2.0;
  /// Eq. 5.8's radii are scaled by this for disjoint bones: 1 puts the occluded part's near
  /// surface behind the occluder's far surface (thesis), 0 orders the bone points only.
  /// Ours: on the ground-truth drawings the occluded and occluding parts overlap in depth
  /// (an arm held against the body), and the ground truth violates most orders with the
  /// full radii but few with none.
  double disjoint_radii = 0.0;
  /// A T-junction is not used when the outline of a bone sharing no joint with the chosen
  /// one passes within this many epsilon as near a probe (the part is ambiguous, e.g.
  /// mirror limbs overlapping in a side view). Ours.
  double ambiguity = 0.5;
};

/// Per T-junction of `junctions` whose stem and bar are both near embedded bones:
///  - the same bone: intra-part, z(stem-side end joint) >= z(bar-side end joint) (5.7);
///  - bones sharing a joint: z_back(t) >= z_front(u) at the nearest bone points;
///  - disjoint bones: eq. 5.8, z_back(t) - k R_back >= z_front(u) + k R_front
///    (k = options.disjoint_radii).
/// The stem's part is the bone whose outline (the capsule of its interpolated radii) passes
/// nearest a point 2 epsilon back along the stem; the bar's part is, of the other bones
/// whose capsule contains a point just past the bar, the one whose outline passes nearest
/// (the stem's own bone when none: intra-part). Ours: the thesis does not say how a
/// contour is tied to a part; the nearest bone often belongs to the occluder.
/// `embedding` and `radius` are per node (drawing units); epsilon as in contour_samples.
std::vector<DepthOrder> depth_orders(const sketch::Junctions& junctions, const Drawing& drawing,
                                     const GestureSkeleton& skeleton,
                                     const std::vector<Vec2>& embedding,
                                     const std::vector<double>& radius, double epsilon,
                                     const DepthOrderOptions& options = {});

}  // namespace sketchlift::gesture
