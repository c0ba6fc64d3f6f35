// The bad-input suite over real HTTP: each kind of bad request to /v1/quadrangulate gets
// the right 4xx problem+json naming the field, and the server stays healthy after it.
#include <string>
#include <vector>

#include "tests/server/test_server.h"

namespace sketchlift::server::testing {
namespace {

using nlohmann::json;

struct BadInput {
  const char* name;
  std::string body;
  std::string content_type;
  int status;
  std::string kind;
  std::string pointer;  ///< expected first error pointer ("" = do not check)
};

std::string square_with(const std::string& extra_curve, const std::string& cycles) {
  return R"({"curves":[{"id":"a","points":[[0,0,0],[1,0,0]]},{"id":"b","points":[[1,0,0],[1,1,0]]},)"
         R"({"id":"c","points":[[1,1,0],[0,1,0]]},{"id":"d","points":[[0,1,0],[0,0,0]]})" +
         extra_curve + R"(],"cycles":)" + cycles + "}";
}

std::string million_points() {
  std::string body = R"({"curves":[{"id":"big","points":[)";
  body.reserve(8'500'000);
  for (int i = 0; i <= 1'000'000; ++i) body += i ? ",[0,0,0]" : "[0,0,0]";
  return body + "]}]}";
}

std::vector<BadInput> cases() {
  const std::string json_type = "application/json";
  return {
      {"malformed JSON", R"({"curves": [)", json_type, 400, "parse-error", ""},
      {"NaN literal", R"({"curves":[{"id":"a","points":[[NaN,0,0],[1,0,0]]}]})", json_type, 400,
       "parse-error", ""},
      {"curves not an array", R"({"curves": "nope"})", json_type, 422, "invalid-input", "/curves"},
      {"point not numbers", R"({"curves":[{"id":"a","points":[["x",0,0],[1,0,0]]}]})", json_type, 422,
       "invalid-input", "/curves/0/points/0/0"},
      {"infinite number", R"({"curves":[{"id":"a","points":[[0,0,0],[1e400,0,0]]}]})", json_type, 422,
       "invalid-input", "/curves/0/points/1/0"},
      {"empty curves", R"({"curves": []})", json_type, 422, "invalid-input", "/curves"},
      {"one-point curve", R"({"curves":[{"id":"a","points":[[0,0,0]]}]})", json_type, 422,
       "invalid-input", "/curves/0/points"},
      {"unknown curve in cycle", square_with("", R"([["a","b","c9","d"]])"), json_type, 422,
       "invalid-input", "/cycles/0/2"},
      {"curves that do not meet",
       square_with(R"(,{"id":"far","points":[[5,5,0],[6,5,0]]})", R"([["a","b","far","d"]])"), json_type,
       422, "invalid-input", "/cycles/0/2"},
      {"bad edge_length", R"({"curves":[{"id":"a","points":[[0,0,0],[1,0,0]]}],"options":{"edge_length":-1}})",
       json_type, 422, "invalid-input", "/options/edge_length"},
      {"hole names an unknown cycle", square_with("", R"([["a","b","c","d"]],"holes":[[0,1]])"), json_type, 422,
       "invalid-input", "/holes/0/1"},
      {"hole outside its outer face",
       square_with(R"(,{"id":"e","points":[[5,5,0],[6,5,0],[6,6,0],[5,6,0],[5,5,0]]})",
                   R"([["a","b","c","d"],["e"]],"holes":[[0,1]])"),
       json_type, 422, "invalid-input", "/holes/0/1"},
      {"cycle enclosing no area", square_with("", R"([["a","-a"]])"), json_type, 422, "invalid-input",
       "/cycles/0"},
      {"a million points", million_points(), json_type, 413, "too-large", "/curves"},
      {"unsupported media type", "GIF89a", "image/gif", 415, "unsupported-media-type", ""},
      {"OBJ with a bad index", "v 0 0 0\nv 1 0 0\nl 1 7\n", "model/obj", 400, "parse-error", ""},
  };
}

class BadInputHttpTest : public ::testing::TestWithParam<BadInput> {
 protected:
  BadInputHttpTest() : server_(test_settings(), default_endpoints()) {}
  TestServer server_;
};

TEST_P(BadInputHttpTest, AnsweredWithProblemJsonAndServerStaysHealthy) {
  const BadInput& c = GetParam();
  auto client = server_.client();
  auto r = client.Post("/v1/quadrangulate", c.body, c.content_type);
  const json problem = expect_problem(r, c.status, c.kind);
  if (!c.pointer.empty()) {
    ASSERT_FALSE(problem["errors"].empty()) << r->body;
    EXPECT_EQ(problem["errors"][0]["pointer"], c.pointer) << r->body;
  }
  expect_alive(server_);
}

INSTANTIATE_TEST_SUITE_P(Quadrangulate, BadInputHttpTest, ::testing::ValuesIn(cases()),
                         [](const auto& info) {
                           std::string name = info.param.name;
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

TEST(BadInputHttp, BodyOverTheLimitIs413) {
  Settings settings = test_settings();
  settings.body_limit = 1024;
  TestServer server(settings, default_endpoints());
  auto client = server.client();
  auto r = client.Post("/v1/quadrangulate", std::string(4096, ' '), "application/json");
  expect_problem(r, 413, "too-large");
  expect_alive(server);
}

}  // namespace
}  // namespace sketchlift::server::testing
