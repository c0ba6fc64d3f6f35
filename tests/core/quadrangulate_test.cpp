#include "core/quad/quadrangulate.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <string>

#include "core/errors.h"
#include "core/mesh/mesh_checks.h"
#include "core/mesh/quad_quality.h"
#include "tests/core/quad_test_shapes.h"

namespace sketchlift::quad {
namespace {

using test::line;

/// Distance from x to the polyline p.
double distance_to(const Polyline3& p, const Vec3& x) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k + 1 < p.size(); ++k) {
    const Vec3 d = p[k + 1] - p[k];
    const double t = d.squaredNorm() > 0 ? std::clamp((x - p[k]).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (x - (p[k] + t * d)).norm());
  }
  return best;
}

/// Mesh vertices on the mesh boundary (edges used by one face).
std::vector<int> boundary_vertices(const PolyMesh& m) {
  std::map<std::pair<int, int>, int> uses;
  for (const auto& f : m.faces)
    for (size_t k = 0; k < f.size(); ++k) ++uses[{std::min(f[k], f[(k + 1) % f.size()]), std::max(f[k], f[(k + 1) % f.size()])}];
  std::vector<char> on(m.vertices.size(), 0);
  for (const auto& [e, n] : uses)
    if (n == 1) on[static_cast<size_t>(e.first)] = on[static_cast<size_t>(e.second)] = 1;
  std::vector<int> out;
  for (size_t v = 0; v < on.size(); ++v)
    if (on[v]) out.push_back(static_cast<int>(v));
  return out;
}

/// Unit square in the xy plane as 4 curves, walked counter-clockwise seen from +z.
CurveNetwork unit_square(int samples = 11) {
  CurveNetwork n;
  n.curves = {{"bottom", line({0, 0, 0}, {1, 0, 0}, samples)},
              {"right", line({1, 0, 0}, {1, 1, 0}, samples)},
              {"top", line({0, 1, 0}, {1, 1, 0}, samples)},
              {"left", line({0, 0, 0}, {0, 1, 0}, samples)}};
  n.cycles = {{{0, false}, {1, false}, {2, true}, {3, true}}};
  return n;
}

void expect_on_input(const Quadrangulation& q, const CurveNetwork& n, double tol) {
  for (int v : boundary_vertices(q.mesh)) {
    double best = std::numeric_limits<double>::infinity();
    for (const Curve& c : n.curves) best = std::min(best, distance_to(c.points, q.mesh.vertices[static_cast<size_t>(v)]));
    EXPECT_LT(best, tol) << "boundary vertex " << v;
  }
}

