// core/eval/silhouette_iou.h — silhouette agreement of two meshes over novel views
// (the "alternate view" comparison of thesis 4.5.2), by rasterisation.
#pragma once
#include <cstdint>
#include <vector>

#include "core/contour/view.h"
#include "core/mesh/triangle_mesh.h"

namespace sketchlift::eval {

struct SilhouetteOptions {
  int resolution = 256;  ///< pixels along the longer side of the two silhouettes' union box
  /// Views (contour/view.h angles). Empty: default_novel_views().
  std::vector<contour::ViewAngles> views;
};

/// Eight yaws (0, 45, ..., 315) at pitch 15, plus (30, 60) from above and (210, -45) from
/// below: 10 views around the character.
std::vector<contour::ViewAngles> default_novel_views();

/// A binary image, row-major, `width` x `height`; 1 where some triangle covers the pixel
/// centre.
struct Mask {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;
};

/// Covers pixel (i, j) (centre (i+0.5, j+0.5) in the given x, y units) by every triangle of
/// `mesh` projected with `view` (depth ignored). Orientation-independent.
Mask rasterize_silhouette(const TriangleMesh& mesh, const contour::OrthoView& view, int width,
                          int height);

/// The drawing frame of one view shared by two meshes: one scale and offset fitted to the
/// union of their projections, `resolution` pixels along its longer side plus a 2-pixel
/// margin. Throws InvalidInput for non-finite vertices.
struct SilhouetteFrame {
  contour::OrthoView view;
  int width = 0, height = 0;
};
SilhouetteFrame silhouette_frame(const TriangleMesh& a, const TriangleMesh& b,
                                 const contour::ViewAngles& angles, int resolution);

struct SilhouetteIoU {
  double mean = 0.0;            ///< mean over the views
  double min = 0.0;             ///< worst view
  std::vector<double> per_view; ///< |A and B| / |A or B| per view
};

/// Intersection-over-union of the silhouettes of `a` and `b` in each view; both are drawn
/// with one shared scale and offset per view (fitted to the union of their projections).
/// Throws InvalidInput for empty meshes or resolution < 8 or > 4096.
SilhouetteIoU silhouette_iou(const TriangleMesh& a, const TriangleMesh& b,
                             const SilhouetteOptions& options = {});

}  // namespace sketchlift::eval
