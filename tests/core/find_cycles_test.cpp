#include "core/quad/find_cycles.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>

#include "core/errors.h"

namespace sketchlift::quad {
namespace {

/// A straight curve from a to b sampled with n segments.
Curve line(const std::string& id, const Vec3& a, const Vec3& b, int n = 10) {
  Curve c{id, {}};
  for (int i = 0; i <= n; ++i) c.points.push_back(a + (b - a) * (double(i) / n));
  return c;
}

/// The 12 edges of the unit cube, each its own curve.
CurveNetwork cube(int samples = 10) {
  CurveNetwork net;
  int k = 0;
  for (int a = 0; a < 8; ++a)
    for (int axis = 0; axis < 3; ++axis) {
      if (a & (1 << axis)) continue;
      const int b = a | (1 << axis);
      auto corner = [](int i) { return Vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1); };
      net.curves.push_back(line("e" + std::to_string(k++), corner(a), corner(b), samples));
    }
  return net;
}

constexpr double kTau = 2 * 3.14159265358979323846;

/// A closed circle of n segments: centre + radius (cos t u + sin t v), t from t0.
Curve circle(const std::string& id, const Vec3& centre, double radius, const Vec3& u, const Vec3& v,
             int n = 64, double t0 = 0) {
  Curve c{id, {}};
  for (int i = 0; i <= n; ++i) {
    const double t = t0 + kTau * i / n;
    c.points.push_back(centre + radius * (std::cos(t) * u + std::sin(t) * v));
  }
  c.points.back() = c.points.front();
  return c;
}

/// How many cycles use each curve.
std::vector<int> curve_uses(const CurveNetwork& net) {
  std::vector<int> uses(net.curves.size(), 0);
  for (const Cycle& c : net.cycles)
    for (const CurveRef& r : c) ++uses[static_cast<std::size_t>(r.curve)];
  return uses;
}

/// Endpoint of a cycle step (where the walk arrives).
Vec3 step_end(const CurveNetwork& net, const CurveRef& r) {
  const auto& p = net.curves[r.curve].points;
  return r.reversed ? p.front() : p.back();
}
Vec3 step_start(const CurveNetwork& net, const CurveRef& r) {
  const auto& p = net.curves[r.curve].points;
  return r.reversed ? p.back() : p.front();
}

/// Every cycle is closed end to end, and every curve is used at most twice (once per side).
void expect_valid_cycles(const CurveNetwork& net) {
  std::map<int, int> uses;
  for (const Cycle& c : net.cycles) {
    ASSERT_FALSE(c.empty());
    for (std::size_t i = 0; i < c.size(); ++i) {
      EXPECT_LT((step_end(net, c[i]) - step_start(net, c[(i + 1) % c.size()])).norm(), 1e-12);
      ++uses[c[i].curve];
    }
  }
  for (const auto& [curve, n] : uses) EXPECT_LE(n, 2) << net.curves[curve].id;
}

/// Signed area vector of a cycle (points walked in cycle order).
Vec3 area_vector(const CurveNetwork& net, const Cycle& c) {
  Polyline3 loop;
  for (const CurveRef& r : c) {
    auto p = net.curves[r.curve].points;
    if (r.reversed) std::reverse(p.begin(), p.end());
    loop.insert(loop.end(), p.begin(), p.end() - 1);
  }
  Vec3 a = Vec3::Zero();
  for (std::size_t i = 0; i < loop.size(); ++i) a += 0.5 * loop[i].cross(loop[(i + 1) % loop.size()]);
  return a;
}

TEST(FindCycles, CubeWireframeGivesItsSixFacesCounterClockwiseFromOutside) {
  const auto result = find_cycles(cube(), {}, Deadline::never());
  const auto& net = result.network;
  EXPECT_EQ(net.curves.size(), 12u);
  ASSERT_EQ(net.cycles.size(), 6u);
  expect_valid_cycles(net);
  std::set<std::pair<int, int>> faces;  // (axis, side)
  std::map<int, int> uses;
  for (const Cycle& c : net.cycles) {
    EXPECT_EQ(c.size(), 4u);
    for (const auto& r : c) ++uses[r.curve];
    const Vec3 a = area_vector(net, c);
    EXPECT_NEAR(a.norm(), 1.0, 1e-9);  // a unit square
    int axis = 0;
    a.cwiseAbs().maxCoeff(&axis);
    // Outward: the face at coordinate 1 has its area along +axis.
    const double side = step_start(net, c[0])[axis];
    EXPECT_GT(a[axis] * (side - 0.5), 0) << "face winds inward";
    faces.insert({axis, int(side)});
  }
  EXPECT_EQ(faces.size(), 6u);
  for (const auto& [curve, n] : uses) EXPECT_EQ(n, 2);
  EXPECT_EQ(result.snapped_endpoints, 0);
  EXPECT_EQ(result.dropped_dangling, 0);
  // Untouched curves keep their ids.
  for (int i = 0; i < 12; ++i) EXPECT_EQ(net.curves[i].id, "e" + std::to_string(i));
}

TEST(FindCycles, CubeWithPerturbedEndsIsSnapped) {
  auto net = cube();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-1e-3, 1e-3);
  for (auto& c : net.curves)
    for (Vec3* p : {&c.points.front(), &c.points.back()}) *p += Vec3(jitter(rng), jitter(rng), jitter(rng));
  const auto result = find_cycles(net, {}, Deadline::never());
  ASSERT_EQ(result.network.cycles.size(), 6u);
  expect_valid_cycles(result.network);
  EXPECT_EQ(result.snapped_endpoints, 24);
  for (const Cycle& c : result.network.cycles) EXPECT_EQ(c.size(), 4u);
}

