// core/rig/rig.h — a skinned character: joint hierarchy, bind pose and skinned meshes.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/geometry/types.h"

namespace sketchlift::rig {

/// A local transform as glTF nodes carry it: M = T * R * S.
struct Transform {
  Vec3 translation = Vec3::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Vec3 scale = Vec3::Ones();

  Eigen::Matrix4d matrix() const {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topLeftCorner<3, 3>() = rotation.normalized().toRotationMatrix() * scale.asDiagonal();
    m.topRightCorner<3, 1>() = translation;
    return m;
  }
};

/// One joint of the skeleton.
struct Joint {
  std::string name;  ///< node name, or a structural name ("joint_3") when the node has none
  int node = -1;     ///< glTF node index, -1 when the rig did not come from glTF
  int parent = -1;   ///< index into Rig::joints, -1 for a root joint
  Transform rest;    ///< local transform relative to the parent joint in the bind pose
  /// World transform of the (non-joint) ancestors of a root joint; identity for the others.
  Eigen::Matrix4d parent_world = Eigen::Matrix4d::Identity();
};

/// A triangle mesh bound to the skeleton with up to four influences per vertex.
struct SkinnedMesh {
  std::vector<Vec3> positions;            ///< bind-pose positions in the mesh's own space
  std::vector<Eigen::Vector3i> triangles; ///< counter-clockwise seen from outside
  std::vector<Eigen::Vector4i> joints;    ///< per vertex: indices into Rig::joints
  std::vector<Eigen::Vector4d> weights;   ///< per vertex: non-negative, summing to 1
};

/// A rig as read from glTF: joints in `skins[0].joints` order (a parent may follow its
/// child), one inverse bind matrix per joint, and every mesh skinned by that skin.
struct Rig {
  std::vector<Joint> joints;
  std::vector<Eigen::Matrix4d> inverse_bind;
  std::vector<SkinnedMesh> meshes;
};

}  // namespace sketchlift::rig
