// tests/server/build_canvas_http_test.cpp — POST /v1/build-canvas over real HTTP: a canvas for
// a good request, and each kind of bad input of issue 9 a 4xx problem+json naming the joint
// or stroke, with the server healthy after it.
#include <string>
#include <vector>

#include "tests/core/canvas_request_body.h"
#include "tests/server/test_server.h"

namespace sketchlift::server::testing {
namespace {

using nlohmann::json;

json arm() { return canvas::testing::request_json(canvas::testing::straight_arm()); }

struct BadCanvas {
  const char* name;
  std::string body;
  int status;
  std::string kind;
  std::string pointer;
};

std::vector<BadCanvas> cases() {
  std::vector<BadCanvas> out;
  auto with = [&](const char* name, auto edit, int status, const std::string& kind, const std::string& pointer) {
    json b = arm();
    edit(b);
    out.push_back({name, b.dump(), status, kind, pointer});
  };
  with("cycle", [](json& b) { b["skeleton"]["joints"][0]["parent"] = "hand"; }, 422, "invalid-input",
       "/skeleton/joints");
  with("two roots", [](json& b) { b["skeleton"]["joints"][2]["parent"] = nullptr; }, 422, "invalid-input",
       "/skeleton/joints/2/parent");
  with("unknown parent", [](json& b) { b["skeleton"]["joints"][2]["parent"] = "wrist"; }, 422,
       "invalid-input", "/skeleton/joints/2/parent");
  with("duplicate joint names", [](json& b) { b["skeleton"]["joints"][2]["name"] = "elbow"; }, 422,
       "invalid-input", "/skeleton/joints/2/name");
  with("bone outside the drawing", [](json& b) { b["skeleton"]["joints"][2]["position"] = {2000, 100, 50}; },
       422, "invalid-input", "/skeleton/joints/2/position");
  with("zero-length bone", [](json& b) { b["skeleton"]["joints"][2]["position"] = {120, 100, 50}; }, 422,
       "invalid-input", "/skeleton/joints/2/position");
  with("drawing with no strokes", [](json& b) { b["drawing"]["strokes"] = json::array(); }, 422,
       "invalid-input", "/drawing/strokes");
  with("svg drawing with no strokes",
       [](json& b) { b["drawing"] = {{"svg", "<svg xmlns=\"http://www.w3.org/2000/svg\"/>"}}; }, 422,
       "invalid-input", "/drawing");
  with("stroke no bone can claim",
       [](json& b) { b["drawing"]["strokes"].push_back({{40, 420}, {200, 420}}); }, 422, "invalid-input",
       "/drawing/strokes/1");
  with("unknown option", [](json& b) { b["options"] = {{"smoothness", 3}}; }, 422, "invalid-input",
       "/options/smoothness");
  // NaN has no JSON literal: the overflow that makes one, and the literal itself.
  out.push_back({"NaN from overflow",
                 std::string(R"({"drawing":{"strokes":[[[0,0],[1e400,0]]]},"skeleton":{"joints":[]}})"), 422,
                 "invalid-input", ""});
  out.push_back({"NaN literal", R"({"drawing":{"strokes":[[[NaN,0],[1,0]]]}})", 400, "parse-error", ""});
  {
    json b = arm();
    b["skeleton"]["joints"][1]["position"][1] = "NaN";
    out.push_back({"NaN as a string", b.dump(), 422, "invalid-input", "/skeleton/joints/1/position/1"});
  }
  {
    json b = arm();
    for (int i = 0; i < 1001; ++i)
      b["skeleton"]["joints"].push_back({{"name", "j" + std::to_string(i)}, {"parent", "hand"}, {"position", {1, 2, 3}}});
    out.push_back({"too many joints", b.dump(), 413, "too-large", "/skeleton/joints"});
  }
  {
    json b = arm();
    for (int i = 0; i < 20001; ++i) b["drawing"]["strokes"].push_back({{0, 0}, {1, 1}});
    out.push_back({"too many strokes", b.dump(), 413, "too-large", "/drawing/strokes"});
  }
  {
    std::string body = R"({"skeleton":{"joints":[]},"drawing":{"strokes":[[)";
    body.reserve(7'000'000);
    for (int i = 0; i <= 1'000'000; ++i) body += i ? ",[0,0]" : "[0,0]";
    out.push_back({"too many points", body + "]]}}", 413, "too-large", "/drawing/strokes"});
  }
  return out;
}

class BadCanvasHttpTest : public ::testing::TestWithParam<BadCanvas> {
 protected:
  BadCanvasHttpTest() : server_(test_settings(), default_endpoints()) {}
  TestServer server_;
};

TEST_P(BadCanvasHttpTest, AnsweredWithProblemJsonNamingTheField) {
  const BadCanvas& c = GetParam();
  auto client = server_.client();
  auto r = client.Post("/v1/build-canvas", c.body, "application/json");
  const json problem = expect_problem(r, c.status, c.kind);
  if (!c.pointer.empty()) {
    ASSERT_FALSE(problem["errors"].empty()) << r->body;
    EXPECT_EQ(problem["errors"][0]["pointer"], c.pointer) << r->body;
  }
  expect_alive(server_);
}

INSTANTIATE_TEST_SUITE_P(BuildCanvas, BadCanvasHttpTest, ::testing::ValuesIn(cases()), [](const auto& info) {
  std::string name = info.param.name;
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
});

TEST(BuildCanvasHttp, GoodRequestGetsACanvasInEveryFormat) {
  TestServer server(test_settings(), default_endpoints());
  auto client = server.client();
  auto r = client.Post("/v1/build-canvas", arm().dump(), "application/json");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const json doc = json::parse(r->body);
  EXPECT_GT(doc["mesh"]["faces"].size(), 100u);
  EXPECT_EQ(doc["stats"]["bones"], 2);
  auto glb = client.Post("/v1/build-canvas?format=glb", arm().dump(), "application/json");
  ASSERT_TRUE(glb);
  EXPECT_EQ(glb->status, 200);
  EXPECT_EQ(glb->get_header_value("Content-Type"), "model/gltf-binary");
  EXPECT_EQ(glb->body.substr(0, 4), "glTF");
  auto svg = client.Post("/v1/build-canvas?diagnostics=svg", arm().dump(), "application/json");
  ASSERT_TRUE(svg);
  EXPECT_NE(json::parse(svg->body)["diagnostics"]["svg"].get<std::string>().find("<svg"), std::string::npos);
}

}  // namespace
}  // namespace sketchlift::server::testing