TEST(FindCycles, SquareWithDanglingTailDropsTheTail) {
  CurveNetwork net;
  net.curves = {line("a", {0, 0, 0}, {1, 0, 0}), line("b", {1, 0, 0}, {1, 1, 0}),
                line("c", {1, 1, 0}, {0, 1, 0}), line("d", {0, 1, 0}, {0, 0, 0}),
                line("tail", {1, 1, 0}, {2, 1.5, 0})};
  const auto result = find_cycles(net, {}, Deadline::never());
  EXPECT_EQ(result.dropped_dangling, 1);
  ASSERT_EQ(result.network.cycles.size(), 1u);
  ASSERT_EQ(result.network.curves.size(), 4u);
  for (const auto& c : result.network.curves) EXPECT_NE(c.id, "tail");
  const Cycle& cycle = result.network.cycles[0];
  EXPECT_EQ(cycle.size(), 4u);
  expect_valid_cycles(result.network);
  // Flat network: counter-clockwise seen from +z.
  EXPECT_NEAR(area_vector(result.network, cycle).z(), 1.0, 1e-9);
}

TEST(FindCycles, OverTracedEdgeGivesNoSliverFaces) {
  // A unit square whose bottom edge was sketched twice: a second stroke runs 0.004 above
  // it (below the 0.028 snap tolerance) from x = 0.1 to 0.9. The two strokes meet at
  // contacts every few tolerances and bound thin slivers between them (the car, boat and
  // spaceship networks have such over-traced edges).
  CurveNetwork net;
  net.curves = {line("a", {0, 0, 0}, {1, 0, 0}, 50), line("b", {1, 0, 0}, {1, 1, 0}, 50),
                line("c", {1, 1, 0}, {0, 1, 0}, 50), line("d", {0, 1, 0}, {0, 0, 0}, 50),
                line("again", {0.1, 0.004, 0}, {0.9, 0.004, 0}, 40)};
  // The sliver filter on its own (consolidation off): the slivers are left out.
  FindCyclesOptions filter_only;
  filter_only.overtrace_spacings = 0;
  const auto kept = find_cycles(net, filter_only, Deadline::never());
  EXPECT_GT(kept.dropped_thin, 0);
  ASSERT_EQ(kept.network.cycles.size(), 1u);  // the square
  expect_valid_cycles(kept.network);
  EXPECT_NEAR(std::abs(area_vector(kept.network, kept.network.cycles[0]).z()), 1.0, 0.01);
  // By default the two strokes are consolidated first (core/quad/overtraced_strokes.h):
  // no sliver is traced at all.
  const auto merged = find_cycles(net, {}, Deadline::never());
  EXPECT_EQ(merged.consolidated_runs, 1);
  EXPECT_EQ(merged.dropped_thin, 0);
  ASSERT_EQ(merged.network.cycles.size(), 1u);
  expect_valid_cycles(merged.network);
  FindCyclesOptions all = filter_only;
  all.min_width = 0;
  const auto slivers = find_cycles(net, all, Deadline::never());
  EXPECT_EQ(slivers.dropped_thin, 0);
  EXPECT_GT(slivers.network.cycles.size(), 1u);
}

