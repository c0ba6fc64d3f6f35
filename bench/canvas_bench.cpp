// The build-canvas ground-truth suite (thesis 4.5.2): every humanoid rig of
// tests/data/rigs in every library pose (core/rig/pose_library.h), drawn from the front
// with contour::draw_character (through its SVG, as `sketchlift render-contours` writes
// it); the canvas built from that drawing and the projected skeleton is compared with the
// posed, skinned true mesh: silhouette IoU in the input view and after 30, 60 and 90 degree
// turns about the vertical, and Chamfer distance (fraction of the true mesh's bbox
// diagonal); beside a baseline of constant-radius capsules around the bones. Counters also
// give the time of each stage (ms) and the process's peak resident memory (MB). The
// CanvasSymmetric rows ask for options.symmetric with the left and right limbs paired.
// CANVAS_BENCH_PARTS=<file> appends, per case and view, the IoU and what it would be if one
// part group (head, torso, arms, legs, feet; core/rig/joint_roles.h) had no error
// (eval::silhouette_errors: the true mesh's triangles by their heaviest joint, the canvas'
// by its bone's parent joint).
// Run: build/bench/canvas_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "api/contour_render.h"
#include "api/svg_reader.h"
#include "bench/shared_rigs.h"
#include "bench/suite_views.h"
#include "core/canvas/build_canvas.h"
#include "core/eval/mesh_distance.h"
#include "core/eval/silhouette_errors.h"
#include "core/eval/silhouette_iou.h"
#include "core/rig/joint_roles.h"
#include "core/rig/pose_library.h"

