// ?diagnostics=svg on POST /v1/quadrangulate: the drawing of segments, pairs and layout.
#include "api/quad_diagnostics_svg.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>
#include <string>

#include "api/quadrangulate_endpoint.h"
#include "core/quad/quadrangulate.h"
#include "tests/api/square_request.h"

namespace sketchlift::api {
namespace {

using quad::CurveNetwork;

Polyline3 line(const Vec3& a, const Vec3& b, int samples) {
  Polyline3 p;
  for (int k = 0; k < samples; ++k) p.push_back(a + (b - a) * (double(k) / (samples - 1)));
  return p;
}

/// One cycle of straight curves through `corners`, each sampled every ~0.05.
CurveNetwork polygon_network(const std::vector<Vec3>& corners) {
  CurveNetwork n;
  quad::Cycle cyc;
  for (size_t k = 0; k < corners.size(); ++k) {
    const Vec3& a = corners[k];
    const Vec3& b = corners[(k + 1) % corners.size()];
    const int samples = 1 + std::max(2, static_cast<int>(std::ceil((b - a).norm() / 0.05)));
    cyc.push_back({static_cast<int>(n.curves.size()), false});
    n.curves.push_back({"c" + std::to_string(k), line(a, b, samples)});
  }
  n.cycles.push_back(cyc);
  return n;
}

quad::Quadrangulation solve(const CurveNetwork& n) {
  quad::QuadrangulateOptions o;
  o.edge_length = 0.1;
  return quad::quadrangulate(n, o, Deadline::never());
}

int count(const pugi::xml_document& doc, const char* xpath) {
  return static_cast<int>(doc.select_nodes(xpath).size());
}

struct Parsed {
  pugi::xml_document doc;
  bool ok = false;
};

void parse(const std::string& svg, Parsed& p) {
  p.ok = static_cast<bool>(p.doc.load_string(svg.c_str()));
}

TEST(QuadDiagnosticsSvg, SquareHasFourBreaksAndTwoPairs) {
  const quad::Quadrangulation q = solve(polygon_network({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}));
  ASSERT_EQ(q.cycles.size(), 1u);
  EXPECT_EQ(q.cycles[0].segment_breaks.size(), 4u);
  ASSERT_EQ(q.cycles[0].segment_vertices.size(), 4u);
  // The segment starts are the square's corners (mesh vertices).
  for (int v : q.cycles[0].segment_vertices) {
    ASSERT_GE(v, 0);
    const Vec3& p = q.mesh.vertices[static_cast<size_t>(v)];
    EXPECT_NEAR(std::min(p.x(), 1 - p.x()), 0, 1e-12);
    EXPECT_NEAR(std::min(p.y(), 1 - p.y()), 0, 1e-12);
  }
  const std::string svg = quad_diagnostics_svg(q);
  Parsed p;
  parse(svg, p);
  ASSERT_TRUE(p.ok);
  EXPECT_EQ(count(p.doc, "/svg/g[@class='cycle']"), 1);
  EXPECT_EQ(count(p.doc, "//circle[@class='break']"), 4);
  EXPECT_EQ(count(p.doc, "//text[@class='label']"), 4);
  EXPECT_EQ(count(p.doc, "//line[@class='pair']"), 2);
  EXPECT_EQ(count(p.doc, "//path[@class='segment']"), 4);
  EXPECT_EQ(count(p.doc, "//path[@class='patch']"), 1);
  EXPECT_EQ(count(p.doc, "//path[@class='mesh']"), 1);
  // Opposite sides share a colour; the two pairs differ.
  auto colour = [&](int s) {
    return std::string(p.doc.select_node(("//path[@class='segment'][@data-segment='" + std::to_string(s) + "']").c_str())
                           .node().attribute("stroke").value());
  };
  EXPECT_EQ(colour(0), colour(2));
  EXPECT_EQ(colour(1), colour(3));
  EXPECT_NE(colour(0), colour(1));
  // A pair line joins the midpoints of opposite sides: through the square's centre, whose
  // drawing is the centre of the panel (400 x 400, square centred).
  for (const pugi::xpath_node& n : p.doc.select_nodes("//line[@class='pair']")) {
    const double x = 0.5 * (n.node().attribute("x1").as_double() + n.node().attribute("x2").as_double());
    const double y = 0.5 * (n.node().attribute("y1").as_double() + n.node().attribute("y2").as_double());
    EXPECT_NEAR(x, 200, 0.02);
    EXPECT_NEAR(y, 200, 0.02);
    const double len = std::hypot(n.node().attribute("x2").as_double() - n.node().attribute("x1").as_double(),
                                  n.node().attribute("y2").as_double() - n.node().attribute("y1").as_double());
    EXPECT_NEAR(len, 400 - 2 * 24, 0.02);  // the side length at the panel's scale
  }
}

TEST(QuadDiagnosticsSvg, LShapeHasEightBreaksFourPairsThreePatches) {
  const quad::Quadrangulation q =
      solve(polygon_network({{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}}));
  ASSERT_EQ(q.cycles.size(), 1u);
  ASSERT_EQ(q.cycles[0].segments, 8);
  const std::string svg = quad_diagnostics_svg(q);
  Parsed p;
  parse(svg, p);
  ASSERT_TRUE(p.ok);
  EXPECT_EQ(count(p.doc, "//circle[@class='break']"), 8);
  EXPECT_EQ(count(p.doc, "//line[@class='pair']"), 4);
  EXPECT_EQ(count(p.doc, "//path[@class='patch']"), 3);
  // Every segment break is drawn at a mesh vertex on the L's boundary (x or y in {0,1,2}).
  for (int v : q.cycles[0].segment_vertices) {
    ASSERT_GE(v, 0);
    const Vec3& x = q.mesh.vertices[static_cast<size_t>(v)];
    const double dx = std::abs(x.x() - std::round(x.x())), dy = std::abs(x.y() - std::round(x.y()));
    EXPECT_LT(std::min(dx, dy), 1e-9);
  }
}

TEST(QuadDiagnosticsSvg, SameInputSameBytes) {
  const CurveNetwork n = polygon_network({{0, 0, 0}, {2, 0, 0.3}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0.2}, {0, 2, 0}});
  const std::string a = quad_diagnostics_svg(solve(n));
  const std::string b = quad_diagnostics_svg(solve(n));
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.find("-0.00"), std::string::npos);
}

