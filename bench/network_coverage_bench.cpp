// bench/network_coverage_bench.cpp — whole networks as users send them (issue 11): every
// shared network of tests/data/networks posted as OBJ with no cycles, end to end through
// the api parser and quad::quadrangulate. Counters per network:
//   coverage     share of the input curve points within 0.5 % of the bbox diagonal of the mesh
//   t_junctions  stats.t_junctions of the response (core/mesh/mesh_checks.h)
//   cycles       found cycles; unsurfaced: those the layouter could not surface or that fold
//   left_out     traced faces cycle finding did not keep (listed in the response with a reason)
//   quads, watertight, layout_ms (interval assignment's stage time)
//   transitions  patches meshed as transition patches (core/quad/transition_patch.h)
//   min_sj       smallest scaled Jacobian of the mesh
// BM_Network runs the default pipeline (CBC interval assignment); BM_NetworkGreedyIntervals
// the same with the greedy alone, for comparison. BM_FindCyclesDensity/<name>/<k> times
// find_cycles alone on the network with k - 1 points inserted into every curve segment
// (k = 1, 10): the cost as the input grows, with counters points, cycles, left_out (traced
// faces not kept), closed_gaps and dangling.
// BM_NetworkCycles/<name>/<k>/threads:<t> surfaces the first k of the cycles find_cycles
// finds on boat, car and spaceship (those the full run surfaces, holes aside; less any that
// fold among the first k alone), given as explicit cycles, with QuadrangulateOptions::layout_threads = t: how the end-to-end time
// grows with the number of cycles (issue 11), in wall time ("Time") and the CPU time of all
// threads ("CPU"); counters cycles, quads, ms_per_cycle (wall) and cpu_ms_per_cycle (all
// threads), per run of the whole network divided by its cycles.
// Run: build/bench/network_coverage_bench --benchmark_counters_tabular=true (the deadline is
// 600 s wall: CPU time is the measure on a loaded machine)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "api/curves_request.h"
#include "core/deadline.h"
#include "core/errors.h"
#include "core/eval/curve_coverage.h"
#include "core/quad/find_cycles.h"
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
    result = quad::quadrangulate(request.network, request.options, Deadline(600.0));
    benchmark::DoNotOptimize(result.mesh.faces.size());
  }
  std::vector<Polyline3> curves;
  for (const quad::Curve& c : request.network.curves) curves.push_back(c.points);
  const eval::CurveCoverage cov = eval::curve_coverage(curves, result.mesh);
  state.counters["coverage"] = cov.share;
  state.counters["t_junctions"] = result.t_junctions;
  state.counters["cycles"] = static_cast<double>(result.cycles.size()) - result.left_out_faces;
  state.counters["unsurfaced"] = result.unsurfaced_cycles - result.left_out_faces;
  state.counters["left_out"] = result.left_out_faces;
  state.counters["quads"] = static_cast<double>(result.mesh.faces.size());
  state.counters["watertight"] = result.watertight ? 1 : 0;
  state.counters["transitions"] = result.transition_patches;
  state.counters["min_sj"] = result.min_scaled_jacobian;
  state.counters["layout_ms"] = layout_seconds * 1e3;
}

/// The network with every segment cut into k equal pieces (same curves, k x the points).
quad::CurveNetwork denser(const quad::CurveNetwork& network, int k) {
  quad::CurveNetwork out = network;
  for (quad::Curve& c : out.curves) {
    Polyline3 p;
    for (size_t i = 0; i + 1 < c.points.size(); ++i)
      for (int j = 0; j < k; ++j) p.push_back(c.points[i] + (c.points[i + 1] - c.points[i]) * (double(j) / k));
    p.push_back(c.points.back());
    c.points = std::move(p);
  }
  return out;
}

void run_find_cycles(benchmark::State& state, const std::string& path, int k) {
  const quad::CurveNetwork network =
      denser(api::parse_curves_obj(read_file(path), api::Limits{}).network, k);
  quad::CycleSearch search;
  for (auto _ : state) {
    search = quad::find_cycles(network, {}, Deadline(60.0));
    benchmark::DoNotOptimize(search.network.cycles.size());
  }
  double points = 0;
  for (const quad::Curve& c : network.curves) points += static_cast<double>(c.points.size());
  state.counters["points"] = points;
  state.counters["cycles"] = static_cast<double>(search.network.cycles.size());
  state.counters["left_out"] = static_cast<double>(search.left_out.size());
  state.counters["closed_gaps"] = search.closed_gaps;
  state.counters["overtraced"] = search.consolidated_runs;
  state.counters["overtrace_tol"] = search.overtrace_distance;
  state.counters["dangling"] = search.dropped_dangling;
}

