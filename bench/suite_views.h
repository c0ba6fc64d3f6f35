// bench/suite_views.h — the views and the quadruped stance of the ground-truth suites
// (gesture_bench, lift_bench, ground_truth_bench, canvas_bench): one definition for all.
#pragma once

#include <cmath>
#include <numbers>

#include "core/errors.h"
#include "core/gesture/gesture_skeleton.h"
#include "core/rig/joint_roles.h"
#include "core/rig/pose.h"

namespace sketchlift::bench {

/// A camera placed round the character from its front.
struct ViewSpec {
  const char* name;
  double yaw_offset;  ///< degrees around the character from its front, toward its left
  double pitch;
};
inline constexpr ViewSpec kViews[] = {{"front", 0, 5}, {"three_quarter", 45, 10}, {"side", 90, 0}};

/// Camera yaw (degrees) that looks at the character's front: the view direction is -forward.
inline double front_yaw(const rig::JointRoles& r) {
  return std::atan2(r.forward.x(), r.forward.z()) * 180.0 / std::numbers::pi;
}

/// The rig's forward direction from its structure; +Z (glTF's front) when it has no joint
/// roles.
inline Vec3 forward_of(const rig::Rig& rig) {
  try {
    return rig::find_joint_roles(rig).forward;
  } catch (const Error&) {
    return Vec3::UnitZ();
  }
}

/// Camera yaw (degrees) that looks at the front of forward_of(rig).
inline double front_yaw(const rig::Rig& rig) {
  const Vec3 f = forward_of(rig);
  return std::atan2(f.x(), f.z()) * 180.0 / std::numbers::pi;
}

/// The quadruped's stance: each pair of mirror legs swings forward/back by 25 degrees about
/// the axis joining the pair's hips, the tail and neck stay; built from structure only.
inline rig::Pose quadruped_stance(const rig::Rig& rig) {
  const gesture::GestureSkeleton s = gesture::gesture_skeleton(rig);
  rig::Pose pose;
  for (const auto& group : s.symmetric_groups) {
    const int a = s.node_joint[group[0].first], b = s.node_joint[group[0].second];
    const Vec3 axis = s.bind[a] - s.bind[b];
    if (axis.norm() < 1e-9 || s.node_children[group[0].first].empty()) continue;
    const double swing = 25 * std::numbers::pi / 180;
    pose.rotations.push_back({a, rig::RotationFrame::World, rig::axis_angle(axis, swing)});
    pose.rotations.push_back({b, rig::RotationFrame::World, rig::axis_angle(axis, -swing)});
  }
  return pose;
}

}  // namespace sketchlift::bench
