#include "api/svg_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <sstream>
#include <string>

#include "api/errors.h"
#include "core/errors.h"

namespace sketchlift::api {
namespace {

constexpr double kPi = std::numbers::pi;

Drawing read(const std::string& document, SvgReadOptions options = {}, Limits limits = {}) {
  return read_svg(document, options, limits);
}

/// A document with no size and no viewBox: user units == drawing frame.
std::string svg(const std::string& body) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\">" +
         body + "</svg>";
}

Drawing read_path(const std::string& d, SvgReadOptions options = {}) {
  return read(svg("<path d=\"" + d + "\"/>"), options);
}

void expect_points(const Polyline2& got, const std::vector<Vec2>& want, double tol = 1e-9) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i)
    EXPECT_LE((got[i] - want[i]).norm(), tol) << "point " << i << " is (" << got[i].x() << ", "
                                              << got[i].y() << "), want (" << want[i].x() << ", "
                                              << want[i].y() << ")";
}

Vec2 cubic_at(Vec2 p0, Vec2 p1, Vec2 p2, Vec2 p3, double t) {
  const double s = 1 - t;
  return s * s * s * p0 + 3 * s * s * t * p1 + 3 * s * t * t * p2 + t * t * t * p3;
}
Vec2 quad_at(Vec2 p0, Vec2 p1, Vec2 p2, double t) {
  const double s = 1 - t;
  return s * s * p0 + 2 * s * t * p1 + t * t * p2;
}

/// Every vertex k of `got[from..from+n]` is curve(k/n): the flattening samples the true curve.
void expect_samples(const Polyline2& got, std::size_t from, std::size_t to,
                    const std::function<Vec2(double)>& curve) {
  ASSERT_LT(from, to);
  ASSERT_LT(to, got.size());
  const double n = static_cast<double>(to - from);
  for (std::size_t k = from; k <= to; ++k)
    EXPECT_LE((got[k] - curve(static_cast<double>(k - from) / n)).norm(), 1e-9) << "vertex " << k;
}

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
  return (a + t * ab - p).norm();
}
double distance_to_polyline(const Vec2& p, const Polyline2& line, bool closed) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < line.size(); ++i)
    best = std::min(best, distance_to_segment(p, line[i], line[i + 1]));
  if (closed) best = std::min(best, distance_to_segment(p, line.back(), line.front()));
  return best;
}
/// Largest distance from a dense sampling of the true curve to the polyline.
double max_deviation(const std::function<Vec2(double)>& curve, const Polyline2& line, bool closed) {
  double worst = 0;
  for (int i = 0; i <= 4000; ++i)
    worst = std::max(worst, distance_to_polyline(curve(i / 4000.0), line, closed));
  return worst;
}

template <class E>
std::string error_of(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const E& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("WRONG TYPE: ") + e.what();
  }
  return "NO ERROR";
}

// ---------------------------------------------------------------------------------------------
// Path grammar, one command at a time.

TEST(SvgPath, MoveAndLineAbsolute) {
  const Drawing d = read_path("M10 20 L30 40 L-5 7");
  ASSERT_EQ(d.strokes.size(), 1u);
  EXPECT_FALSE(d.closed[0]);
  expect_points(d.strokes[0], {{10, 20}, {30, 40}, {-5, 7}});
}

TEST(SvgPath, MoveAndLineRelative) {
  const Drawing d = read_path("m10 20 l5 5 l-10 0");
  ASSERT_EQ(d.strokes.size(), 1u);
  expect_points(d.strokes[0], {{10, 20}, {15, 25}, {5, 25}});
}

TEST(SvgPath, ExtraPairsAfterMoveAreLineto) {
  expect_points(read_path("M0 0 10 0 10 10").strokes.at(0), {{0, 0}, {10, 0}, {10, 10}});
  expect_points(read_path("m1 1 2 0 0 2").strokes.at(0), {{1, 1}, {3, 1}, {3, 3}});
  // A second relative m is relative to the current point.
  const Drawing d = read_path("m1 1 2 0 m1 1 1 0");
  ASSERT_EQ(d.strokes.size(), 2u);
  expect_points(d.strokes[1], {{4, 2}, {5, 2}});
}

TEST(SvgPath, HorizontalAndVerticalAbsoluteAndRelative) {
  expect_points(read_path("M1 1 H5 V7 h-2 v-3").strokes.at(0), {{1, 1}, {5, 1}, {5, 7}, {3, 7}, {3, 4}});
}

TEST(SvgPath, ImplicitRepeatsOfEveryCommand) {
  expect_points(read_path("M0 0 H1 2 3").strokes.at(0), {{0, 0}, {1, 0}, {2, 0}, {3, 0}});
  expect_points(read_path("M0 0 v1 1 1").strokes.at(0), {{0, 0}, {0, 1}, {0, 2}, {0, 3}});
  expect_points(read_path("M0 0 L1 0 2 1 l1 1 1 1").strokes.at(0), {{0, 0}, {1, 0}, {2, 1}, {3, 2}, {4, 3}});
  // Two cubics in one C command: both end points are vertices.
  const Polyline2 c = read_path("M0 0 C0 1 1 1 1 0 1 -1 2 -1 2 0").strokes.at(0);
  EXPECT_LE((c.back() - Vec2(2, 0)).norm(), 1e-12);
  EXPECT_NE(std::find(c.begin(), c.end(), Vec2(1, 0)), c.end());
  // Two arcs in one a command.
  const Polyline2 a = read_path("M0 0 a1 1 0 0 1 2 0 1 1 0 0 1 2 0").strokes.at(0);
  EXPECT_LE((a.back() - Vec2(4, 0)).norm(), 1e-12);
  EXPECT_NE(std::find(a.begin(), a.end(), Vec2(2, 0)), a.end());
}

TEST(SvgPath, CompactNumbers) {
  expect_points(read_path("M-.5.5L1e-3-2E1").strokes.at(0), {{-0.5, 0.5}, {0.001, -20}});
  expect_points(read_path("M1-1l.5.5.5.5").strokes.at(0), {{1, -1}, {1.5, -0.5}, {2, 0}});
  expect_points(read_path("M1e2 1E+1L+3,4.L5.e1 0").strokes.at(0), {{100, 10}, {3, 4}, {50, 0}});
  expect_points(read_path("M0,0L1e-400,7").strokes.at(0), {{0, 0}, {0, 7}});  // underflow -> 0
  expect_points(read_path("\n\tM 0 , 0 \r\n L 2 ,3 ").strokes.at(0), {{0, 0}, {2, 3}});
}

