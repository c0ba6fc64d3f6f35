// core/gesture/contour_samples.h — the drawing discretized for the embedding (thesis 5.4):
// every stroke sampled every epsilon (2% of the bounding box), strokes joined into bridged
// contours by Gestalt continuity (18 degrees, all four end configurations) and oriented
// consistently along each bridged contour so that "the same side" means the same thing.
#pragma once
#include <vector>

#include "core/geometry/types.h"
#include "core/sketch/drawing.h"

namespace sketchlift::gesture {

struct ContourSampleOptions {
  double epsilon_fraction = 0.02;  ///< epsilon = this * bbox diagonal (thesis 5.4: 2% of the bbox)
  double gestalt_degrees = 18.0;   ///< thesis 5.4 / [55]
  /// Strokes whose ends lie within this * epsilon of each other belong to one chain (see
  /// ContourSample::chain); 0 = chains are the bridged contours. Ours: an outline drawn in
  /// one stroke by hand arrives split at every junction when rendered or traced.
  double touch_fraction = 0.5;
};

struct ContourSample {
  Vec2 point = Vec2::Zero();
  Vec2 normal = Vec2::UnitY();  ///< unit, to the left of the contour's orientation
  int stroke = -1;
  double s = 0.0;               ///< arc length on the stroke
  int contour = -1;             ///< bridged contour id (smallest stroke index in it)
  /// Bridged contours joined where their strokes' ends touch (a drawn outline split at a
  /// junction): the "same contour" of the consistency cost C_c. Sides are only consistent
  /// within `contour`, so the orientation constraint keeps using that.
  int chain = -1;
};

struct ContourSamples {
  double epsilon = 0.0;
  double diagonal = 0.0;            ///< bbox diagonal of the drawing
  Rect2 bbox;
  std::vector<ContourSample> samples;
  std::vector<Vec2> points;         ///< samples[i].point, for spatial grids
  std::vector<std::vector<int>> stroke_samples;  ///< sample indices per stroke, in arc order
  std::vector<double> stroke_length;
  std::vector<bool> closed;
  std::vector<int> stroke_contour;  ///< bridged contour of each stroke
  std::vector<int> stroke_chain;    ///< chain of each stroke (ContourSample::chain)
  int bridges = 0;                  ///< Gestalt bridges found

  /// Arc length between two samples of the same stroke (the shorter way round when closed).
  double arc_between(int a, int b) const;
};

/// Samples `drawing` (at least one stroke). O(points + strokes^2) (the bridge test).
ContourSamples contour_samples(const Drawing& drawing, const ContourSampleOptions& options = {});

}  // namespace sketchlift::gesture