TEST(FindCycles, TwoSquaresSharingAnEdgeGiveTwoCyclesNotThree) {
  CurveNetwork net;
  net.curves = {line("a", {0, 0, 0}, {1, 0, 0}), line("b", {1, 0, 0}, {2, 0, 0}),
                line("c", {2, 0, 0}, {2, 1, 0}), line("d", {2, 1, 0}, {1, 1, 0}),
                line("e", {1, 1, 0}, {0, 1, 0}), line("f", {0, 1, 0}, {0, 0, 0}),
                line("mid", {1, 0, 0}, {1, 1, 0})};
  const auto result = find_cycles(net, {}, Deadline::never());
  ASSERT_EQ(result.network.cycles.size(), 2u);
  expect_valid_cycles(result.network);
  for (const Cycle& c : result.network.cycles) {
    EXPECT_EQ(c.size(), 4u);
    EXPECT_NEAR(area_vector(result.network, c).z(), 1.0, 1e-9);
    bool has_mid = false;
    for (const auto& r : c) has_mid |= result.network.curves[r.curve].id == "mid";
    EXPECT_TRUE(has_mid);
  }
}

TEST(FindCycles, FoldedPairOfSquaresDropsTheOuterHexagon) {
  // Two unit squares hinged at 90 degrees along the z axis.
  CurveNetwork net;
  net.curves = {line("hinge", {0, 0, 0}, {0, 0, 1}), line("x0", {0, 0, 0}, {1, 0, 0}),
                line("x1", {0, 0, 1}, {1, 0, 1}), line("xs", {1, 0, 0}, {1, 0, 1}),
                line("y0", {0, 0, 0}, {0, 1, 0}), line("y1", {0, 0, 1}, {0, 1, 1}),
                line("ys", {0, 1, 0}, {0, 1, 1})};
  const auto result = find_cycles(net, {}, Deadline::never());
  ASSERT_EQ(result.network.cycles.size(), 2u);
  for (const Cycle& c : result.network.cycles) EXPECT_EQ(c.size(), 4u);
}

TEST(FindCycles, TJunctionSplitsTheCurveItLandsOn) {
  // A rectangle whose middle rung ends on the interior of the top and bottom curves.
  CurveNetwork net;
  net.curves = {line("bottom", {0, 0, 0}, {2, 0, 0}, 20), line("right", {2, 0, 0}, {2, 1, 0}),
                line("top", {2, 1, 0}, {0, 1, 0}, 20), line("left", {0, 1, 0}, {0, 0, 0}),
                line("rung", {1, 0.002, 0}, {1, 0.999, 0})};
  const auto result = find_cycles(net, {}, Deadline::never());
  ASSERT_EQ(result.network.cycles.size(), 2u);
  expect_valid_cycles(result.network);
  std::set<std::string> ids;
  for (const auto& c : result.network.curves) ids.insert(c.id);
  EXPECT_EQ(ids, (std::set<std::string>{"bottom.1", "bottom.2", "right", "top.1", "top.2", "left",
                                        "rung"}));
  EXPECT_EQ(result.snapped_endpoints, 2);
}

