// tests/api/pose_from_gesture_endpoint_test.cpp — POST /v1/pose-from-gesture request
// validation, and the answer on a ground-truth drawing (thesis 5.8).
#include "api/pose_from_gesture_endpoint.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "api/errors.h"
#include "api/multipart.h"
#include "core/eval/joint_error.h"
#include "tests/api/gesture_requests.h"

namespace sketchlift::api {
namespace {

using nlohmann::json;

const std::string kSquare =
    "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100\" height=\"100\">"
    "<path d=\"M 10 10 L 90 10 L 90 90 L 10 90 Z\" stroke=\"black\" fill=\"none\"/></svg>";

template <class E>
void expect_error_at(const std::function<void()>& f, const std::string& pointer,
                     const std::string& fragment = "") {
  try {
    f();
    FAIL() << "expected an error at " << pointer;
  } catch (const E& e) {
    ASSERT_FALSE(e.where().empty()) << e.what();
    EXPECT_EQ(e.where()[0].pointer, pointer) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

Encoded call(const json& body, OutputFormat format = OutputFormat::json) {
  RequestContext c;
  c.format = format;
  return pose_from_gesture_endpoint(body.dump(), "application/json", c);
}

TEST(PoseRequest, UnknownKeysAndWrongChoicesNameTheField) {
  json body = testing::pose_request("glb", kSquare);
  body["colour"] = 1;
  expect_error_at<InvalidInput>([&] { parse_pose_request(body.dump(), "application/json", {}); }, "/colour");
  body = testing::pose_request("glb", kSquare);
  body["rig"]["gltf"] = json::object();
  expect_error_at<InvalidInput>([&] { parse_pose_request(body.dump(), "", {}); }, "/rig", "exactly one");
  body = testing::pose_request("glb", kSquare);
  body["camera"]["scale"] = -2;
  expect_error_at<InvalidInput>([&] { parse_pose_request(body.dump(), "", {}); }, "/camera/scale");
  body = testing::pose_request("glb", kSquare);
  body["options"]["candidates"] = 0;
  expect_error_at<InvalidInput>([&] { parse_pose_request(body.dump(), "", {}); }, "/options/candidates");
  body = testing::pose_request("glb", kSquare);
  body["options"]["speed"] = 1;
  expect_error_at<InvalidInput>([&] { parse_pose_request(body.dump(), "", {}); }, "/options/speed");
  body = testing::pose_request("glb", kSquare);
  body["rig"]["glb_base64"] = "not*base64";
  expect_error_at<InvalidInput>([&] { parse_pose_request(body.dump(), "", {}); }, "/rig/glb_base64");
  EXPECT_THROW(parse_pose_request("{\"rig\": ", "application/json", {}), ParseError);
  EXPECT_THROW(parse_pose_request("x", "image/gif", {}), UnsupportedMediaType);
}

TEST(PoseRequest, MultipartCarriesTheRigAndTheDrawing) {
  const std::string glb = testing::shared_rig_bytes("RiggedSimple.glb");
  const std::string body = testing::multipart_body(glb, kSquare, "XyZ42");
  const PoseRequest r = parse_pose_request(body, "multipart/form-data; boundary=XyZ42", {});
  EXPECT_EQ(r.rig_bytes, glb);
  EXPECT_TRUE(r.rig_is_glb);
  ASSERT_EQ(r.drawing.strokes.size(), 1u);
  EXPECT_TRUE(r.drawing.closed[0]);
  const std::string extra = "--B\r\nContent-Disposition: form-data; name=\"colour\"\r\n\r\nred\r\n--B--\r\n";
  expect_error_at<InvalidInput>([&] { parse_pose_request(extra, "multipart/form-data; boundary=B", {}); },
                                "/colour");
  EXPECT_THROW(parse_pose_request("--B\r\nno headers", "multipart/form-data; boundary=B", {}), ParseError);
}

TEST(PoseFromGestureEndpoint, BadRigsAndDrawingsAre422NamingTheField) {
  const std::string figure = testing::shared_rig_bytes("RiggedFigure.glb");
  // A rig without a skin.
  json no_skin = testing::glb_to_gltf(figure);
  no_skin.erase("skins");
  for (auto& n : no_skin["nodes"]) n.erase("skin");
  json body = testing::pose_request(figure, kSquare);
  body["rig"] = {{"gltf", no_skin}};
  expect_error_at<InvalidInput>([&] { call(body); }, "/rig/gltf/skins", "without a skin");
  // Skin joints that are not one tree.
  body["rig"] = {{"gltf", testing::gltf_with_two_skin_trees()}};
  expect_error_at<InvalidInput>([&] { call(body); }, "/rig", "separate trees");
  // A rig naming an external file.
  json external = testing::glb_to_gltf(figure);
  external["buffers"][0]["uri"] = "figure.bin";
  body["rig"] = {{"gltf", external}};
  expect_error_at<InvalidInput>([&] { call(body); }, "/rig/gltf/buffers/0/uri", "file or URL");
  // A drawing with no strokes (only a filled shape, which is not a stroke).
  body = testing::pose_request(figure, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"10\" "
                                       "height=\"10\"><rect width=\"5\" height=\"5\" fill=\"red\"/></svg>");
  expect_error_at<InvalidInput>([&] { call(body); }, "/drawing", "no strokes");
  // A drawing far off the rig's scale: the square is 80 units, the figure at scale 1000 is
  // over a thousand.
  body = testing::pose_request(figure, kSquare);
  body["camera"]["scale"] = 1000.0;
  expect_error_at<InvalidInput>([&] { call(body); }, "/camera/scale", "scale");
}

TEST(PoseFromGestureEndpoint, CountsOverTheLimitsAreTooLarge) {
  json body = testing::pose_request("glb", kSquare);
  body["drawing"] = {{"strokes", json::array()}};
  for (int k = 0; k < 30; ++k) body["drawing"]["strokes"].push_back({{0, k}, {1, k}});
  Limits limits;
  limits.max_strokes = 20;
  expect_error_at<TooLarge>([&] { parse_pose_request(body.dump(), "", limits); }, "/drawing/strokes");
}

}  // namespace
}  // namespace sketchlift::api

namespace sketchlift::api {
namespace {

TEST(PoseFromGestureEndpoint, AnswersAGroundTruthDrawingDeterministicallyInEveryFormat) {
  const std::string glb = testing::shared_rig_bytes("RiggedFigure.glb");
  const rig::Rig rig = read_rig_glb(glb, Limits{});
  const testing::DrawnPose truth = testing::drawn_pose(rig, "walking");
  json body = testing::pose_request(glb, truth.svg);
  body["options"]["candidates"] = 2;
  const json a = json::parse(call(body).body);
  const json b = json::parse(call(body).body);
  ASSERT_EQ(a["joints"].size(), rig.joints.size());
  EXPECT_EQ(a["joints"], b["joints"]);              // same request, same pose
  EXPECT_EQ(a["embedding_2d"], b["embedding_2d"]);
  EXPECT_EQ(a["view_from_model"].size(), 16u);
  EXPECT_GE(a["candidates"].size(), 1u);
  EXPECT_LE(a["candidates"].size(), 2u);
  EXPECT_EQ(a["candidates"][0]["joints"], a["joints"]);
  EXPECT_TRUE(a["camera"]["estimated"].get<bool>());
  // Every position is view_from_model applied to the posed rig: the embedded joints'
  // depths are finite and the rotations unit quaternions.
  for (const auto& j : a["joints"]) {
    const auto q = j["rotation"];
    const double n = std::sqrt(q[0].get<double>() * q[0].get<double>() + q[1].get<double>() * q[1].get<double>() +
                               q[2].get<double>() * q[2].get<double>() + q[3].get<double>() * q[3].get<double>());
    EXPECT_NEAR(n, 1.0, 1e-6);
    for (const auto& x : j["position"]) EXPECT_TRUE(std::isfinite(x.get<double>()));
  }
  // The estimated scale is the drawing's height over the bind character's (within 10%).
  EXPECT_NEAR(a["camera"]["scale"].get<double>() / truth.scale, 1.0, 0.1);
  // GLB: the input rig with the reported node rotations.
  const std::string posed = call(body, OutputFormat::glb).body;
  ASSERT_EQ(posed.substr(0, 4), "glTF");
  const rig::Rig back = read_rig_glb(posed, Limits{});
  ASSERT_EQ(back.joints.size(), rig.joints.size());
  for (std::size_t j = 0; j < back.joints.size(); ++j) {
    const Eigen::Quaterniond q = back.joints[j].rest.rotation.normalized();
    const auto r = a["joints"][j]["rotation"];
    const double dot = std::abs(q.x() * r[0].get<double>() + q.y() * r[1].get<double>() +
                                q.z() * r[2].get<double>() + q.w() * r[3].get<double>());
    EXPECT_NEAR(dot, 1.0, 1e-5) << "joint " << j;
  }
  // glTF JSON and the diagnostics SVG.
  const json gltf = json::parse(call(body, OutputFormat::gltf).body);
  EXPECT_EQ(gltf["skins"][0]["joints"].size(), rig.joints.size());
  RequestContext c;
  c.diagnostics_svg = true;
  const json d = json::parse(pose_from_gesture_endpoint(body.dump(), "application/json", c).body);
  const std::string svg = d["diagnostics"]["svg"];
  EXPECT_NE(svg.find("class=\"joint\""), std::string::npos);
  EXPECT_NE(svg.find("class=\"bone\""), std::string::npos);
  EXPECT_THROW(call(body, OutputFormat::obj), InvalidInput);
}

}  // namespace
}  // namespace sketchlift::api