TEST(SvgPath, CubicAbsoluteAndRelative) {
  const Vec2 p0(10, 10), c1(10, 60), c2(60, 60), p3(60, 10);
  for (const char* d : {"M10 10 C10 60 60 60 60 10", "M10 10 c0 50 50 50 50 0"}) {
    const Polyline2 s = read_path(d).strokes.at(0);
    ASSERT_GT(s.size(), 4u) << d;
    expect_samples(s, 0, s.size() - 1, [&](double t) { return cubic_at(p0, c1, c2, p3, t); });
  }
}

TEST(SvgPath, SmoothCubicReflectsThePreviousControlPoint) {
  // The second curve's first control point is (10,0) + ((10,0) - (10,10)) = (10,-10).
  for (const char* d : {"M0 0 C0 10 10 10 10 0 S20 -10 20 0", "M0 0 c0 10 10 10 10 0 s10 -10 10 0"}) {
    const Polyline2 s = read_path(d).strokes.at(0);
    const auto mid = static_cast<std::size_t>(std::find(s.begin(), s.end(), Vec2(10, 0)) - s.begin());
    ASSERT_LT(mid, s.size()) << d;
    expect_samples(s, mid, s.size() - 1,
                   [](double t) { return cubic_at({10, 0}, {10, -10}, {20, -10}, {20, 0}, t); });
  }
  // S after a non-curve: the first control point is the current point.
  const Polyline2 s = read_path("M0 0 L10 0 S20 10 30 0").strokes.at(0);
  expect_samples(s, 1, s.size() - 1, [](double t) { return cubic_at({10, 0}, {10, 0}, {20, 10}, {30, 0}, t); });
}

TEST(SvgPath, QuadraticAbsoluteAndRelative) {
  for (const char* d : {"M0 0 Q50 100 100 0", "M0 0 q50 100 100 0"}) {
    const Polyline2 s = read_path(d).strokes.at(0);
    ASSERT_GT(s.size(), 4u);
    expect_samples(s, 0, s.size() - 1, [](double t) { return quad_at({0, 0}, {50, 100}, {100, 0}, t); });
  }
}

TEST(SvgPath, SmoothQuadraticReflectsThePreviousControlPoint) {
  // Control of T: (10,0) + ((10,0) - (5,10)) = (15,-10); the next T reflects that: (25,10).
  for (const char* d : {"M0 0 Q5 10 10 0 T20 0 T30 0", "M0 0 q5 10 10 0 t10 0 10 0"}) {
    const Polyline2 s = read_path(d).strokes.at(0);
    const auto a = static_cast<std::size_t>(std::find(s.begin(), s.end(), Vec2(10, 0)) - s.begin());
    const auto b = static_cast<std::size_t>(std::find(s.begin(), s.end(), Vec2(20, 0)) - s.begin());
    ASSERT_LT(b, s.size()) << d;
    expect_samples(s, a, b, [](double t) { return quad_at({10, 0}, {15, -10}, {20, 0}, t); });
    expect_samples(s, b, s.size() - 1, [](double t) { return quad_at({20, 0}, {25, 10}, {30, 0}, t); });
  }
  // T after a non-quadratic has its control point on the current point: a straight segment.
  const Polyline2 line = read_path("M0 0 L10 0 T20 0").strokes.at(0);
  EXPECT_EQ(line.back(), Vec2(20, 0));
  for (const Vec2& p : line) EXPECT_EQ(p.y(), 0);
  for (std::size_t i = 1; i < line.size(); ++i) EXPECT_GT(line[i].x(), line[i - 1].x());
}

TEST(SvgPath, ArcAbsoluteAndRelativeSweep) {
  // Half circles of radius 10 around (10,0); sweep=1 turns towards negative y (y down).
  for (const char* d : {"M0 0 A10 10 0 0 1 20 0", "M0 0 a10 10 0 0 1 20 0"}) {
    const Polyline2 s = read_path(d).strokes.at(0);
    ASSERT_GT(s.size(), 8u);
    for (const Vec2& p : s) {
      EXPECT_NEAR((p - Vec2(10, 0)).norm(), 10, 1e-9);
      EXPECT_LE(p.y(), 1e-9);
    }
    EXPECT_LE((s.back() - Vec2(20, 0)).norm(), 1e-12);
  }
  const Polyline2 other = read_path("M0 0 A10 10 0 0 0 20 0").strokes.at(0);
  ASSERT_GT(other.size(), 8u);
  for (const Vec2& p : other) EXPECT_GE(p.y(), -1e-9);
}

double length_of(const Polyline2& s) {
  double l = 0;
  for (std::size_t i = 0; i + 1 < s.size(); ++i) l += (s[i + 1] - s[i]).norm();
  return l;
}

TEST(SvgPath, OneCharacterArcFlags) {
  // "a1 1 0 00.5.5": rx=1 ry=1 rotation=0 large=0 sweep=0 to (+.5,+.5).
  SvgReadOptions fine;
  fine.flatten_tolerance = 1e-5;  // polyline length within ~1e-4 of the arc length
  const Polyline2 small = read_path("M0 0a1 1 0 00.5.5", fine).strokes.at(0);
  const Polyline2 large = read_path("M0 0a1 1 0 10.5.5", fine).strokes.at(0);
  const Polyline2 small_cw = read_path("M0 0a1,1,0,0,1,.5,.5", fine).strokes.at(0);
  for (const Polyline2* s : {&small, &large, &small_cw}) EXPECT_LE((s->back() - Vec2(0.5, 0.5)).norm(), 1e-12);
  // Chord sqrt(0.5) on a unit circle: the small arc is 2 asin(sqrt(0.5)/2) long, the large 2π - that.
  const double small_len = 2 * std::asin(std::sqrt(0.5) / 2);
  EXPECT_NEAR(length_of(small), small_len, 1e-3);
  EXPECT_NEAR(length_of(large), 2 * kPi - small_len, 1e-3);
  EXPECT_NEAR(length_of(small_cw), small_len, 1e-3);
  // Every vertex at distance 1 from one of the two possible centres (0.25 ∓ c, 0.25 ± c).
  const double c = std::sqrt(1 - 0.125) / std::sqrt(2.0);
  for (const Polyline2* s : {&small, &large}) {
    const Vec2 centre_a(0.25 - c, 0.25 + c), centre_b(0.25 + c, 0.25 - c);
    const Vec2 centre = std::abs(((*s)[s->size() / 2] - centre_a).norm() - 1) < 1e-9 ? centre_a : centre_b;
    for (const Vec2& p : *s) EXPECT_NEAR((p - centre).norm(), 1, 1e-9);
  }
}