TEST(FindCycles, CrossingClosedLoopsBecomeJunctions) {
  // Two circles in perpendicular planes crossing at two points: 4 arcs, and on the sphere
  // they span, 4 lune-shaped faces.
  CurveNetwork net;
  Curve a{"a", {}}, b{"b", {}};
  for (int i = 0; i <= 200; ++i) {
    const double t = 2 * 3.14159265358979323846 * i / 200;
    a.points.push_back({std::cos(t), std::sin(t), 0});
    b.points.push_back({std::cos(t + 0.01), 0, std::sin(t + 0.01)});
  }
  a.points.back() = a.points.front();
  b.points.back() = b.points.front();
  net.curves = {a, b};
  const auto result = find_cycles(net, {}, Deadline::never());
  EXPECT_EQ(result.network.curves.size(), 4u);
  EXPECT_EQ(result.network.cycles.size(), 4u);
  expect_valid_cycles(result.network);
}

TEST(FindCycles, CurvesThatDoNotMeetAreInvalidInputAtCurves) {
  CurveNetwork net;
  net.curves = {line("a", {0, 0, 0}, {1, 0, 0}), line("b", {0, 1, 0}, {1, 1, 0})};
  try {
    find_cycles(net, {}, Deadline::never());
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    ASSERT_EQ(e.where().size(), 1u);
    EXPECT_EQ(e.where()[0].pointer, "/curves");
  }
}

TEST(FindCycles, SingleClosedCurveIsOneCycle) {
  Curve c{"ring", {}};
  for (int i = 0; i <= 50; ++i) {
    const double t = 2 * 3.14159265358979323846 * i / 50;
    c.points.push_back({std::cos(t), std::sin(t), 0});
  }
  c.points.back() = c.points.front();
  const auto result = find_cycles({{c}, {}}, {}, Deadline::never());
  ASSERT_EQ(result.network.cycles.size(), 1u);
  EXPECT_EQ(result.network.cycles[0].size(), 1u);
}

TEST(FindCycles, CylinderOfTwoCirclesAndTwoSeamsGivesFourFacesEachCurveTwice) {
  // Issue 11: top and bottom circles joined by two seams. The seams end on the circles'
  // start points and at their half-way points (T-junctions): 4 arcs + 2 seams, 4 nodes,
  // and 4 faces (two discs, two halves of the tube) of a closed surface (V - E + F = 2).
  CurveNetwork net;
  net.curves = {circle("top", {0, 0, 1}, 1, Vec3::UnitX(), Vec3::UnitY()),
                circle("bottom", {0, 0, 0}, 1, Vec3::UnitX(), Vec3::UnitY()),
                line("seam0", {1, 0, 0}, {1, 0, 1}, 20), line("seam1", {-1, 0, 0}, {-1, 0, 1}, 20)};
  const auto result = find_cycles(net, {}, Deadline::never());
  EXPECT_EQ(result.network.curves.size(), 6u);
  ASSERT_EQ(result.network.cycles.size(), 4u);
  expect_valid_cycles(result.network);
  for (int n : curve_uses(result.network)) EXPECT_EQ(n, 2);
  EXPECT_TRUE(result.left_out.empty());
}

