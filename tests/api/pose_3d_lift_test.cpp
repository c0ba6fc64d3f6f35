// tests/api/pose_3d_lift_test.cpp — the 3D lift of thesis 5.7 alone: a shared rig posed
// with known rotations (core/rig/pose_library), its joints projected by a known view, and
// solve_pose_3d fed those exact 2D joints must recover the 3D pose.
#include <gtest/gtest.h>

#include <cmath>

#include "core/contour/character_drawing.h"
#include "core/eval/joint_error.h"
#include "core/gesture/gesture_skeleton.h"
#include "core/gesture/pose_3d.h"
#include "core/gesture/view_fit.h"
#include "core/rig/forward_kinematics.h"
#include "core/rig/joint_roles.h"
#include "core/rig/pose_library.h"
#include "tests/api/rig_files.h"

namespace sketchlift::gesture {
namespace {

struct LiftError {
  double lifted = 0.0;  ///< mean per-joint 3D error of the lift, fraction of the height
  double bind = 0.0;    ///< the same for the bind pose seen in the true view
};

/// Poses `file` with the library pose, projects it with the view `yaw_offset` degrees from
/// the character's front (pitch `pitch`), lifts the exact 2D joints of the embedded nodes
/// with the true view and scale (`fitted_view`: the view fitted to the 2D torso instead)
/// and compares every joint, after translation alignment, as fractions of the drawn height.
LiftError lift(const std::string& file, const std::string& pose_name, double yaw_offset,
               double pitch, bool fitted_view, const Pose3dOptions& options = {}) {
  const rig::Rig rig = testing::shared_rig(file);
  const rig::JointRoles roles = rig::find_joint_roles(rig);
  contour::CharacterDrawingOptions o;
  o.view = {std::atan2(roles.forward.x(), roles.forward.z()) * 180.0 / M_PI + yaw_offset, pitch, 0};
  o.fit.height_px = 600;
  const contour::CharacterDrawing truth = contour::draw_character(rig, rig::library_pose(rig, pose_name), o);
  const GestureSkeleton s = gesture_skeleton(rig);
  Pose3dInput in;
  in.rig = &rig;
  in.skeleton = &s;
  in.scale = truth.fit.view.scale;
  in.forward = roles.forward;
  for (int n = 0; n < s.nodes(); ++n) in.embedding.push_back(truth.joints[s.node_joint[n]].head<2>());
  in.view = fitted_view ? fit_views(s, in.embedding, in.scale).front().rotation
                        : truth.fit.view.rotation;
  const Pose3d p = solve_pose_3d(in, options);
  double lo = 1e300, hi = -1e300;
  for (const Vec3& q : truth.joints) { lo = std::min(lo, q.y()); hi = std::max(hi, q.y()); }
  std::vector<Vec3> bind;
  for (const Vec3& q : rig::joint_positions(rig::bind_world_transforms(rig)))
    bind.push_back(truth.fit.view.to_drawing(q));
  LiftError e;
  e.lifted = eval::joint_error(p.positions, truth.joints, hi - lo).mean;
  e.bind = eval::joint_error(bind, truth.joints, hi - lo).mean;
  return e;
}

// The views where the drawing determines the pose up to the lift's own preference: limbs
// swinging in the image plane (side views of standing, walking and reaching; the front view
// of standing). E_v (eq. 5.7) pulls every bone toward the image plane, so even exact 2D
// joints leave a residual where the true bones point toward the viewer: measured
// 0.018-0.031 of the height on these eight cases with the true view, the same with the
// view fitted to the 2D torso; against 0.078-0.118 for the bind pose. Elsewhere the depth
// ambiguity dominates (front views of walking and crouching 0.09-0.16, three-quarter views
// 0.05-0.13, twisting above the bind pose); docs/design/gesture.md lists them.
TEST(Pose3dLift, RecoversLibraryPosesFromTheirExact2dJoints) {
  struct Case {
    const char* pose;
    double yaw, pitch;
  };
  for (const char* file : {"RiggedFigure.glb", "CesiumMan.glb"})
    for (const Case& c : {Case{"standing", 0, 5}, Case{"standing", 90, 0}, Case{"walking", 90, 0},
                          Case{"reaching", 90, 0}})
      for (bool fitted : {false, true}) {
        const LiftError e = lift(file, c.pose, c.yaw, c.pitch, fitted);
        const std::string what = std::string(file) + " " + c.pose + " yaw+" +
                                 std::to_string(static_cast<int>(c.yaw)) +
                                 (fitted ? " fitted view" : " true view");
        EXPECT_LT(e.lifted, 0.035) << what;
        EXPECT_LT(e.lifted, 0.4 * e.bind) << what;
      }
}

// A weaker foreshortening term and parallelism only between bones foreshortened alike let
// the exact 2D joints tilt bones out of the image plane: on the crouch seen from the front
// (thighs toward the viewer) and the twist seen from the side, measured 0.157 / 0.116 and
// 0.073 / 0.066 with the defaults, 0.081 / 0.066 and 0.023 / 0.025 with the weaker cues
// (RiggedFigure / CesiumMan). They stay off by default: on drawn embeddings they made the
// answers worse (docs/design/gesture.md, "3D solver").
TEST(Pose3dLift, WeakerForeshorteningLiftsForeshortenedBonesFromExact2d) {
  Pose3dOptions weak;
  weak.foreshortening_weight = 0.3;
  weak.parallel_max_gap = 0.1;
  struct Case {
    const char* pose;
    double yaw, pitch, bound;
  };
  for (const char* file : {"RiggedFigure.glb", "CesiumMan.glb"})
    for (const Case& c : {Case{"crouching", 0, 5, 0.09}, Case{"twisting", 90, 0, 0.03}}) {
      const double base = lift(file, c.pose, c.yaw, c.pitch, false).lifted;
      const double lifted = lift(file, c.pose, c.yaw, c.pitch, false, weak).lifted;
      const std::string what = std::string(file) + " " + c.pose;
      EXPECT_LT(lifted, c.bound) << what;
      EXPECT_LT(lifted, base - 0.03) << what;
    }
}

}  // namespace
}  // namespace sketchlift::gesture
