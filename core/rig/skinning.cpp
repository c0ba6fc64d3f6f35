// core/rig/skinning.cpp
#include "core/rig/skinning.h"

#include <cmath>
#include <string>

#include "core/errors.h"

namespace sketchlift::rig {

std::vector<Eigen::Matrix4d> skinning_matrices(const Rig& rig,
                                               const std::vector<Eigen::Matrix4d>& world) {
  if (world.size() != rig.joints.size() || rig.inverse_bind.size() != rig.joints.size())
    throw InvalidInput("/inverse_bind", "need one world transform and one inverse bind matrix "
                                        "per joint (" + std::to_string(rig.joints.size()) +
                                        " joints)");
  std::vector<Eigen::Matrix4d> s(world.size());
  for (size_t j = 0; j < world.size(); ++j) s[j] = world[j] * rig.inverse_bind[j];
  return s;
}

TriangleMesh skin_mesh(const SkinnedMesh& mesh, const std::vector<Eigen::Matrix4d>& skinning,
                       int mesh_index) {
  const std::string where = "/meshes/" + std::to_string(mesh_index);
  const size_t n = mesh.positions.size();
  if (mesh.joints.size() != n || mesh.weights.size() != n)
    throw InvalidInput(where + "/joints", "every vertex needs four joint indices and weights");
  const int nj = static_cast<int>(skinning.size());
  TriangleMesh out;
  out.vertices.resize(n);
  out.triangles = mesh.triangles;
  for (size_t v = 0; v < n; ++v) {
    const Eigen::Vector4d& w = mesh.weights[v];
    double sum = 0.0;
    for (int k = 0; k < 4; ++k) {
      if (!std::isfinite(w[k]) || w[k] < 0.0)
        throw InvalidInput(where + "/weights/" + std::to_string(v),
                           "skin weights must be finite and non-negative");
      sum += w[k];
    }
    if (sum <= 0.0)
      throw InvalidInput(where + "/weights/" + std::to_string(v),
                         "vertex " + std::to_string(v) + " has no skin weight");
    const Eigen::Vector4d p(mesh.positions[v].x(), mesh.positions[v].y(), mesh.positions[v].z(),
                            1.0);
    Eigen::Vector4d acc = Eigen::Vector4d::Zero();
    for (int k = 0; k < 4; ++k) {
      if (w[k] == 0.0) continue;
      const int j = mesh.joints[v][k];
      if (j < 0 || j >= nj)
        throw InvalidInput(where + "/joints/" + std::to_string(v),
                           "joint index " + std::to_string(j) + " is out of range");
      acc += (w[k] / sum) * (skinning[j] * p);
    }
    out.vertices[v] = acc.head<3>();
  }
  const int nv = static_cast<int>(n);
  for (size_t t = 0; t < out.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      if (out.triangles[t][k] < 0 || out.triangles[t][k] >= nv)
        throw InvalidInput(where + "/triangles/" + std::to_string(t),
                           "vertex index out of range");
  return out;
}

TriangleMesh skin_rig(const Rig& rig, const std::vector<Eigen::Matrix4d>& world) {
  const std::vector<Eigen::Matrix4d> s = skinning_matrices(rig, world);
  TriangleMesh all;
  for (size_t m = 0; m < rig.meshes.size(); ++m) {
    TriangleMesh part = skin_mesh(rig.meshes[m], s, static_cast<int>(m));
    const int offset = static_cast<int>(all.vertices.size());
    all.vertices.insert(all.vertices.end(), part.vertices.begin(), part.vertices.end());
    for (const auto& t : part.triangles)
      all.triangles.push_back(t + Eigen::Vector3i::Constant(offset));
  }
  return all;
}

}  // namespace sketchlift::rig