TEST(FindCycles, TorusGridOfFourMeridiansAndThreeParallelsGivesTwelveFaces) {
  // Closed curves crossing on a torus (R = 2, r = 0.7): 12 X-junctions, 24 arcs (31
  // curves: each of the 7 loops is also cut where it starts) and 4 x 3 = 12 faces
  // (V - E + F = 0 counting X-junctions only); every curve bounds two of them.
  CurveNetwork net;
  for (int i = 0; i < 4; ++i) {
    const double phi = kTau * (i + 0.5) / 4;
    const Vec3 radial(std::cos(phi), std::sin(phi), 0);
    net.curves.push_back(circle("m" + std::to_string(i), 2 * radial, 0.7, radial, Vec3::UnitZ(), 96));
  }
  for (int j = 0; j < 3; ++j) {
    const double theta = kTau * (j + 0.25) / 3;
    net.curves.push_back(circle("p" + std::to_string(j), {0, 0, 0.7 * std::sin(theta)},
                                2 + 0.7 * std::cos(theta), Vec3::UnitX(), Vec3::UnitY(), 256));
  }
  const auto result = find_cycles(net, {}, Deadline::never());
  EXPECT_EQ(result.network.curves.size(), 31u);
  ASSERT_EQ(result.network.cycles.size(), 12u);
  expect_valid_cycles(result.network);
  for (int n : curve_uses(result.network)) EXPECT_EQ(n, 2);
}

TEST(FindCycles, CubeWhoseCornerNormalsAreMisorientedStillGivesSixFaces) {
  // A box whose top face is a crease: the four top edges are bent down into a skirt, so
  // the junction normals are bisectors of faces meeting at right angles. Six faces, each
  // edge in two of them, as on the plain cube.
  auto net = cube(20);
  for (auto& c : net.curves)
    for (auto& p : c.points)
      if (p.z() > 0.5) p.z() += 0.3 * std::sin(3.14159265358979323846 * p.x()) * std::sin(3.14159265358979323846 * p.y());
  const auto result = find_cycles(net, {}, Deadline::never());
  ASSERT_EQ(result.network.cycles.size(), 6u);
  for (int n : curve_uses(result.network)) EXPECT_EQ(n, 2);
}

/// A straight curve from a to b sampled every `spacing` (at least one segment).
Curve line_spaced(const std::string& id, const Vec3& a, const Vec3& b, double spacing = 0.05) {
  return line(id, a, b, std::max(1, static_cast<int>(std::lround((b - a).norm() / spacing))));
}

/// A deck with a cockpit sunk into it: the deck's outer square (4 x 4, z = 0) joined to the
/// cockpit's rim (2 x 2) by four straight joints between the midpoints of their sides, four
/// walls down to a floor at z = -depth, the floor split along x = 0 by a keel and the front
/// wall (y = -1) by a stem (every joint, the keel and the stem end on T-junctions). 11
/// faces: 4 deck pieces, 5 wall pieces, 2 floor halves; the outer square is the open border.
CurveNetwork cockpit(double depth) {
  CurveNetwork net;
  const Vec3 down(0, 0, -depth);
  auto add = [&](const std::string& id, const Vec3& a, const Vec3& b) { net.curves.push_back(line_spaced(id, a, b)); };
  const Vec3 outer[4] = {{-2, -2, 0}, {2, -2, 0}, {2, 2, 0}, {-2, 2, 0}};
  const Vec3 rim[4] = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  for (int k = 0; k < 4; ++k) {
    const std::string n = std::to_string(k);
    add("outer" + n, outer[k], outer[(k + 1) % 4]);
    add("rim" + n, rim[k], rim[(k + 1) % 4]);
    add("joint" + n, 0.5 * (rim[k] + rim[(k + 1) % 4]), 0.5 * (outer[k] + outer[(k + 1) % 4]));
    add("post" + n, rim[k], rim[k] + down);
    add("floor" + n, rim[k] + down, rim[(k + 1) % 4] + down);
  }
  add("keel", Vec3(0, -1, 0) + down, Vec3(0, 1, 0) + down);
  add("stem", Vec3(0, -1, 0) + down, {0, -1, 0});
  return net;
}

