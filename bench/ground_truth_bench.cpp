// The ground-truth suite (thesis 4.5.2 / 5.8): every humanoid rig of tests/data/rigs in
// every library pose (core/rig/pose_library.h) seen from the front, three-quarter and side,
// generated at run time: the contour drawing (SVG), the skeleton in the drawing frame (the
// build-canvas input and the pose-from-gesture answer) and the pose itself.
// Run: build/bench/ground_truth_bench            (times the generation, reports counters)
//      SKETCHLIFT_GROUND_TRUTH_OUT=dir build/bench/ground_truth_bench --benchmark_filter=.
//        also writes dir/<rig>_<pose>_<view>.svg and .json.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "api/contour_render.h"
#include "bench/shared_rigs.h"
#include "bench/suite_views.h"
#include "core/eval/joint_error.h"
#include "core/rig/joint_roles.h"
#include "core/rig/pose_library.h"

namespace {

using namespace sketchlift;

using bench::front_yaw;
using bench::kViews;
using bench::ViewSpec;

void BM_GroundTruth(benchmark::State& state, const std::string& file, const std::string& pose_name,
                    int view_index) {
  const rig::Rig rig = bench::shared_rig(file);
  const rig::JointRoles roles = rig::find_joint_roles(rig);
  const rig::Pose pose = rig::library_pose(rig, pose_name);
  const ViewSpec& view = kViews[view_index];
  contour::CharacterDrawingOptions o;
  o.view = {front_yaw(roles) + view.yaw_offset, view.pitch, 0};
  o.fit.height_px = 600;
  o.contours.chains.min_length = 2.0;
  o.contours.chains.smoothing_iterations = 1;
  api::ContourRender r;
  for (auto _ : state) {
    r = api::render_contours(rig, pose, o);
    benchmark::DoNotOptimize(r);
  }
  // Sanity numbers of the answer: how far the posed joints moved from the bind pose
  // (the error a "no-op" pose-from-gesture would make), as a fraction of character height.
  const rig::PosedRig posed = rig::apply_pose(rig, pose);
  const rig::PosedRig bind = rig::bind_pose(rig);
  const double height = eval::character_height(bind.joint_positions, roles.up);
  state.counters["bind_pose_joint_error"] =
      eval::joint_error(bind.joint_positions, posed.joint_positions, height).mean;
  state.counters["paths"] = static_cast<double>(std::count(r.svg.begin(), r.svg.end(), '<') - 4);
  if (const char* dir = std::getenv("SKETCHLIFT_GROUND_TRUTH_OUT")) {
    std::filesystem::create_directories(dir);
    const std::string stem = std::string(dir) + "/" +
                             std::filesystem::path(file).stem().string() + "_" + pose_name + "_" +
                             view.name;
    std::ofstream(stem + ".svg") << r.svg;
    std::ofstream(stem + ".json") << r.json.dump(2) << "\n";
  }
}

const bool registered = [] {
  for (const char* file : {"RiggedFigure.glb", "CesiumMan.glb"})
    for (const std::string& pose : rig::pose_library_names())
      for (int v = 0; v < 3; ++v)
        benchmark::RegisterBenchmark(
            (std::string("GroundTruth/") + file + "/" + pose + "/" + kViews[v].name).c_str(),
            [file, pose, v](benchmark::State& s) { BM_GroundTruth(s, file, pose, v); })
            ->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
