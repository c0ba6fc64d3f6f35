// Interior geometry of quad layouts (thesis 3.2.2: eq. 3.1 and Coons u-isolines) and the
// boundary quadric that puts multi-patch interiors on the surface the boundary lies on
// (docs/design/quad_interior_geometry.md). Layouts are built from matchings directly.
#include "core/quad/interior_vertices.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "core/quad/cycle_layout.h"
#include "core/quad/polychord_layout.h"
#include "cycle_mesh_checks.h"
#include "quad_test_shapes.h"

namespace sketchlift::quad {
namespace {

constexpr double kPi = std::numbers::pi;

/// Circle angles of n segment midpoints, slightly perturbed so that no three chords of a
/// regular polygon meet in one point (topology only; geometry comes from the curves).
std::vector<double> angles(int n) {
  std::vector<double> a(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) a[k] = 2 * kPi * (k + 0.5) / n + 0.01 * std::sin(2.4 * k);
  return a;
}

/// Segment k: f along the straight parameter segment corners[k] -> corners[k+1], `m` + 1 points.
std::vector<Polyline3> mapped_sides(const std::vector<Vec2>& corners, const std::function<Vec3(Vec2)>& f,
                                    int m = 24) {
  std::vector<Polyline3> out;
  for (size_t k = 0; k < corners.size(); ++k) {
    const Vec2 a = corners[k], b = corners[(k + 1) % corners.size()];
    Polyline3 side;
    for (int i = 0; i <= m; ++i) side.push_back(f(a + (b - a) * (double(i) / m)));
    out.push_back(side);
  }
  return out;
}

std::vector<Vec3> starts(const std::vector<Polyline3>& sides) {
  std::vector<Vec3> c;
  for (const auto& s : sides) c.push_back(s.front());
  return c;
}

/// Regular hexagon on the unit sphere around the pole: corner k at polar angle `theta`,
/// azimuth 60k deg; sides are great-circle arcs.
std::vector<Polyline3> spherical_hexagon(double theta) {
  std::vector<Vec3> c;
  for (int k = 0; k < 6; ++k) {
    const double a = kPi / 3 * k;
    c.emplace_back(std::sin(theta) * std::cos(a), std::sin(theta) * std::sin(a), std::cos(theta));
  }
  std::vector<Polyline3> out;
  for (int k = 0; k < 6; ++k) {
    Polyline3 side;
    for (int i = 0; i <= 24; ++i) side.push_back(((24 - i) * c[k] + i * c[(k + 1) % 6]).normalized());
    out.push_back(side);
  }
  return out;
}

const std::vector<int> kHexagonPartner{3, 4, 5, 0, 1, 2};  // opposite sides: 3 patches, 1 vertex

TEST(BoundaryQuadric, FindsTheSphereAHexagonLiesOn) {
  const BoundaryQuadric q = boundary_quadric(spherical_hexagon(0.55), InteriorVertexOptions{});
  ASSERT_TRUE(q.found);
  EXPECT_LT(q.residual, 1e-12);
  // The unit sphere: every point at distance 1 from the origin is on it, others are not.
  EXPECT_NEAR(q.value(Vec3(0, 0, 1)), 0.0, 1e-12);
  EXPECT_NEAR(q.value(Vec3(0.6, -0.8, 0)), 0.0, 1e-12);
  EXPECT_GT(std::abs(q.value(Vec3(0, 0, 0.8))), 1e-3);
  const auto p = project_to_quadric(q, Vec3(0.01, 0.02, 0.8), 0.5);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->norm(), 1.0, 1e-12);
}

TEST(BoundaryQuadric, PlanarAndNonQuadricBoundariesHaveNone) {
  // A planar curve lies on many quadrics (the plane times any plane): none is chosen.
  std::vector<Vec2> hex;
  for (int k = 0; k < 6; ++k) hex.emplace_back(std::cos(kPi / 3 * k), std::sin(kPi / 3 * k));
  const auto flat = mapped_sides(hex, [](Vec2 p) { return Vec3(p.x(), p.y(), 0); });
  EXPECT_FALSE(boundary_quadric(flat, InteriorVertexOptions{}).found);
  // A square piece of a torus (R 2, r 0.7, 86 x 86 deg) lies on no quadric.
  const std::vector<Vec2> sq{{-0.75, -0.75}, {0.75, -0.75}, {0.75, 0.75}, {-0.75, 0.75}};
  const auto torus = mapped_sides(sq, [](Vec2 p) {
    return Vec3((2 + 0.7 * std::cos(p.y())) * std::cos(p.x()), (2 + 0.7 * std::cos(p.y())) * std::sin(p.x()),
                0.7 * std::sin(p.y()));
  });
  const BoundaryQuadric t = boundary_quadric(torus, InteriorVertexOptions{});
  EXPECT_FALSE(t.exact);
  InteriorVertexOptions exact_only;
  exact_only.quadric_noise_ratio = 0;
  EXPECT_FALSE(boundary_quadric(torus, exact_only).found);
  EXPECT_GT(boundary_quadric(torus, exact_only).residual, 1e-3);
}

TEST(InteriorGeometry, SphericalHexagonCentreIsThePole) {
  const double theta = 0.55;  // about the cap of the known-surface suite's sphere hexagon
  const auto sides = spherical_hexagon(theta);
  const PolychordLayout l = polychord_layout(kHexagonPartner, angles(6));
  ASSERT_EQ(l.quads.size(), 3u);
  ASSERT_EQ(l.vertices, 7);
  const std::vector<Vec3> eq31 = interior_vertex_positions(l, starts(sides), {}, Deadline::never());
  // Eq. 3.1 alone: parallelogram completion of the corners, on the corners' plane.
  EXPECT_NEAR(eq31[6].z(), std::cos(theta), 1e-6);
  const InteriorGeometry g = interior_geometry(l, eq31, sides, {}, 17);
  ASSERT_TRUE(g.on_quadric);
  EXPECT_LT((g.vertices[6] - Vec3(0, 0, 1)).norm(), 1e-8);
  for (int v = 0; v < 6; ++v) EXPECT_EQ(g.vertices[v], eq31[v]) << "corners never move";
  ASSERT_EQ(g.curves.size(), l.edges.size());
  for (size_t e = 0; e < l.edges.size(); ++e) {
    const Polyline3& c = g.curves[e];
    EXPECT_EQ(c.front(), g.vertices[l.edges[e].from]);
    EXPECT_EQ(c.back(), g.vertices[l.edges[e].to]);
    for (const Vec3& p : c) EXPECT_NEAR(p.norm(), 1.0, 1e-9) << "edge " << e;
  }
  // Without the quadric the thesis geometry is returned unchanged.
  InteriorVertexOptions off;
  off.follow_boundary_quadric = false;
  const InteriorGeometry t = interior_geometry(l, eq31, sides, off, 17);
  EXPECT_FALSE(t.on_quadric);
  EXPECT_EQ(t.vertices, eq31);
  EXPECT_EQ(t.curves, interior_edge_curves(l, eq31, sides, 17));
}

TEST(InteriorGeometry, DeepSphericalCapCentreIsThePole) {
  // Corners 69 deg from the pole: eq. 3.1's centre is 0.64 below it (0.7 boundary radii).
  const auto sides = spherical_hexagon(1.2);
  const PolychordLayout l = polychord_layout(kHexagonPartner, angles(6));
  const std::vector<Vec3> eq31 = interior_vertex_positions(l, starts(sides), {}, Deadline::never());
  EXPECT_NEAR(eq31[6].z(), std::cos(1.2), 1e-6);
  const InteriorGeometry g = interior_geometry(l, eq31, sides, {}, 17);
  ASSERT_TRUE(g.on_quadric);
  EXPECT_LT((g.vertices[6] - Vec3(0, 0, 1)).norm(), 1e-8);
  EXPECT_GT(layout_quality(l, g.vertices).min, 0.0);
}

TEST(InteriorGeometry, PlanarLayoutIsExactlyTheThesisGeometry) {
  // A planar hexagon with bulging (circular) sides: no quadric is used, every point has z = 0.
  std::vector<Polyline3> sides;
  for (int k = 0; k < 6; ++k) {
    const double a0 = kPi / 3 * k, a1 = kPi / 3 * (k + 1);
    Polyline3 s;
    for (int i = 0; i <= 20; ++i) {
      const double a = a0 + (a1 - a0) * i / 20.0, r = 1 + 0.1 * std::sin(kPi * i / 20.0);
      s.emplace_back(r * std::cos(a), r * std::sin(a), 0);
    }
    sides.push_back(s);
  }
  const PolychordLayout l = polychord_layout(kHexagonPartner, angles(6));
  const std::vector<Vec3> eq31 = interior_vertex_positions(l, starts(sides), {}, Deadline::never());
  const InteriorGeometry g = interior_geometry(l, eq31, sides, {}, 17);
  EXPECT_FALSE(g.on_quadric);
  EXPECT_EQ(g.vertices, eq31);
  EXPECT_EQ(g.curves, interior_edge_curves(l, eq31, sides, 17));
  for (const auto& c : g.curves)
    for (const Vec3& p : c) EXPECT_EQ(p.z(), 0.0);
  EXPECT_GT(layout_quality(l, g.vertices).min, 0.5);
}

TEST(InteriorGeometry, FourPatchCylinderPieceStaysOnTheCylinder) {
  // A diamond in (angle, axial) coordinates of the unit cylinder, tips at angle +-1: its
  // sides are helices, each halved, halves paired across: a 2 x 2 layout with one valence-4
  // vertex. Eq. 3.1 puts the centre 0.015 inside the cylinder; the layout's interior must lie on it.
  const auto cyl = [](Vec2 p) { return Vec3(std::sin(p.x()), p.y(), std::cos(p.x())); };
  const std::vector<Vec2> diamond{{0, -1}, {0.5, -0.5}, {1, 0}, {0.5, 0.5}, {0, 1}, {-0.5, 0.5}, {-1, 0}, {-0.5, -0.5}};
  const auto sides = mapped_sides(diamond, cyl);
  const PolychordLayout l = polychord_layout({5, 4, 7, 6, 1, 0, 3, 2}, angles(8));
  ASSERT_EQ(l.quads.size(), 4u);
  ASSERT_EQ(l.interior_valence, (std::vector<int>{4}));
  const std::vector<Vec3> eq31 = interior_vertex_positions(l, starts(sides), {}, Deadline::never());
  const double before = 1 - std::hypot(eq31[8].x(), eq31[8].z());
  EXPECT_GT(before, 0.01);
  const InteriorGeometry g = interior_geometry(l, eq31, sides, {}, 17);
  ASSERT_TRUE(g.on_quadric);
  EXPECT_LT((g.vertices[8] - cyl({0, 0})).norm(), 1e-8);
  double worst = 0;
  for (size_t e = 0; e < l.edges.size(); ++e)
    if (l.edges[e].segment < 0)
      for (const Vec3& p : g.curves[e]) worst = std::max(worst, std::abs(std::hypot(p.x(), p.z()) - 1));
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(layout_quality(l, g.vertices).min, 0.5);
}

// ---- Sketched (noisy) boundaries: ground truth -----------------------------------------
// Known surfaces, their boundary moved off (normal noise) or along (tangential noise) the
// surface by smooth deterministic noise; each laid out by cycle_layout() and meshed with
// the boundary quadric off (the thesis' geometry) and on. The mesh's interior vertices are
// compared with the surface the boundary was cut from.

using Surface = std::function<Vec3(double, double)>;
using UV = std::array<double, 2>;

Vec3 k_sphere(double u, double v) {  // unit sphere, a 69 x 69 deg cap over the unit square
  const double th = (u - 0.5) * 1.2, ph = (v - 0.5) * 1.2;
  return Vec3(std::sin(th) * std::cos(ph), std::sin(ph), std::cos(th) * std::cos(ph));
}
Vec3 k_cylinder(double u, double v) {  // unit radius, u about the axis, v along it
  const double a = (u - 0.5) * 2.0;
  return Vec3(std::sin(a), 1.5 * v, std::cos(a));
}
Vec3 k_saddle(double u, double v) { return Vec3(u, v, 0.6 * (u - 0.5) * (v - 0.5)); }
Vec3 k_torus(double u, double v) {  // R 2, r 0.7: no quadric
  const double a = (u - 0.5) * 1.5, b = (v - 0.5) * 1.5, R = 2, r = 0.7;
  return Vec3((R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a), r * std::sin(b));
}
Vec3 k_bicubic(double u, double v) { return Vec3(2 * u, 2 * v, 0.3 * u * u * u - 0.4 * v * v * u + 0.2 * v * v * v); }
Vec3 k_plane(double u, double v) { return Vec3(u, v, 0); }

std::vector<UV> regular_uv(int sides) {
  std::vector<UV> out;
  for (int k = 0; k < sides; ++k) {
    const double a = 2 * kPi * k / sides - kPi / 2 + kPi / sides;
    out.push_back({0.5 + 0.45 * std::cos(a), 0.5 + 0.45 * std::sin(a)});
  }
  return out;
}

/// The loop cut from f over the polygon `domain`, every sample moved `normal` x diameter
/// along the surface normal and `along` x diameter within the surface across the curve.
/// Each offset is a smooth noise of the loop's arc fraction s (a sketch wobbles, it does
/// not jitter per sample): six sinusoids of 2..13 waves per loop with fixed-seed
/// (std::mt19937, raw draws) frequencies, phases and weights, scaled to that peak.
Polyline3 noisy_loop(const Surface& f, const std::vector<UV>& domain, double step, double normal, double along,
                     unsigned seed) {
  const Polyline3 flat = test::polygon2(domain, step);
  Polyline3 p;
  for (const Vec3& q : flat) p.push_back(f(q.x(), q.y()));
  const size_t n = p.size();
  double diameter = 0;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) diameter = std::max(diameter, (p[i] - p[j]).norm());
  std::mt19937 gen(seed);
  auto unit = [&] { return static_cast<double>(gen()) / 4294967296.0; };
  auto field = [&] {
    std::array<double, 18> w{};  // (waves, phase, weight) x 6
    for (int k = 0; k < 6; ++k) w[3 * k] = 2 + gen() % 12, w[3 * k + 1] = 2 * kPi * unit(), w[3 * k + 2] = 0.5 + 0.5 * unit();
    std::vector<double> out(n, 0.0);
    double peak = 0;
    for (size_t i = 0; i < n; ++i) {
      const double s = double(i) / double(n);
      for (int k = 0; k < 6; ++k) out[i] += w[3 * k + 2] * std::sin(2 * kPi * w[3 * k] * s + w[3 * k + 1]);
      peak = std::max(peak, std::abs(out[i]));
    }
    for (double& x : out) x /= peak;
    return out;
  };
  const std::vector<double> fn = field(), fa = field();
  Polyline3 out(n);
  const double h = 1e-6;
  for (size_t i = 0; i < n; ++i) {
    const double u = flat[i].x(), v = flat[i].y();
    const Vec3 nrm = (f(u + h, v) - f(u - h, v)).cross(f(u, v + h) - f(u, v - h)).normalized();
    const Vec3 tangent = p[(i + 1) % n] - p[(i + n - 1) % n];
    const Vec3 across = nrm.cross(tangent).normalized();
    out[i] = p[i] + diameter * (normal * fn[i] * nrm + along * fa[i] * across);
  }
  return out;
}

