// core/mesh/untangle.cpp — local Laplacian repair of folded quads.
#include "core/mesh/untangle.h"

#include <algorithm>

#include "core/mesh/quad_quality.h"

namespace sketchlift {
namespace {

int count_folded(const std::vector<char>& folded) {
  return static_cast<int>(std::count(folded.begin(), folded.end(), 1));
}

/// Vertices within `rings` edge steps of a vertex of a folded face.
std::vector<char> neighbourhood(const PolyMesh& mesh, const std::vector<char>& folded,
                                const std::vector<std::vector<int>>& adjacent, int rings) {
  std::vector<char> in(mesh.vertices.size(), 0);
  std::vector<int> front;
  for (size_t f = 0; f < mesh.faces.size(); ++f)
    if (folded[f])
      for (int v : mesh.faces[f])
        if (!in[static_cast<size_t>(v)]) { in[static_cast<size_t>(v)] = 1; front.push_back(v); }
  for (int r = 0; r < rings; ++r) {
    std::vector<int> next;
    for (int v : front)
      for (int w : adjacent[static_cast<size_t>(v)])
        if (!in[static_cast<size_t>(w)]) { in[static_cast<size_t>(w)] = 1; next.push_back(w); }
    front = std::move(next);
  }
  return in;
}

}  // namespace

UntangleResult untangle_folds(PolyMesh& mesh, const std::vector<char>& fixed, const std::vector<int>& group,
                              const UntangleOptions& options) {
  UntangleResult out;
  std::vector<char> folded = folded_faces(mesh, group);
  out.folded_before = out.folded_after = count_folded(folded);
  if (out.folded_before == 0) return out;
  // Edge neighbours of every vertex, sorted and unique (deterministic sweeps).
  std::vector<std::vector<int>> adjacent(mesh.vertices.size());
  for (const auto& f : mesh.faces)
    for (size_t k = 0; k < f.size(); ++k) {
      const int a = f[k], b = f[(k + 1) % f.size()];
      adjacent[static_cast<size_t>(a)].push_back(b);
      adjacent[static_cast<size_t>(b)].push_back(a);
    }
  for (auto& a : adjacent) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  // Each group is repaired on its own (free vertices touch the faces of one group only):
  // all or nothing per group.
  std::vector<int> groups;
  for (size_t f = 0; f < folded.size(); ++f)
    if (folded[f]) groups.push_back(group[f]);
  std::sort(groups.begin(), groups.end());
  groups.erase(std::unique(groups.begin(), groups.end()), groups.end());
  const std::vector<char> first_folded = folded;
  for (int g : groups) {
    std::vector<char> mine(folded.size(), 0);
    for (size_t f = 0; f < mine.size(); ++f) mine[f] = first_folded[f] && group[f] == g;
    auto folded_in_group = [&] {
      const std::vector<char> now = folded_faces(mesh, group);
      int n = 0;
      for (size_t f = 0; f < now.size(); ++f) n += now[f] && group[f] == g;
      return n;
    };
    bool repaired = false;
    for (int rings : options.rings) {
      const std::vector<char> region = neighbourhood(mesh, mine, adjacent, rings);
      std::vector<int> free;
      for (size_t v = 0; v < region.size(); ++v)
        if (region[v] && !fixed[v]) free.push_back(static_cast<int>(v));
      const std::vector<Vec3> before = mesh.vertices;
      for (int sweep = 0; sweep < options.sweeps && !repaired; ++sweep) {
        for (int v : free) {
          Vec3 sum = Vec3::Zero();
          for (int w : adjacent[static_cast<size_t>(v)]) sum += mesh.vertices[static_cast<size_t>(w)];
          mesh.vertices[static_cast<size_t>(v)] = sum / static_cast<double>(adjacent[static_cast<size_t>(v)].size());
        }
        repaired = folded_in_group() == 0;
      }
      if (repaired) {
        out.moved += static_cast<int>(free.size());
        break;
      }
      mesh.vertices = before;  // try a larger neighbourhood from the original positions
    }
  }
  out.folded_after = count_folded(folded_faces(mesh, group));
  return out;
}

}  // namespace sketchlift
