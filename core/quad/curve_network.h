// core/quad/curve_network.h — the input of quadrangulation: 3D curves and cycles over them.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "core/geometry/types.h"

namespace sketchlift::quad {

/// One design curve: a polyline of >= 2 points. Closed when first and last points coincide.
struct Curve {
  std::string id;
  Polyline3 points;
};

/// One step of a cycle: curve index into CurveNetwork::curves, walked backwards if `reversed`.
struct CurveRef {
  int curve = -1;
  bool reversed = false;
};

/// A closed loop of curves, consecutive ones meeting end to end.
using Cycle = std::vector<CurveRef>;

/// Curves plus the cycles to surface. Empty `cycles` means "find them" (quad/find_cycles.h).
struct CurveNetwork {
  std::vector<Curve> curves;
  std::vector<Cycle> cycles;
  /// Faces with holes (thesis 3.4): {outer cycle, hole cycle} index pairs into `cycles`.
  /// The outer cycle is surfaced with every hole listed for it (core/quad/interior_loops.h);
  /// a hole cycle is a boundary only and is not surfaced on its own (list its curves again
  /// as another cycle to fill it). Needs explicit `cycles`.
  std::vector<std::array<int, 2>> holes;
};

}  // namespace sketchlift::quad
