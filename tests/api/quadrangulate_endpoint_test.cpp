#include "api/quadrangulate_endpoint.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "api/errors.h"
#include "core/errors.h"
#include "tests/api/square_request.h"

namespace sketchlift::api {
namespace {

using testing::square_request;

void expect_one_square_patch(const std::string& body) {
  const auto j = nlohmann::json::parse(body);
  EXPECT_EQ(j["stats"]["cycles"], 1);
  EXPECT_EQ(j["stats"]["patches"], 1);
  ASSERT_EQ(j["patches"].size(), 1u);
  const int nu = j["patches"][0]["grid"][0], nv = j["patches"][0]["grid"][1];
  EXPECT_EQ(j["stats"]["quads"].get<int>(), nu * nv);
  EXPECT_EQ(j["stats"]["vertices"].get<int>(), (nu + 1) * (nv + 1));
  EXPECT_EQ(j["mesh"]["faces"].size(), static_cast<std::size_t>(nu * nv));
  EXPECT_EQ(j["mesh"]["vertices"].size(), static_cast<std::size_t>((nu + 1) * (nv + 1)));
  EXPECT_EQ(nu, 10);
  EXPECT_EQ(nv, 10);
  EXPECT_TRUE(j["stats"]["watertight"].get<bool>());
  ASSERT_EQ(j["cycles"].size(), 1u);
  EXPECT_EQ(j["cycles"][0]["curves"].size(), 4u);
  EXPECT_EQ(j["cycles"][0]["segments"], 4);
}

TEST(QuadrangulateEndpoint, SquareWithGivenCycle) {
  const Encoded out = quadrangulate_endpoint(square_request(true), "application/json", {});
  EXPECT_EQ(out.content_type, "application/json");
  expect_one_square_patch(out.body);
  const auto j = nlohmann::json::parse(out.body);
  EXPECT_EQ(j["cycles"][0]["curves"],
            nlohmann::json::parse(R"(["bottom","right","-top","left"])"));
}

TEST(QuadrangulateEndpoint, SquareWithCyclesFound) {
  const Encoded out = quadrangulate_endpoint(square_request(false), "application/json", {});
  expect_one_square_patch(out.body);
}

TEST(QuadrangulateEndpoint, SameRequestSameBytesExceptSolveTime) {
  auto strip = [](std::string body) {
    auto j = nlohmann::json::parse(body);
    j["stats"].erase("solve_ms");
    return j.dump();
  };
  const auto a = quadrangulate_endpoint(square_request(true), "application/json", {}).body;
  const auto b = quadrangulate_endpoint(square_request(true), "application/json", {}).body;
  EXPECT_EQ(strip(a), strip(b));
}

TEST(QuadrangulateEndpoint, FallbackLayoutIsReported) {
  // A four-pointed star as one closed curve: the thesis' layout folds, so the cycle is one
  // patch on its four tips and says so; the square does not carry the key at all.
  const double pts[8][2] = {{0, -1}, {0.3, -0.3}, {1, 0}, {0.3, 0.3}, {0, 1}, {-0.3, 0.3}, {-1, 0}, {-0.3, -0.3}};
  std::string points;
  for (int k = 0; k <= 8; ++k) {
    const double* a = pts[k % 8];
    const double* b = pts[(k + 1) % 8];
    for (int i = 0; i < (k == 8 ? 1 : 20); ++i) {
      const double t = i / 20.0;
      points += (points.empty() ? "[" : ",[") + std::to_string(a[0] + t * (b[0] - a[0])) + "," +
                std::to_string(a[1] + t * (b[1] - a[1])) + ",0]";
    }
  }
  const std::string body = R"({"curves":[{"id":"star","points":[)" + points +
                           R"(]}],"cycles":[["star"]],"options":{"edge_length":0.05}})";
  const auto j = nlohmann::json::parse(quadrangulate_endpoint(body, "application/json", {}).body);
  ASSERT_EQ(j["cycles"].size(), 1u);
  EXPECT_EQ(j["cycles"][0]["fallback_layout"], true);
  EXPECT_EQ(j["cycles"][0]["patches"], 1);
  EXPECT_EQ(j["cycles"][0]["segments"], 4);
  const auto square = nlohmann::json::parse(quadrangulate_endpoint(square_request(true), "application/json", {}).body);
  EXPECT_FALSE(square["cycles"][0].contains("fallback_layout"));
}

/// A polyline from (x0, y0) to (x1, y1) at z = 0, `n` intervals.
std::string line_curve(const char* id, double x0, double y0, double x1, double y1, int n) {
  std::string pts;
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    pts += (i ? "," : "") + std::string("[") + std::to_string(x0 + t * (x1 - x0)) + "," +
           std::to_string(y0 + t * (y1 - y0)) + ",0]";
  }
  return std::string("{\"id\":\"") + id + "\",\"points\":[" + pts + "]}";
}

TEST(QuadrangulateEndpoint, TJunctionsAreListedWithTheirReason) {
  // Given cycles are not snapped: square A = [0,1]^2 sits on rectangle B = [0,1.25] x [-1,0],
  // whose top curve runs under A's bottom without sharing it. At edge_length 0.1, A's bottom
  // has 10 intervals and B's top 13 (0.096 each): A's samples at x = 0.1 .. 1 lie inside B's
  // edges and B's at x = 0.096 .. 0.96 inside A's, 20 T-junctions on y = 0, listed per cycle.
  const std::string body =
      "{\"curves\":[" + line_curve("a_bottom", 0, 0, 1, 0, 20) + "," + line_curve("a_right", 1, 0, 1, 1, 20) + "," +
      line_curve("a_top", 1, 1, 0, 1, 20) + "," + line_curve("a_left", 0, 1, 0, 0, 20) + "," +
      line_curve("b_bottom", 0, -1, 1.25, -1, 25) + "," + line_curve("b_right", 1.25, -1, 1.25, 0, 20) + "," +
      line_curve("b_top", 1.25, 0, 0, 0, 25) + "," + line_curve("b_left", 0, 0, 0, -1, 20) +
      "],\"cycles\":[[\"a_bottom\",\"a_right\",\"a_top\",\"a_left\"],[\"b_bottom\",\"b_right\",\"b_top\",\"b_left\"]]"
      ",\"options\":{\"edge_length\":0.1}}";
  const auto j = nlohmann::json::parse(quadrangulate_endpoint(body, "application/json", {}).body);
  const int count = j["stats"]["t_junctions"];
  EXPECT_EQ(count, 20);
  EXPECT_FALSE(j["stats"]["watertight"].get<bool>());
  ASSERT_EQ(j["t_junctions"].size(), 2u);
  int listed = 0;
  for (size_t k = 0; k < 2; ++k) {
    const auto& t = j["t_junctions"][k];
    EXPECT_EQ(t["cycle"], static_cast<int>(k));
    EXPECT_EQ(t["reason"], "unshared boundary");
    EXPECT_EQ(t["patch"], -1);
    // A's corner (1, 0), inside B's edge, also lies on a_right.
    EXPECT_EQ(t["curves"], k == 0 ? nlohmann::json::array({"a_bottom", "a_right"}) : nlohmann::json::array({"b_top"}));
    EXPECT_NE(t["problem"].get<std::string>().find("do not share"), std::string::npos);
    EXPECT_EQ(t["vertices"].size(), 10u);
    for (int v : t["vertices"]) {  // on y = 0, inside the other cycle's side
      const auto& p = j["mesh"]["vertices"][static_cast<size_t>(v)];
      EXPECT_NEAR(p[1].get<double>(), 0.0, 1e-9);
      EXPECT_GT(p[0].get<double>(), 0.05);
      EXPECT_LT(p[0].get<double>(), 1.0 + 1e-9);
    }
    EXPECT_EQ(j["cycles"][k]["t_junctions"], 10);
    listed += static_cast<int>(t["vertices"].size());
  }
  EXPECT_EQ(listed, count);
  // A network without any: an empty list, no per-cycle count, and watertight.
  const auto square = nlohmann::json::parse(quadrangulate_endpoint(square_request(true), "application/json", {}).body);
  EXPECT_EQ(square["t_junctions"], nlohmann::json::array());
  EXPECT_FALSE(square["cycles"][0].contains("t_junctions"));
  EXPECT_EQ(square["stats"]["t_junctions"], 0);
  EXPECT_TRUE(square["stats"]["watertight"].get<bool>());
}

TEST(QuadrangulateEndpoint, ObjOutputKeepsQuads) {
  RequestContext ctx;
  ctx.format = OutputFormat::obj;
  const Encoded out = quadrangulate_endpoint(square_request(true), "application/json", ctx);
  EXPECT_EQ(out.content_type, "model/obj");
  std::size_t v = 0, f = 0, pos = 0;
  while (pos < out.body.size()) {
    const auto nl = out.body.find('\n', pos);
    const std::string line = out.body.substr(pos, nl - pos);
    if (line.rfind("v ", 0) == 0) ++v;
    if (line.rfind("f ", 0) == 0) {
      ++f;
      EXPECT_EQ(std::count(line.begin(), line.end(), ' '), 4) << line;
    }
    pos = nl + 1;
  }
  EXPECT_EQ(v, 121u);
  EXPECT_EQ(f, 100u);
}

TEST(QuadrangulateEndpoint, GlbOutputIsAGlbContainer) {
  RequestContext ctx;
  ctx.format = OutputFormat::glb;
  const Encoded out = quadrangulate_endpoint(square_request(true), "application/json", ctx);
  EXPECT_EQ(out.content_type, "model/gltf-binary");
  ASSERT_GE(out.body.size(), 12u);
  EXPECT_EQ(out.body.substr(0, 4), "glTF");
}

TEST(QuadrangulateEndpoint, BadInputPropagatesTypedErrors) {
  EXPECT_THROW(quadrangulate_endpoint("{", "application/json", {}), ParseError);
  EXPECT_THROW(quadrangulate_endpoint(square_request(true), "text/csv", {}), UnsupportedMediaType);
  try {
    // Two parallel lines never close a cycle: core's find_cycles says so at /curves.
    quadrangulate_endpoint(R"({"curves":[{"points":[[0,0,0],[1,0,0]]},{"points":[[0,1,0],[1,1,0]]}]})",
                           "application/json", {});
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    ASSERT_FALSE(e.where().empty());
    EXPECT_EQ(e.where()[0].pointer, "/curves");
  }
}

/// OBJ text of closed polygons (corner lists), each edge sampled every `step`; one `l` each.
std::string obj_polygons(const std::vector<std::vector<std::array<double, 2>>>& polygons, double step) {
  std::string v, l;
  int n = 0;
  for (const auto& poly : polygons) {
    const int first = n + 1;
    std::string line = "l";
    for (size_t k = 0; k < poly.size(); ++k) {
      const auto a = poly[k], b = poly[(k + 1) % poly.size()];
      const int pieces = std::max(1, static_cast<int>(std::lround(std::hypot(b[0] - a[0], b[1] - a[1]) / step)));
      for (int i = 0; i < pieces; ++i) {
        const double t = static_cast<double>(i) / pieces;
        v += "v " + std::to_string(a[0] + t * (b[0] - a[0])) + " " + std::to_string(a[1] + t * (b[1] - a[1])) + " 0\n";
        line += " " + std::to_string(++n);
      }
    }
    l += line + " " + std::to_string(first) + "\n";
  }
  return v + l;
}

TEST(QuadrangulateEndpoint, LeftOutFacesCarryTheirReason) {
  // A unit square and, beside it, a comb-shaped loop (10 slots 0.1 wide, 0.8 deep) whose
  // perimeter (~20) is over 5 diagonals of its 2 x 1 box: cycle finding leaves it out as
  // winding round, and the response lists it after the square with the reason. The backs of
  // both loops are borders of faces already listed and are not repeated.
  std::vector<std::array<double, 2>> comb = {{2, 0}, {4, 0}, {4, 1}};
  for (int i = 0; i < 10; ++i) {
    const double x = 4 - 0.2 * i;
    comb.push_back({x - 0.05, 1});
    comb.push_back({x - 0.05, 0.2});
    comb.push_back({x - 0.15, 0.2});
    comb.push_back({x - 0.15, 1});
  }
  comb.push_back({2, 1});
  const std::string obj = obj_polygons({{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, comb}, 0.01);
  const auto j = nlohmann::json::parse(quadrangulate_endpoint(obj, "model/obj", {}).body);
  ASSERT_EQ(j["cycles"].size(), 2u) << j["cycles"].dump();
  EXPECT_EQ(j["stats"]["cycles"], 2);
  EXPECT_EQ(j["stats"]["unsurfaced_cycles"], 1);
  EXPECT_FALSE(j["cycles"][0].contains("surfaced"));
  EXPECT_FALSE(j["cycles"][0].contains("reason"));
  EXPECT_EQ(j["cycles"][0]["patches"], 1);
  const auto& left = j["cycles"][1];
  EXPECT_EQ(left["surfaced"], false);
  EXPECT_EQ(left["reason"], "winds around");
  EXPECT_FALSE(left["problem"].get<std::string>().empty());
  EXPECT_EQ(left["patches"], 0);
  EXPECT_EQ(left["curves"].size(), 1u);
  for (const auto& p : j["patches"]) EXPECT_EQ(p["cycle"], 0);
  EXPECT_TRUE(j["stats"]["watertight"].get<bool>());
}

TEST(QuadrangulateEndpoint, ObjBodyOfASquare) {
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nl 1 2\nl 2 3\nl 3 4\nl 4 1\n";
  const Encoded out = quadrangulate_endpoint(obj, "model/obj", {});
  const auto j = nlohmann::json::parse(out.body);
  EXPECT_EQ(j["stats"]["cycles"], 1);
  EXPECT_GT(j["stats"]["quads"].get<int>(), 0);
}

}  // namespace
}  // namespace sketchlift::api
