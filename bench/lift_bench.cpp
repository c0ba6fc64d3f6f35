// bench/lift_bench.cpp — the 3D lift of thesis 5.7 alone on the gesture suite's 57 cases
// (gesture_bench's rigs, poses and views): pose_3d fed the TRUE 2D joints at the true
// scale, from the view fitted to the true 2D torso (gesture_bench's t2d_err3d) and from the
// true view (t2d_tv_err3d), beside the bind pose's error, as fractions of the height.
// Run: build/bench/lift_bench [FILTER]   (FILTER: substring of "rig/pose/view"); 2 s for all.
//      SKETCHLIFT_LIFT_EV, _PARALLEL, _PARALLEL_GAP, _SYMMETRY, _CONTACT, _SMOOTH, _SIGMA_F,
//      _KICK set the Pose3dOptions of the same names (foreshortening_weight, parallel_weight,
//      parallel_max_gap, symmetry_weight, contact_weight, smooth_weight, sigma_f,
//      kick_degrees). SKETCHLIFT_LIFT_DUMP=1 prints every node's true and lifted position;
//      SKETCHLIFT_LIFT_CANDIDATES=1 also runs pose_from_gesture on the rendered drawing and
//      prints every lifted candidate's ranking terms and 3D error (SKETCHLIFT_LIFT_TWIST,
//      _FRONT set twist_weight, front_weight; SKETCHLIFT_GESTURE_KNOWN_SCALE=1 passes the scale).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "api/contour_render.h"
#include "api/gltf_reader.h"
#include "api/svg_reader.h"
#include "core/deadline.h"
#include "core/gesture/pose_from_gesture.h"
#include "bench/shared_rigs.h"
#include "bench/suite_views.h"
#include "core/contour/character_drawing.h"
#include "core/errors.h"
#include "core/eval/joint_error.h"
#include "core/gesture/joint_radii.h"
#include "core/gesture/pose_3d.h"
#include "core/gesture/view_fit.h"
#include "core/rig/forward_kinematics.h"
#include "core/rig/joint_roles.h"
#include "core/rig/pose_library.h"

using namespace sketchlift;

