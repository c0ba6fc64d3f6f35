// core/contour/character_drawing.cpp
#include "core/contour/character_drawing.h"

#include "core/errors.h"

namespace sketchlift::contour {

CharacterDrawing draw_character(const rig::Rig& rig, const rig::Pose& pose,
                                const CharacterDrawingOptions& options,
                                const Deadline* deadline) {
  if (rig.meshes.empty()) throw InvalidInput("/meshes", "the rig has no skinned mesh to draw");
  CharacterDrawing out;
  out.posed = rig::apply_pose(rig, pose);
  out.mesh = rig::posed_mesh(rig, out.posed);
  out.fit = fit_view(view_rotation(options.view), out.mesh.vertices, options.fit);
  out.drawing = draw_contours(to_drawing(out.mesh, out.fit.view), options.contours, deadline);
  out.joints.reserve(out.posed.joint_positions.size());
  for (const Vec3& p : out.posed.joint_positions) out.joints.push_back(out.fit.view.to_drawing(p));
  return out;
}

}  // namespace sketchlift::contour