TEST(SvgPath, ArcRadiiTooSmallAreScaledUpAndZeroRadiusIsALine) {
  const Polyline2 scaled = read_path("M0 0 A1 1 0 0 1 10 0").strokes.at(0);
  ASSERT_GT(scaled.size(), 3u);
  for (const Vec2& p : scaled) EXPECT_NEAR((p - Vec2(5, 0)).norm(), 5, 1e-9);
  expect_points(read_path("M0 0 A0 5 0 0 1 10 0").strokes.at(0), {{0, 0}, {10, 0}});
  // Same end point: the arc is omitted.
  expect_points(read_path("M0 0 L1 0 A5 5 0 0 1 1 0").strokes.at(0), {{0, 0}, {1, 0}});
}

TEST(SvgPath, RotatedEllipticalArc) {
  // rx=20 along the rotated (vertical) axis: from (0,0) to (0,40) is half an ellipse at (0,20).
  const Polyline2 s = read_path("M0 0 A20 10 90 0 1 0 40").strokes.at(0);
  ASSERT_GT(s.size(), 8u);
  for (const Vec2& p : s) {
    EXPECT_NEAR(std::pow(p.x() / 10, 2) + std::pow((p.y() - 20) / 20, 2), 1, 1e-9);
    EXPECT_GE(p.x(), -1e-9);  // sweep=1 from the top goes through +x
  }
}

TEST(SvgPath, FullCircleFromTwoArcs) {
  for (double tol : {1.0, 0.25, 0.01}) {
    SvgReadOptions o;
    o.flatten_tolerance = tol;
    const Drawing d = read_path("M30 20 A10 10 0 0 1 10 20 A10 10 0 0 1 30 20 Z", o);
    ASSERT_EQ(d.strokes.size(), 1u);
    EXPECT_TRUE(d.closed[0]);
    const Polyline2& s = d.strokes[0];
    EXPECT_NE(s.front(), s.back());  // closed strokes do not repeat their first point
    for (const Vec2& p : s) EXPECT_NEAR((p - Vec2(20, 20)).norm(), 10, 1e-9);
    const double dev = max_deviation(
        [](double t) { return Vec2(20 + 10 * std::cos(2 * kPi * t), 20 + 10 * std::sin(2 * kPi * t)); }, s, true);
    EXPECT_LE(dev, tol) << "tolerance " << tol;
    EXPECT_GT(dev, tol / 8) << "not wastefully fine at " << tol;
  }
}

TEST(SvgPath, CloseMarksClosedAndReturnsToTheStart) {
  Drawing d = read_path("M0 0 L10 0 L10 10 Z");
  ASSERT_EQ(d.strokes.size(), 1u);
  EXPECT_TRUE(d.closed[0]);
  expect_points(d.strokes[0], {{0, 0}, {10, 0}, {10, 10}});
  d = read_path("M0 0 L10 0 L10 10 L0 0 z");  // explicit return to the start is not repeated
  expect_points(d.strokes.at(0), {{0, 0}, {10, 0}, {10, 10}});
  EXPECT_TRUE(d.closed[0]);
  d = read_path("M0 0 L10 0 L10 10 Z L0 10 M5 5 L6 6");  // after Z drawing resumes at the start
  ASSERT_EQ(d.strokes.size(), 3u);
  EXPECT_TRUE(d.closed[0]);
  EXPECT_FALSE(d.closed[1]);
  EXPECT_FALSE(d.closed[2]);
  expect_points(d.strokes[1], {{0, 0}, {0, 10}});
  expect_points(d.strokes[2], {{5, 5}, {6, 6}});
}

TEST(SvgPath, DegenerateSubpathsAreDroppedAndDuplicatesMerged) {
  const Drawing d = read_path("M1 1 M2 2 Z M3 3 L3 3 L4 4 L4 4");
  ASSERT_EQ(d.strokes.size(), 1u);
  expect_points(d.strokes[0], {{3, 3}, {4, 4}});
  EXPECT_TRUE(read_path("").strokes.empty());
  EXPECT_TRUE(read(svg("<path/>")).strokes.empty());
}

TEST(SvgPath, SyntaxErrorsNameElementAndPosition) {
  auto parse_error = [](const std::string& d) {
    return error_of<ParseError>([&] { read(svg("<g>\n<path id=\"p7\" d=\"" + d + "\"/></g>")); });
  };
  const std::string e = parse_error("M0 0 L1 x");
  EXPECT_NE(e.find("<path> id=\"p7\" (line 2)"), std::string::npos) << e;
  EXPECT_NE(e.find("attribute \"d\" at character 8"), std::string::npos) << e;
  for (const char* bad : {"L0 0", "M0 0 L1", "M0 0 X1 2", "M0 0 A1 1 0 2 0 1 1", "M0,,0", "M,0 0",
                          "M0 0,", "M0 0, L1 1", "M0 0 Lnan 0", "M0 0 Linf 0", "M0 0 L1 1 2",
                          "M0 0 Z 1 1", "M0 0 L&lol; 0", "M0 0 L1.2.3"}) {
    if (std::string(bad) == "M0 0 L1.2.3") continue;  // "1.2" ".3" is two valid numbers
    EXPECT_EQ(parse_error(bad).rfind("<path>", 0), 0u) << bad << ": " << parse_error(bad);
  }
  expect_points(read_path("M0 0 L1.2.3").strokes.at(0), {{0, 0}, {1.2, 0.3}});
}

