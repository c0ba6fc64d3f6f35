// core/gesture/joint_radii.cpp
#include "core/gesture/joint_radii.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "core/rig/forward_kinematics.h"
#include "core/rig/skinning.h"

namespace sketchlift::gesture {
namespace {

/// Sphere radius and PCA range of the `fraction` nearest points to `centre`.
JointRadius fit_region(std::vector<Vec3> points, const Vec3& centre, double fraction) {
  std::sort(points.begin(), points.end(), [&](const Vec3& a, const Vec3& b) {
    return (a - centre).squaredNorm() < (b - centre).squaredNorm();
  });
  const size_t k = std::max<size_t>(4, static_cast<size_t>(fraction * points.size()));
  points.resize(std::min(k, points.size()));
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  double sum_sq = 0.0;
  for (const Vec3& p : points) {
    const Vec3 d = p - centre;
    c += d * d.transpose();
    sum_sq += d.squaredNorm();
  }
  c /= static_cast<double>(points.size());
  JointRadius r;
  r.radius = std::sqrt(sum_sq / points.size());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(c);
  // A ring of radius R in a plane has variance R^2/2 along each in-plane axis.
  const double a = std::sqrt(2.0 * std::max(0.0, eig.eigenvalues()(2)));
  const double b = std::sqrt(2.0 * std::max(0.0, eig.eigenvalues()(1)));
  r.min = std::clamp(b, 0.5 * r.radius, r.radius);
  r.max = std::clamp(a, r.radius, 1.5 * r.radius);
  return r;
}

}  // namespace

std::vector<JointRadius> joint_radii(const rig::Rig& rig, const JointRadiiOptions& options) {
  const int n = static_cast<int>(rig.joints.size());
  const auto world = rig::bind_world_transforms(rig);
  const auto joints = rig::joint_positions(world);
  const TriangleMesh mesh = rig::skin_rig(rig, world);
  std::vector<std::vector<Vec3>> influenced(n);
  size_t base = 0;
  for (const rig::SkinnedMesh& m : rig.meshes) {
    for (size_t v = 0; v < m.positions.size(); ++v)
      for (int k = 0; k < 4; ++k)
        if (m.weights[v](k) > 0.25) influenced[m.joints[v](k)].push_back(mesh.vertices[base + v]);
    base += m.positions.size();
  }
  std::vector<double> longest(n, 0.0);
  for (int j = 0; j < n; ++j) {
    const int p = rig.joints[j].parent;
    if (p < 0) continue;
    const double l = (joints[j] - joints[p]).norm();
    longest[j] = std::max(longest[j], l);
    longest[p] = std::max(longest[p], l);
  }
  std::vector<JointRadius> out(n);
  for (int j = 0; j < n; ++j) {
    if (influenced[j].size() >= 4) {
      out[j] = fit_region(std::move(influenced[j]), joints[j], options.region_fraction);
    } else {
      const double r = options.fallback_fraction * longest[j];
      out[j] = {r, r, r};
    }
  }
  return out;
}

}  // namespace sketchlift::gesture