TEST(Quadrangulate, UnitSquareFromFourCurves) {
  const CurveNetwork net = unit_square();
  QuadrangulateOptions opt;
  opt.edge_length = 0.1;
  std::vector<std::string> stages;
  opt.on_stage = [&](std::string_view s, double secs) {
    stages.emplace_back(s);
    EXPECT_GE(secs, 0.0);
  };
  const Quadrangulation q = quadrangulate(net, opt, Deadline::never());
  EXPECT_EQ(stages, (std::vector<std::string>{"cycles", "segmentation", "layout", "meshing"}));
  ASSERT_EQ(q.patches.size(), 1u);
  EXPECT_EQ(q.patches[0].grid, (std::array<int, 2>{10, 10}));
  EXPECT_EQ(q.mesh.vertices.size(), 121u);
  EXPECT_EQ(q.mesh.faces.size(), 100u);
  EXPECT_TRUE(q.watertight);
  EXPECT_EQ(q.t_junctions, 0);
  EXPECT_NEAR(q.min_scaled_jacobian, 1.0, 1e-9);
  EXPECT_GT(quad_quality(q.mesh).min, 0.0);
  expect_on_input(q, net, 1e-9);
  // Counter-clockwise seen from +z (the side the cycle's walk turns around): normals +z.
  for (const auto& f : q.mesh.faces) {
    const auto& v = q.mesh.vertices;
    const Vec3 nrm = (v[static_cast<size_t>(f[1])] - v[static_cast<size_t>(f[0])]).cross(v[static_cast<size_t>(f[3])] - v[static_cast<size_t>(f[0])]);
    EXPECT_GT(nrm.z(), 0.0);
  }
  // Corners are the square's corners, in cycle order from the first curve's start.
  const std::array<Vec3, 4> expect{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  for (size_t k = 0; k < 4; ++k) EXPECT_EQ(q.mesh.vertices[static_cast<size_t>(q.patches[0].corners[k])], expect[k]);
  ASSERT_EQ(q.cycles.size(), 1u);
  EXPECT_EQ(q.cycles[0].segments, 4);
  EXPECT_EQ(q.cycles[0].pairs, (std::vector<std::array<int, 2>>{{0, 2}, {1, 3}}));
  EXPECT_EQ(q.cycles[0].patches, 1);
  EXPECT_EQ(q.irregular_vertices, 0);
}

TEST(Quadrangulate, EveryScaleGivesTheSameMesh) {
  // The geometry is scale-free: 1e-300 and 1e300 squares mesh as the unit square does,
  // vertex for vertex (scaled), with and without given cycles.
  QuadrangulateOptions opt;
  opt.edge_length = 0.1;
  const Quadrangulation unit = quadrangulate(unit_square(), opt, Deadline::never());
  for (double scale : {1e-300, 1e-30, 1e30, 1e300}) {
    for (bool found : {false, true}) {
      CurveNetwork net = unit_square();
      for (Curve& c : net.curves)
        for (Vec3& p : c.points) p *= scale;
      if (found) net.cycles.clear();
      QuadrangulateOptions scaled = opt;
      scaled.edge_length = 0.1 * scale;
      const Quadrangulation q = quadrangulate(net, scaled, Deadline::never());
      ASSERT_EQ(q.mesh.vertices.size(), unit.mesh.vertices.size()) << scale;
      ASSERT_EQ(q.mesh.faces.size(), unit.mesh.faces.size()) << scale;
      EXPECT_TRUE(q.watertight);
      if (found) continue;  // found cycles may start elsewhere; the counts above still hold
      for (std::size_t v = 0; v < q.mesh.vertices.size(); ++v)
        EXPECT_LT((q.mesh.vertices[v] / scale - unit.mesh.vertices[v]).norm(), 1e-12) << scale;
    }
  }
}

TEST(Quadrangulate, ThinRectangleIsStillFourSided) {
  // 100 x 1 from four curves: default h = diag / 50 = 2.0001, so 50 x 1 quads.
  CurveNetwork n;
  n.curves = {{"b", line({0, 0, 0}, {100, 0, 0}, 101)}, {"r", line({100, 0, 0}, {100, 1, 0}, 3)},
              {"t", line({100, 1, 0}, {0, 1, 0}, 101)}, {"l", line({0, 1, 0}, {0, 0, 0}, 3)}};
  n.cycles = {{{0, false}, {1, false}, {2, false}, {3, false}}};
  const Quadrangulation q = quadrangulate(n, {}, Deadline::never());
  ASSERT_EQ(q.patches.size(), 1u);
  EXPECT_EQ(q.patches[0].grid, (std::array<int, 2>{50, 1}));
  EXPECT_TRUE(q.watertight);
  EXPECT_NEAR(q.min_scaled_jacobian, 1.0, 1e-9);
}

TEST(Quadrangulate, DefaultEdgeLengthIsOneFiftiethOfTheDiagonal) {
  const Quadrangulation q = quadrangulate(unit_square(), {}, Deadline::never());
  // h = sqrt(2)/50 = 0.02828: round(1 / h) = 35 intervals per side.
  EXPECT_EQ(q.patches[0].grid, (std::array<int, 2>{35, 35}));
  EXPECT_EQ(q.mesh.vertices.size(), 36u * 36u);
  EXPECT_EQ(q.mesh.faces.size(), 35u * 35u);
}

TEST(Quadrangulate, TwoSquaresSharingACurveAreWelded) {
  // Square A = [0,1]^2, square B = [1,2]x[0,1]; "mid" (x = 1) is shared, walked up by A and
  // down by B. B's horizontal sides are 1.6 long: count 16 vs A's 10, and mid must equal
  // A's left (10) and B's right.
  CurveNetwork n;
  n.curves = {{"a_bottom", line({0, 0, 0}, {1, 0, 0}, 7)},  {"mid", line({1, 0, 0}, {1, 1, 0}, 9)},
              {"a_top", line({1, 1, 0}, {0, 1, 0}, 5)},     {"a_left", line({0, 1, 0}, {0, 0, 0}, 3)},
              {"b_bottom", line({1, 0, 0}, {2.6, 0, 0}, 4)}, {"b_right", line({2.6, 0, 0}, {2.6, 1, 0}, 6)},
              {"b_top", line({2.6, 1, 0}, {1, 1, 0}, 8)}};
  n.cycles = {{{0, false}, {1, false}, {2, false}, {3, false}},
              {{4, false}, {5, false}, {6, false}, {1, true}}};
  QuadrangulateOptions opt;
  opt.edge_length = 0.1;
  const Quadrangulation q = quadrangulate(n, opt, Deadline::never());
  ASSERT_EQ(q.patches.size(), 2u);
  EXPECT_EQ(q.patches[0].grid, (std::array<int, 2>{10, 10}));
  EXPECT_EQ(q.patches[1].grid, (std::array<int, 2>{16, 10}));
  // (10+1)^2 + (16+1)(10+1) - (10+1) shared vertices on "mid".
  EXPECT_EQ(q.mesh.vertices.size(), 121u + 187u - 11u);
  EXPECT_EQ(q.mesh.faces.size(), 100u + 160u);
  EXPECT_TRUE(q.watertight);
  EXPECT_EQ(q.t_junctions, 0);
  const MeshCheck mc = check_mesh(q.mesh);
  EXPECT_EQ(mc.boundary_loops, 1);
  EXPECT_EQ(mc.misoriented_edges, 0);
  EXPECT_EQ(mc.boundary_edges, 2 * 10 + 2 * 10 + 2 * 16);
  EXPECT_GT(q.min_scaled_jacobian, 0.99);
  expect_on_input(q, n, 1e-9);
}

TEST(Quadrangulate, FindsCyclesWhenNoneAreGiven) {
  // The two-square network without cycles: find_cycles traces them, then both are meshed.
  CurveNetwork n;
  n.curves = {{"a_bottom", line({0, 0, 0}, {1, 0, 0}, 7)},  {"mid", line({1, 0, 0}, {1, 1, 0}, 9)},
              {"a_top", line({1, 1, 0}, {0, 1, 0}, 5)},     {"a_left", line({0, 1, 0}, {0, 0, 0}, 3)},
              {"b_bottom", line({1, 0, 0}, {2, 0, 0}, 4)}, {"b_right", line({2, 0, 0}, {2, 1, 0}, 6)},
              {"b_top", line({2, 1, 0}, {1, 1, 0}, 8)}};
  QuadrangulateOptions opt;
  opt.edge_length = 0.1;
  const Quadrangulation q = quadrangulate(n, opt, Deadline::never());
  EXPECT_EQ(q.network.cycles.size(), 2u);
  ASSERT_EQ(q.patches.size(), 2u);
  EXPECT_EQ(q.mesh.vertices.size(), 2u * 121u - 11u);
  EXPECT_TRUE(q.watertight);
  EXPECT_GT(q.min_scaled_jacobian, 0.99);
  expect_on_input(q, n, 1e-9);
}

TEST(Quadrangulate, CountsPropagateAcrossAStrip) {
  // Three squares in a row: the bottom of the long middle one (2 long) forces nothing on the
  // others, but all verticals share one count, and the result stays welded.
  CurveNetwork n;
  for (int k = 0; k <= 3; ++k) n.curves.push_back({"v" + std::to_string(k), line({double(k), 0, 0}, {double(k), 1, 0}, 4)});
  for (int k = 0; k < 3; ++k) {
    n.curves.push_back({"b" + std::to_string(k), line({double(k), 0, 0}, {k + 1.0, 0, 0}, 4)});
    n.curves.push_back({"t" + std::to_string(k), line({double(k), 1, 0}, {k + 1.0, 1, 0}, 4)});
  }
  for (int k = 0; k < 3; ++k) n.cycles.push_back({{4 + 2 * k, false}, {k + 1, false}, {5 + 2 * k, true}, {k, true}});
  QuadrangulateOptions opt;
  opt.edge_length = 0.25;
  const Quadrangulation q = quadrangulate(n, opt, Deadline::never());
  EXPECT_EQ(q.mesh.vertices.size(), 13u * 5u);
  EXPECT_TRUE(q.watertight);
}

TEST(Quadrangulate, SingleClosedCurveWithFourCorners) {
  // One closed curve around a 2 x 1 rectangle, starting at a corner.
  CurveNetwork n;
  Polyline3 p;
  const std::vector<Vec3> c{{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}, {0, 0, 0}};
  for (size_t s = 0; s + 1 < c.size(); ++s) {
    const Polyline3 l = line(c[s], c[s + 1], 21);
    p.insert(p.end(), l.begin(), l.end() - 1);
  }
  p.push_back(c.front());
  n.curves = {{"loop", p}};
  n.cycles = {{{0, false}}};
  QuadrangulateOptions opt;
  opt.edge_length = 0.125;
  const Quadrangulation q = quadrangulate(n, opt, Deadline::never());
  EXPECT_EQ(q.patches[0].grid, (std::array<int, 2>{16, 8}));
  EXPECT_EQ(q.mesh.vertices.size(), 17u * 9u);
  EXPECT_TRUE(q.watertight);
  EXPECT_NEAR(q.min_scaled_jacobian, 1.0, 1e-9);
  expect_on_input(q, n, 1e-9);
}

TEST(Quadrangulate, ClosedCurveStartingMidSide) {
  // The same rectangle, but the curve starts in the middle of the bottom side: that side is
  // then two spans, still one side; mesh is valid and on the input.
  CurveNetwork n;
  Polyline3 p;
  const std::vector<Vec3> c{{0.7, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}, {0, 0, 0}, {0.7, 0, 0}};
  for (size_t s = 0; s + 1 < c.size(); ++s) {
    const Polyline3 l = line(c[s], c[s + 1], 15);
    p.insert(p.end(), l.begin(), l.end() - 1);
  }
  p.push_back(c.front());
  n.curves = {{"loop", p}};
  n.cycles = {{{0, false}}};
  QuadrangulateOptions opt;
  opt.edge_length = 0.1;
  const Quadrangulation q = quadrangulate(n, opt, Deadline::never());
  ASSERT_EQ(q.patches.size(), 1u);
  // Patch corners start at the first corner along the walk, (2, 0): side 0 is the right side.
  EXPECT_EQ(q.patches[0].grid, (std::array<int, 2>{10, 20}));
  EXPECT_EQ(q.mesh.vertices[static_cast<size_t>(q.patches[0].corners[0])], Vec3(2, 0, 0));
  EXPECT_TRUE(q.watertight);
  EXPECT_GT(q.min_scaled_jacobian, 0.9);
  expect_on_input(q, n, 1e-9);
}

TEST(Quadrangulate, CylinderBandWeldsItsSeam) {
  // One cycle [bottom, seam, -top, -seam] around the unit cylinder, 0 <= z <= 1: the seam is
  // both side 1 and side 3, so the band closes up into a tube with two boundary loops.
  const int n = 120;
  CurveNetwork net;
  Curve bottom{"bottom", {}}, top{"top", {}};
  for (int k = 0; k <= n; ++k) {
    const double t = 2 * std::numbers::pi * (k % n) / n;
    bottom.points.emplace_back(std::cos(t), std::sin(t), 0.0);
    top.points.emplace_back(std::cos(t), std::sin(t), 1.0);
  }
  net.curves = {bottom, {"seam", line({1, 0, 0}, {1, 0, 1}, 5)}, top};
  net.cycles = {{{0, false}, {1, false}, {2, true}, {1, true}}};
  QuadrangulateOptions opt;
  opt.edge_length = 0.1;
  const Quadrangulation q = quadrangulate(net, opt, Deadline::never());
  ASSERT_EQ(q.patches.size(), 1u);
  const int nu = q.patches[0].grid[0], nv = q.patches[0].grid[1];
  EXPECT_EQ(nu, 63);  // round(2 pi / 0.1), measured along the 120-gon: 62.8 -> 63
  EXPECT_EQ(nv, 10);
  EXPECT_EQ(q.mesh.vertices.size(), static_cast<size_t>(nu * (nv + 1)));
  const MeshCheck mc = check_mesh(q.mesh);
  EXPECT_EQ(mc.boundary_loops, 2);
  EXPECT_TRUE(mc.oriented_manifold);
  EXPECT_TRUE(q.watertight);
  EXPECT_GT(q.min_scaled_jacobian, 0.99);
  // Normals point away from the axis (the walk is counter-clockwise seen from outside).
  for (const auto& f : q.mesh.faces) {
    const auto& v = q.mesh.vertices;
    const Vec3 a = v[static_cast<size_t>(f[0])];
    const Vec3 nrm = (v[static_cast<size_t>(f[1])] - a).cross(v[static_cast<size_t>(f[3])] - a);
    EXPECT_GT(nrm.dot(Vec3(a.x(), a.y(), 0)), 0.0);
  }
  expect_on_input(q, net, 1e-9);
}

TEST(Quadrangulate, FiveCornersIsNotForcedIntoOnePatch) {
  // A regular pentagon (corners turn by 72 degrees) after a valid square. The four-sided
  // path must not take it: either the general layouter (core/quad/cycle_layout.h) surfaces
  // it with its own segmentation, or it is Unsolvable at "/cycles/1" saying why.
  std::vector<Vec3> c;
  for (int k = 0; k < 5; ++k) c.emplace_back(3 + std::cos(2 * std::numbers::pi * k / 5), std::sin(2 * std::numbers::pi * k / 5), 0);
  CurveNetwork both = unit_square();
  const int base = static_cast<int>(both.curves.size());
  for (int k = 0; k < 5; ++k) both.curves.push_back({"e" + std::to_string(k), line(c[static_cast<size_t>(k)], c[static_cast<size_t>((k + 1) % 5)], 40)});
  Cycle pent;
  for (int k = 0; k < 5; ++k) pent.push_back({base + k, false});
  both.cycles.push_back(pent);
  QuadrangulateOptions opt;
  opt.edge_length = 0.1;
  try {
    const Quadrangulation q = quadrangulate(both, opt, Deadline::never());
    ASSERT_EQ(q.cycles.size(), 2u);
    EXPECT_EQ(q.cycles[0].segments, 4);
    EXPECT_NE(q.cycles[1].segments, 4);
    EXPECT_GT(q.cycles[1].patches, 1);
    EXPECT_GT(q.min_scaled_jacobian, 0.0);
    EXPECT_TRUE(check_mesh(q.mesh).oriented_manifold);
    expect_on_input(q, both, 1e-9);
  } catch (const Unsolvable& e) {
    ASSERT_EQ(e.where().size(), 1u);
    EXPECT_EQ(e.where()[0].pointer, "/cycles/1");
  }
}

TEST(Quadrangulate, CurvesThatDoNotMeetAreInvalidInput) {
  CurveNetwork n = unit_square();
  n.curves[2].points = line({0, 1.3, 0}, {1, 1.3, 0}, 11);  // top lifted: right's end misses it
  try {
    quadrangulate(n, {}, Deadline::never());
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    ASSERT_EQ(e.where().size(), 1u);
    EXPECT_EQ(e.where()[0].pointer, "/cycles/0/2");
    EXPECT_NE(std::string(e.what()).find("curve \"right\" does not meet curve \"top\" (gap 0.3)"), std::string::npos)
        << e.what();
  }
}

TEST(Quadrangulate, BadGeometryIsInvalidInputWithPointer) {
  auto pointer_of = [](const CurveNetwork& n) {
    try {
      quadrangulate(n, {}, Deadline::never());
    } catch (const InvalidInput& e) {
      return e.where().at(0).pointer;
    }
    return std::string("no error");
  };
  CurveNetwork nan = unit_square();
  nan.curves[3].points[7].y() = std::nan("");
  EXPECT_EQ(pointer_of(nan), "/curves/3/points/7");
  CurveNetwork flat = unit_square();
  flat.curves[1].points.assign(5, Vec3(1, 0, 0));
  EXPECT_EQ(pointer_of(flat), "/curves/1");
  CurveNetwork shortc = unit_square();
  shortc.curves[0].points.resize(1);
  EXPECT_EQ(pointer_of(shortc), "/curves/0/points");
  CurveNetwork unknown = unit_square();
  unknown.cycles[0][1].curve = 9;
  EXPECT_EQ(pointer_of(unknown), "/cycles/0/1");
  CurveNetwork empty_cycle = unit_square();
  empty_cycle.cycles.push_back({});
  EXPECT_EQ(pointer_of(empty_cycle), "/cycles/1");
  CurveNetwork tiny = unit_square();
  QuadrangulateOptions opt;
  opt.edge_length = 1e-7;
  try {
    quadrangulate(tiny, opt, Deadline::never());
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.where().at(0).pointer, "/options/edge_length");
  }
}

