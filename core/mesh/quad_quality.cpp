#include "core/mesh/quad_quality.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>

namespace sketchlift {

std::array<double, 4> scaled_jacobians(const Vec3& p0, const Vec3& p1, const Vec3& p2,
                                       const Vec3& p3) {
  const std::array<const Vec3*, 4> p{&p0, &p1, &p2, &p3};
  const Vec3 normal = (p2 - p0).cross(p3 - p1);
  const double nn = normal.norm();
  std::array<double, 4> out{};
  for (int k = 0; k < 4; ++k) {
    const Vec3 a = *p[static_cast<size_t>((k + 1) % 4)] - *p[static_cast<size_t>(k)];
    const Vec3 b = *p[static_cast<size_t>((k + 3) % 4)] - *p[static_cast<size_t>(k)];
    const double den = a.norm() * b.norm() * nn;
    out[static_cast<size_t>(k)] = den > 0 ? a.cross(b).dot(normal) / den : 0.0;
  }
  return out;
}

QuadQuality quad_quality(const PolyMesh& mesh) {
  QuadQuality q;
  q.face_min.assign(mesh.faces.size(), std::numeric_limits<double>::quiet_NaN());
  double total = 0;
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& face = mesh.faces[f];
    if (face.size() != 4) continue;
    const auto& v = mesh.vertices;
    const auto sj = scaled_jacobians(v[static_cast<size_t>(face[0])], v[static_cast<size_t>(face[1])],
                                     v[static_cast<size_t>(face[2])], v[static_cast<size_t>(face[3])]);
    const double m = *std::min_element(sj.begin(), sj.end());
    q.face_min[f] = m;
    q.min = q.quads == 0 ? m : std::min(q.min, m);
    total += m;
    ++q.quads;
  }
  if (q.quads > 0) q.mean = total / q.quads;
  return q;
}

std::vector<char> folded_faces(const PolyMesh& mesh, const std::vector<int>& group) {
  const QuadQuality quality = quad_quality(mesh);
  const auto& v = mesh.vertices;
  std::vector<char> folded(mesh.faces.size(), 0);
  std::vector<Vec3> normal;
  normal.reserve(mesh.faces.size());
  // Every edge as (low vertex, high vertex, face); equal keys end up next to each other.
  std::vector<std::array<int, 3>> edges;
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& face = mesh.faces[f];
    if (face.size() == 4) {
      if (!(quality.face_min[f] > 0)) folded[f] = 1;
      normal.push_back((v[face[2]] - v[face[0]]).cross(v[face[3]] - v[face[1]]));
    } else {
      normal.push_back((v[face[1]] - v[face[0]]).cross(v[face[2]] - v[face[0]]));
    }
    for (size_t k = 0; k < face.size(); ++k) {
      const auto [lo, hi] = std::minmax(face[k], face[(k + 1) % face.size()]);
      edges.push_back({lo, hi, static_cast<int>(f)});
    }
  }
  std::sort(edges.begin(), edges.end());
  for (size_t i = 0; i + 1 < edges.size(); ++i) {
    const auto& a = edges[i];
    for (size_t j = i + 1; j < edges.size() && edges[j][0] == a[0] && edges[j][1] == a[1]; ++j) {
      const auto fa = static_cast<size_t>(a[2]);
      const auto fb = static_cast<size_t>(edges[j][2]);
      if (group[fa] == group[fb] && normal[fa].dot(normal[fb]) < 0) folded[fa] = folded[fb] = 1;
    }
  }
  return folded;
}

}  // namespace sketchlift
