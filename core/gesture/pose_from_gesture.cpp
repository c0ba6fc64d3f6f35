// core/gesture/pose_from_gesture.cpp
#include "core/gesture/pose_from_gesture.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/deadline.h"
#include "core/errors.h"
#include "core/geometry/point_grid2.h"
#include "core/geometry/segment_index2.h"
#include "core/rig/forward_kinematics.h"
#include "core/rig/joint_roles.h"
#include "core/rig/skinning.h"
#include "core/sketch/junctions.h"

namespace sketchlift::gesture {
namespace {

class StageClock {
 public:
  StageClock(PoseFromGesture& out, const PoseFromGestureOptions& o) : out_(out), o_(o) {}
  void done(const char* stage) {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - start_).count();
    start_ = now;
    for (auto& [name, t] : out_.stage_seconds)
      if (name == stage) { t += s; if (o_.on_stage) o_.on_stage(stage, s); return; }
    out_.stage_seconds.emplace_back(stage, s);
    if (o_.on_stage) o_.on_stage(stage, s);
  }

 private:
  PoseFromGesture& out_;
  const PoseFromGestureOptions& o_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

/// Extent of the bind-pose character (skinned vertices, or joints without meshes) along
/// the rig's world up (+Y, glTF): the drawn height of an upright character.
double rig_height(const rig::Rig& rig, const GestureSkeleton& s) {
  std::vector<Vec3> points = s.bind;
  if (!rig.meshes.empty()) points = rig::skin_rig(rig, rig::bind_world_transforms(rig)).vertices;
  double lo = points[0].y(), hi = points[0].y();
  for (const Vec3& p : points) { lo = std::min(lo, p.y()); hi = std::max(hi, p.y()); }
  return hi - lo;
}

/// The character's front in the rig's world frame: where its feet point for a humanoid
/// (joint_roles.h), glTF's +Z otherwise.
Vec3 rig_forward(const rig::Rig& rig) {
  try {
    return rig::find_joint_roles(rig).forward;
  } catch (const Error&) {
    return Vec3::UnitZ();
  }
}

/// The discrete and refined embedding at one camera scale (5.4–5.6).
struct EmbeddingRun {
  ContourSamples samples;
  std::vector<NodeCandidates> candidates;
  Embedding embedding;
  std::vector<Embedding> permutations;
};

void embed_at_scale(const Drawing& drawing, const GestureSkeleton& skeleton,
                    const std::vector<JointRadius>& radii, double scale,
                    const PoseFromGestureOptions& o, const Deadline& deadline, StageClock& clock,
                    const ContourSamples& samples, EmbeddingRun& run) {
  const geometry::PointGrid2 grid(samples.points, std::max(samples.epsilon, 1e-12));
  const geometry::SegmentIndex2 strokes(drawing.strokes, drawing.closed);
  EmbeddingInput input;
  input.skeleton = &skeleton;
  input.costs.drawing = &drawing;
  input.costs.samples = &samples;
  input.costs.sample_grid = &grid;
  input.costs.strokes = &strokes;
  input.costs.options = o.costs;
  input.scale = scale;
  std::vector<JointRadius> radii_px(skeleton.nodes());
  for (int n = 0; n < skeleton.nodes(); ++n) {
    const JointRadius& r = radii[skeleton.node_joint[n]];
    radii_px[n] = {r.radius * scale, r.min * scale, r.max * scale};
  }
  run.candidates = solution_space(input.costs, skeleton, radii_px, o.space, &deadline);
  input.candidates = &run.candidates;
  clock.done("solution_space");
  const Embedding discrete = embed_skeleton(input, o.embedding, &deadline);
  clock.done("embedding");
  RefineOptions refine = o.refine;
  run.embedding = refine_embedding(input, discrete, o.embedding, refine, &deadline);
  run.embedding.assignments_tried = discrete.assignments_tried;
  clock.done("refine_2d");
  run.permutations = symmetric_permutations(input, run.embedding, o.embedding);
  std::stable_sort(run.permutations.begin(), run.permutations.end(),
                   [](const Embedding& a, const Embedding& b) { return a.score() < b.score(); });
  clock.done("permutations");
}

std::vector<Vec2> positions(const Embedding& e) {
  std::vector<Vec2> out;
  for (const Candidate& c : e.joints) out.push_back(c.position);
  return out;
}

double torso_twist(const rig::Rig& rig, const GestureSkeleton& s, const Pose3d& p) {
  double twist = 0.0;
  for (int n : torso_nodes(s)) {
    if (n == 0) continue;
    const int j = s.node_joint[n];
    const Eigen::Quaterniond d = rig.joints[j].rest.rotation.normalized().conjugate() * p.local[j].rotation;
    twist += Eigen::AngleAxisd(d).angle();
  }
  return twist;
}

double facing(const rig::Rig& rig, const GestureSkeleton& s, const Pose3d& p, const Vec3& forward) {
  const int root = s.node_joint[0];
  const auto bind = rig::bind_world_transforms(rig);
  const auto posed = rig::joint_world_transforms(rig, p.local);
  const Eigen::Matrix3d turn = posed[root].topLeftCorner<3, 3>() * bind[root].topLeftCorner<3, 3>().inverse();
  const Vec3 d = p.view.rotation * (turn * forward);
  return d.norm() > 0 ? -d.z() / d.norm() : 0.0;
}

double mean_distance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double d = 0.0;
  for (size_t k = 0; k < a.size(); ++k) d += (a[k] - b[k]).norm();
  return d / std::max<size_t>(1, a.size());
}

}  // namespace