TEST(Quadrangulate, DeadlineIsHonoured) {
  const Deadline expired(1e-9);
  while (!expired.expired()) {
  }
  EXPECT_THROW(quadrangulate(unit_square(), {}, expired), DeadlineExceeded);
}

TEST(Quadrangulate, DeadlineStopsInsideOneLargePatch) {
  // One patch of a million quads takes far longer than 5 ms to mesh; the solve must stop
  // inside it rather than finish late.
  QuadrangulateOptions options;
  options.edge_length = 1e-3;
  EXPECT_THROW(quadrangulate(unit_square(), options, Deadline(0.005)), DeadlineExceeded);
}

// ---- a real loop: pocket4sided.lop (cubic B-splines), sampled densely --------------------

Vec3 de_boor(int degree, const std::vector<double>& knots, const std::vector<Vec3>& cps, double t) {
  const int n = static_cast<int>(cps.size()) - 1;
  int span = degree;
  while (span < n && t >= knots[static_cast<size_t>(span + 1)]) ++span;
  std::vector<Vec3> d;
  for (int j = 0; j <= degree; ++j) d.push_back(cps[static_cast<size_t>(j + span - degree)]);
  for (int r = 1; r <= degree; ++r) {
    for (int j = degree; j >= r; --j) {
      const double lo = knots[static_cast<size_t>(j + span - degree)];
      const double hi = knots[static_cast<size_t>(j + 1 + span - r)];
      const double a = hi > lo ? (t - lo) / (hi - lo) : 0.0;
      d[static_cast<size_t>(j)] = (1 - a) * d[static_cast<size_t>(j - 1)] + a * d[static_cast<size_t>(j)];
    }
  }
  return d[static_cast<size_t>(degree)];
}