struct NoisyRun {
  double thesis_max = 0, thesis_rms = 0;  ///< interior mesh vertices' distance, quadric off
  double fit_max = 0, fit_rms = 0;        ///< the same, quadric on
  bool took_quadric = false;              ///< the two geometries differ
  double fit_min_sj = 0;                  ///< dense mesh, quadric on
  double thesis_min_sj = 0;               ///< dense mesh, quadric off
  double diameter = 0;
};

NoisyRun run_noisy(const Surface& f, const std::vector<UV>& domain, double normal, double along, unsigned seed,
                   const std::string& name) {
  const Polyline3 loop = noisy_loop(f, domain, 0.01, normal, along, seed);
  NoisyRun r;
  for (const bool on : {false, true}) {
    CycleLayoutOptions o;
    o.interior.follow_boundary_quadric = on;
    const CycleLayout l = cycle_layout(loop, {}, o, Deadline::never());
    const double size = l.boundary.diameter();
    r.diameter = size;
    const PolyMesh mesh = mesh_cycle_layout(l, chord_intervals(l, size / 40));
    const test::CycleMeshBoundary b = test::expect_valid_cycle_mesh(mesh, loop, size);
    double worst = 0, sum = 0;
    int count = 0;
    for (int v = 0; v < static_cast<int>(mesh.vertices.size()); ++v) {
      if (b.vertices.count(v)) continue;
      const double d = test::distance_to_surface(mesh.vertices[v], f, domain);
      worst = std::max(worst, d);
      sum += d * d;
      ++count;
    }
    const double rms = std::sqrt(sum / std::max(count, 1));
    if (on) {
      r.fit_max = worst, r.fit_rms = rms, r.fit_min_sj = b.min_scaled_jacobian;
    } else {
      r.thesis_max = worst, r.thesis_rms = rms, r.thesis_min_sj = b.min_scaled_jacobian;
    }
    static std::vector<Vec3> thesis_vertices;
    static std::vector<Polyline3> thesis_curves;
    if (!on) {
      thesis_vertices = l.vertices, thesis_curves = l.curves;
    } else {
      r.took_quadric = !(l.vertices == thesis_vertices && l.curves == thesis_curves);
    }
  }
  InteriorVertexOptions wide;
  wide.quadric_noise_ratio = wide.quadric_noise_tolerance = wide.quadric_noise_uncertainty = 1e9;
  const BoundaryQuadric q = boundary_quadric({loop}, wide);
  std::printf("[ noisy    ] %-17s n %.0e a %.0e s %u | quadric %d | interior max %.2e -> %.2e, rms %.2e -> %.2e "
              "| min SJ %.3f -> %.3f | fit max %.1e rms %.1e plane %.1e next %.1e\n",
              name.c_str(), normal, along, seed, int(r.took_quadric), r.thesis_max, r.fit_max, r.thesis_rms, r.fit_rms,
              r.thesis_min_sj, r.fit_min_sj, q.residual, q.rms, q.plane_rms, q.runner_up_rms);
  return r;
}

