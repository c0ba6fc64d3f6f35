// --max-request-memory over HTTP: a request whose estimated peak memory (api/memory_estimate.h)
// is over the limit is refused with 413 problem+json naming the field that drives it, before
// anything is solved; the same request under a larger limit is solved.
#include <chrono>

#include "tests/api/gesture_requests.h"
#include "tests/api/rig_files.h"
#include "tests/server/test_server.h"

namespace sketchlift::server::testing {
namespace {

using nlohmann::json;
namespace t = sketchlift::testing;

json square(double edge_length) {
  json body = json::parse(R"({"curves": [{"id": "b", "points": [[0,0,0],[1,0,0]]},
    {"id": "r", "points": [[1,0,0],[1,1,0]]}, {"id": "t", "points": [[1,1,0],[0,1,0]]},
    {"id": "l", "points": [[0,1,0],[0,0,0]]}], "cycles": [["b", "r", "t", "l"]]})");
  body["options"]["edge_length"] = edge_length;
  return body;
}

std::string first_pointer(const json& problem) {
  if (!problem.contains("errors") || problem["errors"].empty()) return "<none>";
  return problem["errors"][0].value("pointer", "<none>");
}

Settings with_limit(std::size_t bytes) {
  Settings s = test_settings();
  s.max_request_memory = bytes;
  return s;
}

TEST(RequestMemoryHttp, QuadrangulateOverTheLimitIs413AtEdgeLengthBeforeSolving) {
  // edge_length 0.001: about 1.3M quads (the solver's own cap is 4M), about 415 MB as glb;
  // refused against 64 MiB at once.
  TestServer server(with_limit(64u << 20), default_endpoints());
  auto c = server.client();
  const auto start = std::chrono::steady_clock::now();
  const json p = expect_problem(c.Post("/v1/quadrangulate?format=glb", square(0.001).dump(), "application/json"),
                                413, "too-large");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(first_pointer(p), "/options/edge_length");
  EXPECT_NE(p.value("detail", "").find("quads"), std::string::npos) << p.dump();
  EXPECT_NE(p.value("detail", "").find("--max-request-memory"), std::string::npos) << p.dump();
  // Solving would take several seconds of CPU: the refusal came first (generous bound).
  EXPECT_LT(seconds, 5.0);
  // Under the limit: 0.02 (about 2.5k quads, about 9 MB) is solved.
  const auto ok = c.Post("/v1/quadrangulate", square(0.02).dump(), "application/json");
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 200) << ok->body;
  EXPECT_EQ(json::parse(ok->body)["stats"]["quads"], 2500);
}

TEST(RequestMemoryHttp, TheFormatCountsTheSameQuadsCostMoreAsGltf) {
  // 300k quads of a square (estimate about 1.27 * 300k): json about 84 MB, gltf about 200 MB.
  TestServer server(with_limit(150u << 20), default_endpoints());
  auto c = server.client();
  c.set_read_timeout(120);
  expect_problem(c.Post("/v1/quadrangulate?format=gltf", square(1.0 / 548).dump(), "application/json"), 413,
                 "too-large");
  const auto ok = c.Post("/v1/quadrangulate?format=json", square(1.0 / 548).dump(), "application/json");
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 200) << ok->body.substr(0, 300);
}

TEST(RequestMemoryHttp, BuildCanvasOverTheLimitIs413AtRingVertices) {
  const json body = json::parse(R"({"drawing": {"strokes": [[[0,0],[100,0],[100,100],[0,100],[0,0]]]},
    "skeleton": {"joints": [{"name": "a", "parent": null, "position": [50, 10, 0]},
                            {"name": "b", "parent": "a", "position": [50, 90, 0]}]},
    "options": {"ring_vertices": 240}})");
  TestServer server(with_limit(16u << 20), default_endpoints());
  auto c = server.client();
  const json p = expect_problem(c.Post("/v1/build-canvas", body.dump(), "application/json"), 413, "too-large");
  EXPECT_EQ(first_pointer(p), "/options/ring_vertices");
  EXPECT_NE(p.value("detail", "").find("rings"), std::string::npos) << p.dump();
}

TEST(RequestMemoryHttp, PoseFromGestureOverTheLimitIs413AndUnderItIsSolved) {
  const std::string glb = t::shared_rig_bytes("RiggedFigure.glb");
  const t::DrawnPose drawn = t::drawn_pose(t::shared_rig("RiggedFigure.glb"), "standing");
  const std::string body = t::pose_request(glb, drawn.svg).dump();
  {
    TestServer server(with_limit(1u << 20), default_endpoints(true));
    auto c = server.client();
    const json p = expect_problem(c.Post("/v1/pose-from-gesture", body, "application/json"), 413, "too-large");
    EXPECT_EQ(first_pointer(p), "/drawing");
  }
  TestServer server(with_limit(256u << 20), default_endpoints(true));
  auto c = server.client();
  c.set_read_timeout(60);
  const auto ok = c.Post("/v1/pose-from-gesture", body, "application/json");
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 200) << ok->body.substr(0, 300);
}

TEST(RequestMemoryHttp, DefaultLimitIsSizedToTheMachine) {
  Settings s = test_settings();
  const std::size_t memory = machine_memory_bytes();
  ASSERT_GT(memory, 0u);
  EXPECT_EQ(s.effective_max_request_memory(), memory / 4 * 3 / s.effective_max_concurrent());
  s.max_request_memory = 123456789;
  EXPECT_EQ(s.effective_max_request_memory(), 123456789u);
}

}  // namespace
}  // namespace sketchlift::server::testing
