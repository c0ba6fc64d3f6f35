// bench/network_coverage_bench.cpp — whole networks as users send them (issue 11): every
// shared network of tests/data/networks posted as OBJ with no cycles, end to end through
// the api parser and quad::quadrangulate. Counters per network:
//   coverage     share of the input curve points within 0.5 % of the bbox diagonal of the mesh
//   t_junctions  stats.t_junctions of the response (core/mesh/mesh_checks.h)
//   cycles, unsurfaced, quads, watertight, layout_ms (interval assignment's stage time)
// BM_Network runs the default pipeline (CBC interval assignment); BM_NetworkGreedyIntervals
// the same with the greedy alone, for comparison.
// Run: build/bench/network_coverage_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "api/curves_request.h"
#include "core/deadline.h"
#include "core/eval/curve_coverage.h"
#include "core/quad/quadrangulate.h"

namespace {

using namespace sketchlift;

std::vector<std::string> network_files() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(SKETCHLIFT_SHARED_DATA "/networks"))
    if (e.path().extension() == ".obj") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void run_network(benchmark::State& state, const std::string& path, bool use_solver) {
  api::CurvesRequest request = api::parse_curves_obj(read_file(path), api::Limits{});
  request.options.intervals.use_solver = use_solver;
  double layout_seconds = 0;
  request.options.on_stage = [&](std::string_view stage, double seconds) {
    if (stage == "layout") layout_seconds = seconds;
  };
  quad::Quadrangulation result;
  for (auto _ : state) {
    result = quad::quadrangulate(request.network, request.options, Deadline(30.0));
    benchmark::DoNotOptimize(result.mesh.faces.size());
  }
  std::vector<Polyline3> curves;
  for (const quad::Curve& c : request.network.curves) curves.push_back(c.points);
  const eval::CurveCoverage cov = eval::curve_coverage(curves, result.mesh);
  state.counters["coverage"] = cov.share;
  state.counters["t_junctions"] = result.t_junctions;
  state.counters["cycles"] = static_cast<double>(result.cycles.size());
  state.counters["unsurfaced"] = result.unsurfaced_cycles;
  state.counters["quads"] = static_cast<double>(result.mesh.faces.size());
  state.counters["watertight"] = result.watertight ? 1 : 0;
  state.counters["layout_ms"] = layout_seconds * 1e3;
}

const int registered = [] {
  for (const std::string& path : network_files()) {
    const std::string name = std::filesystem::path(path).stem().string();
    benchmark::RegisterBenchmark(("BM_Network/" + name).c_str(),
                                 [path](benchmark::State& s) { run_network(s, path, true); })
        ->Unit(benchmark::kMillisecond)
        ->Iterations(3);
    benchmark::RegisterBenchmark(("BM_NetworkGreedyIntervals/" + name).c_str(),
                                 [path](benchmark::State& s) { run_network(s, path, false); })
        ->Unit(benchmark::kMillisecond)
        ->Iterations(3);
  }
  return 0;
}();

}  // namespace

BENCHMARK_MAIN();
