// tests/api/build_canvas_endpoint_test.cpp — POST /v1/build-canvas through the api layer:
// response shape, formats, determinism, validation pointers, and a GLB that poses like the
// project's own forward kinematics and skinning say it should.
#include "api/build_canvas_endpoint.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "api/errors.h"
#include "api/gltf_reader.h"
#include "core/errors.h"
#include "core/rig/pose.h"
#include "tests/core/canvas_request_body.h"

namespace sketchlift::api {
namespace {

using nlohmann::json;
using canvas::testing::request_json;

Encoded call(const json& body, OutputFormat format = OutputFormat::json, bool diagnostics = false) {
  RequestContext context;
  context.format = format;
  context.diagnostics_svg = diagnostics;
  return build_canvas_endpoint(body.dump(), "application/json", context);
}

std::string pointer_of(const json& body) {
  try {
    call(body);
  } catch (const Error& e) {
    return std::string(e.kind()) + " " + (e.where().empty() ? "" : e.where()[0].pointer);
  }
  return "accepted";
}

TEST(BuildCanvasEndpoint, JsonResponseCarriesMeshSkinSegmentationAndCurveSkeleton) {
  const json body = request_json(canvas::testing::straight_arm());
  const json r = json::parse(call(body, OutputFormat::json, true).body);
  const std::size_t n = r["mesh"]["vertices"].size();
  ASSERT_GT(n, 0u);
  EXPECT_EQ(r["mesh"]["bone"].size(), n);
  EXPECT_EQ(r["mesh"]["uv"].size(), n);
  for (const json& uv : r["mesh"]["uv"]) {
    EXPECT_GE(uv[0].get<double>(), 0.0);
    EXPECT_LT(uv[0].get<double>(), 1.0);
    EXPECT_GE(uv[1].get<double>(), 0.0);
    EXPECT_LE(uv[1].get<double>(), 1.0);
  }
  for (const json& b : r["mesh"]["bone"]) EXPECT_TRUE(b == 0 || b == 1);
  EXPECT_EQ(r["skin"]["joints"], json({"shoulder", "elbow", "hand"}));
  EXPECT_EQ(r["skin"]["weights"].size(), n);
  for (const json& w : r["skin"]["weights"])
    EXPECT_NEAR(w[0].get<double>() + w[1].get<double>() + w[2].get<double>() + w[3].get<double>(), 1.0, 1e-6);
  ASSERT_FALSE(r["segmentation"].empty());
  for (const json& p : r["segmentation"]) {
    EXPECT_EQ(p["stroke"], 0);
    EXPECT_LT(p["from"].get<double>(), p["to"].get<double>());
    EXPECT_TRUE(p["bone"] == json({"shoulder", "elbow"}) || p["bone"] == json({"elbow", "hand"}));
  }
  ASSERT_EQ(r["curve_skeleton"].size(), 2u);
  EXPECT_EQ(r["curve_skeleton"][1]["bone"], json({"elbow", "hand"}));
  // The curve skeleton of a symmetric band lies on its centre line.
  for (const json& p : r["curve_skeleton"][0]["points"]) EXPECT_NEAR(p[1].get<double>(), 100.0, 0.5);
  EXPECT_EQ(r["stats"]["bones"], 2);
  EXPECT_EQ(r["stats"]["vertices"], n);
  const std::string svg = r["diagnostics"]["svg"];
  EXPECT_NE(svg.find("class=\"piece\""), std::string::npos);
  EXPECT_NE(svg.find("data-bone=\"elbow&gt;hand\""), std::string::npos);
}

TEST(BuildCanvasEndpoint, SameRequestSameBytesApartFromTimings) {
  const json body = request_json(canvas::testing::leg_behind_leg());
  json a = json::parse(call(body).body), b = json::parse(call(body).body);
  a.erase("stats");
  b.erase("stats");
  EXPECT_EQ(a.dump(), b.dump());
  EXPECT_EQ(call(body, OutputFormat::obj).body, call(body, OutputFormat::obj).body);
}

TEST(BuildCanvasEndpoint, ValidationNamesTheField) {
  const json ok = request_json(canvas::testing::straight_arm());
  json b = ok;
  b["extra"] = 1;
  EXPECT_EQ(pointer_of(b), "invalid-input /extra");
  b = ok;
  b["options"] = {{"ring_vertices", 3}};
  EXPECT_EQ(pointer_of(b), "invalid-input /options/ring_vertices");
  b = ok;
  b["options"] = {{"colour", "red"}};
  EXPECT_EQ(pointer_of(b), "invalid-input /options/colour");
  b = ok;
  b["options"]["symmetric"] = json::array({json::array({"elbow", "knee"})});
  EXPECT_EQ(pointer_of(b), "invalid-input /options/symmetric/0/1");
  b = ok;
  b["skeleton"]["joints"][1]["position"][0] = "x";
  EXPECT_EQ(pointer_of(b), "invalid-input /skeleton/joints/1/position/0");
  b = ok;
  b["skeleton"]["joints"][2]["wings"] = true;
  EXPECT_EQ(pointer_of(b), "invalid-input /skeleton/joints/2/wings");
  b = ok;
  b["drawing"] = {{"svg", "<svg xmlns=\"http://www.w3.org/2000/svg\"/>"}};
  EXPECT_EQ(pointer_of(b), "invalid-input /drawing");
  b = ok;
  b["drawing"]["svg"] = "<svg/>";
  EXPECT_EQ(pointer_of(b), "invalid-input /drawing");  // both forms at once
  EXPECT_EQ(pointer_of(json::array()), "invalid-input ");
  RequestContext context;
  EXPECT_THROW(build_canvas_endpoint("{", "application/json", context), ParseError);
  EXPECT_THROW(build_canvas_endpoint(ok.dump(), "image/png", context), UnsupportedMediaType);
  context.limits.max_joints = 2;
  EXPECT_THROW(build_canvas_endpoint(ok.dump(), "application/json", context), TooLarge);
}

TEST(BuildCanvasEndpoint, SvgDrawingIsReadInTheDrawingFrame) {
  json b = request_json(canvas::testing::straight_arm());
  b["drawing"] = {{"svg", "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"260\" height=\"200\">"
                          "<path d=\"M40 85 L200 85 A15 15 0 0 1 200 115 L40 115 A15 15 0 0 1 40 85 Z\" "
                          "stroke=\"black\" fill=\"none\"/></svg>"}};
  const json r = json::parse(call(b).body);
  double ymin = 1e9, ymax = -1e9;
  for (const json& v : r["mesh"]["vertices"]) ymin = std::min(ymin, v[1].get<double>()), ymax = std::max(ymax, v[1].get<double>());
  EXPECT_NEAR(ymin, 85.0, 1.5);
  EXPECT_NEAR(ymax, 115.0, 1.5);
}

/// Output of the Khronos glTF Validator (tools/validate-gltf.mjs) on `bytes`, or "" when
/// node is not on PATH.
std::string khronos_validation(const std::string& bytes) {
  if (std::system("command -v node > /dev/null 2>&1") != 0) return "";
  const std::string path = ::testing::TempDir() + "/sketchlift_canvas_" + std::to_string(getpid()) + ".glb";
  std::ofstream(path, std::ios::binary) << bytes;
  const std::string command =
      "node " + std::string(SKETCHLIFT_SOURCE_DIR) + "/tools/validate-gltf.mjs " + path + " 2>&1";
  std::string output;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    char buf[4096];
    std::size_t n;
    while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) output.append(buf, n);
    const int status = pclose(pipe);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) output += "\n(validator exit status != 0)";
  }
  std::remove(path.c_str());
  return output;
}

