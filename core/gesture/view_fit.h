// core/gesture/view_fit.h — the orthographic view of the character that a 2D embedding
// implies: the bind pose's torso (the joints that move rigidly together: branch joints, the
// root and their children) is fitted to its embedded locations over a grid of view angles,
// the in-plane roll by 2D Procrustes. Ours: the thesis starts its 3D solve from the bind
// pose without saying how it is turned to the view.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/gesture/gesture_skeleton.h"

namespace sketchlift::gesture {

struct ViewFitOptions {
  double yaw_step_degrees = 10.0;
  double max_pitch_degrees = 30.0;
  double pitch_step_degrees = 15.0;
};

struct ViewFit {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< model -> drawing directions
  double yaw_degrees = 0.0, pitch_degrees = 0.0, roll_degrees = 0.0;
  double error = 0.0;  ///< RMS distance of the fitted torso joints, drawing units
};

/// The torso nodes used by fit_views (at least 3 nodes; all nodes when the tree is smaller).
std::vector<int> torso_nodes(const GestureSkeleton& skeleton);

/// One best fit per yaw sample (over pitch and roll), best first. `embedding` holds the
/// drawing location of every node; `scale` is the camera scale. O(yaws * pitches * nodes).
std::vector<ViewFit> fit_views(const GestureSkeleton& skeleton, const std::vector<Vec2>& embedding,
                               double scale, const ViewFitOptions& options = {});

}  // namespace sketchlift::gesture
