// Contour rendering speed: a ~10,000-triangle character (CesiumMan, 4,672 triangles, with
// every triangle split in three at its centroid: 14,016) and an icosphere of 20,480.
// Run: build/bench/render_contours_bench
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

#include "bench/shared_rigs.h"
#include "core/contour/character_drawing.h"
#include "core/contour/contour_drawing.h"
#include "core/contour/view.h"
#include "core/rig/pose_library.h"

namespace {

using namespace sketchlift;

/// Splits each triangle at its centroid (same surface, 3x the triangles, same skin).
rig::Rig refined(rig::Rig rig) {
  for (auto& m : rig.meshes) {
    std::vector<Eigen::Vector3i> tris;
    for (const auto& t : m.triangles) {
      const int c = static_cast<int>(m.positions.size());
      m.positions.push_back((m.positions[t[0]] + m.positions[t[1]] + m.positions[t[2]]) / 3.0);
      m.joints.push_back(m.joints[t[0]]);
      m.weights.push_back(m.weights[t[0]]);
      tris.emplace_back(t[0], t[1], c);
      tris.emplace_back(t[1], t[2], c);
      tris.emplace_back(t[2], t[0], c);
    }
    m.triangles = std::move(tris);
  }
  return rig;
}

void BM_DrawCharacter(benchmark::State& state) {
  static const rig::Rig rig = refined(bench::shared_rig("CesiumMan.glb"));
  const rig::Pose pose = rig::library_pose(rig, "walking");
  contour::CharacterDrawingOptions o;
  o.view = {60, 10, 0};
  o.fit.height_px = 1000;
  o.contours.chains.min_length = 2.0;
  size_t triangles = 0, polylines = 0;
  for (auto _ : state) {
    const contour::CharacterDrawing d = contour::draw_character(rig, pose, o);
    triangles = d.mesh.triangles.size();
    polylines = d.drawing.polylines.size();
    benchmark::DoNotOptimize(d);
  }
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["polylines"] = static_cast<double>(polylines);
}
BENCHMARK(BM_DrawCharacter)->Unit(benchmark::kMillisecond);

void BM_DrawSphere(benchmark::State& state) {
  // icosphere 4 subdivisions twice over: 20 * 4^5 = 20,480 triangles
  TriangleMesh m;
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  m.vertices = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int s = 0; s < 5; ++s) {
    std::vector<Eigen::Vector3i> g;
    for (const auto& f : m.triangles) {
      int mid[3];
      for (int k = 0; k < 3; ++k) {
        m.vertices.push_back((m.vertices[f[k]] + m.vertices[f[(k + 1) % 3]]).normalized());
        mid[k] = static_cast<int>(m.vertices.size()) - 1;
      }
      g.emplace_back(f[0], mid[0], mid[2]);
      g.emplace_back(f[1], mid[1], mid[0]);
      g.emplace_back(f[2], mid[2], mid[1]);
      g.emplace_back(mid[0], mid[1], mid[2]);
    }
    m.triangles = std::move(g);
  }
  contour::OrthoView v;
  v.rotation = contour::view_rotation({20, 30, 0});
  v.scale = 400;
  const TriangleMesh d = contour::to_drawing(m, v);  // unwelded midpoints: weld does the work
  for (auto _ : state) benchmark::DoNotOptimize(contour::draw_contours(d));
  state.counters["triangles"] = static_cast<double>(m.triangles.size());
}
BENCHMARK(BM_DrawSphere)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
