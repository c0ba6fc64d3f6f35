// bench/quadrangulate_bench.cpp — per-cycle time of the general layouter (thesis 3.2) on a
// suite of closed curves, and its scaling with the number of boundary samples.
// Goal (task): median < 20 ms per cycle, every suite cycle < 1 s on one core.
#include <benchmark/benchmark.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "../tests/core/quad_test_shapes.h"
#include "core/quad/cycle_layout.h"

namespace {

using namespace sketchlift;
using namespace sketchlift::quad;

struct Case {
  std::string name;
  Polyline3 loop;
};

std::vector<Case> suite() {
  using test::polygon2;
  std::vector<Case> c;
  c.push_back({"square", polygon2({{0, 0}, {1, 0}, {1, 1}, {0, 1}})});
  c.push_back({"triangle", test::regular_polygon(3)});
  c.push_back({"pentagon", test::regular_polygon(5)});
  c.push_back({"hexagon", test::regular_polygon(6)});
  c.push_back({"rect_hexagon", polygon2({{0, 0}, {3, 0}, {3.4, 0.5}, {3, 1}, {0, 1}, {-0.4, 0.5}})});
  c.push_back({"L", polygon2({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}})});
  c.push_back({"U", polygon2({{0, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 1}, {1, 1}, {1, 2}, {0, 2}})});
  c.push_back({"T", polygon2({{0, 2}, {0, 1.5}, {0.75, 1.5}, {0.75, 0}, {1.25, 0}, {1.25, 1.5}, {2, 1.5}, {2, 2}})});
  c.push_back({"circle", test::circle(160)});
  c.push_back({"saddle", test::mapped_square([](double u, double v) { return Vec3(u, v, (u - 0.5) * (v - 0.5)); })});
  c.push_back({"sphere_piece", test::mapped_square([](double u, double v) {
                 const double th = (u - 0.5) * 1.2, ph = (v - 0.5) * 1.2;
                 return Vec3(std::sin(th) * std::cos(ph), std::sin(ph), std::cos(th) * std::cos(ph));
               })});
  return c;
}

/// One suite cycle with `options`; counters: the layout's patches, segments, irregular
/// vertices, smooth chord merges and flow-dislocation swaps.
void run_case(benchmark::State& state, const CycleLayoutOptions& options) {
  static const std::vector<Case> cases = suite();
  const Case& c = cases[static_cast<size_t>(state.range(0))];
  state.SetLabel(c.name);
  CycleLayout l;
  for (auto _ : state) {
    l = cycle_layout(c.loop, {}, options, Deadline::never());
    benchmark::DoNotOptimize(l.patches.size());
  }
  state.counters["patches"] = static_cast<double>(l.patches.size());
  state.counters["segments"] = l.segments();
  state.counters["irregular"] = l.irregular_vertices;
  state.counters["merges"] = l.merged_polychords;
  state.counters["swaps"] = l.dislocation_swaps;
}

void BM_CycleLayout(benchmark::State& state) { run_case(state, {}); }
BENCHMARK(BM_CycleLayout)->DenseRange(0, 10)->Unit(benchmark::kMillisecond);

/// The same without the two quad-layout steps of thesis 3.2.2 (smooth poly-chord merging,
/// flow-dislocation swaps), for comparison.
void BM_CycleLayoutWithoutMergeAndSwaps(benchmark::State& state) {
  CycleLayoutOptions o;
  o.merge.enabled = false;
  o.dislocation.enabled = false;
  run_case(state, o);
}
BENCHMARK(BM_CycleLayoutWithoutMergeAndSwaps)->DenseRange(0, 10)->Unit(benchmark::kMillisecond);

/// Pentagon with `range` samples per unit length of boundary.
void BM_CycleLayoutScaling(benchmark::State& state) {
  const Polyline3 loop = test::regular_polygon(5, 1.0 / static_cast<double>(state.range(0)));
  state.counters["samples"] = static_cast<double>(loop.size());
  for (auto _ : state) {
    CycleLayout l = cycle_layout(loop, {}, {}, Deadline::never());
    benchmark::DoNotOptimize(l.patches.size());
  }
}
BENCHMARK(BM_CycleLayoutScaling)->RangeMultiplier(2)->Range(10, 320)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
