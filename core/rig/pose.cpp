// core/rig/pose.cpp
#include "core/rig/pose.h"

#include <Eigen/SVD>
#include <cmath>

#include "core/errors.h"
#include "core/rig/forward_kinematics.h"
#include "core/rig/skinning.h"

namespace sketchlift::rig {
namespace {

/// Closest rotation to the linear part of `m` (polar decomposition), as a quaternion.
Eigen::Quaterniond rotation_part(const Eigen::Matrix4d& m) {
  const Eigen::Matrix3d a = m.topLeftCorner<3, 3>();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d r = svd.matrixU() * svd.matrixV().transpose();
  if (r.determinant() < 0) {
    Eigen::Matrix3d u = svd.matrixU();
    u.col(2) *= -1.0;
    r = u * svd.matrixV().transpose();
  }
  return Eigen::Quaterniond(r).normalized();
}

bool finite(const Eigen::Quaterniond& q) { return q.coeffs().allFinite(); }

}  // namespace

Eigen::Quaterniond axis_angle(const Vec3& axis, double radians, const std::string& pointer) {
  if (!axis.allFinite() || !std::isfinite(radians))
    throw InvalidInput(pointer, "rotation axis and angle must be finite");
  const double n = axis.norm();
  if (n < 1e-12) throw InvalidInput(pointer, "rotation axis must not be zero");
  return Eigen::Quaterniond(Eigen::AngleAxisd(radians, axis / n));
}

int find_joint(const Rig& rig, const std::string& name) {
  for (size_t j = 0; j < rig.joints.size(); ++j)
    if (rig.joints[j].name == name) return static_cast<int>(j);
  return -1;
}

PosedRig apply_pose(const Rig& rig, const Pose& pose) {
  const int n = static_cast<int>(rig.joints.size());
  if (!pose.root_translation.allFinite())
    throw InvalidInput("/root/translation", "root translation must be finite");
  PosedRig posed;
  posed.local.reserve(n);
  for (const Joint& j : rig.joints) posed.local.push_back(j.rest);

  std::vector<Eigen::Matrix4d> bind_world;  // computed only if a World rotation needs it
  std::vector<int> seen(n, -1);
  for (size_t k = 0; k < pose.rotations.size(); ++k) {
    const JointRotation& r = pose.rotations[k];
    const std::string at = "/joints/" + std::to_string(k);
    if (r.joint < 0 || r.joint >= n)
      throw InvalidInput(at + "/joint", "joint index " + std::to_string(r.joint) +
                                            " is out of range (rig has " + std::to_string(n) +
                                            " joints)");
    if (seen[r.joint] >= 0)
      throw InvalidInput(at + "/joint", "joint " + std::to_string(r.joint) +
                                            " is already posed by entry " +
                                            std::to_string(seen[r.joint]));
    seen[r.joint] = static_cast<int>(k);
    if (!finite(r.rotation) || r.rotation.norm() < 1e-12)
      throw InvalidInput(at + "/rotation", "rotation must be a finite, non-zero quaternion");
    const Eigen::Quaterniond q = r.rotation.normalized();
    Transform& t = posed.local[r.joint];
    const Eigen::Quaterniond rest = rig.joints[r.joint].rest.rotation.normalized();
    switch (r.frame) {
      case RotationFrame::Local:
        t.rotation = (rest * q).normalized();
        break;
      case RotationFrame::World: {
        if (bind_world.empty()) bind_world = bind_world_transforms(rig);
        const Eigen::Quaterniond b = rotation_part(bind_world[r.joint]);
        t.rotation = (rest * (b.conjugate() * q * b)).normalized();
        break;
      }
      case RotationFrame::Node:
        t.rotation = q;
        break;
    }
  }
  if (!pose.root_translation.isZero(0.0)) {
    for (int j = 0; j < n; ++j) {
      if (rig.joints[j].parent >= 0) continue;
      const Eigen::Matrix3d pw = rig.joints[j].parent_world.topLeftCorner<3, 3>();
      posed.local[j].translation += pw.inverse() * pose.root_translation;
    }
  }
  posed.world = joint_world_transforms(rig, posed.local);
  posed.joint_positions = joint_positions(posed.world);
  return posed;
}

PosedRig bind_pose(const Rig& rig) { return apply_pose(rig, Pose{}); }

TriangleMesh posed_mesh(const Rig& rig, const PosedRig& posed) {
  return skin_rig(rig, posed.world);
}

Pose pose_from_local_transforms(const Rig& rig, const std::vector<Transform>& local) {
  const int n = static_cast<int>(rig.joints.size());
  if (static_cast<int>(local.size()) != n)
    throw InvalidInput("/joints", "expected " + std::to_string(n) + " local transforms");
  Pose pose;
  bool have_offset = false;
  for (int j = 0; j < n; ++j) {
    pose.rotations.push_back({j, RotationFrame::Node, local[j].rotation});
    const Vec3 dt = local[j].translation - rig.joints[j].rest.translation;
    const double tol = 1e-9 * (1.0 + rig.joints[j].rest.translation.norm());
    if (rig.joints[j].parent >= 0) {
      if (dt.norm() > tol)
        throw InvalidInput("/joints/" + std::to_string(j) + "/translation",
                           "only root joints may move; joint " + std::to_string(j) +
                               " changed its translation");
      continue;
    }
    const Vec3 offset = rig.joints[j].parent_world.topLeftCorner<3, 3>() * dt;
    if (have_offset && (offset - pose.root_translation).norm() > tol)
      throw InvalidInput("/joints/" + std::to_string(j) + "/translation",
                         "all root joints must move by the same offset");
    pose.root_translation = offset;
    have_offset = true;
  }
  return pose;
}

}  // namespace sketchlift::rig
