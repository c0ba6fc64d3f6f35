// core/contour/character_drawing.h — a posed rig drawn as contours in a fitted orthographic
// view, with its joints in the same drawing frame: the ground-truth input of thesis 5.8
// (projected occlusion contours of a posed model) together with the answer.
#pragma once
#include <vector>

#include "core/contour/contour_drawing.h"
#include "core/contour/view.h"
#include "core/rig/pose.h"

namespace sketchlift {
class Deadline;
}

namespace sketchlift::contour {

struct CharacterDrawingOptions {
  ViewAngles view;                 ///< camera angles (view.h)
  FitOptions fit;                  ///< page height and margin: the posed mesh fills the height
  ContourDrawingOptions contours;  ///< weld, visibility, chaining, smoothing, fragment filter
};

struct CharacterDrawing {
  FittedView fit;                 ///< model (rig world) -> drawing frame, page size
  ContourDrawing drawing;         ///< polylines in the drawing frame
  rig::PosedRig posed;            ///< the rig in the pose (world frame)
  TriangleMesh mesh;              ///< the posed, skinned mesh (world frame)
  std::vector<Vec3> joints;       ///< posed joint positions in the drawing frame
};

/// Poses `rig`, skins it, fits the view to the posed mesh (FitOptions) and draws its
/// contours. Throws InvalidInput for a rig without meshes (pointer "/meshes").
CharacterDrawing draw_character(const rig::Rig& rig, const rig::Pose& pose,
                                const CharacterDrawingOptions& options = {},
                                const Deadline* deadline = nullptr);

}  // namespace sketchlift::contour
