// tests/core/rig_fixtures.h — small rigs and meshes built in code for the rig/contour tests.
#pragma once
#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "core/mesh/triangle_mesh.h"
#include "core/rig/rig.h"

namespace sketchlift::testing {

/// A chain j0 -> j1 -> ... of `joints` joints with unit bones along +x and identity inverse
/// binds, no meshes: for the stages where only the tree and the bind positions matter.
inline rig::Rig unit_chain(int joints) {
  rig::Rig rig;
  for (int j = 0; j < joints; ++j) {
    rig::Joint joint;
    joint.name = "j" + std::to_string(j);
    joint.parent = j - 1;
    if (j > 0) joint.rest.translation = Vec3(1, 0, 0);
    rig.joints.push_back(joint);
    rig.inverse_bind.push_back(Eigen::Matrix4d::Identity());
  }
  return rig;
}

/// A closed tube of radius r from y=0 to y=2 along +y (rings every 0.125, `segments`
/// around), two joints: joint 0 at the origin, joint 1 at (0,1,0) (child of 0). Vertices
/// with y < 0.75 follow joint 0, y > 1.25 joint 1, linear blend in between. Caps are fans.
inline rig::Rig two_bone_tube(int segments = 16, double r = 0.2) {
  rig::Rig rig;
  rig::Joint j0;
  j0.name = "lower";
  rig::Joint j1;
  j1.name = "upper";
  j1.parent = 0;
  j1.rest.translation = Vec3(0, 1, 0);
  rig.joints = {j0, j1};
  Eigen::Matrix4d ib0 = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d ib1 = Eigen::Matrix4d::Identity();
  ib1(1, 3) = -1.0;
  rig.inverse_bind = {ib0, ib1};
  rig::SkinnedMesh m;
  const int rings = 17;
  for (int i = 0; i < rings; ++i) {
    const double y = 2.0 * i / (rings - 1);
    const double w1 = std::clamp((y - 0.75) / 0.5, 0.0, 1.0);
    for (int s = 0; s < segments; ++s) {
      const double a = 2.0 * M_PI * s / segments;
      m.positions.emplace_back(r * std::cos(a), y, -r * std::sin(a));
      m.joints.emplace_back(0, 1, 0, 0);
      m.weights.emplace_back(1.0 - w1, w1, 0, 0);
    }
  }
  auto id = [&](int i, int s) { return i * segments + (s % segments); };
  for (int i = 0; i + 1 < rings; ++i)
    for (int s = 0; s < segments; ++s) {
      // outward CCW: ring i at angle s, s+1 then ring i+1
      m.triangles.emplace_back(id(i, s), id(i, s + 1), id(i + 1, s + 1));
      m.triangles.emplace_back(id(i, s), id(i + 1, s + 1), id(i + 1, s));
    }
  const int bottom = static_cast<int>(m.positions.size());
  m.positions.emplace_back(0, 0, 0);
  m.joints.emplace_back(0, 1, 0, 0);
  m.weights.emplace_back(1, 0, 0, 0);
  const int top = bottom + 1;
  m.positions.emplace_back(0, 2, 0);
  m.joints.emplace_back(0, 1, 0, 0);
  m.weights.emplace_back(0, 1, 0, 0);
  for (int s = 0; s < segments; ++s) {
    m.triangles.emplace_back(bottom, id(0, s + 1), id(0, s));
    m.triangles.emplace_back(top, id(rings - 1, s), id(rings - 1, s + 1));
  }
  rig.meshes.push_back(std::move(m));
  return rig;
}

/// Icosphere (subdivided icosahedron) of radius r around c, CCW outward.
inline TriangleMesh icosphere(int subdivisions, double r = 1.0, const Vec3& c = Vec3::Zero()) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                         {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (auto& p : v) p.normalize();
  std::vector<Eigen::Vector3i> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                    {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                    {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                    {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      return mid[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<Eigen::Vector3i> g;
    for (const auto& tri : f) {
      const int a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]),
                c2 = midpoint(tri[2], tri[0]);
      g.emplace_back(tri[0], a, c2);
      g.emplace_back(tri[1], b, a);
      g.emplace_back(tri[2], c2, b);
      g.emplace_back(a, b, c2);
    }
    f = std::move(g);
  }
  TriangleMesh m;
  for (const auto& p : v) m.vertices.push_back(c + r * p);
  m.triangles = f;
  return m;
}

/// Cylinder of radius r around the y axis from y=0 to y=h, `segments` around, `stacks`
/// along; capped with centre fans when `capped`. CCW outward.
inline TriangleMesh cylinder(int segments, int stacks, double r, double h, bool capped) {
  TriangleMesh m;
  for (int i = 0; i <= stacks; ++i)
    for (int s = 0; s < segments; ++s) {
      const double a = 2.0 * M_PI * s / segments;
      m.vertices.emplace_back(r * std::cos(a), h * i / stacks, -r * std::sin(a));
    }
  auto id = [&](int i, int s) { return i * segments + (s % segments); };
  for (int i = 0; i < stacks; ++i)
    for (int s = 0; s < segments; ++s) {
      m.triangles.emplace_back(id(i, s), id(i, s + 1), id(i + 1, s + 1));
      m.triangles.emplace_back(id(i, s), id(i + 1, s + 1), id(i + 1, s));
    }
  if (capped) {
    const int b = static_cast<int>(m.vertices.size());
    m.vertices.emplace_back(0, 0, 0);
    m.vertices.emplace_back(0, h, 0);
    for (int s = 0; s < segments; ++s) {
      m.triangles.emplace_back(b, id(0, s + 1), id(0, s));
      m.triangles.emplace_back(b + 1, id(stacks, s), id(stacks, s + 1));
    }
  }
  return m;
}

}  // namespace sketchlift::testing