struct NoisyCase {
  std::string name;
  Surface f;
  std::vector<UV> domain;
};

const NoisyCase kSphereHexagon{"sphere hexagon", k_sphere, regular_uv(6)};
const NoisyCase kCylinderHexagon{"cylinder hexagon", k_cylinder,
                                 {{0.1, 0.3}, {0.9, 0.3}, {1.0, 0.5}, {0.9, 0.7}, {0.1, 0.7}, {0.0, 0.5}}};
const NoisyCase kSaddlePentagon{"saddle pentagon", k_saddle, regular_uv(5)};
const NoisyCase kTorusPentagon{"torus pentagon", k_torus, regular_uv(5)};
const NoisyCase kBicubicTriangle{"bicubic triangle", k_bicubic, {{0, 0}, {1, 0}, {0, 1}}};
const NoisyCase kPlaneHexagon{"plane hexagon", k_plane, regular_uv(6)};

/// Every noise variant: off the surface (normal) or along it, 1e-3 and 5e-3 of the
/// diameter; two seeds each.
std::vector<NoisyRun> run_variants(const NoisyCase& c) {
  std::vector<NoisyRun> out;
  for (const auto& [nn, na] : std::vector<std::pair<double, double>>{
           {1e-3, 0}, {0, 1e-3}, {5e-3, 0}, {0, 5e-3}})
    for (unsigned seed : {1u, 2u}) out.push_back(run_noisy(c.f, c.domain, nn, na, seed, c.name));
  return out;
}