TEST(BuildCanvasEndpoint, GlbPassesTheKhronosValidator) {
  const std::string glb = call(request_json(canvas::testing::straight_arm()), OutputFormat::glb).body;
  const std::string report = khronos_validation(glb);
  if (report.empty()) GTEST_SKIP() << "node not on PATH";
  EXPECT_NE(report.find("errors: 0,"), std::string::npos) << report;
  EXPECT_EQ(report.find("exit status"), std::string::npos) << report;
}

TEST(BuildCanvasEndpoint, GlbPosesLikeForwardKinematicsAndSkinning) {
  const json body = request_json(canvas::testing::straight_arm());
  const std::string glb = call(body, OutputFormat::glb).body;
  const json r = json::parse(call(body).body);
  const rig::Rig rig = read_rig_glb(glb, Limits{});
  ASSERT_EQ(rig.joints.size(), 3u);
  const int elbow = rig::find_joint(rig, "elbow");
  ASSERT_GE(elbow, 0);
  // Turn the elbow 90 degrees about the glTF view axis (+Z, toward the viewer).
  rig::Pose pose;
  pose.rotations.push_back({elbow, rig::RotationFrame::World, rig::axis_angle(Vec3::UnitZ(), M_PI / 2)});
  const TriangleMesh posed = rig::posed_mesh(rig, rig::apply_pose(rig, pose));
  const TriangleMesh bind = rig::posed_mesh(rig, rig::bind_pose(rig));
  ASSERT_EQ(posed.vertices.size(), r["mesh"]["vertices"].size());
  const Vec3 pivot(120, -100, -50);  // the elbow, drawing (120, 100, 50) in glTF's frame
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()).toRotationMatrix();
  int forearm = 0, upper = 0;
  for (std::size_t v = 0; v < posed.vertices.size(); ++v) {
    const Vec3 drawing(r["mesh"]["vertices"][v][0], r["mesh"]["vertices"][v][1], r["mesh"]["vertices"][v][2]);
    const Vec3 gltf(drawing.x(), -drawing.y(), -drawing.z());
    EXPECT_LT((bind.vertices[v] - gltf).norm(), 1e-3) << v;  // bind pose = the canvas
    const int bone = r["mesh"]["bone"][v];
    const double axial = r["mesh"]["uv"][v][1];
    if (bone == 1 && axial > 0.25) {  // forearm beyond the blend: turns rigidly about the elbow
      EXPECT_LT((posed.vertices[v] - (pivot + turn * (gltf - pivot))).norm(), 1e-3) << v;
      ++forearm;
    } else if (bone == 0 && axial < 0.75) {  // upper arm away from the elbow: stays
      EXPECT_LT((posed.vertices[v] - gltf).norm(), 1e-3) << v;
      ++upper;
    }
  }
  EXPECT_GT(forearm, 100);
  EXPECT_GT(upper, 100);
}

}  // namespace
}  // namespace sketchlift::api
