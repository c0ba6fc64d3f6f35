// bench/quad_vs_fair_bench.cpp — our design-driven quadrangulation (thesis 3.2) against CGAL's
// fair hole filling (the baseline of thesis 2.3, Fig. 2.4) on boundaries cut from surfaces of
// known shape (tests/core/quad_test_shapes.h: known_surfaces x 3..8 sides).
//
// Per case, as benchmark counters (distances are fractions of the boundary's bounding-box
// diagonal, from surface samples of the fill to the known surface):
//   ours_mean/ours_max  cycle_layout + mesh_cycle_layout, quads split along one diagonal
//   fair_mean/fair_max  CGAL triangulate_refine_and_fair_hole, fairing_continuity 1 (Fig. 2.4c)
//   lap_mean/lap_max    the same with fairing_continuity 0, Laplacian diffusion (Fig. 2.4b)
//   ours_ms/fair_ms/lap_ms  wall time of each fill (mean over the iterations)
// Samples: every mesh vertex plus 20000 area-uniform points (core/eval/mesh_distance.h); the
// known surface is a 240x240-quad triangulation of its whole unit parameter square. A
// markdown table of the same numbers is printed after the benchmark output.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "../tests/core/quad_test_shapes.h"
#include "core/errors.h"
#include "core/eval/fair_hole_filling.h"
#include "core/eval/mesh_distance.h"
#include "core/quad/cycle_layout.h"

namespace {

using namespace sketchlift;
using Clock = std::chrono::steady_clock;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Distance {
  double mean = kNaN, max = kNaN;
};

struct Row {
  std::string surface;
  int sides = 0;
  int boundary_points = 0;
  Distance ours, fair, lap;
  double ours_ms = kNaN, fair_ms = kNaN, lap_ms = kNaN;
  std::string note;
};

std::vector<Row>& rows() {
  static std::vector<Row> r;
  return r;
}

/// The known surface over its whole parameter square, as a fine triangle mesh.
TriangleMesh reference_mesh(const quad::test::KnownSurface& s, int n = 240) {
  TriangleMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.vertices.push_back(s.f(double(i) / n, double(j) / n));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      m.triangles.emplace_back(a, b, c);
      m.triangles.emplace_back(a, c, d);
    }
  return m;
}

TriangleMesh triangulated(const PolyMesh& p) {
  TriangleMesh m;
  m.vertices = p.vertices;
  for (const auto& f : p.faces)
    for (size_t k = 1; k + 1 < f.size(); ++k) m.triangles.emplace_back(f[0], f[k], f[k + 1]);
  return m;
}

