// core/quad/quadrangulate.h — surface a network of closed 3D design curves with quads.
#pragma once
#include <functional>
#include <string_view>

#include "core/deadline.h"
#include "core/quad/curve_network.h"
#include "core/quad/quadrangulation.h"

namespace sketchlift::quad {

struct QuadrangulateOptions {
  /// Target quad edge length; <= 0 means 1/50 of the network's bounding-box diagonal (API.md).
  double edge_length = 0;
  /// Called once per stage ("cycles", "segmentation", "layout", "meshing") with its wall time.
  std::function<void(std::string_view stage, double seconds)> on_stage;
};

/// Quadrangulates every cycle of `network` (cycles are found first when the list is empty)
/// and welds the patches into one mesh: a vertex on a shared curve appears once.
/// Thesis chapter 3. Throws InvalidInput (pointer into the request) for unusable geometry,
/// Unsolvable for a cycle the method cannot surface, DeadlineExceeded when time runs out.
Quadrangulation quadrangulate(const CurveNetwork& network, const QuadrangulateOptions& options,
                              const Deadline& deadline);

}  // namespace sketchlift::quad
