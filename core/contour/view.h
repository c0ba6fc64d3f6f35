// core/contour/view.h — orthographic views: yaw/pitch/roll -> rotation into the drawing frame,
// and fitting a model to a drawing height. Drawing frame (API.md): x right, y down,
// z depth away from the viewer; orthographic along +z.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/geometry/types.h"
#include "core/mesh/triangle_mesh.h"

namespace sketchlift::contour {

/// Camera angles in degrees around a model in glTF's frame (+Y up, front facing +Z).
/// (0,0,0) looks at the front: model +X -> drawing +x, +Y -> -y, +Z -> -z (toward viewer),
/// i.e. API.md's glTF mapping (x,y,z) -> (x,-y,-z).
///   yaw:   the camera orbits about model +Y toward model +X (yaw 90 shows the +X side);
///   pitch: the camera rises above the model, looking down (pitch 90 looks straight down);
///   roll:  the drawing turns clockwise on the page by this angle (about drawing +z).
/// Rotation = Rz(roll) * diag(1,-1,-1) * Rx(pitch) * Ry(-yaw).
struct ViewAngles {
  double yaw_deg = 0.0;
  double pitch_deg = 0.0;
  double roll_deg = 0.0;
};

/// The rotation taking model coordinates to drawing-frame directions for these angles.
Eigen::Matrix3d view_rotation(const ViewAngles& angles);

/// A similarity from model to drawing frame: d = scale * rotation * p + offset.
struct OrthoView {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  double scale = 1.0;   ///< drawing units per model unit (API.md camera.scale)
  Vec3 offset = Vec3::Zero();

  Vec3 to_drawing(const Vec3& p) const { return scale * (rotation * p) + offset; }
  /// The 4x4 matrix of to_drawing (API.md view_from_model).
  Eigen::Matrix4d matrix() const;
};

/// Fit options: the page is `height_px` tall and the model's projected vertical extent
/// fills it except for a margin of `margin * height_px` above and below.
struct FitOptions {
  double height_px = 512.0;  ///< SVG height (user units)
  double margin = 0.05;      ///< fraction of the height left free on every side
};

/// A fitted view and the page size it was fitted to.
struct FittedView {
  OrthoView view;
  double width = 0.0;   ///< projected width * scale + 2 margins
  double height = 0.0;  ///< = FitOptions::height_px
};

/// Scales and offsets `rotation` so the projection of `points` (the posed character's
/// vertices) spans [margin, height - margin] in y, starts at x = margin, and has its
/// nearest point at depth 0. Throws InvalidInput("/height") for a non-positive or
/// non-finite height or margin >= 0.5, and InvalidInput("/mesh") when the points have
/// no vertical extent in this view.
FittedView fit_view(const Eigen::Matrix3d& rotation, const std::vector<Vec3>& points,
                    const FitOptions& options = {});

/// Every vertex of `mesh` mapped by `view` (triangles kept; a similarity with positive
/// scale keeps the orientation).
TriangleMesh to_drawing(const TriangleMesh& mesh, const OrthoView& view);

}  // namespace sketchlift::contour
