// POST /v1/quadrangulate through the real endpoint table (server/endpoints.cpp), in process.
#include <cmath>
#include <sstream>

#include "tests/server/test_server.h"

namespace sketchlift::server::testing {
namespace {

using nlohmann::json;

/// The unit square as four curves meeting end to end, with the cycle given explicitly.
json unit_square_request() {
  return json{
      {"curves",
       {{{"id", "top"}, {"points", {{0, 0, 0}, {0.5, 0, 0}, {1, 0, 0}}}},
        {{"id", "right"}, {"points", {{1, 0, 0}, {1, 0.5, 0}, {1, 1, 0}}}},
        {{"id", "bottom"}, {"points", {{0, 1, 0}, {0.5, 1, 0}, {1, 1, 0}}}},
        {{"id", "left"}, {"points", {{0, 1, 0}, {0, 0.5, 0}, {0, 0, 0}}}}}},
      {"cycles", {{"top", "right", "-bottom", "left"}}},
      {"options", {{"edge_length", 0.25}}}};
}

class QuadrangulateHttpTest : public ::testing::Test {
 protected:
  QuadrangulateHttpTest() : server_(test_settings(), default_endpoints()) {}
  TestServer server_;
};

TEST_F(QuadrangulateHttpTest, UnitSquareGivesAQuadMeshOnTheSquare) {
  auto c = server_.client();
  auto r = c.Post("/v1/quadrangulate", unit_square_request().dump(), "application/json");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(r->get_header_value("Content-Type"), "application/json");
  const json doc = json::parse(r->body);
  const auto& vertices = doc["mesh"]["vertices"];
  const auto& faces = doc["mesh"]["faces"];
  ASSERT_GT(faces.size(), 0u);
  for (const auto& v : vertices) {
    EXPECT_GE(v[0].get<double>(), -1e-9);
    EXPECT_LE(v[0].get<double>(), 1 + 1e-9);
    EXPECT_GE(v[1].get<double>(), -1e-9);
    EXPECT_LE(v[1].get<double>(), 1 + 1e-9);
    EXPECT_NEAR(v[2].get<double>(), 0, 1e-9);  // a planar boundary gives a planar patch
  }
  for (const auto& f : faces) {
    ASSERT_EQ(f.size(), 4u);
    for (const auto& i : f) EXPECT_LT(i.get<std::size_t>(), vertices.size());
  }
  EXPECT_EQ(doc["stats"]["cycles"], 1);
  EXPECT_EQ(doc["stats"]["quads"], faces.size());
  EXPECT_EQ(doc["stats"]["vertices"], vertices.size());
  EXPECT_EQ(doc["cycles"][0]["curves"], json({"top", "right", "-bottom", "left"}));
  expect_alive(server_);
}

TEST_F(QuadrangulateHttpTest, FaceWithAHoleIsOneWatertightSurface) {
  // A 3x3 square with a 1x1 square hole, each one closed curve.
  auto square = [](double a, double b) {
    json pts = json::array();
    for (int k = 0; k <= 40; ++k) {
      const double t = (b - a) * (k % 10) / 10.0;
      const int side = k / 10 % 4;
      const double x = side == 0 ? a + t : side == 1 ? b : side == 2 ? b - t : a;
      const double y = side == 0 ? a : side == 1 ? a + t : side == 2 ? b : b - t;
      pts.push_back({x, y, 0});
    }
    return pts;
  };
  const json request = {{"curves", {{{"id", "outer"}, {"points", square(0, 3)}}, {{"id", "hole"}, {"points", square(1, 2)}}}},
                        {"cycles", {{"outer"}, {"hole"}}},
                        {"holes", {{0, 1}}},
                        {"options", {{"edge_length", 0.25}}}};
  auto c = server_.client();
  auto r = c.Post("/v1/quadrangulate", request.dump(), "application/json");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const json doc = json::parse(r->body);
  EXPECT_TRUE(doc["stats"]["watertight"].get<bool>());
  EXPECT_EQ(doc["cycles"][0]["curves"], json({"outer"}));
  EXPECT_GT(doc["cycles"][0]["patches"].get<int>(), 0);
  EXPECT_EQ(doc["cycles"][1]["patches"], 0);  // the hole is a boundary only
  // No quad covers the hole: every face centre lies outside the open square (1, 2)^2.
  const auto& v = doc["mesh"]["vertices"];
  double area = 0;
  for (const auto& f : doc["mesh"]["faces"]) {
    double cx = 0, cy = 0;
    for (const auto& i : f) {
      cx += v[i.get<std::size_t>()][0].get<double>() / 4;
      cy += v[i.get<std::size_t>()][1].get<double>() / 4;
    }
    EXPECT_FALSE(cx > 1 && cx < 2 && cy > 1 && cy < 2) << cx << " " << cy;
    auto p = [&](int k) { return v[f[k].get<std::size_t>()]; };
    area += 0.5 * ((p(2)[0].get<double>() - p(0)[0].get<double>()) * (p(3)[1].get<double>() - p(1)[1].get<double>()) -
                   (p(2)[1].get<double>() - p(0)[1].get<double>()) * (p(3)[0].get<double>() - p(1)[0].get<double>()));
  }
  EXPECT_NEAR(std::abs(area), 8.0, 1e-6);
  expect_alive(server_);
}

TEST_F(QuadrangulateHttpTest, ObjFormatKeepsQuads) {
  auto c = server_.client();
  auto r = c.Post("/v1/quadrangulate?format=obj", unit_square_request().dump(), "application/json");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(r->get_header_value("Content-Type"), "model/obj");
  std::istringstream in(r->body);
  std::string line;
  int faces = 0;
  while (std::getline(in, line)) {
    if (line.rfind("f ", 0) != 0) continue;
    ++faces;
    std::istringstream f(line.substr(2));
    int n = 0;
    std::string index;
    while (f >> index) ++n;
    EXPECT_EQ(n, 4) << line;
  }
  EXPECT_GT(faces, 0);
}

TEST_F(QuadrangulateHttpTest, MalformedJsonIs400) {
  auto c = server_.client();
  auto doc = expect_problem(c.Post("/v1/quadrangulate", "{\"curves\": [", "application/json"), 400,
                            "parse-error");
  EXPECT_FALSE(doc.value("detail", "").empty());
  expect_alive(server_);
}

TEST_F(QuadrangulateHttpTest, WrongTypesAre422WithAPointer) {
  auto c = server_.client();
  for (const char* body : {R"({"curves": "nope"})", R"({"curves": [{"id": "a", "points": [[0,0,"x"],[1,0,0]]}]})",
                           R"({"curves": [{"id": "a", "points": [[0,0,0]]}]})"}) {
    SCOPED_TRACE(body);
    auto doc = expect_problem(c.Post("/v1/quadrangulate", body, "application/json"), 422,
                              "invalid-input");
    ASSERT_FALSE(doc["errors"].empty());
    EXPECT_EQ(doc["errors"][0]["pointer"].get<std::string>().rfind("/curves", 0), 0u)
        << doc.dump();
    expect_alive(server_);
  }
}

TEST_F(QuadrangulateHttpTest, UnsupportedMediaTypeIs415) {
  auto c = server_.client();
  expect_problem(c.Post("/v1/quadrangulate", "hello", "text/plain"), 415, "unsupported-media-type");
  expect_alive(server_);
}

}  // namespace
}  // namespace sketchlift::server::testing
