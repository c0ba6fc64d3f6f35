// core/mesh/untangle.cpp — local Laplacian repair of folded quads.
#include "core/mesh/untangle.h"

#include <algorithm>

#include "core/mesh/quad_quality.h"

namespace sketchlift {
namespace {

int count_folded(const std::vector<char>& folded) {
  return static_cast<int>(std::count(folded.begin(), folded.end(), 1));
}

/// The faces of one group as a mesh of their own (vertices renumbered), with the map back.
struct GroupMesh {
  PolyMesh mesh;
  std::vector<int> global;  ///< local vertex -> vertex of the whole mesh
  std::vector<char> fixed;  ///< per local vertex
};

GroupMesh group_mesh(const PolyMesh& mesh, const std::vector<char>& fixed, const std::vector<int>& group, int g) {
  GroupMesh out;
  std::vector<int> local(mesh.vertices.size(), -1);
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    if (group[f] != g) continue;
    std::vector<int> face;
    for (int v : mesh.faces[f]) {
      int& l = local[static_cast<size_t>(v)];
      if (l < 0) {
        l = static_cast<int>(out.global.size());
        out.global.push_back(v);
        out.mesh.vertices.push_back(mesh.vertices[static_cast<size_t>(v)]);
        out.fixed.push_back(fixed[static_cast<size_t>(v)]);
      }
      face.push_back(l);
    }
    out.mesh.faces.push_back(std::move(face));
  }
  return out;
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

/// Smooths the free vertices of `gm` near its folded faces until none folds; returns the
/// number of vertices moved, or -1 (and `gm` as it was) when the largest neighbourhood fails.
int repair(GroupMesh& gm, const UntangleOptions& options) {
  const std::vector<int> one(gm.mesh.faces.size(), 0);
  const std::vector<char> folded = folded_faces(gm.mesh, one);
  // Edge neighbours of every vertex, sorted and unique (deterministic sweeps).
  std::vector<std::vector<int>> adjacent(gm.mesh.vertices.size());
  for (const auto& f : gm.mesh.faces)
    for (size_t k = 0; k < f.size(); ++k) {
      const int a = f[k], b = f[(k + 1) % f.size()];
      adjacent[static_cast<size_t>(a)].push_back(b);
      adjacent[static_cast<size_t>(b)].push_back(a);
    }
  for (auto& a : adjacent) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  const std::vector<Vec3> original = gm.mesh.vertices;
  for (int rings : options.rings) {
    const std::vector<char> region = neighbourhood(gm.mesh, folded, adjacent, rings);
    std::vector<int> free;
    for (size_t v = 0; v < region.size(); ++v)
      if (region[v] && !gm.fixed[v]) free.push_back(static_cast<int>(v));
    for (int sweep = 0; sweep < options.sweeps && !free.empty(); ++sweep) {
      for (int v : free) {
        Vec3 sum = Vec3::Zero();
        for (int w : adjacent[static_cast<size_t>(v)]) sum += gm.mesh.vertices[static_cast<size_t>(w)];
        gm.mesh.vertices[static_cast<size_t>(v)] = sum / static_cast<double>(adjacent[static_cast<size_t>(v)].size());
      }
      if (count_folded(folded_faces(gm.mesh, one)) == 0) return static_cast<int>(free.size());
    }
    gm.mesh.vertices = original;  // try a larger neighbourhood from the original positions
  }
  return -1;
}

}  // namespace

UntangleResult untangle_folds(PolyMesh& mesh, const std::vector<char>& fixed, const std::vector<int>& group,
                              const UntangleOptions& options) {
  UntangleResult out;
  const std::vector<char> folded = folded_faces(mesh, group);
  out.folded_before = out.folded_after = count_folded(folded);
  if (out.folded_before == 0) return out;
  // Each group is repaired on its own, on its faces only: folds and moves never reach
  // another group (its vertices across a shared curve are fixed or not in this group).
  std::vector<int> groups;
  for (size_t f = 0; f < folded.size(); ++f)
    if (folded[f]) groups.push_back(group[f]);
  std::sort(groups.begin(), groups.end());
  groups.erase(std::unique(groups.begin(), groups.end()), groups.end());
  for (int g : groups) {
    GroupMesh gm = group_mesh(mesh, fixed, group, g);
    const int moved = repair(gm, options);
    if (moved < 0) continue;
    for (size_t v = 0; v < gm.global.size(); ++v) mesh.vertices[static_cast<size_t>(gm.global[v])] = gm.mesh.vertices[v];
    out.moved += moved;
  }
  out.folded_after = count_folded(folded_faces(mesh, group));
  return out;
}

}  // namespace sketchlift
