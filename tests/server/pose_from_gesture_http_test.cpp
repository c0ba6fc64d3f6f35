// tests/server/pose_from_gesture_http_test.cpp — POST /v1/pose-from-gesture over HTTP: each
// kind of bad input gets its problem+json naming the field (JSON and multipart bodies),
// limits 413, and a multipart ground-truth request is answered with the pose.
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "tests/api/gesture_requests.h"
#include "tests/server/test_server.h"

namespace sketchlift::server::testing {
namespace {

using nlohmann::json;
namespace t = sketchlift::testing;

const std::string kSquare =
    "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100\" height=\"100\">"
    "<path d=\"M 10 10 L 90 10 L 90 90 L 10 90 Z\" stroke=\"black\" fill=\"none\"/></svg>";

std::string first_pointer(const json& problem) {
  if (!problem.contains("errors") || problem["errors"].empty()) return "<none>";
  return problem["errors"][0].value("pointer", "<none>");
}

class PoseFromGestureHttp : public ::testing::Test {
 protected:
  PoseFromGestureHttp() : server_(test_settings(), default_endpoints(true)) {}
  httplib::Result post_json(const json& body) {
    auto c = server_.client();
    c.set_read_timeout(60);
    return c.Post("/v1/pose-from-gesture", body.dump(), "application/json");
  }
  httplib::Result post_multipart(const std::string& rig, const std::string& svg,
                                 const std::string& query = "") {
    auto c = server_.client();
    c.set_read_timeout(60);
    return c.Post("/v1/pose-from-gesture" + query, t::multipart_body(rig, svg, "b0undary"),
                  "multipart/form-data; boundary=b0undary");
  }
  TestServer server_;
  const std::string figure_ = t::shared_rig_bytes("RiggedFigure.glb");
};

TEST(PoseFromGestureOff, ByDefaultTheRouteIs404SayingItIsExperimental) {
  TestServer server(test_settings(), default_endpoints());
  auto c = server.client();
  const auto doc = expect_problem(c.Post("/v1/pose-from-gesture", "{}", "application/json"), 404,
                                  "not-found");
  EXPECT_NE(doc.value("detail", "").find("--experimental"), std::string::npos) << doc.dump();
  expect_alive(server);
}

TEST_F(PoseFromGestureHttp, RigWithoutASkinIs422AtTheRig) {
  json gltf = t::glb_to_gltf(figure_);
  gltf.erase("skins");
  for (auto& n : gltf["nodes"]) n.erase("skin");
  json body = t::pose_request(figure_, kSquare);
  body["rig"] = {{"gltf", gltf}};
  const json p = expect_problem(post_json(body), 422, "invalid-input");
  EXPECT_EQ(first_pointer(p).rfind("/rig/gltf", 0), 0u) << first_pointer(p);
  EXPECT_NE(p.value("detail", "").find("skin"), std::string::npos);
  expect_alive(server_);
}

TEST_F(PoseFromGestureHttp, SkinJointsNotATreeAre422AtTheRig) {
  json body = t::pose_request(figure_, kSquare);
  body["rig"] = {{"gltf", t::gltf_with_two_skin_trees()}};
  const json p = expect_problem(post_json(body), 422, "invalid-input");
  EXPECT_EQ(first_pointer(p), "/rig");
  // The same rig as a multipart GLB part.
  json two = t::gltf_with_two_skin_trees();
  const json q = expect_problem(post_multipart(two.dump(), kSquare), 422, "invalid-input");
  EXPECT_EQ(first_pointer(q), "/rig");
}

TEST_F(PoseFromGestureHttp, ExternalUriIs422AtTheUri) {
  json gltf = t::glb_to_gltf(figure_);
  gltf["buffers"][0]["uri"] = "https://example.com/figure.bin";
  json body = t::pose_request(figure_, kSquare);
  body["rig"] = {{"gltf", gltf}};
  const json p = expect_problem(post_json(body), 422, "invalid-input");
  EXPECT_EQ(first_pointer(p), "/rig/gltf/buffers/0/uri");
}

TEST_F(PoseFromGestureHttp, DrawingWithoutStrokesIs422AtTheDrawing) {
  const std::string empty = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"10\" height=\"10\"/>";
  const json p = expect_problem(post_json(t::pose_request(figure_, empty)), 422, "invalid-input");
  EXPECT_EQ(first_pointer(p), "/drawing");
  const json q = expect_problem(post_multipart(figure_, empty), 422, "invalid-input");
  EXPECT_EQ(first_pointer(q), "/drawing");
}

TEST_F(PoseFromGestureHttp, DrawingFarOffTheRigsScaleIs422AtTheScale) {
  json body = t::pose_request(figure_, kSquare);
  body["camera"]["scale"] = 5000.0;
  const json p = expect_problem(post_json(body), 422, "invalid-input");
  EXPECT_EQ(first_pointer(p), "/camera/scale");
}

TEST_F(PoseFromGestureHttp, UnknownMemberIs422AndUnknownPartToo) {
  json body = t::pose_request(figure_, kSquare);
  body["options"]["colour"] = "red";
  EXPECT_EQ(first_pointer(expect_problem(post_json(body), 422, "invalid-input")), "/options/colour");
  auto c = server_.client();
  const std::string extra =
      "--b\r\nContent-Disposition: form-data; name=\"pose\"\r\n\r\n{}\r\n--b--\r\n";
  auto r = c.Post("/v1/pose-from-gesture", extra, "multipart/form-data; boundary=b");
  EXPECT_EQ(first_pointer(expect_problem(r, 422, "invalid-input")), "/pose");
}

TEST_F(PoseFromGestureHttp, MultipartGroundTruthDrawingIsPosed) {
  const rig::Rig rig = t::shared_rig("RiggedFigure.glb");
  const t::DrawnPose truth = t::drawn_pose(rig, "standing");
  auto r = post_multipart(figure_, truth.svg);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(r->get_header_value("Content-Type"), "application/json");
  const json doc = json::parse(r->body);
  EXPECT_EQ(doc["joints"].size(), rig.joints.size());
  EXPECT_GT(doc["stats"]["coverage"].get<double>(), 0.0);
  auto g = post_multipart(figure_, truth.svg, "?format=glb");
  ASSERT_TRUE(g);
  EXPECT_EQ(g->status, 200);
  EXPECT_EQ(g->get_header_value("Content-Type"), "model/gltf-binary");
  EXPECT_EQ(g->body.substr(0, 4), "glTF");
  expect_alive(server_);
}

// RobotExpressive: 43 joints with fingers, its feet IK leaves under the root, most of its
// body meshes parented rigidly to joint nodes (docs/design/gesture.md "Rigs"). Standing:
// the robot's embeddings are poor elsewhere (bench err2d median 0.42; walking front's posed
// joints span 0.72 of the drawn height), and that accuracy is the bench's to report.
TEST_F(PoseFromGestureHttp, RigWithFingersAndIkFeetIsPosed) {
  const std::string glb = t::shared_rig_bytes("RobotExpressive.glb");
  const rig::Rig rig = t::shared_rig("RobotExpressive.glb");
  const t::DrawnPose truth = t::drawn_pose(rig, "standing");
  auto r = post_multipart(glb, truth.svg);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const json doc = json::parse(r->body);
  ASSERT_EQ(doc["joints"].size(), 43u);
  for (const auto& j : doc["joints"])
    for (const char* k : {"rotation", "translation", "position"})
      for (const auto& x : j[k]) ASSERT_TRUE(std::isfinite(x.get<double>())) << k;
  // The estimated scale: the drawing's height over the bind character's, within 10%.
  EXPECT_NEAR(doc["camera"]["scale"].get<double>() / truth.scale, 1.0, 0.1);
  // The posed joints lie on the drawing: their 2D box within 25% of the true joints' height.
  double lo = 1e300, hi = -1e300;
  for (const auto& j : doc["joints"]) {
    lo = std::min(lo, j["position"][1].get<double>());
    hi = std::max(hi, j["position"][1].get<double>());
  }
  EXPECT_NEAR((hi - lo) / truth.height, 1.0, 0.25);
  expect_alive(server_);
}

TEST(PoseFromGestureHttpLimits, TooManyStrokesAndTooLargeBodiesAre413) {
  TestServer server(test_settings(), default_endpoints(true));
  json body = t::pose_request("x", kSquare);
  body["drawing"] = {{"strokes", json::array()}};
  for (int k = 0; k < 20001; ++k) body["drawing"]["strokes"].push_back({{0, k}, {1, k}});
  auto c = server.client();
  const json p = expect_problem(c.Post("/v1/pose-from-gesture", body.dump(), "application/json"),
                                413, "too-large");
  EXPECT_EQ(first_pointer(p), "/drawing/strokes");
  Settings small = test_settings();
  small.body_limit = 1024;
  TestServer tight(small, default_endpoints(true));
  auto c2 = tight.client();
  expect_problem(c2.Post("/v1/pose-from-gesture",
                         t::multipart_body(t::shared_rig_bytes("RiggedFigure.glb"), kSquare, "b"),
                         "multipart/form-data; boundary=b"),
                 413, "too-large");
  expect_alive(tight);
}

}  // namespace
}  // namespace sketchlift::server::testing
