// core/mesh/untangle.cpp — local repair of folded quads: neighbour means, then Winslow.
#include "core/mesh/untangle.h"

#include <algorithm>
#include <array>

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

/// The regular-grid stencil of a vertex with exactly four quads round it: its edge
/// neighbours e[0..3] in cyclic order and the far corners d[k] of the quad between e[k]
/// and e[k+1]. Absent (valid = false) at other vertices.
struct GridStencil {
  bool valid = false;
  std::array<int, 4> e{}, d{};
};

/// Stencils of every vertex, from the faces round it chained edge to edge.
std::vector<GridStencil> grid_stencils(const PolyMesh& mesh) {
  struct Corner {
    int next, opposite, prev;
  };
  std::vector<std::vector<Corner>> round(mesh.vertices.size());
  for (const auto& f : mesh.faces) {
    if (f.size() != 4) continue;
    for (size_t k = 0; k < 4; ++k)
      round[static_cast<size_t>(f[k])].push_back({f[(k + 1) % 4], f[(k + 2) % 4], f[(k + 3) % 4]});
  }
  std::vector<GridStencil> out(mesh.vertices.size());
  for (size_t v = 0; v < round.size(); ++v) {
    const std::vector<Corner>& c = round[v];
    if (c.size() != 4) continue;
    // Quad k+1 follows quad k across their shared edge: its `prev` is quad k's `next`.
    std::array<int, 4> order{0, -1, -1, -1};
    bool closed = true;
    for (int k = 1; k < 4 && closed; ++k) {
      order[static_cast<size_t>(k)] = -1;
      for (int q = 0; q < 4; ++q)
        if (c[static_cast<size_t>(q)].prev == c[static_cast<size_t>(order[static_cast<size_t>(k - 1)])].next)
          order[static_cast<size_t>(k)] = q;
      closed = order[static_cast<size_t>(k)] >= 0;
    }
    if (!closed || c[static_cast<size_t>(order[3])].next != c[static_cast<size_t>(order[0])].prev) continue;
    GridStencil& s = out[v];
    s.valid = true;
    for (size_t k = 0; k < 4; ++k) {
      s.e[k] = c[static_cast<size_t>(order[k])].next;
      s.d[k] = c[static_cast<size_t>(order[(k + 1) % 4])].opposite;
    }
  }
  return out;
}

/// One Winslow (inverse harmonic map) update of a grid vertex: the solution of
/// a x_uu - 2 b x_uv + c x_vv = 0 for x with the metric of the present neighbours, u along
/// e[0] -> e[2], v along e[1] -> e[3]. Unlike the neighbour mean it does not pull a grid
/// across a concave boundary. Not in the thesis.
Vec3 winslow_position(const PolyMesh& mesh, const GridStencil& s) {
  const auto x = [&](int v) -> const Vec3& { return mesh.vertices[static_cast<size_t>(v)]; };
  const Vec3 xu = 0.5 * (x(s.e[0]) - x(s.e[2])), xv = 0.5 * (x(s.e[1]) - x(s.e[3]));
  const double a = xv.squaredNorm(), c = xu.squaredNorm(), b = xu.dot(xv);
  // d[0] lies between +u and +v, d[1] between +v and -u, d[2] between -u and -v, d[3] between -v and +u.
  const Vec3 xuv = 0.25 * (x(s.d[0]) - x(s.d[1]) + x(s.d[2]) - x(s.d[3]));
  const double w = 2 * (a + c);
  if (!(w > 0)) return Vec3::Zero();
  return (a * (x(s.e[0]) + x(s.e[2])) + c * (x(s.e[1]) + x(s.e[3])) - 2 * b * xuv) / w;
}

/// Smooths the free vertices of `gm` near its folded faces until none folds, by the mean
/// of their edge neighbours (or by the Winslow update at grid vertices when `winslow`);
/// returns the number of vertices moved, or -1 (and `gm` as it was) when the largest
/// neighbourhood fails.
int repair(GroupMesh& gm, const std::vector<int>& rings_tried, int sweeps, bool winslow) {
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
  const std::vector<GridStencil> stencils = winslow ? grid_stencils(gm.mesh) : std::vector<GridStencil>{};
  const std::vector<Vec3> original = gm.mesh.vertices;
  for (int rings : rings_tried) {
    const std::vector<char> region = neighbourhood(gm.mesh, folded, adjacent, rings);
    std::vector<int> free;
    for (size_t v = 0; v < region.size(); ++v)
      if (region[v] && !gm.fixed[v]) free.push_back(static_cast<int>(v));
    for (int sweep = 0; sweep < sweeps && !free.empty(); ++sweep) {
      for (int v : free) {
        Vec3& p = gm.mesh.vertices[static_cast<size_t>(v)];
        if (winslow && stencils[static_cast<size_t>(v)].valid) {
          p = winslow_position(gm.mesh, stencils[static_cast<size_t>(v)]);
          continue;
        }
        Vec3 sum = Vec3::Zero();
        for (int w : adjacent[static_cast<size_t>(v)]) sum += gm.mesh.vertices[static_cast<size_t>(w)];
        p = sum / static_cast<double>(adjacent[static_cast<size_t>(v)].size());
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
    int moved = repair(gm, options.rings, options.sweeps, false);
    if (moved < 0 && options.winslow_sweeps > 0) moved = repair(gm, options.winslow_rings, options.winslow_sweeps, true);
    if (moved < 0) continue;
    for (size_t v = 0; v < gm.global.size(); ++v) mesh.vertices[static_cast<size_t>(gm.global[v])] = gm.mesh.vertices[v];
    out.moved += moved;
  }
  out.folded_after = count_folded(folded_faces(mesh, group));
  return out;
}

}  // namespace sketchlift
