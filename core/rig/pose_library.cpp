// core/rig/pose_library.cpp
#include "core/rig/pose_library.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/errors.h"
#include "core/rig/forward_kinematics.h"

namespace sketchlift::rig {
namespace {

double deg(double d) { return d * M_PI / 180.0; }

/// Builds a pose bone by bone, tracking each joint's accumulated world rotation (the
/// World-frame composition rule of pose.h: A_j = A_parent * R_j).
class PoseBuilder {
 public:
  PoseBuilder(const Rig& rig, const JointRoles& roles)
      : rig_(rig), roles_(roles), bind_world_(bind_world_transforms(rig)), bind_(joint_positions(bind_world_)),
        rotation_(rig.joints.size(), Eigen::Quaterniond::Identity()), set_(rig.joints.size(), 0) {}

  /// Body-frame direction (left, up, forward) -> world, normalised.
  Vec3 body(double l, double u, double f) const {
    return (l * roles_.left + u * roles_.up + f * roles_.forward).normalized();
  }

  /// World rotation of `joint` about a body axis (composes with an earlier one).
  void turn(int joint, const Vec3& axis, double degrees) {
    rotation_[joint] = Eigen::Quaterniond(Eigen::AngleAxisd(deg(degrees), axis)) * rotation_[joint];
    set_[joint] = 1;
  }

  /// Points the bone from limb.joints[bone] to its end (Limb::bone_end) along `target`.
  void aim(const Limb& limb, int bone, const Vec3& target) {
    if (bone < 0) return;
    const int j = limb.joints[bone];
    const Vec3 b = (limb.bone_end(bind_, bone) - bind_[j]).normalized();
    const Eigen::Quaterniond parent = accumulated(rig_.joints[j].parent);
    rotation_[j] = Eigen::Quaterniond::FromTwoVectors(b, parent.conjugate() * target);
    set_[j] = 1;
  }

  Pose pose() const {
    Pose p;
    for (size_t j = 0; j < rotation_.size(); ++j)
      if (set_[j]) p.rotations.push_back({static_cast<int>(j), RotationFrame::World, rotation_[j]});
    // feet on the ground: keep the lowest leg end at its bind height
    const PosedRig posed = apply_pose(rig_, p);
    double bind_low = std::numeric_limits<double>::infinity(), posed_low = bind_low;
    for (const Limb* l : {&roles_.left_leg, &roles_.right_leg}) {
      for (int j : l->joints) {
        bind_low = std::min(bind_low, bind_[j].dot(roles_.up));
        posed_low = std::min(posed_low, posed.joint_positions[j].dot(roles_.up));
      }
      if (l->lower + 1 == static_cast<int>(l->joints.size())) {  // the shin ends at the tip
        const int last = l->joints.back();
        const Eigen::Matrix4d m = posed.world[last] * bind_world_[last].inverse();
        bind_low = std::min(bind_low, l->tip.dot(roles_.up));
        posed_low = std::min(posed_low, (m * l->tip.homogeneous()).head<3>().dot(roles_.up));
      }
    }
    p.root_translation = (bind_low - posed_low) * roles_.up;
    return p;
  }

 private:
  Eigen::Quaterniond accumulated(int j) const {
    Eigen::Quaterniond a = Eigen::Quaterniond::Identity();
    for (; j >= 0; j = rig_.joints[j].parent) a = rotation_[j] * a;
    return a;
  }