namespace {

using namespace sketchlift;

constexpr double kPi = 3.14159265358979323846;

using bench::front_yaw;

TriangleMesh triangulate(const PolyMesh& m) {
  TriangleMesh t;
  t.vertices = m.vertices;
  for (const auto& f : m.faces)
    for (std::size_t k = 1; k + 1 < f.size(); ++k) t.triangles.push_back({f[0], f[k], f[k + 1]});
  return t;
}

/// Constant-radius capsules (cylinder + two hemispheres) around every bone.
TriangleMesh capsules(const canvas::Skeleton& s, double radius) {
  TriangleMesh out;
  const int ring = 24, cap = 6;
  for (int b = 0; b < s.bone_count(); ++b) {
    const Vec3 a = s.head(b), c = s.tail(b);
    const Vec3 n = (c - a).normalized();
    const Vec3 u = canvas::silhouette_direction(n), w = n.cross(u);
    // Latitude rings from the head pole to the tail pole.
    std::vector<std::pair<Vec3, double>> rings;  // centre, radius
    for (int j = cap; j >= 0; --j) {
      const double phi = 0.5 * kPi * j / cap;
      rings.push_back({a - radius * std::sin(phi) * n, radius * std::cos(phi)});
    }
    for (int j = 0; j <= cap; ++j) {
      const double phi = 0.5 * kPi * j / cap;
      rings.push_back({c + radius * std::sin(phi) * n, radius * std::cos(phi)});
    }
    const int base = static_cast<int>(out.vertices.size());
    for (const auto& [centre, r] : rings)
      for (int k = 0; k < ring; ++k) {
        const double th = 2 * kPi * k / ring;
        out.vertices.push_back(centre + r * (std::cos(th) * u + std::sin(th) * w));
      }
    for (int i = 0; i + 1 < static_cast<int>(rings.size()); ++i)
      for (int k = 0; k < ring; ++k) {
        const int k1 = (k + 1) % ring;
        const int v00 = base + i * ring + k, v01 = base + i * ring + k1;
        const int v10 = base + (i + 1) * ring + k, v11 = base + (i + 1) * ring + k1;
        out.triangles.push_back({v00, v01, v11});
        out.triangles.push_back({v00, v11, v10});
      }
  }
  return out;
}

/// The baseline radius: the mean 2D distance from the drawing's points to their nearest bone.
double mean_contour_distance(const Drawing& d, const canvas::Skeleton& s) {
  double sum = 0;
  int n = 0;
  for (const Polyline2& line : d.strokes)
    for (const Vec2& p : line) {
      double best = std::numeric_limits<double>::infinity();
      for (int b = 0; b < s.bone_count(); ++b) {
        const Vec2 a = s.head(b).head<2>(), c = s.tail(b).head<2>();
        const double l2 = (c - a).squaredNorm();
        const double t = l2 > 0 ? std::clamp((p - a).dot(c - a) / l2, 0.0, 1.0) : 0.0;
        best = std::min(best, (a + t * (c - a) - p).norm());
      }
      sum += best;
      ++n;
    }
  return n > 0 ? sum / n : 1.0;
}

canvas::Skeleton skeleton_of(const rig::Rig& rig, const std::vector<Vec3>& positions) {
  std::vector<canvas::JointInput> joints;
  for (std::size_t j = 0; j < rig.joints.size(); ++j) {
    canvas::JointInput in;
    in.name = rig.joints[j].name;
    in.has_parent = rig.joints[j].parent >= 0;
    if (in.has_parent) in.parent = rig.joints[rig.joints[j].parent].name;
    in.position = positions[j];
    joints.push_back(in);
  }
  return canvas::make_skeleton(joints);
}

long peak_rss_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

/// options.symmetric: the character's left and right arm and leg joints, pairwise.
std::vector<std::pair<int, int>> limb_pairs(const rig::JointRoles& r, const canvas::Skeleton& s,
                                            const rig::Rig& rig) {
  std::vector<std::pair<int, int>> out;
  auto index = [&](int rig_joint) {
    for (int j = 0; j < s.joint_count(); ++j)
      if (s.names[j] == rig.joints[rig_joint].name) return j;
    return -1;
  };
  for (const auto& [a, b] : {std::pair{&r.left_arm, &r.right_arm}, std::pair{&r.left_leg, &r.right_leg}})
    for (std::size_t i = 0; i < std::min(a->joints.size(), b->joints.size()); ++i)
      out.push_back({index(a->joints[i]), index(b->joints[i])});
  return out;
}

/// Per rig joint: its part group (0 head, 1 torso, 2 arms, 3 legs, 4 feet).
std::vector<int> part_groups(const rig::Rig& rig, const rig::JointRoles& r) {
  std::vector<int> g(rig.joints.size(), 1);
  for (int j : r.neck) g[j] = 0;
  for (const rig::Limb* arm : {&r.left_arm, &r.right_arm})
    for (int j : arm->joints) g[j] = 2;
  for (const rig::Limb* leg : {&r.left_leg, &r.right_leg})
    for (std::size_t k = 0; k < leg->joints.size(); ++k)
      g[leg->joints[k]] = leg->end >= 0 && static_cast<int>(k) >= leg->end ? 4 : 3;
  return g;
}

/// Appends the part report of one case to `path` (CANVAS_BENCH_PARTS).
void report_parts(const std::string& path, const std::string& name, const rig::Rig& rig,
                  const rig::JointRoles& roles, const canvas::Skeleton& s, const canvas::Canvas& c,
                  const TriangleMesh& mine, const TriangleMesh& truth, const eval::SilhouetteOptions& so) {
  const std::vector<int> group = part_groups(rig, roles);
  std::vector<int> truth_labels;  // per vertex, then per triangle
  for (const rig::SkinnedMesh& m : rig.meshes)
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
      int best = 0;
      for (int k = 1; k < 4; ++k)
        if (m.weights[v][k] > m.weights[v][best]) best = k;
      truth_labels.push_back(group[m.joints[v][best]]);
    }
  std::vector<int> tl, ml;
  for (const auto& t : truth.triangles) tl.push_back(truth_labels[t[0]]);
  for (const auto& t : mine.triangles) {
    const std::string& joint = s.names[s.bones[c.mesh.bone[t[0]]].parent];
    int g = 1;
    for (std::size_t j = 0; j < rig.joints.size(); ++j)
      if (rig.joints[j].name == joint) g = group[j];
    ml.push_back(g);
  }
  const std::vector<eval::SilhouetteErrors> e = eval::silhouette_errors(mine, ml, truth, tl, 5, so);
  std::FILE* out = std::fopen(path.c_str(), "a");
  if (!out) return;
  for (std::size_t v = 0; v < e.size(); ++v) {
    std::fprintf(out, "%-32s view %3.0f  IoU %.3f  without errors of: head %.3f torso %.3f arms %.3f legs %.3f feet %.3f\n",
                 name.c_str(), so.views[v].yaw_deg, e[v].iou(), e[v].iou_without_errors_of({0}),
                 e[v].iou_without_errors_of({1}), e[v].iou_without_errors_of({2}), e[v].iou_without_errors_of({3}),
                 e[v].iou_without_errors_of({4}));
  }
  std::fclose(out);
}