/// The cycles of `path`'s network that find_cycles finds and the full run surfaces, in the
/// found order, as explicit cycles (faces with holes left out).
quad::CurveNetwork surfaced_cycles(const std::string& path) {
  const quad::CurveNetwork input = api::parse_curves_obj(read_file(path), api::Limits{}).network;
  const quad::CycleSearch search = quad::find_cycles(input, {}, Deadline(600.0));
  const quad::Quadrangulation full = quad::quadrangulate(input, {}, Deadline(600.0));
  std::vector<char> in_hole(search.network.cycles.size(), 0);
  for (const auto& h : search.network.holes)
    for (int c : h) in_hole[static_cast<size_t>(c)] = 1;
  quad::CurveNetwork out;
  out.curves = search.network.curves;
  for (size_t c = 0; c < search.network.cycles.size(); ++c)
    if (c < full.cycles.size() && full.cycles[c].surfaced && !in_hole[c]) out.cycles.push_back(search.network.cycles[c]);
  return out;
}

/// The first k cycles of `all`, less those that cannot be surfaced among these alone (a
/// requested cycle that folds is Unsolvable at "/cycles/<i>"; found among all, it was
/// dropped quietly). Untimed.
quad::CurveNetwork first_cycles(const quad::CurveNetwork& all, int k) {
  quad::CurveNetwork network = all;
  network.cycles.resize(std::min(network.cycles.size(), static_cast<size_t>(k)));
  for (;;) {
    try {
      quad::quadrangulate(network, {}, Deadline(600.0));
      return network;
    } catch (const Unsolvable& e) {
      const std::string prefix = "/cycles/";
      if (e.where().empty() || e.where()[0].pointer.rfind(prefix, 0) != 0) throw;
      const size_t c = std::stoul(e.where()[0].pointer.substr(prefix.size()));
      if (c >= network.cycles.size()) throw;
      network.cycles.erase(network.cycles.begin() + static_cast<std::ptrdiff_t>(c));
    }
  }
}

/// CPU time of every thread of the process so far.
double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void run_cycles(benchmark::State& state, const quad::CurveNetwork& all, int k, int threads) {
  const quad::CurveNetwork network = first_cycles(all, k);
  quad::QuadrangulateOptions options;
  options.layout_threads = threads;
  quad::Quadrangulation result;
  double wall = 0, cpu = 0;
  for (auto _ : state) {
    const auto w0 = std::chrono::steady_clock::now();
    const double c0 = process_cpu_seconds();
    result = quad::quadrangulate(network, options, Deadline(600.0));
    benchmark::DoNotOptimize(result.mesh.faces.size());
    cpu += process_cpu_seconds() - c0;
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  }
  const double cycles = static_cast<double>(network.cycles.size());
  state.counters["cycles"] = cycles;
  state.counters["quads"] = static_cast<double>(result.mesh.faces.size());
  state.counters["ms_per_cycle"] = benchmark::Counter(1e3 * wall / cycles, benchmark::Counter::kAvgIterations);
  state.counters["cpu_ms_per_cycle"] = benchmark::Counter(1e3 * cpu / cycles, benchmark::Counter::kAvgIterations);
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
    for (int k : {1, 10})
      benchmark::RegisterBenchmark(("BM_FindCyclesDensity/" + name + "/" + std::to_string(k)).c_str(),
                                   [path, k](benchmark::State& s) { run_find_cycles(s, path, k); })
          ->Unit(benchmark::kMillisecond)
          ->Iterations(2);
  }
  for (const char* name : {"boat", "car", "spaceship"}) {
    const std::string path = std::string(SKETCHLIFT_SHARED_DATA "/networks/") + name + ".obj";
    auto network = std::make_shared<quad::CurveNetwork>();
    for (int k : {1, 2, 4, 8, 16, 32, 64})
      for (int threads : {1, 2})
        benchmark::RegisterBenchmark(
            ("BM_NetworkCycles/" + std::string(name) + "/" + std::to_string(k) + "/threads:" + std::to_string(threads)).c_str(),
            [path, network, k, threads](benchmark::State& s) {
              // Cycle finding and the full run happen once, at the first of these that runs.
              if (network->curves.empty()) *network = surfaced_cycles(path);
              if (k / 2 >= static_cast<int>(network->cycles.size())) {
                s.SkipWithError("the smaller k has every cycle already");
                return;
              }
              run_cycles(s, *network, k, threads);
            })
            ->Unit(benchmark::kMillisecond)
            ->Iterations(2)
            ->UseRealTime()
            ->MeasureProcessCPUTime();
  }
  return 0;
}();

}  // namespace

BENCHMARK_MAIN();