TEST(FindCycles, SunkenCockpitGivesEveryDeckWallAndFloorFace) {
  // Issue 11 (the boat's cockpit). Where the keel and the stem meet the front wall's foot,
  // and where the stem and a joint meet the rim, two surfaces meet at a crease and the
  // junction's normal is their bisector; the straight floor and rim edges carry a normal
  // nearly perpendicular to it, which says little about its sign. Normals are oriented
  // along the edges whose carried normal agrees best with the far end's estimate. Oriented
  // along the shortest edges first, the network gave 5 faces (2 of them the outer square and
  // the rim) and one "not simple" face over everything else.
  for (double depth : {0.5, 1.0}) {
    const auto result = find_cycles(cockpit(depth), {}, Deadline::never());
    expect_valid_cycles(result.network);
    EXPECT_EQ(result.network.cycles.size(), 11u) << depth;
    for (const Cycle& c : result.network.cycles) {
      EXPECT_GE(c.size(), 4u) << depth;
      EXPECT_LE(c.size(), 6u) << depth;
    }
    // Left out: the open border alone (8 pieces of the outer square), as turning right.
    ASSERT_EQ(result.left_out.size(), 1u) << depth;
    EXPECT_EQ(result.left_out[0].reason, "turns right");
    EXPECT_EQ(result.left_out[0].curves.size(), 8u);
    const auto uses = curve_uses(result.network);
    for (std::size_t c = 0; c < uses.size(); ++c)
      EXPECT_EQ(uses[c], result.network.curves[c].id.rfind("outer", 0) == 0 ? 1 : 2) << result.network.curves[c].id;
  }
}

TEST(FindCycles, StrokeStoppingShortOfItsTargetIsExtendedOntoIt) {
  // A square whose left side stops 0.06 above the bottom (2 snap tolerances of 0.028).
  CurveNetwork net;
  net.curves = {line("a", {0, 0, 0}, {1, 0, 0}), line("b", {1, 0, 0}, {1, 1, 0}),
                line("c", {1, 1, 0}, {0, 1, 0}), line("d", {0, 1, 0}, {0, 0.06, 0})};
  const auto result = find_cycles(net, {}, Deadline::never());
  EXPECT_EQ(result.closed_gaps, 1);
  EXPECT_EQ(result.dropped_dangling, 0);
  ASSERT_EQ(result.network.cycles.size(), 1u);
  EXPECT_NEAR(area_vector(result.network, result.network.cycles[0]).z(), 1.0, 1e-9);
  FindCyclesOptions off;
  off.max_gap = 0;
  EXPECT_THROW(find_cycles(net, off, Deadline::never()), InvalidInput);
}

TEST(FindCycles, LeftOutFacesSayWhy) {
  // The over-traced square of OverTracedEdgeGivesNoSliverFaces: its slivers are listed.
  CurveNetwork net;
  net.curves = {line("a", {0, 0, 0}, {1, 0, 0}, 50), line("b", {1, 0, 0}, {1, 1, 0}, 50),
                line("c", {1, 1, 0}, {0, 1, 0}, 50), line("d", {0, 1, 0}, {0, 0, 0}, 50),
                line("again", {0.1, 0.004, 0}, {0.9, 0.004, 0}, 40)};
  FindCyclesOptions filter_only;  // not consolidated, so the slivers are traced
  filter_only.overtrace_spacings = 0;
  const auto result = find_cycles(net, filter_only, Deadline::never());
  int thin = 0;
  for (const LeftOutFace& f : result.left_out) {
    thin += f.reason == "thinner than min_width";
    EXPECT_FALSE(f.curves.empty());
  }
  EXPECT_EQ(thin, result.dropped_thin);
  EXPECT_GT(thin, 0);
}

TEST(FindCycles, ExpiredDeadlineThrows) {
  std::atomic<bool> cancel{true};
  EXPECT_THROW(find_cycles(cube(), {}, Deadline(10, &cancel)), DeadlineExceeded);
}

}  // namespace
}  // namespace sketchlift::quad
