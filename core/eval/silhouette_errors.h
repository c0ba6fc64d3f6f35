// core/eval/silhouette_errors.h — where two silhouettes disagree, by part: the pixels
// each labelled part of one mesh covers alone (the thesis 4.5.2 IoU, attributed to parts).
#pragma once
#include <vector>

#include "core/eval/silhouette_iou.h"

namespace sketchlift::eval {

/// One view of two labelled meshes, drawn as silhouette_iou draws them.
struct SilhouetteErrors {
  long intersection = 0;      ///< pixels both cover
  long union_pixels = 0;      ///< pixels either covers
  std::vector<long> only_a;   ///< per label: pixels a covers and b does not, by a's front-most triangle
  std::vector<long> only_b;   ///< per label: pixels b covers and a does not, by b's front-most triangle

  double iou() const;
  /// The IoU if the labels in `labels` had no error: their only_b pixels counted as shared
  /// and their only_a pixels removed. An upper bound on what fixing those parts gains.
  double iou_without_errors_of(const std::vector<int>& labels) const;
};

/// Per view of `options.views` (empty: default_novel_views()), the silhouettes of `a` and
/// `b` in the frame silhouette_iou uses, with each pixel that only one mesh covers credited
/// to the label of that mesh's front-most triangle there (smallest depth in the view).
/// `a_labels` and `b_labels` give one label in [0, labels) per triangle. Throws
/// InvalidInput for empty meshes, label arrays of the wrong size or labels out of range,
/// and the resolutions silhouette_iou rejects.
std::vector<SilhouetteErrors> silhouette_errors(const TriangleMesh& a, const std::vector<int>& a_labels,
                                                const TriangleMesh& b, const std::vector<int>& b_labels,
                                                int labels, const SilhouetteOptions& options = {});

}  // namespace sketchlift::eval