/// The boundary quadric never takes a noisy piece farther from its true surface than the
/// thesis' geometry (max and RMS over the mesh's interior vertices), quadric or not.
void expect_never_worse(const NoisyCase& c) {
  SCOPED_TRACE(c.name);
  for (const NoisyRun& r : run_variants(c)) {
    EXPECT_LE(r.fit_max, r.thesis_max + 1e-12);
    EXPECT_LE(r.fit_rms, r.thesis_rms + 1e-12);
    if (!r.took_quadric) EXPECT_EQ(r.fit_min_sj, r.thesis_min_sj);
  }
}

TEST(NoisyBoundaries, QuadricPiecesNeverWorse) {
  expect_never_worse(kSphereHexagon);
  expect_never_worse(kCylinderHexagon);
  expect_never_worse(kSaddlePentagon);
}

TEST(NoisyBoundaries, NonQuadricAndPlanarPiecesNeverWorse) {
  expect_never_worse(kTorusPentagon);
  expect_never_worse(kBicubicTriangle);
  expect_never_worse(kPlaneHexagon);
}

TEST(NoisyBoundaries, CylinderAndSaddleGetTheirSurfaceBackAtSketchNoise) {
  for (unsigned seed : {1u, 2u}) {
    // Normal noise of 1e-3 diameters (1.7e-3): the least-squares cylinder explains the
    // boundary to 0.3% of its departure from its plane. Noise-free the mesh is 3.1e-3 off
    // (the patches' Coons error); the fitted surface is off by about the noise, and
    // interior curves take the corners' noise near them: 3.1e-3 + 2 x 1.7e-3 < 0.01.
    // Eq. 3.1 and the thesis' isolines: 0.158.
    const NoisyRun cyl = run_noisy(kCylinderHexagon.f, kCylinderHexagon.domain, 1e-3, 0, seed, kCylinderHexagon.name);
    EXPECT_TRUE(cyl.took_quadric);
    EXPECT_LT(cyl.fit_max, 0.01);
    EXPECT_GT(cyl.thesis_max, 0.15);
    // The saddle (hyperbolic paraboloid): thesis 5.3e-3, noise 0.86e-3.
    const NoisyRun sad = run_noisy(kSaddlePentagon.f, kSaddlePentagon.domain, 1e-3, 0, seed, kSaddlePentagon.name);
    EXPECT_TRUE(sad.took_quadric);
    EXPECT_LT(sad.fit_max, 0.5 * sad.thesis_max);
    EXPECT_LT(sad.fit_rms, 0.5 * sad.thesis_rms);
  }
  // Noise along the surface leaves the samples on it: the exact test still finds the sphere.
  const NoisyRun sph = run_noisy(kSphereHexagon.f, kSphereHexagon.domain, 0, 5e-3, 1, kSphereHexagon.name);
  EXPECT_TRUE(sph.took_quadric);
  EXPECT_LT(sph.fit_max, 0.015);
}

