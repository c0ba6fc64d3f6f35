// core/gesture/view_fit.cpp
#include "core/gesture/view_fit.h"

#include <algorithm>
#include <cmath>

#include "core/contour/view.h"

namespace sketchlift::gesture {

std::vector<int> torso_nodes(const GestureSkeleton& s) {
  std::vector<char> in(s.nodes(), 0);
  in[0] = 1;
  for (int n = 0; n < s.nodes(); ++n)
    if (s.node_children[n].size() >= 2 || n == 0) {
      in[n] = 1;
      for (int c : s.node_children[n]) in[c] = 1;
    }
  std::vector<int> out;
  for (int n = 0; n < s.nodes(); ++n)
    if (in[n]) out.push_back(n);
  if (out.size() < 3) {
    out.clear();
    for (int n = 0; n < s.nodes(); ++n) out.push_back(n);
  }
  return out;
}

std::vector<ViewFit> fit_views(const GestureSkeleton& s, const std::vector<Vec2>& embedding,
                               double scale, const ViewFitOptions& options) {
  const std::vector<int> torso = torso_nodes(s);
  Vec2 target_mean = Vec2::Zero();
  for (int n : torso) target_mean += embedding[n];
  target_mean /= static_cast<double>(torso.size());
  std::vector<ViewFit> out;
  for (double yaw = 0; yaw < 360 - 1e-9; yaw += options.yaw_step_degrees) {
    ViewFit best;
    best.error = std::numeric_limits<double>::infinity();
    for (double pitch = -options.max_pitch_degrees; pitch <= options.max_pitch_degrees + 1e-9;
         pitch += options.pitch_step_degrees) {
      const Eigen::Matrix3d r = contour::view_rotation({yaw, pitch, 0.0});
      std::vector<Vec2> q;
      Vec2 mean = Vec2::Zero();
      for (int n : torso) {
        const Vec3 p = scale * (r * s.bind[s.node_joint[n]]);
        q.emplace_back(p.x(), p.y());
        mean += q.back();
      }
      mean /= static_cast<double>(torso.size());
      double dot = 0, cross = 0;
      for (size_t k = 0; k < torso.size(); ++k) {
        const Vec2 a = q[k] - mean, b = embedding[torso[k]] - target_mean;
        dot += a.dot(b);
        cross += a.x() * b.y() - a.y() * b.x();
      }
      const double roll = std::atan2(cross, dot);
      const Eigen::Matrix2d rot2 = Eigen::Rotation2Dd(roll).toRotationMatrix();
      double err = 0;
      for (size_t k = 0; k < torso.size(); ++k)
        err += (rot2 * (q[k] - mean) - (embedding[torso[k]] - target_mean)).squaredNorm();
      err = std::sqrt(err / torso.size());
      if (err < best.error) {
        Eigen::Matrix3d rz = Eigen::Matrix3d::Identity();
        rz.topLeftCorner<2, 2>() = rot2;
        best.rotation = rz * r;
        best.yaw_degrees = yaw;
        best.pitch_degrees = pitch;
        best.roll_degrees = roll * 180.0 / M_PI;
        best.error = err;
      }
    }
    out.push_back(best);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const ViewFit& a, const ViewFit& b) { return a.error < b.error; });
  return out;
}

}  // namespace sketchlift::gesture