namespace {

using bench::front_yaw;
using bench::kViews;
using bench::quadruped_stance;
using bench::ViewSpec;

double env(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v ? std::atof(v) : fallback;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

}  // namespace

int main(int argc, char** argv) {
  const std::string filter = argc > 1 ? argv[1] : "";
  gesture::Pose3dOptions po;
  po.symmetry_weight = env("SKETCHLIFT_LIFT_SYMMETRY", po.symmetry_weight);
  po.contact_weight = env("SKETCHLIFT_LIFT_CONTACT", po.contact_weight);
  po.smooth_weight = env("SKETCHLIFT_LIFT_SMOOTH", po.smooth_weight);
  po.sigma_f = env("SKETCHLIFT_LIFT_SIGMA_F", po.sigma_f);
  po.foreshortening_weight = env("SKETCHLIFT_LIFT_EV", po.foreshortening_weight);
  po.kick_degrees = env("SKETCHLIFT_LIFT_KICK", po.kick_degrees);
  po.parallel_weight = env("SKETCHLIFT_LIFT_PARALLEL", po.parallel_weight);
  po.parallel_max_gap = env("SKETCHLIFT_LIFT_PARALLEL_GAP", po.parallel_max_gap);
  std::map<std::string, std::vector<double>> fitted, true_view, bind_err;
  std::map<std::string, int> beats;
  for (const char* file : {"RiggedFigure.glb", "CesiumMan.glb", "RobotExpressive.glb", "Fox.glb"}) {
    const rig::Rig rig = bench::shared_rig(file);
    const bool quad = std::string(file) == "Fox.glb";
    const gesture::GestureSkeleton s = gesture::gesture_skeleton(rig);
    const Vec3 forward = bench::forward_of(rig);
    const double front = front_yaw(rig);
    const std::vector<std::string> poses =
        quad ? std::vector<std::string>{"stance"} : rig::pose_library_names();
    for (const std::string& pose_name : poses)
      for (const ViewSpec& v : kViews) {
        const std::string name = std::string(file) + "/" + pose_name + "/" + v.name;
        if (name.find(filter) == std::string::npos) continue;
        const rig::Pose pose = quad ? quadruped_stance(rig) : rig::library_pose(rig, pose_name);
        contour::CharacterDrawingOptions o;
        o.view = {front + v.yaw_offset, v.pitch, 0};
        o.fit.height_px = 600;
        const contour::CharacterDrawing truth = contour::draw_character(rig, pose, o);
        double lo = 1e300, hi = -1e300;
        for (const Vec3& p : truth.joints) { lo = std::min(lo, p.y()); hi = std::max(hi, p.y()); }
        const double height = hi - lo;
        gesture::Pose3dInput in;
        in.rig = &rig;
        in.skeleton = &s;
        in.scale = truth.fit.view.scale;
        in.forward = forward;
        for (int n = 0; n < s.nodes(); ++n) in.embedding.push_back(truth.joints[s.node_joint[n]].head<2>());
        const std::vector<gesture::JointRadius> radii = gesture::joint_radii(rig);
        for (int n = 0; n < s.nodes(); ++n) in.radius.push_back(radii[s.node_joint[n]].radius * in.scale);
        std::vector<Vec3> bind;
        for (const Vec3& p : rig::joint_positions(rig::bind_world_transforms(rig)))
          bind.push_back(truth.fit.view.to_drawing(p));
        const double b = eval::joint_error(bind, truth.joints, height).mean;
        in.view = gesture::fit_views(s, in.embedding, in.scale).front().rotation;
        const gesture::Pose3d pf = gesture::solve_pose_3d(in, po);
        const double ef = eval::joint_error(pf.positions, truth.joints, height).mean;
        if (std::getenv("SKETCHLIFT_LIFT_DUMP")) {
          const auto je = eval::joint_error(pf.positions, truth.joints, height);
          for (int n = 0; n < s.nodes(); ++n) {
            const int j = s.node_joint[n];
            const Vec3 a = pf.positions[j] + je.translation, t = truth.joints[j];
            std::printf("  %2d %-22s par %2d  err %.3f  true %7.1f %7.1f %7.1f  got %7.1f %7.1f %7.1f\n", n,
                        rig.joints[j].name.c_str(), s.node_parent[n], je.per_joint[j], t.x(), t.y(), t.z(),
                        a.x(), a.y(), a.z());
          }
        }
        if (std::getenv("SKETCHLIFT_LIFT_CANDIDATES")) {
          o.contours.chains.min_length = 2.0;
          o.contours.chains.smoothing_iterations = 1;
          const api::ContourRender render = api::render_contours(rig, pose, o);
          const Drawing drawing = api::read_svg(render.svg, {}, api::Limits{});
          gesture::PoseFromGestureOptions go;
          go.pose = po;
          go.candidates = 12;
          go.distinct_fraction = 0.0;
          go.twist_weight = env("SKETCHLIFT_LIFT_TWIST", go.twist_weight);
          go.front_weight = env("SKETCHLIFT_LIFT_FRONT", go.front_weight);
          if (std::getenv("SKETCHLIFT_GESTURE_KNOWN_SCALE")) go.scale = truth.fit.view.scale;
          const auto r = gesture::pose_from_gesture(rig, drawing, go, Deadline(120));
          for (const auto& c : r.candidates) {
            const double deg = Eigen::AngleAxisd(Eigen::Matrix3d(c.pose.view.rotation *
                                                                 truth.fit.view.rotation.transpose())).angle() * 180 / M_PI;
            std::printf("   cand score %.3f  ematch %.3f  e3d %.3f  twist %.2f  facing %+.2f  view %3.0f  err3d %.3f\n",
                        c.score, c.embedding.score(), c.pose.energy, c.twist, c.facing, deg,
                        eval::joint_error(c.pose.positions, truth.joints, height).mean);
          }
        }
        in.view = truth.fit.view.rotation;
        const gesture::Pose3d pt = gesture::solve_pose_3d(in, po);
        const double et = eval::joint_error(pt.positions, truth.joints, height).mean;
        std::printf("%-44s t2d %.3f  tv %.3f  bind %.3f  E %.3f/%.3f it %d\n", name.c_str(), ef, et, b,
                    pf.energy, pt.energy, pf.iterations);
        std::fflush(stdout);
        fitted[file].push_back(ef);
        true_view[file].push_back(et);
        bind_err[file].push_back(b);
        beats[file] += ef < b;
      }
  }
  for (auto& [file, v] : fitted) {
    std::printf("%-20s t2d %.3f/%.3f/%.3f  tv median %.3f  bind median %.3f  beat bind %d/%zu\n",
                file.c_str(), *std::min_element(v.begin(), v.end()), median(v),
                *std::max_element(v.begin(), v.end()), median(true_view[file]), median(bind_err[file]),
                beats[file], v.size());
  }
  return 0;
}