  const Rig& rig_;
  const JointRoles& roles_;
  std::vector<Eigen::Matrix4d> bind_world_;
  std::vector<Vec3> bind_;
  std::vector<Eigen::Quaterniond> rotation_;
  std::vector<char> set_;
};

/// Arms hanging by the sides, legs straight down.
void relaxed(PoseBuilder& b, const JointRoles& r) {
  b.aim(r.left_arm, r.left_arm.upper, b.body(0.2, -1, 0));
  b.aim(r.left_arm, r.left_arm.lower, b.body(0.15, -1, 0.1));
  b.aim(r.right_arm, r.right_arm.upper, b.body(-0.2, -1, 0));
  b.aim(r.right_arm, r.right_arm.lower, b.body(-0.15, -1, 0.1));
  for (const Limb* l : {&r.left_leg, &r.right_leg}) {
    const double side = l == &r.left_leg ? 0.06 : -0.06;
    b.aim(*l, l->upper, b.body(side, -1, 0));
    b.aim(*l, l->lower, b.body(side, -1, 0));
  }
}

}  // namespace

const std::vector<std::string>& pose_library_names() {
  static const std::vector<std::string> names = {"standing", "walking",  "reaching",
                                                 "crouching", "twisting", "arms_crossed"};
  return names;
}

Pose library_pose(const Rig& rig, const std::string& name) {
  const auto& names = pose_library_names();
  if (std::find(names.begin(), names.end(), name) == names.end())
    throw InvalidInput("/pose", "unknown library pose \"" + name + "\"");
  const JointRoles r = find_joint_roles(rig);
  PoseBuilder b(rig, r);
  const int spine_mid = r.spine.size() > 2 ? r.spine[1] : r.chest;
  if (name == "standing") {
    relaxed(b, r);
  } else if (name == "walking") {
    b.aim(r.left_leg, r.left_leg.upper, b.body(0.05, -1, 0.5));
    b.aim(r.left_leg, r.left_leg.lower, b.body(0.05, -1, 0.15));
    b.aim(r.right_leg, r.right_leg.upper, b.body(-0.05, -1, -0.35));
    b.aim(r.right_leg, r.right_leg.lower, b.body(-0.05, -1, -0.75));
    b.aim(r.left_arm, r.left_arm.upper, b.body(0.2, -1, -0.45));
    b.aim(r.left_arm, r.left_arm.lower, b.body(0.15, -1, -0.2));
    b.aim(r.right_arm, r.right_arm.upper, b.body(-0.2, -1, 0.45));
    b.aim(r.right_arm, r.right_arm.lower, b.body(-0.1, -0.6, 1.0));
  } else if (name == "reaching") {
    b.turn(spine_mid, r.left, 15);  // lean forward
    relaxed(b, r);
    b.aim(r.right_arm, r.right_arm.upper, b.body(-0.15, 0.45, 1));
    b.aim(r.right_arm, r.right_arm.lower, b.body(-0.1, 0.55, 1));
  } else if (name == "crouching") {
    b.turn(spine_mid, r.left, 20);
    b.aim(r.left_leg, r.left_leg.upper, b.body(0.25, -0.35, 1));
    b.aim(r.left_leg, r.left_leg.lower, b.body(0.1, -1, -0.35));
    b.aim(r.right_leg, r.right_leg.upper, b.body(-0.25, -0.35, 1));
    b.aim(r.right_leg, r.right_leg.lower, b.body(-0.1, -1, -0.35));
    b.aim(r.left_arm, r.left_arm.upper, b.body(0.3, -0.3, 1));
    b.aim(r.left_arm, r.left_arm.lower, b.body(0.1, -0.1, 1));
    b.aim(r.right_arm, r.right_arm.upper, b.body(-0.3, -0.3, 1));
    b.aim(r.right_arm, r.right_arm.lower, b.body(-0.1, -0.1, 1));
  } else if (name == "twisting") {
    relaxed(b, r);
    b.turn(spine_mid, r.up, 25);
    b.turn(r.chest, r.up, 20);
    if (!r.neck.empty()) b.turn(r.neck[0], r.up, -25);
    b.aim(r.left_arm, r.left_arm.upper, b.body(1, -0.35, 0.25));
    b.aim(r.left_arm, r.left_arm.lower, b.body(0.6, 0.1, 1));
    b.aim(r.right_arm, r.right_arm.upper, b.body(-1, -0.35, -0.2));
    b.aim(r.right_arm, r.right_arm.lower, b.body(-1, -0.2, -0.3));
  } else if (name == "arms_crossed") {
    relaxed(b, r);
    // upper arms forward-down, forearms across the chest at two heights
    b.aim(r.left_arm, r.left_arm.upper, b.body(0.15, -0.75, 0.65));
    b.aim(r.left_arm, r.left_arm.lower, b.body(-1, 0.12, 0.35));
    b.aim(r.right_arm, r.right_arm.upper, b.body(-0.15, -0.6, 0.8));
    b.aim(r.right_arm, r.right_arm.lower, b.body(1, 0.3, 0.5));
    // and the right leg crossing in front of the left
    b.aim(r.right_leg, r.right_leg.upper, b.body(0.2, -1, 0.12));
    b.aim(r.right_leg, r.right_leg.lower, b.body(0.15, -1, 0.05));
  }
  return b.pose();
}

}  // namespace sketchlift::rig