PoseFromGesture pose_from_gesture(const rig::Rig& rig, const Drawing& drawing,
                                  const PoseFromGestureOptions& o, const Deadline& deadline) {
  if (drawing.strokes.empty())
    throw InvalidInput("/drawing", "the drawing has no strokes (nothing visible to pose from)");
  const Rect2 box = bounding_box(drawing);
  if (!(std::max(box.width, box.height) > 0))
    throw InvalidInput("/drawing", "the drawing's strokes have no extent");
  PoseFromGesture out;
  StageClock clock(out, o);
  out.skeleton = gesture_skeleton(rig, o.skeleton);
  const GestureSkeleton& skeleton = out.skeleton;
  const std::vector<JointRadius> radii = joint_radii(rig, o.radii);
  const double extent = rig_height(rig, skeleton);
  const double drawn_extent = box.height;
  if (!(extent > 0)) throw InvalidInput("/rig", "the bind-pose character has no height along +Y");
  if (!(drawn_extent > 0)) throw InvalidInput("/drawing", "the drawing's strokes have no height");
  if (o.scale) {
    if (!(*o.scale > 0) || !std::isfinite(*o.scale))
      throw InvalidInput("/camera/scale", "camera.scale must be a positive number");
    const double ratio = drawn_extent / (*o.scale * extent);
    if (ratio > o.max_scale_mismatch || ratio < 1.0 / o.max_scale_mismatch)
      throw InvalidInput("/camera/scale",
                         "the drawing is " + std::to_string(ratio) +
                             " times the size of the rig at camera.scale " +
                             std::to_string(*o.scale) + "; pose-from-gesture needs a drawing "
                             "roughly at the character's scale (thesis 5.4)");
    out.scale = *o.scale;
  } else {
    out.scale = drawn_extent / extent;
    out.scale_estimated = true;
  }
  clock.done("initialization");

  const ContourSamples samples = contour_samples(drawing, o.sampling);
  out.samples = static_cast<int>(samples.samples.size());
  out.bridges = samples.bridges;
  clock.done("contour_samples");
  EmbeddingRun run;
  embed_at_scale(drawing, skeleton, radii, out.scale, o, deadline, clock, samples, run);
  if (out.scale_estimated && o.rescale_tolerance > 0) {
    // The torso, which the pose barely changes, tells the scale better than the drawing's extent.
    const std::vector<Vec2> x = positions(run.embedding);
    const ViewFit fit = fit_views(skeleton, x, out.scale, o.view).front();
    const std::vector<int> torso = torso_nodes(skeleton);
    double drawn = 0.0, model = 0.0;
    for (int n : torso)
      for (int m : torso)
        if (m > n) {
          drawn += (x[n] - x[m]).norm();
          const Vec3 d = fit.rotation * (skeleton.bind[skeleton.node_joint[n]] - skeleton.bind[skeleton.node_joint[m]]);
          model += d.head<2>().norm();
        }
    clock.done("view_fit");
    if (model > 0 && drawn > 0) {
      const double refined = drawn / model;
      if (std::abs(refined / out.scale - 1.0) > o.rescale_tolerance) {
        out.scale = refined;
        embed_at_scale(drawing, skeleton, radii, out.scale, o, deadline, clock, samples, run);
      }
    }
  }

  const sketch::Junctions junctions = sketch::find_junctions(drawing);
  out.t_junctions = static_cast<int>(junctions.t_junctions.size());
  clock.done("junctions");
  const Vec3 forward = rig_forward(rig);
  const int lifted = std::min<int>(o.permutations_lifted, static_cast<int>(run.permutations.size()));
  for (int k = 0; k < lifted; ++k) {
    const Embedding& e = run.permutations[k];
    Pose3dInput in;
    in.rig = &rig;
    in.skeleton = &skeleton;
    in.embedding = positions(e);
    in.scale = out.scale;
    in.forward = forward;
    std::vector<double> radius;
    for (const Candidate& c : e.joints) radius.push_back(c.radius);
    in.radius = radius;
    in.orders = depth_orders(junctions, drawing, skeleton, in.embedding, radius, samples.epsilon, o.orders);
    const std::vector<ViewFit> fits = fit_views(skeleton, in.embedding, out.scale, o.view);
    clock.done("view_fit");
    // The best view, and the best one turned the other way round (the front/back reading).
    std::vector<const ViewFit*> views{&fits.front()};
    for (const ViewFit& f : fits) {
      double d = std::abs(f.yaw_degrees - fits.front().yaw_degrees);
      d = std::min(d, 360.0 - d);
      if (d >= 90.0) { views.push_back(&f); break; }
    }
    for (const ViewFit* v : views) {
      in.view = v->rotation;
      PoseCandidate c;
      c.pose = solve_pose_3d(in, o.pose, &deadline);
      c.embedding = e;
      c.twist = torso_twist(rig, skeleton, c.pose);
      c.facing = facing(rig, skeleton, c.pose, forward);
      c.score = e.score() + c.pose.energy + o.twist_weight * c.twist +
                o.front_weight * 0.5 * (1.0 - c.facing);
      out.candidates.push_back(std::move(c));
    }
    clock.done("pose_3d");
  }
  if (out.candidates.empty())
    throw Unsolvable("/drawing", "no symmetric reading of the embedding is consistent");
  std::stable_sort(out.candidates.begin(), out.candidates.end(),
                   [](const PoseCandidate& a, const PoseCandidate& b) { return a.score < b.score; });
  // Keep distinct readings only, best first.
  std::vector<PoseCandidate> distinct;
  const double min_apart = o.distinct_fraction * drawn_extent;
  for (PoseCandidate& c : out.candidates) {
    bool same = false;
    for (const PoseCandidate& d : distinct)
      if (mean_distance(c.pose.positions, d.pose.positions) < min_apart) { same = true; break; }
    if (!same) distinct.push_back(std::move(c));
    if (static_cast<int>(distinct.size()) >= std::max(1, o.candidates)) break;
  }
  out.candidates = std::move(distinct);
  out.epsilon = samples.epsilon;
  const auto& best = out.candidates.front().embedding.joints;
  out.bone_contours.resize(skeleton.nodes());
  for (int n = 1; n < skeleton.nodes(); ++n)
    for (int k : bone_segment(samples, best[skeleton.node_parent[n]], best[n]))
      out.bone_contours[n].push_back(samples.samples[k].point);
  return out;
}

}  // namespace sketchlift::gesture
