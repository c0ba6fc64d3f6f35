// core/canvas/curve_skeleton.h — the 3D curve skeleton and the 3D contour points on its
// trajectories (thesis 4.4.1, eqs. 4.1–4.5, Fig. 4.11).
#pragma once
#include <array>
#include <vector>

#include "core/canvas/part_segmentation.h"
#include "core/canvas/skeleton.h"

namespace sketchlift {
class Deadline;
}

namespace sketchlift::canvas {

struct CurveSkeletonOptions {
  int trajectories_on_shortest_bone = 10;  ///< at least this many on the shortest bone (thesis 4.6)
  double max_spacing = 0.01;       ///< trajectory spacing <= 1% of the bbox diagonal (thesis 4.6)
  /// Spacing never below this fraction of the bbox diagonal, so a tiny control bone cannot
  /// multiply the mesh. Ours.
  double min_spacing = 0.006;
  double depth_weight = 0.1;       ///< weight of Ez in E = Es + Ec + 0.1 Ez (eq. 4.5)
  /// Weak pull of every trajectory origin toward the straight skeleton, so origins with no
  /// contour point on either side stay put. Ours (the thesis pulls only at joints, eq. 4.3).
  double anchor_weight = 1e-3;
  /// Normals turn toward the joint bisector over this fraction of a bone at valence-two
  /// joints (the rotation of 4.4.1 "Trajectory Normal Computation"). Ours.
  double joint_blend = 1.0 / 3.0;
  /// Contour rays reach this fraction of the bbox diagonal. Ours.
  double ray_reach = 0.15;
  /// Matches farther than this multiple of their bone's median match distance are dropped. Ours.
  double outlier_factor = 2.0;
};

/// One planar trajectory (thesis 4.4.1): origin on the curve skeleton, normal along the
/// local axis, and up to two contour points, side 0 along +i and side 1 along -i with
/// i = n x (0, 0, 1) (the two silhouette directions of the ring).
struct Trajectory {
  int bone = -1;
  double axial = 0.0;         ///< position along the bone, 0 at the parent joint, 1 at the child
  Vec3 initial = Vec3::Zero();///< on the straight skeleton
  Vec3 origin = Vec3::Zero(); ///< solved
  Vec3 normal = Vec3::UnitX();///< unit
  std::array<bool, 2> has_contour = {false, false};
  std::array<Vec3, 2> contour = {Vec3::Zero(), Vec3::Zero()};  ///< x, y fixed by matching; z solved
  std::array<int, 2> contour_stroke = {-1, -1};
  double radius = 0.0;        ///< mean distance origin -> contour points (interpolated without)
};

/// Unit i = n x z of a trajectory (in the view plane), or a perpendicular of n when n
/// points along the view.
Vec3 silhouette_direction(const Vec3& normal);

struct CurveSkeleton {
  std::vector<Trajectory> trajectories;  ///< grouped by bone (bone order), along each bone
  std::vector<int> first;                ///< per bone: index of its first trajectory
  std::vector<int> count;                ///< per bone: number of trajectories
  /// Per bone: distance along the axis from its last trajectory to where the continuation
  /// meets the drawn tip (terminal bones), or -1.
  std::vector<double> tip_distance;
  std::vector<double> head_tip_distance;  ///< the same beyond the first trajectory of a root bone
  double spacing = 0.0;                  ///< drawing units
  int variables = 0, equalities = 0, inequalities = 0;
  int solver_iterations = 0;
  double solver_ms = 0.0;
};

/// Samples trajectories along the straight skeleton (continuing terminal bones to the
/// drawn tip), precomputes their normals (bone directions turned toward the joint
/// bisector at valence-two joints), matches contour points by rays orthogonal to the
/// local axis on the contour pieces of the trajectory's bone, then solves
/// E = Es + Ec + 0.1 Ez subject to planarity (4.2) and the origin orientation
/// inequalities as one QP (core/solve, Ipopt). Throws Unsolvable if the QP fails,
/// DeadlineExceeded.
CurveSkeleton compute_curve_skeleton(const Drawing& drawing, const Skeleton& skeleton,
                                     const PartSegmentation& segmentation,
                                     const CurveSkeletonOptions& options = {},
                                     const Deadline* deadline = nullptr);

}  // namespace sketchlift::canvas
