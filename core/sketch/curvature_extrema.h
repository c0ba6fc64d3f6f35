// core/sketch/curvature_extrema.h — local extrema of a stroke's turning (discrete curvature):
// where segment boundaries slide to (thesis 4.3, Fig. 4.7 f) and where candidate joint
// positions consolidate (5.5.1).
#pragma once
#include <vector>

#include "core/geometry/types.h"

namespace sketchlift::sketch {

struct CurvatureOptions {
  /// Turning is measured between the chords over +- this arc length; 0 means 1% of the
  /// stroke's bounding-box diagonal. Ours.
  double window = 0.0;
  /// Extrema turning less than this (degrees, over the window) are left out. Ours.
  double min_turn_degrees = 10.0;
};

struct CurvatureExtremum {
  double s = 0.0;          ///< arc length along the stroke
  int vertex = 0;          ///< nearest stroke vertex
  double turn = 0.0;       ///< signed turning over the window, radians (sign as geometry::turning_angle)
};

/// Signed turning at every vertex of `stroke` over +-window of arc length.
std::vector<double> turning(const Polyline2& stroke, bool closed, double window);

/// Vertices where |turning| is a local maximum (over +-window) of at least min_turn_degrees,
/// sorted by s.
std::vector<CurvatureExtremum> curvature_extrema(const Polyline2& stroke, bool closed,
                                                 const CurvatureOptions& options = {});

}  // namespace sketchlift::sketch