using testing::square_request;

TEST(QuadDiagnosticsSvg, EndpointAddsTheFieldOnlyWhenAskedAndOnlyForJson) {
  RequestContext ctx;
  const auto plain = nlohmann::json::parse(quadrangulate_endpoint(square_request(), "application/json", ctx).body);
  EXPECT_FALSE(plain.contains("diagnostics"));
  ctx.diagnostics_svg = true;
  const auto with = nlohmann::json::parse(quadrangulate_endpoint(square_request(), "application/json", ctx).body);
  ASSERT_TRUE(with.contains("diagnostics"));
  ASSERT_TRUE(with["diagnostics"]["svg"].is_string());
  const std::string svg = with["diagnostics"]["svg"];
  Parsed p;
  parse(svg, p);
  ASSERT_TRUE(p.ok);
  EXPECT_EQ(count(p.doc, "//circle[@class='break']"), 4);
  EXPECT_EQ(count(p.doc, "//line[@class='pair']"), 2);
  // The rest of the response is unchanged.
  EXPECT_EQ(with["mesh"], plain["mesh"]);
  EXPECT_EQ(with["cycles"], plain["cycles"]);
  // Same request, same drawing.
  const auto again = nlohmann::json::parse(quadrangulate_endpoint(square_request(), "application/json", ctx).body);
  EXPECT_EQ(again["diagnostics"]["svg"], with["diagnostics"]["svg"]);
  // Other formats ignore the flag.
  ctx.format = OutputFormat::obj;
  const std::string obj = quadrangulate_endpoint(square_request(), "application/json", ctx).body;
  EXPECT_EQ(obj.find("<svg"), std::string::npos);
  EXPECT_NE(obj.find("\nf "), std::string::npos);
}

}  // namespace
}  // namespace sketchlift::api
