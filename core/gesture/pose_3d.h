// core/gesture/pose_3d.h — the full 3D pose from a 2D embedding (thesis 5.7): joint
// rotations (twist variables) found from the bind pose by a sequence of linearised
// quadratic programs with conformity, foreshortening, parallelism, symmetry, contact and
// smoothness terms, depth-order
// inequality constraints and the stabilizer alpha = 200.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/contour/view.h"
#include "core/gesture/depth_order.h"
#include "core/gesture/gesture_skeleton.h"
#include "core/rig/rig.h"

namespace sketchlift {
class Deadline;
}

namespace sketchlift::gesture {

struct Pose3dOptions {
  /// alpha of eq. 5.9 at the first iteration (thesis 5.7: 200). Ours: the stabilizer is
  /// relaxed by `stabilizer_decay` after every accepted step and raised 4x after a rejected
  /// one (Levenberg-Marquardt), so the pose leaves the bind pose gradually but converges in
  /// tens of iterations.
  double stabilizer = 200.0;
  double stabilizer_decay = 0.5;
  double min_stabilizer = 1e-4;
  int max_iterations = 60;
  double step_tolerance = 1e-6;     ///< stop when the largest rotation step is below (radians)
  double sigma_f = 0.2;             ///< sigma_f, eq. 5.7
  /// Factor on E_v (eq. 5.6) against E_c, both divided by l^2. Ours: the thesis leaves the
  /// units of the two terms unstated. With weight w a lone bone drawn at c of its length
  /// settles at cos(tilt) = c / (1 - w w_v) and lies in the image plane when w w_v >= 1 - c,
  /// so at 1 every bone foreshortened less than average (w_v = 1) is flattened; lower
  /// weights lift exact 2D joints closer but drawn embeddings worse (docs/design/gesture.md).
  double foreshortening_weight = 1.0;
  double parallel_degrees = 10.0;   ///< 5.7 parallelism: bones whose 2D directions agree within
  /// Weight of the parallelism term (thesis: enforced strictly; Ours: a strong soft term so
  /// that contradicting pairs cannot make the program infeasible).
  double parallel_weight = 1.0;
  /// Parallel pairs must also be foreshortened alike: |f_a - f_b| (drawn over 3D length)
  /// at most this (Ours; default: no limit, every 2D-parallel pair).
  double parallel_max_gap = 1e9;
  /// 5.7 symmetry: after the first solve, mirror bone pairs (GestureSkeleton::symmetric_groups,
  /// the plane's normal through the two mirror subtrees' roots) whose 3D directions are
  /// mirror images within `symmetry_degrees` are made symmetric by a second solve with the
  /// soft term symmetry_weight * |u_a - M u_b|^2 (u: unit bone directions, M: the
  /// reflection). Thesis: "nearly symmetric", then exact; Ours: the angle, and a soft term
  /// like parallelism. Off by default (0): on the ground truth it made more poses worse
  /// than better (docs/design/gesture.md "Regularities").
  double symmetry_degrees = 15.0;
  double symmetry_weight = 0.0;
  /// 5.7 contact: nodes more than two bones apart whose drawn circles (Pose3dInput::radius)
  /// overlap keep touching in 3D: contact_weight / l_mean^2 * max(0, |dz| - b)^2 with
  /// b = sqrt((r_i + r_j)^2 - d_2D^2). 0 = off.
  double contact_weight = 0.0;
  /// 5.7 smoothness: limbs whose joints lie within half their radius of a quadratic fitted
  /// to the limb's 2D joints are attracted to it: smooth_weight / l_mean^2 per joint. 0 = off.
  double smooth_weight = 0.0;
  /// Weight of the depth-order penalty in the step acceptance test (the QP enforces the
  /// linearised constraints exactly). Ours.
  double order_penalty = 100.0;
  /// A bone lying in the image plane while its drawing is foreshortened sits on a saddle of
  /// the energy (the first-order change of its projected length is zero), so the bone is
  /// first tilted by this angle toward the character's front, the natural side for limbs to
  /// bend to; the iterations and the depth orders then decide. Ours.
  double kick_degrees = 5.0;
  /// Bones drawn shorter than this fraction of their length get the kick. Ours.
  double kick_below = 0.95;
  /// Solver of the steps whose free minimiser violates a linearised depth order:
  /// solve::solve_qp_sparse_interior_point (default; it falls back to Ipopt itself) or
  /// solve::solve_qp (Ipopt). Both give the same step to the solvers' tolerances. Ours.
  enum class InteriorPoint { kSparse, kIpopt };
  InteriorPoint interior_point = InteriorPoint::kSparse;
  /// The sparse interior point's primal and dual tolerances for these steps
  /// (solve::SparseInteriorPointOptions; its defaults are 1e-9 and 1e-7). Ours: each step is
  /// one linearisation that the next corrects, and at the defaults most constrained steps
  /// ended with a failed factorisation near the optimum (complementarity 1e-12) and went to
  /// Ipopt, about 10 ms each. The ground-truth errors move by under 2e-4 of the height.
  double interior_tolerance = 1e-6;
  double interior_dual_tolerance = 1e-4;
};

struct Pose3dInput {
  const rig::Rig* rig = nullptr;
  const GestureSkeleton* skeleton = nullptr;
  std::vector<Vec2> embedding;       ///< per node, drawing frame
  double scale = 1.0;                ///< drawing units per model unit
  Eigen::Matrix3d view = Eigen::Matrix3d::Identity();  ///< model -> drawing directions
  std::vector<DepthOrder> orders;
  std::vector<rig::Transform> start; ///< initial local transforms; empty = bind pose
  Vec3 forward = Vec3::UnitZ();      ///< the character's front in the rig's world frame
  /// Per node, the joint's radius in drawing units (contact and smoothness); empty = those
  /// two regularities are off.
  std::vector<double> radius;
};

struct Pose3d {
  std::vector<rig::Transform> local;  ///< per joint (Rig::joints order), joint-local TRS
  std::vector<Vec3> positions;        ///< per joint, drawing frame
  contour::OrthoView view;            ///< model (posed rig world) -> drawing frame
  /// E_c + E_v + parallelism + contact + smoothness at the end of the first solve (before
  /// the symmetry post-process, so that symmetry does not rank the candidates)
  double energy = 0.0;
  int iterations = 0;
  int orders = 0;                     ///< depth-order constraints used
  int orders_violated = 0;            ///< of those, violated at the end (by > 1% of a bone)
  bool orders_dropped = false;        ///< the constrained program was infeasible: solved without
  int symmetric = 0;                  ///< mirror bone pairs made symmetric
  int contacts = 0;                   ///< contact pairs
  int smoothed = 0;                   ///< joints attracted to their limb's spline
};

/// Thesis 5.7. Rotations are applied about each embedded joint (its subtree turns rigidly);
/// joints that ride along keep their bind local rotation. The offset of the view puts the
/// centroid of the embedded joints on the embedding's centroid and the nearest joint at
/// depth 0. Each program is one direct KKT solve (solve::solve_qp) unless its minimiser
/// violates a linearised order; then Pose3dOptions::interior_point solves it, started at that
/// minimiser. Checks `deadline` every iteration.
Pose3d solve_pose_3d(const Pose3dInput& input, const Pose3dOptions& options = {},
                     const Deadline* deadline = nullptr);

}  // namespace sketchlift::gesture
