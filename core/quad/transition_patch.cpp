#include "core/quad/transition_patch.h"

#include <algorithm>

namespace sketchlift::quad {
namespace {

/// Chord-length parameters of `p` (0 to 1), or `given` when it has one per sample.
std::vector<double> side_params(const Polyline3& p, const std::vector<double>& given) {
  if (given.size() == p.size()) return given;
  std::vector<double> t(p.size(), 0.0);
  for (size_t k = 1; k < p.size(); ++k) t[k] = t[k - 1] + (p[k] - p[k - 1]).norm();
  const double len = t.back();
  for (double& x : t) x = len > 0 ? x / len : 0.0;
  return t;
}

/// The point of `p` at parameter t, linear between the samples' parameters `par`.
Vec3 at_param(const Polyline3& p, const std::vector<double>& par, double t) {
  if (t <= par.front()) return p.front();
  if (t >= par.back()) return p.back();
  const size_t k = static_cast<size_t>(std::upper_bound(par.begin(), par.end(), t) - par.begin());
  const double w = par[k] - par[k - 1];
  const double a = w > 0 ? (t - par[k - 1]) / w : 0.0;
  return (1 - a) * p[k - 1] + a * p[k];
}

/// The patch's Coons map (coons_patch.h) with side 0 at the bottom.
struct CoonsMap {
  std::array<Polyline3, 4> side;
  std::array<std::vector<double>, 4> par;