TEST(SvgPath, OverflowingNumbersAreInvalidInput) {
  EXPECT_NE(error_of<InvalidInput>([] { read_path("M0 0 L1e400 0"); }).find("out of range"), std::string::npos);
  EXPECT_NE(error_of<InvalidInput>([] { read_path("M0 0 L-" + std::string(400, '9') + " 0"); }).find("out of range"),
            std::string::npos);
  EXPECT_NE(error_of<InvalidInput>([] { read_path("M0 0 L0.000" + std::string(400, '9') + "e312 0"); }).find("out of range"),
            std::string::npos);
  // Tiny values are underflow, not errors.
  expect_points(read_path("M0 0 L0." + std::string(400, '0') + "1 1").strokes.at(0), {{0, 0}, {0, 1}});
  // Finite numbers whose transformed value overflows.
  EXPECT_NE(error_of<InvalidInput>([] {
              read(svg("<g transform=\"scale(1e300)\"><path d=\"M0 0 L1e300 0\"/></g>"));
            }).find("not finite"),
            std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Flattening.

TEST(SvgFlatten, ToleranceBoundsTheDeviationFromTheTrueCurve) {
  const Vec2 p0(0, 0), p1(0, 100), p2(100, 100), p3(100, 0);
  std::size_t previous = 0;
  for (double tol : {2.0, 0.25, 0.01}) {
    SvgReadOptions o;
    o.flatten_tolerance = tol;
    const Polyline2 c = read_path("M0 0 C0 100 100 100 100 0", o).strokes.at(0);
    EXPECT_LE(max_deviation([&](double t) { return cubic_at(p0, p1, p2, p3, t); }, c, false), tol);
    EXPECT_GT(c.size(), previous) << "finer tolerance, more points";
    previous = c.size();
    const Polyline2 q = read_path("M0 0 Q50 200 100 0", o).strokes.at(0);
    EXPECT_LE(max_deviation([&](double t) { return quad_at({0, 0}, {50, 200}, {100, 0}, t); }, q, false), tol);
  }
}

TEST(SvgFlatten, ToleranceHoldsInTheDrawingFrameUnderTransforms) {
  // An ellipse and a cubic scaled unevenly and rotated: tolerance is in output units.
  SvgReadOptions o;
  o.flatten_tolerance = 0.1;
  const Drawing d = read(svg("<g transform=\"rotate(30) scale(20 3)\"><ellipse cx=\"5\" cy=\"5\" rx=\"4\" ry=\"2\"/>"
                             "<path d=\"M0 0 C0 10 10 10 10 0\"/></g>"),
                         o);
  ASSERT_EQ(d.strokes.size(), 2u);
  const double c = std::cos(kPi / 6), s = std::sin(kPi / 6);
  auto map = [&](Vec2 p) { p = Vec2(20 * p.x(), 3 * p.y()); return Vec2(c * p.x() - s * p.y(), s * p.x() + c * p.y()); };
  EXPECT_LE(max_deviation([&](double t) { return map({5 + 4 * std::cos(2 * kPi * t), 5 + 2 * std::sin(2 * kPi * t)}); },
                          d.strokes[0], true),
            0.1);
  EXPECT_LE(max_deviation([&](double t) { return map(cubic_at({0, 0}, {0, 10}, {10, 10}, {10, 0}, t)); },
                          d.strokes[1], false),
            0.1);
}

TEST(SvgFlatten, SegmentsPerCurveAreCapped) {
  SvgReadOptions o;
  o.flatten_tolerance = 1e-9;
  o.max_segments_per_curve = 10'000;
  const Polyline2 a = read_path("M0 0 A1e6 1e6 0 1 1 1 0", o).strokes.at(0);
  EXPECT_EQ(a.size(), 10'001u);
  const Polyline2 c = read_path("M0 0 C1e9 1e9 -1e9 1e9 1 0", o).strokes.at(0);
  EXPECT_EQ(c.size(), 10'001u);
}

// ---------------------------------------------------------------------------------------------
// Transforms, viewports and units.

Vec2 first_point(const std::string& document) { return read(document).strokes.at(0).front(); }

TEST(SvgTransform, NestedTranslateInsideRotateInsideScale) {
  const Drawing d = read(svg("<g transform=\"scale(2)\"><g transform=\"rotate(90)\">"
                             "<path transform=\"translate(10 0)\" d=\"M0 0 L1 0 L1 3\"/></g></g>"));
  // (x,y) -> translate -> rotate 90 (x,y)->(-y,x) -> scale 2.
  expect_points(d.strokes.at(0), {{0, 20}, {0, 22}, {-6, 22}}, 1e-12);
}

TEST(SvgTransform, EveryFunctionAndLists) {
  auto at = [](const std::string& t, Vec2 p) {
    return first_point(svg("<path transform=\"" + t + "\" d=\"M" + std::to_string(p.x()) + " " +
                           std::to_string(p.y()) + " L1000 1000\"/>"));
  };
  EXPECT_LE((at("matrix(1 2 3 4 5 6)", {1, 1}) - Vec2(9, 12)).norm(), 1e-12);
  EXPECT_LE((at("translate(10,20) scale(2)", {1, 1}) - Vec2(12, 22)).norm(), 1e-12);
  EXPECT_LE((at("translate(1)scale(2,3)", {1, 1}) - Vec2(3, 3)).norm(), 1e-12);
  EXPECT_LE((at("translate(1),scale(2)", {1, 1}) - Vec2(3, 2)).norm(), 1e-12);
  EXPECT_LE((at("translate(5)", {1, 1}) - Vec2(6, 1)).norm(), 1e-12);
  EXPECT_LE((at("rotate(90 10 10)", {20, 10}) - Vec2(10, 20)).norm(), 1e-12);
  EXPECT_LE((at("rotate(-90)", {1, 0}) - Vec2(0, -1)).norm(), 1e-12);
  EXPECT_LE((at("skewX(45)", {0, 10}) - Vec2(10, 10)).norm(), 1e-12);
  EXPECT_LE((at("skewY(45)", {10, 0}) - Vec2(10, 10)).norm(), 1e-12);
  EXPECT_LE((at(" scale( 2 ) ", {1, 1}) - Vec2(2, 2)).norm(), 1e-12);
  for (const char* bad : {"rotate(1 2)", "foo(1)", "translate(1", "scale()", "translate(1,)", "matrix(1 2 3)"})
    EXPECT_EQ(error_of<ParseError>([&] { at(bad, {0, 0}); }).rfind("<path>", 0), 0u) << bad;
}

TEST(SvgViewport, ViewBoxMeetCentresByDefault) {
  const Drawing d = read("<svg width=\"200\" height=\"100\" viewBox=\"0 0 100 100\"><path d=\"M0 0 L100 100\"/></svg>");
  expect_points(d.strokes.at(0), {{50, 0}, {150, 100}});
  EXPECT_EQ(d.viewport.width, 200);
  EXPECT_EQ(d.viewport.height, 100);
}

TEST(SvgViewport, PreserveAspectRatioVariants) {
  auto map = [](const std::string& par) {
    return read("<svg width=\"200\" height=\"100\" viewBox=\"0 0 100 100\" preserveAspectRatio=\"" + par +
                "\"><path d=\"M0 0 L100 100\"/></svg>")
        .strokes.at(0);
  };
  expect_points(map("none"), {{0, 0}, {200, 100}});
  expect_points(map("xMinYMin meet"), {{0, 0}, {100, 100}});
  expect_points(map("xMaxYMax"), {{100, 0}, {200, 100}});
  expect_points(map("xMinYMin slice"), {{0, 0}, {200, 200}});
  expect_points(map("xMidYMid slice"), {{0, -50}, {200, 150}});
  EXPECT_NE(error_of<ParseError>([&] { map("xFooYMid"); }), "NO ERROR");
}

TEST(SvgViewport, ViewBoxOffsetAndDerivedSizes) {
  expect_points(read("<svg width=\"40\" height=\"40\" viewBox=\"10 10 20 20\"><path d=\"M10 10 L30 30\"/></svg>")
                    .strokes.at(0),
                {{0, 0}, {40, 40}});
  // Only width: height follows the viewBox aspect ratio.
  const Drawing d = read("<svg width=\"200\" viewBox=\"0 0 100 50\"><path d=\"M0 0 L100 50\"/></svg>");
  EXPECT_EQ(d.viewport.height, 100);
  expect_points(d.strokes.at(0), {{0, 0}, {200, 100}});
  // Percentages on the outermost svg and absent sizes take the viewBox size.
  const Drawing p = read("<svg width=\"100%\" height=\"100%\" viewBox=\"0 0 70 30\"><path d=\"M0 0 L70 30\"/></svg>");
  EXPECT_EQ(p.viewport.width, 70);
  expect_points(p.strokes.at(0), {{0, 0}, {70, 30}});
  const Drawing none = read(svg("<path d=\"M0 0 L1 1\"/>"));
  EXPECT_EQ(none.viewport.width, 300);
  EXPECT_EQ(none.viewport.height, 150);
}

TEST(SvgViewport, AbsoluteUnitsAt96Dpi) {
  auto scale_of = [](const std::string& width) {
    const Drawing d = read("<svg width=\"" + width + "\" height=\"" + width + "\" viewBox=\"0 0 1 1\"><path d=\"M0 0 L1 1\"/></svg>");
    return d.strokes.at(0).back().x();
  };
  EXPECT_NEAR(scale_of("1in"), 96, 1e-9);
  EXPECT_NEAR(scale_of("2.54cm"), 96, 1e-9);
  EXPECT_NEAR(scale_of("25.4mm"), 96, 1e-9);
  EXPECT_NEAR(scale_of("72pt"), 96, 1e-9);
  EXPECT_NEAR(scale_of("6pc"), 96, 1e-9);
  EXPECT_NEAR(scale_of("6em"), 96, 1e-9);
  EXPECT_NEAR(scale_of("96px"), 96, 1e-9);
  EXPECT_NEAR(scale_of("96"), 96, 1e-9);
  const Drawing d = read("<svg width=\"10cm\" height=\"5cm\" viewBox=\"0 0 100 50\"><path d=\"M20 10 L0 0\"/></svg>");
  EXPECT_NEAR(d.viewport.width, 100 * 96 / 25.4, 1e-9);
  expect_points(d.strokes.at(0), {{20 * 9.6 / 2.54, 10 * 9.6 / 2.54}, {0, 0}});
  EXPECT_NE(error_of<ParseError>([] { read("<svg width=\"3furlong\"><path d=\"M0 0 L1 1\"/></svg>"); }), "NO ERROR");
}

TEST(SvgViewport, NestedSvgAndPercentLengths) {
  const Drawing d = read(svg("<svg x=\"10\" y=\"20\" width=\"50\" height=\"50\" viewBox=\"0 0 10 10\">"
                             "<path d=\"M1 1 L2 1\"/></svg>"));
  expect_points(d.strokes.at(0), {{15, 25}, {20, 25}});
  // Percentages are of the nearest viewBox: 200 x 100 here.
  const Drawing r = read("<svg width=\"400\" height=\"200\" viewBox=\"0 0 200 100\">"
                         "<rect x=\"10%\" y=\"10%\" width=\"50%\" height=\"50%\"/></svg>");
  expect_points(r.strokes.at(0), {{40, 20}, {240, 20}, {240, 120}, {40, 120}});
}

// ---------------------------------------------------------------------------------------------
// Shapes.

TEST(SvgShapes, RectIsClosedFourCorners) {
  const Drawing d = read(svg("<rect x=\"1\" y=\"2\" width=\"10\" height=\"5\"/>"));
  ASSERT_EQ(d.strokes.size(), 1u);
  EXPECT_TRUE(d.closed[0]);
  expect_points(d.strokes[0], {{1, 2}, {11, 2}, {11, 7}, {1, 7}});
  EXPECT_TRUE(read(svg("<rect width=\"0\" height=\"5\"/>")).strokes.empty());
  EXPECT_NE(error_of<InvalidInput>([] { read(svg("<rect width=\"-1\" height=\"5\"/>")); }).find("negative"),
            std::string::npos);
}

TEST(SvgShapes, RoundedRect) {
  // ry defaults to rx; corner arcs of radius 2 around the inset corner centres.
  const Drawing d = read(svg("<rect x=\"0\" y=\"0\" width=\"20\" height=\"10\" rx=\"2\"/>"));
  ASSERT_EQ(d.strokes.size(), 1u);
  EXPECT_TRUE(d.closed[0]);
  const Polyline2& s = d.strokes[0];
  EXPECT_EQ(s.front(), Vec2(2, 0));
  for (const Vec2& corner : {Vec2(18, 0), Vec2(20, 2), Vec2(20, 8), Vec2(18, 10), Vec2(2, 10), Vec2(0, 8), Vec2(0, 2)})
    EXPECT_NE(std::find(s.begin(), s.end(), corner), s.end()) << corner.transpose();
  for (const Vec2& p : s) {
    const Vec2 c(std::clamp(p.x(), 2.0, 18.0), std::clamp(p.y(), 2.0, 8.0));
    if (c != p && (c - p).cwiseAbs().minCoeff() > 0) EXPECT_NEAR((p - c).norm(), 2, 1e-9) << p.transpose();
  }
  const Rect2 box = bounding_box(d);
  EXPECT_EQ(box.x, 0);
  EXPECT_EQ(box.width, 20);
  EXPECT_EQ(box.height, 10);
  // rx larger than half the width is clamped to it, and ry (= rx) to half the height.
  const Drawing e = read(svg("<rect width=\"10\" height=\"20\" rx=\"100\"/>"));
  for (const Vec2& p : e.strokes.at(0)) {
    const Vec2 c(5, std::clamp(p.y(), 10.0, 10.0));
    EXPECT_NEAR(std::pow((p.x() - c.x()) / 5, 2) + std::pow((p.y() - c.y()) / 10, 2), 1, 1e-9);
  }
}

TEST(SvgShapes, CircleEllipseLinePolylinePolygon) {
  const Drawing d = read(svg("<circle cx=\"10\" cy=\"20\" r=\"5\"/><ellipse cx=\"0\" cy=\"0\" rx=\"4\" ry=\"2\"/>"
                             "<ellipse rx=\"3\"/><line x1=\"1\" y1=\"2\" x2=\"3\" y2=\"4\"/>"
                             "<polyline points=\"0,0 1,0 1,1\"/><polygon points=\"0 0,1 0 1-1\"/>"));
  ASSERT_EQ(d.strokes.size(), 6u);
  EXPECT_EQ(d.closed, (std::vector<bool>{true, true, true, false, false, true}));
  for (const Vec2& p : d.strokes[0]) EXPECT_NEAR((p - Vec2(10, 20)).norm(), 5, 1e-9);
  for (const Vec2& p : d.strokes[1]) EXPECT_NEAR(std::pow(p.x() / 4, 2) + std::pow(p.y() / 2, 2), 1, 1e-9);
  for (const Vec2& p : d.strokes[2]) EXPECT_NEAR(p.norm(), 3, 1e-9);  // ry auto = rx
  expect_points(d.strokes[3], {{1, 2}, {3, 4}});
  expect_points(d.strokes[4], {{0, 0}, {1, 0}, {1, 1}});
  expect_points(d.strokes[5], {{0, 0}, {1, 0}, {1, -1}});
  EXPECT_NE(error_of<ParseError>([] { read(svg("<polyline points=\"0,0 1\"/>")); }).find("odd"), std::string::npos);
  EXPECT_NE(error_of<InvalidInput>([] { read(svg("<circle r=\"-1\"/>")); }), "NO ERROR");
}

// ---------------------------------------------------------------------------------------------
// What is ignored.

TEST(SvgIgnored, FillOnlyHiddenTextAndDefs) {
  const std::string visible = "<path d=\"M0 0 L1 1\"/>";
  EXPECT_EQ(read(svg(visible)).strokes.size(), 1u);
  for (const char* body : {
           "<path fill=\"red\" d=\"M0 0 L1 1\"/>",
           "<path style=\"fill:#fff\" d=\"M0 0 L1 1\"/>",
           "<path stroke=\"none\" d=\"M0 0 L1 1\"/>",
           "<g fill=\"black\"><path d=\"M0 0 L1 1\"/></g>",
           "<path display=\"none\" d=\"M0 0 L1 1\"/>",
           "<g style=\"display: none\"><path stroke=\"red\" d=\"M0 0 L1 1\"/></g>",
           "<path visibility=\"hidden\" d=\"M0 0 L1 1\"/>",
           "<g visibility=\"hidden\"><rect width=\"1\" height=\"1\"/></g>",
           "<text x=\"0\" y=\"0\">hello</text>",
           "<image href=\"x.png\" width=\"10\" height=\"10\"/>",
           "<defs><path d=\"M0 0 L1 1\"/></defs>",
           "<clipPath id=\"c\"><rect width=\"5\" height=\"5\"/></clipPath>",
           "<mask id=\"m\"><rect width=\"5\" height=\"5\"/></mask>",
           "<symbol id=\"s\"><rect width=\"5\" height=\"5\"/></symbol>",
           "<use href=\"other.svg#a\"/>",
           "<use href=\"#missing\"/>",
           "<foreignObject><rect width=\"5\" height=\"5\"/></foreignObject>"}) {
    EXPECT_TRUE(read(svg(body)).strokes.empty()) << body;
  }
  // A stroke paint keeps a filled shape; visibility can be overridden by a child; the style
  // sheet is not applied; include_filled keeps fill-only shapes.
  for (const char* body : {"<path fill=\"red\" stroke=\"blue\" d=\"M0 0 L1 1\"/>",
                           "<g fill=\"red\" stroke=\"#000\"><path d=\"M0 0 L1 1\"/></g>",
                           "<path style=\"fill:none\" d=\"M0 0 L1 1\"/>",
                           "<g visibility=\"hidden\"><path visibility=\"visible\" d=\"M0 0 L1 1\"/></g>",
                           "<style>path { stroke: none; display: none }</style><path d=\"M0 0 L1 1\"/>"}) {
    EXPECT_EQ(read(svg(body)).strokes.size(), 1u) << body;
  }
  SvgReadOptions all;
  all.include_filled = true;
  EXPECT_EQ(read(svg("<path fill=\"red\" d=\"M0 0 L1 1\"/><rect style=\"fill:#fff\" width=\"1\" height=\"1\"/>"), all)
                .strokes.size(),
            2u);
}

TEST(SvgIgnored, SwitchRendersOnlyItsFirstUnconditionalChild) {
  const Drawing d = read(svg("<switch><path systemLanguage=\"fr\" d=\"M0 0 L1 0\"/><g><path d=\"M0 0 L2 0\"/></g>"
                             "<path d=\"M0 0 L3 0\"/></switch>"));
  ASSERT_EQ(d.strokes.size(), 1u);
  expect_points(d.strokes[0], {{0, 0}, {2, 0}});
}

TEST(SvgUse, InternalReferencesAreInstantiated) {
  const Drawing d = read(svg("<defs><path id=\"p\" d=\"M0 0 L1 0\"/></defs>"
                             "<use href=\"#p\" x=\"10\" y=\"5\"/><use xlink:href=\"#p\" transform=\"scale(2)\"/>"
                             "<symbol id=\"s\" viewBox=\"0 0 1 1\"><path d=\"M0 0 L1 1\"/></symbol>"
                             "<use href=\"#s\" x=\"100\" width=\"10\" height=\"10\"/>"));
  ASSERT_EQ(d.strokes.size(), 3u);
  expect_points(d.strokes[0], {{10, 5}, {11, 5}});
  expect_points(d.strokes[1], {{0, 0}, {2, 0}});
  expect_points(d.strokes[2], {{100, 0}, {110, 10}});
}

TEST(SvgUse, CyclesAndExponentialExpansionAreRefused) {
  EXPECT_NE(error_of<InvalidInput>([] { read(svg("<g id=\"a\"><use href=\"#a\"/></g>")); }).find("<use>"),
            std::string::npos);
  EXPECT_NE(error_of<InvalidInput>([] {
              read(svg("<defs><g id=\"a\"><use href=\"#b\"/></g><g id=\"b\"><use href=\"#a\"/></g></defs><use href=\"#a\"/>"));
            }),
            "NO ERROR");
  // Each level uses the previous one twice: 2^24 instances from 50 elements.
  std::string body = "<defs><path id=\"l0\" d=\"M0 0 L1 1\"/>";
  for (int i = 1; i <= 24; ++i)
    body += "<g id=\"l" + std::to_string(i) + "\"><use href=\"#l" + std::to_string(i - 1) +
            "\"/><use href=\"#l" + std::to_string(i - 1) + "\"/></g>";
  body += "</defs><use href=\"#l24\"/>";
  Limits limits;
  limits.max_svg_depth = 1000;
  limits.max_strokes = 1u << 30;
  limits.max_points = 1u << 30;
  EXPECT_NE(error_of<TooLarge>([&] { read(svg(body), {}, limits); }).find("elements"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Hostile and malformed documents.

TEST(SvgHostile, BillionLaughsIsRefused) {
  std::string doc = "<?xml version=\"1.0\"?>\n<!DOCTYPE svg [\n<!ENTITY lol \"lol\">\n";
  for (int i = 1; i <= 9; ++i) {
    doc += "<!ENTITY lol" + std::to_string(i) + " \"";
    for (int k = 0; k < 10; ++k) doc += "&lol" + (i == 1 ? std::string() : std::to_string(i - 1)) + ";";
    doc += "\">\n";
  }
  doc += "]>\n<svg xmlns=\"http://www.w3.org/2000/svg\"><text>&lol9;</text><path d=\"M0 0 L1 1\"/></svg>";
  const std::string e = error_of<ParseError>([&] { read(doc); });
  EXPECT_NE(e.find("entities"), std::string::npos) << e;
  // A parameter entity (external DTD pull) is refused the same way.
  EXPECT_NE(error_of<ParseError>([] {
              read("<!DOCTYPE svg [<!ENTITY % ext SYSTEM \"http://example.com/x.dtd\"> %ext;]><svg/>");
            }).find("entities"),
            std::string::npos);
}

TEST(SvgHostile, DoctypeWithoutEntitiesIsAcceptedAndEntitiesAreNeverExpanded) {
  const Drawing d = read(
      "<?xml version=\"1.0\" standalone=\"no\"?>\n<!DOCTYPE svg PUBLIC \"-//W3C//DTD SVG 1.1//EN\" "
      "\"http://www.w3.org/Graphics/SVG/1.1/DTD/svg11.dtd\">\n" + svg("<path d=\"M0 0 L1 1\"/>"));
  EXPECT_EQ(d.strokes.size(), 1u);
  // Predefined and character references are fine; an undeclared one stays literal text.
  EXPECT_EQ(read(svg("<path d=\"M0&#x20;0 L1&#32;1\" stroke=\"&quot;x&quot;\"/>")).strokes.size(), 1u);
  EXPECT_NE(error_of<ParseError>([] { read(svg("<path d=\"M0 0 L&foo; 1\"/>")); }), "NO ERROR");
}

TEST(SvgHostile, EntityDeclarationsAreRefusedEvenWhenHarmless) {
  EXPECT_NE(error_of<ParseError>([] {
              read("<!DOCTYPE svg [<!ENTITY a \"M0 0 L1 1\">]><svg><path d=\"&a;\"/></svg>");
            }).find("entities"),
            std::string::npos);
  // Other internal-subset declarations are not entities and are accepted (and ignored).
  EXPECT_EQ(read("<!DOCTYPE svg [<!ATTLIST svg a CDATA #IMPLIED>]><svg><path d=\"M0 0 L1 1\"/></svg>").strokes.size(), 1u);
}

TEST(SvgHostile, NestingThroughUseIsBounded) {
  // Each <g> uses the previous one: 40 levels of use -> 80+ levels of rendering.
  std::string body = "<defs><path id=\"l0\" d=\"M0 0 L1 1\"/>";
  for (int i = 1; i <= 40; ++i)
    body += "<g id=\"l" + std::to_string(i) + "\"><use href=\"#l" + std::to_string(i - 1) + "\"/></g>";
  body += "</defs><use href=\"#l40\"/>";
  EXPECT_NE(error_of<TooLarge>([&] { read(svg(body)); }).find("deeper than 64"), std::string::npos);
}

TEST(SvgHostile, MutatedDocumentsNeverCrash) {
  // Random byte edits of a real file: each result parses or raises a typed sketchlift::Error.
  const std::string base = [] {
    std::ifstream in(std::filesystem::path(SKETCHLIFT_SHARED_DATA) / "drawings" / "boy.svg", std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }();
  ASSERT_GT(base.size(), 1000u);
  std::uint64_t state = 12345;
  auto next = [&] { state = state * 6364136223846793005ULL + 1442695040888963407ULL; return state >> 33; };
  const std::string alphabet = "<>/=\"'&;#-+.,eE0123456789 MmLlCcAaZz()%";
  int parsed = 0, refused = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::string doc = base;
    for (int k = 0; k < 4; ++k) {
      const std::size_t at = next() % doc.size();
      switch (next() % 3) {
        case 0: doc[at] = alphabet[next() % alphabet.size()]; break;
        case 1: doc.erase(at, 1 + next() % 8); break;
        default: doc.insert(at, 1, alphabet[next() % alphabet.size()]); break;
      }
    }
    try {
      const Drawing d = read(doc);
      ASSERT_EQ(d.strokes.size(), d.closed.size());
      for (const Polyline2& s : d.strokes) {
        ASSERT_GE(s.size(), 2u);
        for (const Vec2& p : s) ASSERT_TRUE(std::isfinite(p.x()) && std::isfinite(p.y()));
      }
      ++parsed;
    } catch (const Error&) {
      ++refused;
    }
  }
  EXPECT_EQ(parsed + refused, 400);
  EXPECT_GT(refused, 0);
  EXPECT_GT(parsed, 0);
}

TEST(SvgHostile, DeepNestingIsTooLarge) {
  std::string doc = "<svg>";
  for (int i = 0; i < 10'000; ++i) doc += "<g>";
  doc += "<path d=\"M0 0 L1 1\"/>";
  for (int i = 0; i < 10'000; ++i) doc += "</g>";
  doc += "</svg>";
  EXPECT_NE(error_of<TooLarge>([&] { read(doc); }).find("deeper than 64"), std::string::npos);
  // Exactly at the limit: svg + 62 g + path = 64 levels.
  std::string ok = "<svg>";
  for (int i = 0; i < 62; ++i) ok += "<g>";
  ok += "<path d=\"M0 0 L1 1\"/>";
  for (int i = 0; i < 62; ++i) ok += "</g>";
  EXPECT_EQ(read(ok + "</svg>").strokes.size(), 1u);
}

TEST(SvgHostile, TooManyElementsIsTooLarge) {
  std::string doc = "<svg>";
  doc.reserve(300'000 * 4 + 20);
  for (int i = 0; i < 300'000; ++i) doc += "<g/>";
  doc += "</svg>";
  EXPECT_NE(error_of<TooLarge>([&] { read(doc); }).find("200000 elements"), std::string::npos);
}

TEST(SvgHostile, TooManyPointsAndStrokesAreTooLarge) {
  std::string d = "M0 0";
  d.reserve(16'000'000);
  for (int i = 1; i <= 1'000'000; ++i) d += " L" + std::to_string(i) + " 1";  // 2M numbers
  EXPECT_NE(error_of<TooLarge>([&] { read_path(d); }).find("1000000 points"), std::string::npos);
  std::string many;
  for (int i = 0; i <= 20'000; ++i) many += "M0 0 L1 1";
  EXPECT_NE(error_of<TooLarge>([&] { read_path(many); }).find("20000 strokes"), std::string::npos);
  Limits small;
  small.max_points = 100;
  SvgReadOptions fine;
  fine.flatten_tolerance = 1e-6;  // a single circle would need thousands of points
  EXPECT_NE(error_of<TooLarge>([&] { read(svg("<circle r=\"100\"/>"), fine, small); }), "NO ERROR");
}

TEST(SvgHostile, MalformedDocumentsAreParseErrors) {
  for (const char* doc : {"", "not xml", "<svg><path></svg>", "<svg", "<svg><g></svg>", "<svg a=\"1\" a=\"2\"/>x<"}) {
    EXPECT_NE(error_of<ParseError>([&] { read(doc); }).find("malformed"), std::string::npos) << doc;
  }
  EXPECT_NE(error_of<ParseError>([] { read("<html><svg/></html>"); }).find("<html>"), std::string::npos);
  EXPECT_NE(error_of<ParseError>([] { read(svg("<path d=\"M0 0 L1 1\"/>").substr(0, 60)); }), "NO ERROR");
}

TEST(SvgErrors, PointerAndOptionsValidation) {
  SvgReadOptions o;
  o.pointer = "/drawing/svg";
  try {
    read(svg("<path d=\"M0 0 Lx\"/>"), o);
    FAIL();
  } catch (const ParseError& e) {
    ASSERT_EQ(e.where().size(), 1u);
    EXPECT_EQ(e.where()[0].pointer, "/drawing/svg");
  }
  for (double bad : {0.0, -1.0, std::nan(""), HUGE_VAL}) {
    SvgReadOptions b;
    b.flatten_tolerance = bad;
    EXPECT_NE(error_of<InvalidInput>([&] { read(svg(""), b); }).find("flatten_tolerance"), std::string::npos);
  }
}

// ---------------------------------------------------------------------------------------------
// The real drawings in tests/data/drawings.

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(SvgRealFiles, AllDrawingsParseInsideTheirViewport) {
  // Expected strokes: one per subpath (every path here has a single M) plus the unstyled
  // background <rect> of the AlphaContours exports (style sheets are not applied).
  const std::vector<std::pair<std::string, std::size_t>> files = {
      {"12345.svg", 27}, {"BowTie.svg", 40}, {"Bunny01.svg", 44}, {"Giraffe.svg", 82},
      {"Pig01.svg", 118}, {"bear.svg", 200}, {"fish.svg", 42}};
  for (const auto& [name, strokes] : files) {
    const Drawing d = read(slurp(std::filesystem::path(SKETCHLIFT_SHARED_DATA) / "drawings" / name));
    EXPECT_EQ(d.strokes.size(), strokes) << name;
    ASSERT_GT(d.viewport.width, 0) << name;
    const Rect2 box = bounding_box(d);
    EXPECT_GE(box.x, -1) << name;
    EXPECT_GE(box.y, -1) << name;
    EXPECT_LE(box.x + box.width, d.viewport.width + 1) << name;
    EXPECT_LE(box.y + box.height, d.viewport.height + 1) << name;
    EXPECT_GT(box.width, d.viewport.width / 4) << name;  // the drawing covers its page
    EXPECT_GE(point_count(d), 2 * strokes) << name;
  }
  // Spot check against the file text: the background rect comes first, then
  // "M 0.000000 51.100000 L 2.926313 51.187486 ...".
  const Drawing d = read(slurp(std::filesystem::path(SKETCHLIFT_SHARED_DATA) / "drawings" / "12345.svg"));
  expect_points(d.strokes.at(0), {{0, 0}, {854, 0}, {854, 180}, {0, 180}});
  EXPECT_TRUE(d.closed[0]);
  EXPECT_EQ(d.strokes.at(1)[0], Vec2(0, 51.1));
  EXPECT_EQ(d.strokes.at(1)[1], Vec2(2.926313, 51.187486));
  EXPECT_FALSE(d.closed[1]);
}

TEST(SvgRealFiles, BoyHasGroupsWithTransformsAndFilledShapes) {
  const std::string doc = slurp(std::filesystem::path(SKETCHLIFT_SHARED_DATA) / "drawings" / "boy.svg");
  const Drawing strokes_only = read(doc);
  SvgReadOptions all;
  all.include_filled = true;
  const Drawing with_fills = read(doc, all);
  EXPECT_EQ(strokes_only.viewport.width, 1000);
  // 172 shapes: 30 are fill-only (a fill in their style, no stroke); the other 142 (joint
  // circles, skeleton lines, stroked lips and nose, an unstyled line) are one stroke each.
  EXPECT_EQ(strokes_only.strokes.size(), 142u);
  EXPECT_EQ(with_fills.strokes.size(), 142u + 30u);
  for (const Drawing* d : {&strokes_only, &with_fills}) {
    const Rect2 box = bounding_box(*d);
    EXPECT_GE(box.x, 0);
    EXPECT_GE(box.y, 0);
    EXPECT_LE(box.x + box.width, 1000);
    EXPECT_LE(box.y + box.height, 1000);
  }
  // The rightWrist ellipse (125.9, 300.8) r 8.2 carries
  // matrix(0.9951 -0.09853767 0.09853767 0.9951 -29.0274 13.8698), a near-rotation.
  const double a = 0.9951, b = -9.853767e-02;
  const Vec2 centre(a * 125.9 - b * 300.8 - 29.0274, b * 125.9 + a * 300.8 + 13.8698);
  const double radius = 8.2 * std::hypot(a, b);
  int found = 0;
  for (const Polyline2& s : strokes_only.strokes) {
    Vec2 c = Vec2::Zero();
    for (const Vec2& p : s) c += p;
    c /= static_cast<double>(s.size());
    if ((c - centre).norm() > 0.5) continue;
    ++found;
    for (const Vec2& p : s) EXPECT_NEAR((p - centre).norm(), radius, 1e-9);
  }
  EXPECT_EQ(found, 1);
  // The polygon of the torso skeleton is closed, the limb polylines open.
  const auto torso = std::find_if(strokes_only.strokes.begin(), strokes_only.strokes.end(),
                                  [](const Polyline2& s) { return !s.empty() && s.front() == Vec2(392.7, 294.6); });
  ASSERT_NE(torso, strokes_only.strokes.end());
  EXPECT_TRUE(strokes_only.closed[static_cast<std::size_t>(torso - strokes_only.strokes.begin())]);
  EXPECT_EQ(torso->size(), 4u);
}

}  // namespace
}  // namespace sketchlift::api