double diagonal(const Polyline3& loop) {
  Vec3 lo = loop.front(), hi = lo;
  for (const Vec3& p : loop) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

double mean_edge(const Polyline3& loop) {
  double total = 0;
  for (size_t k = 0; k < loop.size(); ++k) total += (loop[(k + 1) % loop.size()] - loop[k]).norm();
  return total / static_cast<double>(loop.size());
}

/// One-sided distance fill -> known surface, over the boundary diagonal.
Distance distance(const TriangleMesh& fill, const TriangleMesh& reference, double boundary_diagonal) {
  const eval::MeshDistance d = eval::mesh_distance(fill, reference);
  return {d.mean_a_to_b * d.diagonal / boundary_diagonal, d.max_a_to_b * d.diagonal / boundary_diagonal};
}

TriangleMesh ours(const Polyline3& loop) {
  const quad::CycleLayout l = quad::cycle_layout(loop, {}, {}, Deadline::never());
  return triangulated(quad::mesh_cycle_layout(l, quad::chord_intervals(l, mean_edge(loop))));
}

TriangleMesh fair(const Polyline3& loop, unsigned continuity) {
  eval::FairHoleFillingOptions o;
  o.fairing_continuity = continuity;
  return eval::fair_hole_filling(loop, o).mesh;
}

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

void run_case(benchmark::State& state, const quad::test::KnownSurface& surface, int sides,
              const TriangleMesh* reference) {
  const Polyline3 loop = quad::test::known_surface_cycle(surface, sides);
  const double diag = diagonal(loop);
  Row row;
  row.surface = surface.name;
  row.sides = sides;
  row.boundary_points = static_cast<int>(loop.size());
  bool ours_ok = true, fair_ok = true, lap_ok = true;
  try {
    row.ours = distance(ours(loop), *reference, diag);
  } catch (const Error& e) {
    ours_ok = false;
    row.note += std::string("ours: ") + e.kind() + " (" + e.what() + ") ";
  }
  try {
    row.fair = distance(fair(loop, 1), *reference, diag);
  } catch (const Error& e) {
    fair_ok = false;
    row.note += std::string("fair: ") + e.kind() + " (" + e.what() + ") ";
  }
  try {
    row.lap = distance(fair(loop, 0), *reference, diag);
  } catch (const Error& e) {
    lap_ok = false;
    row.note += std::string("lap: ") + e.kind() + " (" + e.what() + ") ";
  }
  double t_ours = 0, t_fair = 0, t_lap = 0;
  for (auto _ : state) {
    Clock::time_point t0 = Clock::now();
    if (ours_ok) benchmark::DoNotOptimize(ours(loop).triangles.size());
    t_ours += ms_since(t0);
    t0 = Clock::now();
    if (fair_ok) benchmark::DoNotOptimize(fair(loop, 1).triangles.size());
    t_fair += ms_since(t0);
    t0 = Clock::now();
    if (lap_ok) benchmark::DoNotOptimize(fair(loop, 0).triangles.size());
    t_lap += ms_since(t0);
  }
  const double n = static_cast<double>(state.iterations());
  if (ours_ok) row.ours_ms = t_ours / n;
  if (fair_ok) row.fair_ms = t_fair / n;
  if (lap_ok) row.lap_ms = t_lap / n;
  state.counters["ours_mean"] = row.ours.mean;
  state.counters["ours_max"] = row.ours.max;
  state.counters["fair_mean"] = row.fair.mean;
  state.counters["fair_max"] = row.fair.max;
  state.counters["lap_mean"] = row.lap.mean;
  state.counters["lap_max"] = row.lap.max;
  state.counters["ours_ms"] = row.ours_ms;
  state.counters["fair_ms"] = row.fair_ms;
  state.counters["lap_ms"] = row.lap_ms;
  if (!row.note.empty()) state.SetLabel(row.note);
  rows().push_back(row);
}

void print_table() {
  std::printf("\n| surface | sides | boundary pts | ours mean | ours max | fair mean | fair max |"
              " lap mean | lap max | ours ms | fair ms | lap ms | closest (mean) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::map<std::string, int> wins;
  for (const Row& r : rows()) {
    // Closest of the three by mean distance (a failed method does not compete).
    const char* closer = "-";
    double best = std::numeric_limits<double>::infinity();
    for (const auto& [name, d] : {std::pair{"ours", r.ours.mean}, {"fair", r.fair.mean}, {"lap", r.lap.mean}})
      if (!std::isnan(d) && d < best) {
        best = d;
        closer = name;
      }
    ++wins[closer];
    std::printf("| %s | %d | %d | %.2e | %.2e | %.2e | %.2e | %.2e | %.2e | %.1f | %.1f | %.1f | %s |%s%s\n",
                r.surface.c_str(), r.sides, r.boundary_points, r.ours.mean, r.ours.max,
                r.fair.mean, r.fair.max, r.lap.mean, r.lap.max, r.ours_ms, r.fair_ms, r.lap_ms,
                closer, r.note.empty() ? "" : " ", r.note.c_str());
  }
  std::printf("\nclosest by mean distance: ours %d, fair (continuity 1) %d, lap (continuity 0) %d"
              " of %zu cases\n", wins["ours"], wins["fair"], wins["lap"], rows().size());
}

}  // namespace

int main(int argc, char** argv) {
  static const std::vector<quad::test::KnownSurface> surfaces = quad::test::known_surfaces();
  static std::map<std::string, TriangleMesh> references;
  for (const auto& s : surfaces) references[s.name] = reference_mesh(s);
  for (const auto& s : surfaces)
    for (int sides = 3; sides <= 8; ++sides) {
      const TriangleMesh* ref = &references[s.name];
      benchmark::RegisterBenchmark(
          (std::string("quad_vs_fair/") + s.name + "/" + std::to_string(sides)).c_str(),
          [&s, sides, ref](benchmark::State& st) { run_case(st, s, sides, ref); })
          ->Iterations(3)
          ->Unit(benchmark::kMillisecond);
    }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  print_table();
  return 0;
}
