// core/gesture/pose_from_gesture.h — the whole method of thesis chapter 5: a rigged
// character in its bind pose and a gesture drawing of it -> the pose the drawing conveys.
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/gesture/contour_samples.h"
#include "core/gesture/depth_order.h"
#include "core/gesture/embedding_costs.h"
#include "core/gesture/gesture_skeleton.h"
#include "core/gesture/joint_radii.h"
#include "core/gesture/pose_3d.h"
#include "core/gesture/refine_embedding.h"
#include "core/gesture/solution_space.h"
#include "core/gesture/tree_embedding.h"
#include "core/gesture/view_fit.h"
#include "core/rig/rig.h"
#include "core/sketch/drawing.h"

namespace sketchlift {
class Deadline;
}

namespace sketchlift::gesture {

struct PoseFromGestureOptions {
  SkeletonOptions skeleton;
  JointRadiiOptions radii;
  ContourSampleOptions sampling;
  CostOptions costs;
  SolutionSpaceOptions space;
  EmbeddingOptions embedding;
  RefineOptions refine;          ///< refine.seed is options.seed of the request
  ViewFitOptions view;
  DepthOrderOptions orders;
  Pose3dOptions pose;
  /// Camera scale (drawing units per model unit, API.md camera.scale); estimated when absent.
  std::optional<double> scale;
  /// With a given scale, a drawing whose extent differs from the scaled rig's by more than
  /// this factor is refused (InvalidInput at /camera/scale). Ours.
  double max_scale_mismatch = 3.0;
  /// When the scale is estimated (drawing height over the bind character's height along +Y):
  /// a second embedding runs if the scale of the torso in the fitted view differs from that
  /// estimate by more than this fraction; 0 turns the second pass off (the default: a poor
  /// first embedding made the estimate worse on the ground-truth suite). Ours.
  double rescale_tolerance = 0.0;
  int candidates = 1;               ///< distinct poses to return (API.md options.candidates)
  int permutations_lifted = 3;      ///< symmetric permutations lifted to 3D and ranked. Ours.
  double twist_weight = 4.0;        ///< ranking: per radian of torso twist (5.5.5). Ours.
  double front_weight = 0.5;        ///< ranking: 0 facing the viewer .. this, facing away. Ours.
  /// Two candidates are distinct when their joints differ by this fraction of the drawing's
  /// height on average. Ours.
  double distinct_fraction = 0.03;
  /// Called once per stage with its wall time (seconds).
  std::function<void(std::string_view stage, double seconds)> on_stage;
};

/// One reading of the drawing.
struct PoseCandidate {
  Pose3d pose;
  Embedding embedding;
  double score = 0.0;    ///< lower is better: E_match + overlap penalty + twist + front terms
  double twist = 0.0;    ///< radians of torso rotation away from the bind pose
  double facing = 0.0;   ///< cosine between the character's front and the direction to the viewer
};

struct PoseFromGesture {
  GestureSkeleton skeleton;
  std::vector<PoseCandidate> candidates;  ///< best first; at least one
  double scale = 1.0;
  bool scale_estimated = false;
  int samples = 0, bridges = 0, t_junctions = 0;
  double epsilon = 0.0;   ///< the discretization step (drawing units)
  /// Per node of the best candidate: the contour points matched to the bone from its parent
  /// (thesis Fig. 5.9 b), empty for the root and unmatched bones.
  std::vector<Polyline2> bone_contours;
  std::vector<std::pair<std::string, double>> stage_seconds;
};

/// Thesis 5.4–5.7. Throws InvalidInput ("/drawing" no strokes or no extent; "/rig" skeleton
/// not a tree; "/camera/scale" non-positive or far off the drawing), Unsolvable when no
/// consistent embedding exists, DeadlineExceeded.
PoseFromGesture pose_from_gesture(const rig::Rig& rig, const Drawing& drawing,
                                  const PoseFromGestureOptions& options, const Deadline& deadline);

}  // namespace sketchlift::gesture