void BM_Canvas(benchmark::State& state, const std::string& file, const std::string& pose_name, bool symmetric) {
  const rig::Rig rig = bench::shared_rig(file);
  const rig::JointRoles roles = rig::find_joint_roles(rig);
  contour::CharacterDrawingOptions o;
  o.view = {front_yaw(roles), 5, 0};
  o.fit.height_px = 600;
  o.contours.chains.min_length = 2.0;
  o.contours.chains.smoothing_iterations = 1;
  const rig::Pose pose = rig::library_pose(rig, pose_name);
  const contour::CharacterDrawing cd = contour::draw_character(rig, pose, o);
  const api::ContourRender render = api::render_contours(rig, pose, o);
  const Drawing drawing = api::read_svg(render.svg, {}, api::Limits{});
  const canvas::Skeleton skeleton = skeleton_of(rig, cd.joints);
  canvas::CanvasOptions options;
  if (symmetric) options.symmetric = limb_pairs(roles, skeleton, rig);
  canvas::Canvas c;
  for (auto _ : state) {
    c = canvas::build_canvas(drawing, skeleton, options, Deadline(60));
    benchmark::DoNotOptimize(c);
  }
  const TriangleMesh truth = contour::to_drawing(cd.mesh, cd.fit.view);
  const TriangleMesh mine = triangulate(c.mesh.mesh);
  const TriangleMesh baseline = capsules(skeleton, mean_contour_distance(drawing, skeleton));
  eval::SilhouetteOptions so;
  so.resolution = 256;
  so.views = {{0, 0, 0}, {30, 0, 0}, {60, 0, 0}, {90, 0, 0}};
  const eval::SilhouetteIoU iou = eval::silhouette_iou(mine, truth, so);
  const eval::SilhouetteIoU base = eval::silhouette_iou(baseline, truth, so);
  const char* names[] = {"iou_input", "iou_30", "iou_60", "iou_90"};
  const char* base_names[] = {"capsule_input", "capsule_30", "capsule_60", "capsule_90"};
  for (int v = 0; v < 4; ++v) {
    state.counters[names[v]] = iou.per_view[v];
    state.counters[base_names[v]] = base.per_view[v];
  }
  if (const char* path = std::getenv("CANVAS_BENCH_PARTS"))
    report_parts(path, (symmetric ? "CanvasSymmetric/" : "Canvas/") + file + "/" + pose_name, rig, roles,
                 skeleton, c, mine, truth, so);
  state.counters["chamfer"] = eval::mesh_distance(mine, truth).chamfer;
  state.counters["capsule_chamfer"] = eval::mesh_distance(baseline, truth).chamfer;
  state.counters["seg_ms"] = c.times.segmentation_ms;
  state.counters["skel_ms"] = c.times.curve_skeleton_ms;
  state.counters["surf_ms"] = c.times.surfacing_ms;
  state.counters["qp_iterations"] = c.rings.solver_iterations;
  state.counters["bones"] = skeleton.bone_count();
  state.counters["vertices"] = static_cast<double>(c.mesh.mesh.vertices.size());
  state.counters["peak_mb"] = peak_rss_kb() / 1024.0;
}

const bool registered = [] {
  for (const bool symmetric : {false, true})
    for (const char* file : {"RiggedFigure.glb", "CesiumMan.glb"})
      for (const std::string& pose : rig::pose_library_names())
        benchmark::RegisterBenchmark(
            (std::string(symmetric ? "CanvasSymmetric/" : "Canvas/") + file + "/" + pose).c_str(),
            [file, pose, symmetric](benchmark::State& s) { BM_Canvas(s, file, pose, symmetric); })
            ->Unit(benchmark::kMillisecond)
            ->Iterations(1);
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
