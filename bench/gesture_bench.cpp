// The pose-from-gesture ground-truth suite (thesis 5.8): every rig of tests/data/rigs
// posed (humanoids: core/rig/pose_library; the quadruped: a walking stance built from its
// mirror-symmetric legs), drawn by contour::draw_character as an SVG, read back like a
// request, posed by gesture::pose_from_gesture. Per case, as fractions of the character's
// drawn height: the mean per-joint 3D error after translation alignment and the 2D error,
// beside the error of returning the bind pose; time by stage; peak memory (max RSS).
// Run: build/bench/gesture_bench [--benchmark_filter=RiggedFigure]
//      SKETCHLIFT_GESTURE_KNOWN_SCALE=1 also passes the true camera.scale.
//      SKETCHLIFT_GESTURE_MATCHED=1 sets CostOptions::matched_contours (bone contours from
//      the matched samples, thesis 5.5.3); SKETCHLIFT_GESTURE_TANGENT=N sets
//      SolutionSpaceOptions::max_contour_candidates; SKETCHLIFT_GESTURE_ESCAPE=N sets
//      SolutionSpaceOptions::max_escaping_rays (-1: no enclosure filter);
//      SKETCHLIFT_GESTURE_MCHAIN=0/1 sets CostOptions::matched_chains;
//      SKETCHLIFT_GESTURE_MIN_COVERAGE=F sets EmbeddingOptions::min_coverage.
//      SKETCHLIFT_GESTURE_SYMMETRY=W, _CONTACT=W, _SMOOTH=W set the Pose3dOptions weights
//      of the 5.7 regularities (symmetry_weight, contact_weight, smooth_weight);
//      SKETCHLIFT_GESTURE_SYMMETRY_DEG=D sets symmetry_degrees; SKETCHLIFT_GESTURE_EV=W sets
//      Pose3dOptions::foreshortening_weight (E_v against E_c), SKETCHLIFT_GESTURE_PARALLEL=W
//      parallel_weight, SKETCHLIFT_GESTURE_PARALLEL_GAP=G parallel_max_gap;
//      SKETCHLIFT_GESTURE_VIEWS=N sets PoseFromGestureOptions::views_lifted.
//      SKETCHLIFT_GESTURE_STAGES=1 adds the stage measures against the ground truth (all as
//      fractions of the height unless named otherwise):
//        t2d_err3d      3D error of pose_3d fed the TRUE 2D joints (fitted view, true scale)
//        t2d_ord_err3d  the same with the depth orders read off the drawing's T-junctions
//        ord_intra, ord_inter (_wrong)  those orders, and how many the true depths violate
//        t2d_tv_err3d   the same as t2d_err3d from the TRUE view
//        t2d_view_deg   angle between the view fitted to the true 2D joints and the true view
//        view_deg       angle between the answer's view and the true view
//        emb_err2d      2D error of the answer's embedding on the embedded joints
//        cand_near      mean over embedded joints of the distance of the nearest candidate
//        cand_near_max  the largest of those
//        tan_near       the same mean over tangent (contour) candidates only (1 when none)
//        tan_far        joints with no tangent candidate within 4% of the truth
//        e_truth        E_match of the nearest-candidate labelling; cov_truth its coverage
//        e_truth_near   the least E_match with every joint within 4% of its true location
//        e_chosen       E_match of the discrete embedding the pipeline picks; cov_chosen
//        e_best         the exact minimum of E_match (every terminal free)
//        termfix_err2d  2D error of the E_match minimum with only the terminals held near
//                       the truth (e_termfix its energy): thesis 5.5.5's claim that the
//                       terminals decide the rest
//        term_rank_mean, term_rank_max  unary-cost rank of the best near-truth location
//                       of each terminal (the search tries the first 4)
//        tn_*, gb_*, ch_*  E_match split by term (term_counters) for the near-truth
//                       minimum, the global minimum and the chosen discrete embedding
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cmath>
#include <cstdlib>

#include "api/contour_render.h"
#include "api/svg_reader.h"
#include "bench/shared_rigs.h"
#include "bench/suite_views.h"
#include "core/deadline.h"
#include "core/eval/joint_error.h"
#include "core/geometry/point_grid2.h"
#include "core/geometry/segment_index2.h"
#include "core/gesture/pose_from_gesture.h"
#include "core/gesture/tree_mrf.h"
#include "core/sketch/junctions.h"
#include "core/rig/forward_kinematics.h"
#include "core/rig/joint_roles.h"
#include "core/rig/pose_library.h"