TEST(NoisyBoundaries, BicubicTriangleTakesItsLeastSquaresQuadric) {
  // Not a quadric, but its boundary is within 3e-3 radii of one (1/30 of its departure
  // from its plane, the next quadric 6x farther): the interior follows it. Eq. 3.1: 0.098
  // off the bicubic; with the quadric 0.015 (noise-free and 1e-3 normal noise).
  for (const double normal : {0.0, 1e-3}) {
    const NoisyRun r = run_noisy(kBicubicTriangle.f, kBicubicTriangle.domain, normal, 0, 1, kBicubicTriangle.name);
    EXPECT_TRUE(r.took_quadric);
    EXPECT_LT(r.fit_max, 0.02);
    EXPECT_GT(r.thesis_max, 0.09);
  }
}

TEST(NoisyBoundaries, NearlyPlanarSphereCapTakesItsSphereUnderNormalNoise) {
  // The sphere hexagon's boundary departs from its plane by only 0.02 radii (RMS);
  // noise-free another quadric is within 1.3e-3 radii of it (RMS), so under normal noise of
  // 1e-3 diameters (2e-3 radii) the general quadric is undetermined (its best fit no better
  // than 0.1 x the next). The sphere family (4 coefficients fewer) is determined: the mesh
  // is then the noise-free 1.8e-3 plus about twice the noise peak (1e-3) off, < 5e-3.
  for (unsigned seed : {1u, 2u}) {
    const Polyline3 loop = noisy_loop(kSphereHexagon.f, kSphereHexagon.domain, 0.01, 1e-3, 0, seed);
    InteriorVertexOptions wide;
    wide.quadric_noise_ratio = wide.quadric_noise_tolerance = wide.quadric_noise_uncertainty = 1e9;
    const BoundaryQuadric general = boundary_quadric({loop}, wide);
    EXPECT_GT(general.rms, InteriorVertexOptions{}.quadric_noise_uncertainty * general.runner_up_rms);
    const BoundaryQuadric q = boundary_quadric({loop}, InteriorVertexOptions{});
    ASSERT_TRUE(q.found);
    EXPECT_NEAR(q.q[0], q.q[1], 1e-12);  // a sphere: equal squares, no mixed terms
    EXPECT_EQ(q.q[3], 0.0);
    const NoisyRun r = run_noisy(kSphereHexagon.f, kSphereHexagon.domain, 1e-3, 0, seed, kSphereHexagon.name);
    EXPECT_TRUE(r.took_quadric);
    EXPECT_LT(r.fit_max, 5e-3);
    EXPECT_GT(r.thesis_max, 0.13);
    // The limit: at 5e-3 diameters the noise is half the plane deviation; nothing is used.
    EXPECT_FALSE(run_noisy(kSphereHexagon.f, kSphereHexagon.domain, 5e-3, 0, seed, kSphereHexagon.name).took_quadric);
  }
}

TEST(NoisyBoundaries, InPlaneNoiseKeepsAPlanarFaceExactlyPlanar) {
  // Noise within the plane: the samples stay exactly planar, every quadric through them
  // contains the plane, none is used, every mesh vertex keeps z = 0 exactly.
  for (unsigned seed : {1u, 2u}) {
    const Polyline3 loop = noisy_loop(kPlaneHexagon.f, kPlaneHexagon.domain, 0.01, 0, 5e-3, seed);
    EXPECT_FALSE(boundary_quadric({loop}, InteriorVertexOptions{}).found);
    const CycleLayout l = cycle_layout(loop, {}, {}, Deadline::never());
    const PolyMesh mesh = mesh_cycle_layout(l, chord_intervals(l, l.boundary.diameter() / 40));
    for (const Vec3& v : mesh.vertices) EXPECT_EQ(v.z(), 0.0);
    CycleLayoutOptions off;
    off.interior.follow_boundary_quadric = false;
    const CycleLayout t = cycle_layout(loop, {}, off, Deadline::never());
    EXPECT_EQ(l.vertices, t.vertices);
    EXPECT_EQ(l.curves, t.curves);
  }
}

}  // namespace
}  // namespace sketchlift::quad