CurveNetwork read_lop(const std::string& path, int samples) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  int n = 0;
  in >> n;
  CurveNetwork net;
  Cycle cyc;
  for (int c = 0; c < n; ++c) {
    int degree = 0, nk = 0, np = 0;
    in >> degree >> nk;
    std::vector<double> knots(static_cast<size_t>(nk));
    for (double& k : knots) in >> k;
    in >> np;
    std::vector<Vec3> cps(static_cast<size_t>(np));
    for (Vec3& p : cps) in >> p.x() >> p.y() >> p.z();
    Curve curve{"c" + std::to_string(c), {}};
    const double t0 = knots[static_cast<size_t>(degree)], t1 = knots[static_cast<size_t>(np)];
    for (int k = 0; k < samples; ++k) curve.points.push_back(de_boor(degree, knots, cps, t0 + (t1 - t0) * k / (samples - 1)));
    curve.points.front() = cps.front();  // clamped: the ends are the end control points
    curve.points.back() = cps.back();
    net.curves.push_back(curve);
    cyc.push_back({c, false});
  }
  net.cycles = {cyc};
  return net;
}

TEST(Quadrangulate, Pocket4SidedLoop) {
  const CurveNetwork net = read_lop(std::string(SKETCHLIFT_SHARED_DATA) + "/loops/pocket4sided.lop", 400);
  ASSERT_EQ(net.curves.size(), 4u);
  const Quadrangulation q = quadrangulate(net, {}, Deadline::never());
  ASSERT_EQ(q.patches.size(), 1u);
  // The four corners are the four curve joins.
  for (size_t k = 0; k < 4; ++k) EXPECT_EQ(q.mesh.vertices[static_cast<size_t>(q.patches[0].corners[k])], net.curves[k].points.front());
  const int nu = q.patches[0].grid[0], nv = q.patches[0].grid[1];
  EXPECT_GE(nu, 20);
  EXPECT_GE(nv, 20);
  EXPECT_EQ(q.mesh.vertices.size(), static_cast<size_t>((nu + 1) * (nv + 1)));
  EXPECT_TRUE(q.watertight);
  EXPECT_GT(q.min_scaled_jacobian, 0.0);
  const MeshCheck mc = check_mesh(q.mesh);
  EXPECT_EQ(mc.boundary_loops, 1);
  EXPECT_TRUE(mc.oriented_manifold);
  expect_on_input(q, net, 1e-9);
}

TEST(Quadrangulate, SameInputSameMesh) {
  const CurveNetwork net = read_lop(std::string(SKETCHLIFT_SHARED_DATA) + "/loops/pocket4sided.lop", 300);
  const Quadrangulation a = quadrangulate(net, {}, Deadline::never());
  const Quadrangulation b = quadrangulate(net, {}, Deadline::never());
  ASSERT_EQ(a.mesh.vertices.size(), b.mesh.vertices.size());
  for (size_t v = 0; v < a.mesh.vertices.size(); ++v) {
    EXPECT_EQ(a.mesh.vertices[v], b.mesh.vertices[v]);  // bit for bit
  }
  EXPECT_EQ(a.mesh.faces, b.mesh.faces);
}

}  // namespace
}  // namespace sketchlift::quad