namespace {

using namespace sketchlift;

using bench::front_yaw;
using bench::kViews;
using bench::quadruped_stance;
using bench::ViewSpec;

std::vector<Vec3> flat(std::vector<Vec3> p) {
  for (Vec3& q : p) q.z() = 0;
  return p;
}

void run_case(benchmark::State& state, const std::string& file, const std::string& pose_name,
              int view_index);

double rotation_degrees(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(Eigen::Matrix3d(a * b.transpose())).angle() * 180.0 / M_PI;
}

/// Everything the stage measures share: the truth projected on the embedded joints.
struct StageCase {
  const rig::Rig& rig;
  const Drawing& drawing;
  const contour::CharacterDrawing& truth;
  const gesture::PoseFromGesture& result;
  const gesture::PoseFromGestureOptions& options;
  double height;
  std::vector<Vec2> true2d;  ///< per node
};

/// 3D lifting alone: pose_3d fed the true 2D joints at the true scale.
void lifting_measures(benchmark::State& state, const StageCase& c) {
  const gesture::GestureSkeleton& s = c.result.skeleton;
  const double scale = c.truth.fit.view.scale;
  gesture::Pose3dInput in;
  in.rig = &c.rig;
  in.skeleton = &s;
  in.embedding = c.true2d;
  in.scale = scale;
  try {
    in.forward = rig::find_joint_roles(c.rig).forward;
  } catch (const Error&) {
    in.forward = Vec3::UnitZ();
  }
  std::vector<double> radius;
  const std::vector<gesture::JointRadius> r = gesture::joint_radii(c.rig, c.options.radii);
  for (int n = 0; n < s.nodes(); ++n) radius.push_back(r[s.node_joint[n]].radius * scale);
  in.radius = radius;
  auto err3d = [&](const gesture::Pose3dInput& x) {
    return eval::joint_error(gesture::solve_pose_3d(x, c.options.pose).positions, c.truth.joints,
                             c.height).mean;
  };
  in.view = gesture::fit_views(s, c.true2d, scale, c.options.view).front().rotation;
  state.counters["t2d_view_deg"] = rotation_degrees(in.view, c.truth.fit.view.rotation);
  state.counters["t2d_err3d"] = err3d(in);
  // The depth orders read off the drawing with the true 2D joints, checked against the
  // true depths (intra-part orders have two terms, the others four).
  gesture::Pose3dInput ordered = in;
  ordered.orders = gesture::depth_orders(
      sketch::find_junctions(c.drawing), c.drawing, s, c.true2d, radius,
      gesture::contour_samples(c.drawing, c.options.sampling).epsilon, c.options.orders);
  int bad[2] = {0, 0}, all[2] = {0, 0};
  for (const gesture::DepthOrder& d : ordered.orders) {
    double v = 0.0;
    for (auto [n, k] : d.terms) v += k * c.truth.joints[s.node_joint[n]].z();
    const int kind = d.terms.size() == 2 ? 0 : 1;
    ++all[kind];
    if (v < d.margin) ++bad[kind];
  }
  state.counters["ord_intra"] = all[0];
  state.counters["ord_intra_wrong"] = bad[0];
  state.counters["ord_inter"] = all[1];
  state.counters["ord_inter_wrong"] = bad[1];
  state.counters["t2d_ord_err3d"] = err3d(ordered);
  in.view = c.truth.fit.view.rotation;
  state.counters["t2d_tv_err3d"] = err3d(in);
  state.counters["view_deg"] =
      rotation_degrees(c.result.candidates.front().pose.view.rotation, c.truth.fit.view.rotation);
}

double mean_error(const std::vector<gesture::Candidate>& joints, const StageCase& c) {
  double e = 0.0;
  for (size_t n = 0; n < joints.size(); ++n) e += (joints[n].position - c.true2d[n]).norm();
  return e / joints.size() / c.height;
}

/// E_match of `joints` split by term, with its coverage and overlaps, as counters
/// `prefix`_un (unary), _len (C_l), _cf (C_cf), _cc (C_c), _ctr (the contour part of
/// E(i, j)), _up (upright prior), _ang (C_n), _shared (bones on one contour), _cov, _ovl.
void term_counters(benchmark::State& state, const std::string& prefix,
                   const gesture::EmbeddingInput& input, const gesture::EmbeddingOptions& options,
                   const std::vector<gesture::Candidate>& joints) {
  const gesture::EnergyTerms t = gesture::matching_terms(input, joints);
  gesture::Embedding e;
  e.joints = joints;
  gesture::evaluate_global(input, options, e);
  const std::pair<const char*, double> values[] = {
      {"_un", t.unary},   {"_len", t.length},  {"_cf", t.conformity},
      {"_cc", t.consistency}, {"_ctr", t.contour}, {"_up", t.upright},
      {"_ang", t.angle},  {"_shared", t.shared_bones}, {"_cov", e.coverage},
      {"_ovl", e.overlaps}, {"_E", t.total}};
  for (const auto& [name, v] : values) state.counters[prefix + name] = v;
}

std::vector<gesture::Candidate> labelled(const std::vector<gesture::NodeCandidates>& candidates,
                                         const std::vector<int>& labels) {
  std::vector<gesture::Candidate> out;
  for (size_t n = 0; n < labels.size(); ++n) out.push_back(candidates[n].list[labels[n]]);
  return out;
}

/// The discrete embedding: solution space, E_match and the terminal search against the truth.
void embedding_measures(benchmark::State& state, const StageCase& c) {
  const gesture::GestureSkeleton& s = c.result.skeleton;
  state.counters["emb_err2d"] = mean_error(c.result.candidates.front().embedding.joints, c);
  const gesture::ContourSamples samples = gesture::contour_samples(c.drawing, c.options.sampling);
  const geometry::PointGrid2 grid(samples.points, std::max(samples.epsilon, 1e-12));
  const geometry::SegmentIndex2 strokes(c.drawing.strokes, c.drawing.closed);
  gesture::EmbeddingInput input;
  input.skeleton = &s;
  input.costs.drawing = &c.drawing;
  input.costs.samples = &samples;
  input.costs.sample_grid = &grid;
  input.costs.strokes = &strokes;
  input.costs.options = c.options.costs;
  input.scale = c.result.scale;
  const std::vector<gesture::JointRadius> radii = gesture::joint_radii(c.rig, c.options.radii);
  std::vector<gesture::JointRadius> radii_px(s.nodes());
  for (int n = 0; n < s.nodes(); ++n) {
    const gesture::JointRadius& r = radii[s.node_joint[n]];
    radii_px[n] = {r.radius * input.scale, r.min * input.scale, r.max * input.scale};
  }
  const auto candidates = gesture::solution_space(input.costs, s, radii_px, c.options.space);
  input.candidates = &candidates;
  // Nearest candidate per joint, and the labels within 4% of the height of the truth.
  double near_sum = 0.0, near_max = 0.0, tan_sum = 0.0;
  int tan_far = 0;
  std::vector<gesture::Candidate> nearest;
  std::vector<std::vector<int>> allowed(s.nodes());
  for (int n = 0; n < s.nodes(); ++n) {
    const auto& list = candidates[n].list;
    size_t best = 0;
    for (size_t k = 0; k < list.size(); ++k) {
      const double d = (list[k].position - c.true2d[n]).norm();
      if (d < (list[best].position - c.true2d[n]).norm()) best = k;
      if (d < 0.04 * c.height) allowed[n].push_back(static_cast<int>(k));
    }
    double tan_d = 1e300;
    for (int k = 0; k < candidates[n].grid_begin; ++k)
      tan_d = std::min(tan_d, (list[k].position - c.true2d[n]).norm() / c.height);
    tan_sum += std::min(tan_d, 1.0);
    if (tan_d > 0.04) ++tan_far;
    if (allowed[n].empty()) allowed[n].push_back(static_cast<int>(best));
    const double d = (list[best].position - c.true2d[n]).norm() / c.height;
    near_sum += d;
    near_max = std::max(near_max, d);
    nearest.push_back(list[best]);
  }
  state.counters["cand_near"] = near_sum / s.nodes();
  state.counters["cand_near_max"] = near_max;
  state.counters["tan_near"] = tan_sum / s.nodes();
  state.counters["tan_far"] = tan_far;
  state.counters["e_truth"] = gesture::matching_energy(input, nearest);
  gesture::Embedding truth_like;
  truth_like.joints = nearest;
  gesture::evaluate_global(input, c.options.embedding, truth_like);
  state.counters["cov_truth"] = truth_like.coverage;
  const gesture::Embedding discrete = gesture::embed_skeleton(input, c.options.embedding);
  state.counters["e_chosen"] = discrete.energy;
  state.counters["cov_chosen"] = discrete.coverage;
  const gesture::TreeMrf mrf = gesture::matching_mrf(input);
  const gesture::MrfSolution global = gesture::solve_tree_mrf(mrf);
  const gesture::MrfSolution near_truth = gesture::solve_tree_mrf(mrf, allowed);
  state.counters["e_best"] = global.energy;
  state.counters["e_truth_near"] = near_truth.energy;
  term_counters(state, "tn", input, c.options.embedding, labelled(candidates, near_truth.labels));
  term_counters(state, "gb", input, c.options.embedding, labelled(candidates, global.labels));
  term_counters(state, "ch", input, c.options.embedding, discrete.joints);
  // Thesis 5.5.5: with the terminals placed right, E_match places the other joints.
  std::vector<std::vector<int>> terminals_fixed(s.nodes());
  double rank_sum = 0.0, rank_max = 0.0;
  int terminals = 0;
  for (int n = 1; n < s.nodes(); ++n) {
    if (!s.terminal(n)) continue;
    terminals_fixed[n] = allowed[n];
    // Rank by unary cost among the tangent locations of the best near-truth one.
    int rank = candidates[n].grid_begin;
    for (int k : allowed[n]) rank = std::min(rank, k);
    rank_sum += rank;
    rank_max = std::max<double>(rank_max, rank);
    ++terminals;
  }
  const gesture::MrfSolution fixed = gesture::solve_tree_mrf(mrf, terminals_fixed);
  std::vector<gesture::Candidate> fixed_joints;
  for (int n = 0; n < s.nodes(); ++n) fixed_joints.push_back(candidates[n].list[fixed.labels[n]]);
  state.counters["e_termfix"] = fixed.energy;
  state.counters["termfix_err2d"] = mean_error(fixed_joints, c);
  state.counters["term_rank_mean"] = rank_sum / std::max(1, terminals);
  state.counters["term_rank_max"] = rank_max;
}

/// The SKETCHLIFT_GESTURE_STAGES measures (see the file comment).
void stage_measures(benchmark::State& state, const rig::Rig& rig, const Drawing& drawing,
                    const contour::CharacterDrawing& truth, const gesture::PoseFromGesture& result,
                    const gesture::PoseFromGestureOptions& options, double height) {
  StageCase c{rig, drawing, truth, result, options, height, {}};
  for (int n = 0; n < result.skeleton.nodes(); ++n)
    c.true2d.push_back(truth.joints[result.skeleton.node_joint[n]].head<2>());
  lifting_measures(state, c);
  embedding_measures(state, c);
}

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
  if (std::getenv("SKETCHLIFT_GESTURE_MATCHED")) options.costs.matched_contours = true;
  if (const char* k = std::getenv("SKETCHLIFT_GESTURE_MCHAIN"))
    options.costs.matched_chains = std::atoi(k) != 0;
  if (const char* k = std::getenv("SKETCHLIFT_GESTURE_ESCAPE"))
    options.space.max_escaping_rays = std::atoi(k);
  if (const char* k = std::getenv("SKETCHLIFT_GESTURE_MIN_COVERAGE"))
    options.embedding.min_coverage = std::atof(k);
  if (const char* k = std::getenv("SKETCHLIFT_GESTURE_TANGENT"))
    options.space.max_contour_candidates = std::atoi(k);
  if (const char* k = std::getenv("SKETCHLIFT_GESTURE_SYMMETRY")) options.pose.symmetry_weight = std::atof(k);
  if (const char* k = std::getenv("SKETCHLIFT_GESTURE_SYMMETRY_DEG")) options.pose.symmetry_degrees = std::atof(k);
  if (const char* k = std::getenv("SKETCHLIFT_GESTURE_CONTACT")) options.pose.contact_weight = std::atof(k);
  if (const char* k = std::getenv("SKETCHLIFT_GESTURE_SMOOTH")) options.pose.smooth_weight = std::atof(k);
  if (const char* k = std::getenv("SKETCHLIFT_GESTURE_EV")) options.pose.foreshortening_weight = std::atof(k);
  if (const char* k = std::getenv("SKETCHLIFT_GESTURE_PARALLEL")) options.pose.parallel_weight = std::atof(k);
  if (const char* k = std::getenv("SKETCHLIFT_GESTURE_PARALLEL_GAP")) options.pose.parallel_max_gap = std::atof(k);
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
  if (std::getenv("SKETCHLIFT_GESTURE_STAGES"))
    stage_measures(state, rig, drawing, truth, result, options, height);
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