  Vec3 bottom(double u) const { return at_param(side[0], par[0], u); }
  Vec3 right(double v) const { return at_param(side[1], par[1], v); }
  Vec3 top(double u) const { return at_param(side[2], par[2], 1 - u); }
  Vec3 left(double v) const { return at_param(side[3], par[3], 1 - v); }
  Vec3 operator()(double u, double v) const {
    const Vec3 &c0 = side[0].front(), &c1 = side[1].front(), &c2 = side[2].front(), &c3 = side[3].front();
    return (1 - v) * bottom(u) + v * top(u) + (1 - u) * left(v) + u * right(v) -
           ((1 - u) * (1 - v) * c0 + u * (1 - v) * c1 + u * v * c2 + (1 - u) * v * c3);
  }
};

}  // namespace

std::optional<TransitionMesh> transition_patch(const CoonsBoundary& in) {
  std::array<int, 4> count{};
  for (size_t k = 0; k < 4; ++k) {
    count[k] = static_cast<int>(in.sides[k].size()) - 1;
    if (count[k] < 1) return std::nullopt;
  }
  // `rot`: the side that becomes the bottom, the finer of the unequal pair.
  int rot = -1;
  if (count[1] == count[3] && count[0] != count[2]) rot = count[0] > count[2] ? 0 : 2;
  if (count[0] == count[2] && count[1] != count[3]) rot = count[1] > count[3] ? 1 : 3;
  if (rot < 0) return std::nullopt;
  std::array<int, 4> offset{};  // loop index of each side's first sample
  for (size_t k = 1; k < 4; ++k) offset[k] = offset[k - 1] + count[k - 1];
  const int total = offset[3] + count[3];
  CoonsMap map;
  for (size_t k = 0; k < 4; ++k) {
    const size_t s = (k + static_cast<size_t>(rot)) % 4;
    map.side[k] = in.sides[s];
    map.par[k] = side_params(in.sides[s], in.params[s]);
  }
  // Sample i of (rotated) side k as a local vertex.
  auto loop = [&](int k, int i) { return (offset[static_cast<size_t>((k + rot) % 4)] + i) % total; };
  const int fine = count[static_cast<size_t>(rot)], coarse = count[static_cast<size_t>((rot + 2) % 4)];
  const int rows = count[static_cast<size_t>((rot + 1) % 4)];
  if ((fine - coarse) % 2 != 0) return std::nullopt;
  // Intervals per level (level 0: the bottom side, level `rows`: the top) and templates per row.
  std::vector<int> level(static_cast<size_t>(rows) + 1, 0), templates(static_cast<size_t>(rows), 0);
  level[0] = fine;
  int left_over = (fine - coarse) / 2;
  for (int j = 0; j < rows; ++j) {
    templates[static_cast<size_t>(j)] = std::min(left_over, level[static_cast<size_t>(j)] / 3);
    left_over -= templates[static_cast<size_t>(j)];
    level[static_cast<size_t>(j) + 1] = level[static_cast<size_t>(j)] - 2 * templates[static_cast<size_t>(j)];
  }
  if (left_over > 0) return std::nullopt;
  int last_transition = 0;  // the level above the last row that holds templates
  for (int j = 0; j < rows; ++j)
    if (templates[static_cast<size_t>(j)] > 0) last_transition = j + 1;

  TransitionMesh out;
  out.boundary_count = total;
  auto add_point = [&](const Vec3& p) {
    out.interior.push_back(p);
    return total + static_cast<int>(out.interior.size()) - 1;
  };
  // v along level j at parameter u, blended between the left and right sides' parameters.
  auto level_v = [&](int j, double u) {
    const double l = 1 - map.par[3][static_cast<size_t>(rows - j)], r = map.par[1][static_cast<size_t>(j)];
    return l + u * (r - l);
  };
  std::vector<double> u_top(static_cast<size_t>(coarse) + 1);
  for (int i = 0; i <= coarse; ++i) u_top[static_cast<size_t>(i)] = 1 - map.par[2][static_cast<size_t>(coarse - i)];

  std::vector<int> below(static_cast<size_t>(fine) + 1);
  std::vector<double> u_below = map.par[0];
  for (int i = 0; i <= fine; ++i) below[static_cast<size_t>(i)] = loop(0, i);
  std::vector<double> u_anchor;  // the u of every column at level `last_transition`
  for (int j = 0; j < rows; ++j) {
    const int n_up = level[static_cast<size_t>(j) + 1], q = templates[static_cast<size_t>(j)];
    // Which upper edges hold a template (spread evenly), and the u of every upper vertex.
    std::vector<char> holds(static_cast<size_t>(n_up), 0);
    std::vector<double> u_up(static_cast<size_t>(n_up) + 1);
    for (int e = 0, b = 0; e < n_up; ++e) {
      holds[static_cast<size_t>(e)] = static_cast<char>((e + 1) * q / n_up - e * q / n_up);
      u_up[static_cast<size_t>(e)] = u_below[static_cast<size_t>(b)];
      b += holds[static_cast<size_t>(e)] ? 3 : 1;
    }
    u_up[static_cast<size_t>(n_up)] = 1.0;
    if (j + 1 == last_transition) u_anchor = u_up;
    if (j + 1 > last_transition && j + 1 < rows) {
      const double s = static_cast<double>(j + 1 - last_transition) / (rows - last_transition);
      for (int i = 0; i <= n_up; ++i)
        u_up[static_cast<size_t>(i)] = (1 - s) * u_anchor[static_cast<size_t>(i)] + s * u_top[static_cast<size_t>(i)];
    }
    std::vector<int> above(static_cast<size_t>(n_up) + 1);
    if (j + 1 == rows) {
      for (int i = 0; i <= n_up; ++i) above[static_cast<size_t>(i)] = loop(2, coarse - i);
      u_up = u_top;
    } else {
      above.front() = loop(3, rows - j - 1);
      above.back() = loop(1, j + 1);
      for (int i = 1; i < n_up; ++i) {
        const double u = u_up[static_cast<size_t>(i)];
        above[static_cast<size_t>(i)] = add_point(map(u, level_v(j + 1, u)));
      }
    }
    for (int e = 0, b = 0; e < n_up; ++e) {
      const int A = above[static_cast<size_t>(e)], B = above[static_cast<size_t>(e) + 1];
      if (!holds[static_cast<size_t>(e)]) {
        out.faces.push_back({below[static_cast<size_t>(b)], below[static_cast<size_t>(b) + 1], B, A});
        b += 1;
        continue;
      }
      const int C = below[static_cast<size_t>(b)], D = below[static_cast<size_t>(b) + 1];
      const int E = below[static_cast<size_t>(b) + 2], F = below[static_cast<size_t>(b) + 3];
      const double ud = u_below[static_cast<size_t>(b) + 1], ue = u_below[static_cast<size_t>(b) + 2];
      const int P = add_point(map(ud, 0.5 * (level_v(j, ud) + level_v(j + 1, ud))));
      const int Q = add_point(map(ue, 0.5 * (level_v(j, ue) + level_v(j + 1, ue))));
      out.faces.push_back({C, D, P, A});
      out.faces.push_back({D, E, Q, P});
      out.faces.push_back({E, F, B, Q});
      out.faces.push_back({P, Q, B, A});
      out.irregular_vertices += 2;
      b += 3;
    }
    below = std::move(above);
    u_below = std::move(u_up);
  }
  return out;
}

}  // namespace sketchlift::quad
