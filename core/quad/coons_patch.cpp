#include "core/quad/coons_patch.h"

#include <stdexcept>

namespace sketchlift::quad {
namespace {

/// The side's parameters, given or by chord length, as a fresh vector.
std::vector<double> side_params(const Polyline3& side, const std::vector<double>& given) {
  if (!given.empty()) {
    if (given.size() != side.size()) {
      throw std::invalid_argument("coons_patch: params and samples differ in count");
    }
    return given;
  }
  std::vector<double> t(side.size(), 0.0);
  for (size_t k = 1; k < side.size(); ++k) t[k] = t[k - 1] + (side[k] - side[k - 1]).norm();
  const double len = t.back();
  for (size_t k = 0; k < t.size(); ++k) {
    t[k] = len > 0 ? t[k] / len : static_cast<double>(k) / static_cast<double>(t.size() - 1);
  }
  t.back() = 1.0;
  return t;
}

}  // namespace

CoonsGrid coons_patch(const CoonsBoundary& b) {
  const auto& s = b.sides;
  if (s[0].size() < 2 || s[1].size() < 2 || s[0].size() != s[2].size() ||
      s[1].size() != s[3].size()) {
    throw std::invalid_argument("coons_patch: opposite sides need equal counts (>= 2 samples)");
  }
  CoonsGrid g;
  g.nu = static_cast<int>(s[0].size()) - 1;
  g.nv = static_cast<int>(s[1].size()) - 1;
  const int nu = g.nu, nv = g.nv;
  const size_t w = static_cast<size_t>(nu + 1);
  g.points.resize(w * static_cast<size_t>(nv + 1));

  // Parameters in patch directions: bottom/top increasing in u, left/right increasing in v.
  const std::vector<double> pb = side_params(s[0], b.params[0]);
  const std::vector<double> pr = side_params(s[1], b.params[1]);
  const std::vector<double> p2 = side_params(s[2], b.params[2]);
  const std::vector<double> p3 = side_params(s[3], b.params[3]);
  std::vector<double> pt(w), pl(static_cast<size_t>(nv + 1));
  for (int i = 0; i <= nu; ++i) pt[static_cast<size_t>(i)] = 1.0 - p2[static_cast<size_t>(nu - i)];
  for (int j = 0; j <= nv; ++j) pl[static_cast<size_t>(j)] = 1.0 - p3[static_cast<size_t>(nv - j)];
  auto B = [&](int i) -> const Vec3& { return s[0][static_cast<size_t>(i)]; };
  auto R = [&](int j) -> const Vec3& { return s[1][static_cast<size_t>(j)]; };
  auto T = [&](int i) -> const Vec3& { return s[2][static_cast<size_t>(nu - i)]; };
  auto L = [&](int j) -> const Vec3& { return s[3][static_cast<size_t>(nv - j)]; };
  const Vec3 c0 = B(0), c1 = B(nu), c2 = T(nu), c3 = T(0);

  auto at = [&](int i, int j) -> Vec3& { return g.points[static_cast<size_t>(j) * w + static_cast<size_t>(i)]; };
  for (int i = 0; i <= nu; ++i) {
    at(i, 0) = B(i);
    at(i, nv) = T(i);
  }
  for (int j = 0; j <= nv; ++j) {
    at(0, j) = L(j);
    at(nu, j) = R(j);
  }
  for (int j = 1; j < nv; ++j) {
    const double lj = pl[static_cast<size_t>(j)], rj = pr[static_cast<size_t>(j)];
    const Vec3 Lj = L(j), Rj = R(j);
    for (int i = 1; i < nu; ++i) {
      const double bi = pb[static_cast<size_t>(i)], ti = pt[static_cast<size_t>(i)];
      const double u = (bi + lj * (ti - bi)) / (1.0 - (ti - bi) * (rj - lj));
      const double v = lj + u * (rj - lj);
      at(i, j) = (1 - v) * B(i) + v * T(i) + (1 - u) * Lj + u * Rj -
                 ((1 - u) * (1 - v) * c0 + u * (1 - v) * c1 + u * v * c2 + (1 - u) * v * c3);
    }
  }
  return g;
}

}  // namespace sketchlift::quad
