// The pose-from-gesture ground-truth suite (thesis 5.8): every rig of tests/data/rigs
// posed (humanoids: core/rig/pose_library; the quadruped: a walking stance built from its
// mirror-symmetric legs), drawn by contour::draw_character as an SVG, read back like a
// request, posed by gesture::pose_from_gesture. Per case, as fractions of the character's
// drawn height: the mean per-joint 3D error after translation alignment and the 2D error,
// beside the error of returning the bind pose; time by stage; peak memory (max RSS).
// Run: build/bench/gesture_bench [--benchmark_filter=RiggedFigure]
//      SKETCHLIFT_GESTURE_KNOWN_SCALE=1 also passes the true camera.scale.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cmath>
#include <cstdlib>

#include "api/contour_render.h"
#include "api/svg_reader.h"
#include "bench/shared_rigs.h"
#include "core/deadline.h"
#include "core/eval/joint_error.h"
#include "core/gesture/pose_from_gesture.h"
#include "core/rig/forward_kinematics.h"
#include "core/rig/joint_roles.h"
#include "core/rig/pose_library.h"

namespace {

using namespace sketchlift;

struct ViewSpec {
  const char* name;
  double yaw_offset;  ///< degrees around the character from its front, toward its left
  double pitch;
};
constexpr ViewSpec kViews[] = {{"front", 0, 5}, {"three_quarter", 45, 10}, {"side", 90, 0}};

/// The quadruped's stance: each pair of mirror legs swings forward/back by 25 degrees about
/// the axis joining the pair's hips, the tail and neck stay; built from structure only.
rig::Pose quadruped_stance(const rig::Rig& rig) {
  const gesture::GestureSkeleton s = gesture::gesture_skeleton(rig);
  rig::Pose pose;
  for (const auto& group : s.symmetric_groups) {
    const int a = s.node_joint[group[0].first], b = s.node_joint[group[0].second];
    const Vec3 axis = s.bind[a] - s.bind[b];
    if (axis.norm() < 1e-9 || s.node_children[group[0].first].empty()) continue;
    pose.rotations.push_back({a, rig::RotationFrame::World, rig::axis_angle(axis, 25 * M_PI / 180)});
    pose.rotations.push_back({b, rig::RotationFrame::World, rig::axis_angle(axis, -25 * M_PI / 180)});
  }
  return pose;
}

double front_yaw(const rig::Rig& rig) {
  try {
    const rig::JointRoles r = rig::find_joint_roles(rig);
    return std::atan2(r.forward.x(), r.forward.z()) * 180.0 / M_PI;
  } catch (const Error&) {
    return 0.0;  // glTF: the front faces +Z
  }
}

std::vector<Vec3> flat(std::vector<Vec3> p) {
  for (Vec3& q : p) q.z() = 0;
  return p;
}

void run_case(benchmark::State& state, const std::string& file, const std::string& pose_name,
              int view_index);

void BM_Gesture(benchmark::State& state, const std::string& file, const std::string& pose_name,
                int view_index) {
  try {
    run_case(state, file, pose_name, view_index);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
  }
}

void run_case(benchmark::State& state, const std::string& file, const std::string& pose_name,
              int view_index) {
  const rig::Rig rig = bench::shared_rig(file);
  const rig::Pose pose = pose_name == "stance" ? quadruped_stance(rig) : rig::library_pose(rig, pose_name);
  const ViewSpec& view = kViews[view_index];
  contour::CharacterDrawingOptions o;
  o.view = {front_yaw(rig) + view.yaw_offset, view.pitch, 0};
  o.fit.height_px = 600;
  o.contours.chains.min_length = 2.0;
  o.contours.chains.smoothing_iterations = 1;
  const contour::CharacterDrawing truth = contour::draw_character(rig, pose, o);
  const api::ContourRender render = api::render_contours(rig, pose, o);
  const Drawing drawing = api::read_svg(render.svg, {}, api::Limits{});

  gesture::PoseFromGestureOptions options;
  if (std::getenv("SKETCHLIFT_GESTURE_KNOWN_SCALE")) options.scale = truth.fit.view.scale;
  gesture::PoseFromGesture result;
  for (auto _ : state) {
    result = gesture::pose_from_gesture(rig, drawing, options, Deadline(60));
    benchmark::DoNotOptimize(result);
  }
  const std::vector<Vec3>& answer = result.candidates.front().pose.positions;
  double lo = 1e300, hi = -1e300;
  for (const Vec3& p : truth.joints) { lo = std::min(lo, p.y()); hi = std::max(hi, p.y()); }
  const double height = hi - lo;
  std::vector<Vec3> bind;
  for (const Vec3& p : rig::joint_positions(rig::bind_world_transforms(rig)))
    bind.push_back(truth.fit.view.to_drawing(p));
  state.counters["err3d"] = eval::joint_error(answer, truth.joints, height).mean;
  state.counters["err2d"] = eval::joint_error(flat(answer), flat(truth.joints), height).mean;
  state.counters["bind3d"] = eval::joint_error(bind, truth.joints, height).mean;
  state.counters["bind2d"] = eval::joint_error(flat(bind), flat(truth.joints), height).mean;
  state.counters["coverage"] = result.candidates.front().embedding.coverage;
  state.counters["scale_ratio"] = result.scale / truth.fit.view.scale;
  state.counters["joints"] = static_cast<double>(rig.joints.size());
  for (const auto& [stage, seconds] : result.stage_seconds)
    state.counters["ms_" + stage] = seconds * 1000.0;
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["peak_rss_mb"] = usage.ru_maxrss / 1024.0;
}

const bool registered = [] {
  struct RigSpec {
    const char* file;
    bool humanoid;
  };
  for (const RigSpec& r : {RigSpec{"RiggedFigure.glb", true}, RigSpec{"CesiumMan.glb", true},
                           RigSpec{"RobotExpressive.glb", true}, RigSpec{"Fox.glb", false}}) {
    const std::vector<std::string> poses =
        r.humanoid ? rig::pose_library_names() : std::vector<std::string>{"stance"};
    for (const std::string& pose : poses)
      for (int v = 0; v < 3; ++v)
        benchmark::RegisterBenchmark(
            (std::string("Gesture/") + r.file + "/" + pose + "/" + kViews[v].name).c_str(),
            [file = std::string(r.file), pose, v](benchmark::State& s) { BM_Gesture(s, file, pose, v); })
            ->Unit(benchmark::kMillisecond)
            ->Iterations(1);
  }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
