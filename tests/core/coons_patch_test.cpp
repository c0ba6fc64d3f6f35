#include "core/quad/coons_patch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

namespace sketchlift::quad {
namespace {

/// The four sides of surface f over [0,1]^2, sampled at the given parameters.
CoonsBoundary boundary_of(const std::function<Vec3(double, double)>& f,
                          const std::vector<double>& us, const std::vector<double>& vs) {
  CoonsBoundary b;
  const size_t nu = us.size() - 1, nv = vs.size() - 1;
  for (size_t i = 0; i <= nu; ++i) b.sides[0].push_back(f(us[i], 0));
  for (size_t j = 0; j <= nv; ++j) b.sides[1].push_back(f(1, vs[j]));
  for (size_t i = 0; i <= nu; ++i) b.sides[2].push_back(f(us[nu - i], 1));
  for (size_t j = 0; j <= nv; ++j) b.sides[3].push_back(f(0, vs[nv - j]));
  return b;
}

std::vector<double> uniform(int n) {
  std::vector<double> t;
  for (int k = 0; k <= n; ++k) t.push_back(static_cast<double>(k) / n);
  return t;
}

TEST(CoonsPatch, PlanarSquareGivesTheExactGrid) {
  const auto f = [](double u, double v) { return Vec3(u, v, 0); };
  const CoonsGrid g = coons_patch(boundary_of(f, uniform(7), uniform(5)));
  ASSERT_EQ(g.nu, 7);
  ASSERT_EQ(g.nv, 5);
  ASSERT_EQ(g.points.size(), 8u * 6u);
  for (int j = 0; j <= 5; ++j)
    for (int i = 0; i <= 7; ++i) EXPECT_LT((g.at(i, j) - Vec3(i / 7.0, j / 5.0, 0)).norm(), 1e-12);
}

TEST(CoonsPatch, ReproducesTheBilinearSaddle) {
  const auto f = [](double u, double v) { return Vec3(2 * u - 1, 2 * v - 1, (2 * u - 1) * (2 * v - 1)); };
  const CoonsGrid g = coons_patch(boundary_of(f, uniform(12), uniform(9)));
  for (int j = 0; j <= 9; ++j)
    for (int i = 0; i <= 12; ++i) EXPECT_LT((g.at(i, j) - f(i / 12.0, j / 9.0)).norm(), 1e-9);
}

TEST(CoonsPatch, NonUniformSidesKeepTheirParametersInside) {
  // Bottom and top share one non-uniform u sampling, left and right another v sampling:
  // the grid is then exactly the product grid (u_i, v_j) of the square.
  const std::vector<double> us{0, 0.05, 0.2, 0.45, 0.5, 0.9, 1};
  const std::vector<double> vs{0, 0.3, 0.35, 0.8, 1};
  const auto f = [](double u, double v) { return Vec3(u, v, 0); };
  const CoonsGrid g = coons_patch(boundary_of(f, us, vs));
  for (size_t j = 0; j < vs.size(); ++j)
    for (size_t i = 0; i < us.size(); ++i)
      EXPECT_LT((g.at(static_cast<int>(i), static_cast<int>(j)) - Vec3(us[i], vs[j], 0)).norm(), 1e-12);
}

TEST(CoonsPatch, InterpolatesTheBoundaryExactly) {
  // A warped, non-uniformly sampled boundary: grid boundary == side samples bit for bit.
  const auto f = [](double u, double v) {
    return Vec3(u + 0.1 * std::sin(3 * v), v * v + 0.2 * u, std::cos(u + 2 * v));
  };
  const std::vector<double> us{0, 0.1, 0.15, 0.6, 1}, vs{0, 0.25, 0.7, 0.71, 0.9, 1};
  const CoonsBoundary b = boundary_of(f, us, vs);
  const CoonsGrid g = coons_patch(b);
  const int nu = g.nu, nv = g.nv;
  for (int i = 0; i <= nu; ++i) {
    EXPECT_EQ(g.at(i, 0), b.sides[0][static_cast<size_t>(i)]);
    EXPECT_EQ(g.at(i, nv), b.sides[2][static_cast<size_t>(nu - i)]);
  }
  for (int j = 0; j <= nv; ++j) {
    EXPECT_EQ(g.at(nu, j), b.sides[1][static_cast<size_t>(j)]);
    EXPECT_EQ(g.at(0, j), b.sides[3][static_cast<size_t>(nv - j)]);
  }
}

TEST(CoonsPatch, CylinderPatchStaysNearTheCylinder) {
  // A quarter of the unit cylinder x^2 + y^2 = 1 between two wavy rims (z varies along
  // each rim differently), sides sampled by chord length like the mesher does.
  const int n = 40, m = 30;
  const double q = std::numbers::pi / 2;
  CoonsBoundary b;
  auto rim0 = [&](double t) { return Vec3(std::cos(q * t), std::sin(q * t), 0.1 * std::sin(2 * q * t)); };
  auto rim1 = [&](double t) { return Vec3(std::cos(q * t), std::sin(q * t), 1 + 0.05 * std::sin(4 * q * t)); };
  for (int i = 0; i <= n; ++i) b.sides[0].push_back(rim0(static_cast<double>(i) / n));
  for (int j = 0; j <= m; ++j) b.sides[1].push_back(Vec3(0, 1, rim0(1).z() + (rim1(1).z() - rim0(1).z()) * j / m));
  for (int i = 0; i <= n; ++i) b.sides[2].push_back(rim1(1.0 - static_cast<double>(i) / n));
  for (int j = 0; j <= m; ++j) b.sides[3].push_back(Vec3(1, 0, rim1(0).z() + (rim0(0).z() - rim1(0).z()) * j / m));
  const CoonsGrid g = coons_patch(b);
  double worst = 0;
  for (const Vec3& p : g.points) worst = std::max(worst, std::fabs(std::hypot(p.x(), p.y()) - 1.0));
  // Stated bound: within 1e-3 of the radius-1 cylinder (the rims' chord-length parameters
  // differ by < 0.3%, and the blend of two points at nearby angles sags by ~ their angle^2).
  EXPECT_LT(worst, 1e-3);
}

TEST(CoonsPatch, RejectsMismatchedCounts) {
  CoonsBoundary b = boundary_of([](double u, double v) { return Vec3(u, v, 0); }, uniform(3), uniform(3));
  b.sides[2].pop_back();
  EXPECT_THROW(coons_patch(b), std::invalid_argument);
}

}  // namespace
}  // namespace sketchlift::quad
