// tests/api/gltf_writer_test.cpp — write_gltf_mesh / write_posed_rig: Khronos validator
// reports 0 errors, round trips through the reader, frame change, quad splitting.
#include "api/gltf_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unistd.h>

#include "api/errors.h"
#include "tests/api/rig_files.h"
#include "api/gltf_reader.h"
#include "api/gltf_weights.h"

namespace sketchlift::api {
namespace {

using nlohmann::json;
using testing::read_file;

struct Validation {
  int status = -1;
  std::string output;
};

/// Writes `bytes` to a temporary file and runs tools/validate-gltf.mjs (Khronos glTF
/// Validator) on it with the `node` found on PATH.
Validation validate(const std::string& bytes, const std::string& file_name) {
  Validation result;
  std::string node;
  if (FILE* which = popen("command -v node", "r")) {
    char buf[512];
    while (fgets(buf, sizeof buf, which)) node += buf;
    pclose(which);
  }
  while (!node.empty() && (node.back() == '\n' || node.back() == ' ')) node.pop_back();
  if (node.empty()) {
    result.output = "node not found on PATH";
    return result;
  }
  const std::string path = ::testing::TempDir() + "/sketchlift_" + std::to_string(getpid()) + "_" + file_name;
  std::ofstream(path, std::ios::binary) << bytes;
  const std::string command =
      node + " " + std::string(SKETCHLIFT_SOURCE_DIR) + "/tools/validate-gltf.mjs " + path + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) result.output.append(buf, n);
  const int raw = pclose(pipe);
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::remove(path.c_str());
  return result;
}

void expect_valid(const std::string& bytes, const std::string& file_name) {
  const Validation v = validate(bytes, file_name);
  EXPECT_EQ(v.status, 0) << v.output;
  EXPECT_THAT(v.output, ::testing::HasSubstr("errors: 0,")) << v.output;
}

PolyMesh unit_cube() {
  PolyMesh m;
  for (int i = 0; i < 8; ++i) m.vertices.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  // Counter-clockwise seen from outside.
  m.faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  return m;
}

/// The glTF JSON of a GLB and the floats/uints of accessor `index` (our writer packs tightly).
struct Decoded {
  json doc;
  std::string bin;
  template <typename T>
  std::vector<T> accessor(int index) const {
    const auto& a = doc["accessors"][index];
    const auto& view = doc["bufferViews"][a["bufferView"].get<int>()];
    const std::size_t offset = view["byteOffset"];
    const std::size_t length = view["byteLength"];
    std::vector<T> out(length / sizeof(T));
    std::memcpy(out.data(), bin.data() + offset, length);
    return out;
  }
};

Decoded decode_glb(const std::string& glb) {
  const GlbChunks chunks = split_glb(glb);
  return {json::parse(chunks.json), std::string(chunks.bin)};
}

TEST(GltfWriter, UnitCubeIsValidGlbWithTwelveOutwardTriangles) {
  const PolyMesh cube = unit_cube();
  const std::string glb = write_gltf_mesh(cube, nullptr, GltfWriteOptions{});
  expect_valid(glb, "cube.glb");
  const Decoded d = decode_glb(glb);
  const auto& prim = d.doc["meshes"][0]["primitives"][0];
  const auto pos = d.accessor<float>(prim["attributes"]["POSITION"]);
  const auto nrm = d.accessor<float>(prim["attributes"]["NORMAL"]);
  const auto idx = d.accessor<std::uint32_t>(prim["indices"]);
  ASSERT_EQ(pos.size(), 24u);
  ASSERT_EQ(idx.size(), 36u);  // 6 quads -> 12 triangles
  EXPECT_EQ(d.doc["accessors"][prim["attributes"]["POSITION"].get<int>()]["min"], json::parse("[0,0,0]"));
  EXPECT_EQ(d.doc["accessors"][prim["attributes"]["POSITION"].get<int>()]["max"], json::parse("[1,1,1]"));
  const Vec3 center(0.5, 0.5, 0.5);
  for (std::size_t t = 0; t < 12; ++t) {
    Vec3 p[3];
    for (int k = 0; k < 3; ++k) p[k] = Vec3(pos[3 * idx[3 * t + k]], pos[3 * idx[3 * t + k] + 1], pos[3 * idx[3 * t + k] + 2]);
    const Vec3 n = (p[1] - p[0]).cross(p[2] - p[0]);
    EXPECT_NEAR(n.norm(), 1.0, 1e-6);  // half of a unit square, times 2
    EXPECT_GT(n.dot((p[0] + p[1] + p[2]) / 3 - center), 0) << "triangle " << t << " faces inwards";
  }
  for (int v = 0; v < 8; ++v) {
    const Vec3 n(nrm[3 * v], nrm[3 * v + 1], nrm[3 * v + 2]);
    EXPECT_NEAR(n.norm(), 1.0, 1e-6);
    // Area-weighted corner normal of a cube: along the diagonal, outwards.
    const Vec3 diagonal = (cube.vertices[v] - center).normalized();
    EXPECT_GT(n.dot(diagonal), 0.9) << v;
  }
}

TEST(GltfWriter, GltfTextOutputEmbedsTheBufferAndIsValid) {
  GltfWriteOptions options;
  options.binary = false;
  const std::string text = write_gltf_mesh(unit_cube(), nullptr, options);
  const json doc = json::parse(text);
  EXPECT_EQ(doc["buffers"][0]["uri"].get<std::string>().rfind("data:application/octet-stream;base64,", 0), 0u);
  expect_valid(text, "cube.gltf");
}

TEST(GltfWriter, OutputIsByteIdentical) {
  const PolyMesh cube = unit_cube();
  EXPECT_EQ(write_gltf_mesh(cube, nullptr, GltfWriteOptions{}), write_gltf_mesh(cube, nullptr, GltfWriteOptions{}));
}

TEST(GltfWriter, DrawingFrameMapsToYUp) {
  PolyMesh tri;
  tri.vertices = {Vec3(1, 2, 3), Vec3(2, 2, 3), Vec3(1, 3, 3)};
  tri.faces = {{0, 1, 2}};
  GltfWriteOptions options;
  options.from_drawing_frame = true;
  const Decoded d = decode_glb(write_gltf_mesh(tri, nullptr, options));
  const auto& prim = d.doc["meshes"][0]["primitives"][0];
  const auto pos = d.accessor<float>(prim["attributes"]["POSITION"]);
  EXPECT_EQ(pos[0], 1.0f);
  EXPECT_EQ(pos[1], -2.0f);
  EXPECT_EQ(pos[2], -3.0f);
  // Its drawing-frame normal (0, 0, 1) points away from the viewer; rotated, it is (0, 0, -1).
  const auto nrm = d.accessor<float>(prim["attributes"]["NORMAL"]);
  EXPECT_NEAR(nrm[0], 0.0, 1e-7);
  EXPECT_NEAR(nrm[1], 0.0, 1e-7);
  EXPECT_NEAR(nrm[2], -1.0, 1e-7);
}

TEST(GltfWriter, QuadSplitsAlongItsShorterDiagonal) {
  PolyMesh rhombus;  // long diagonal 0-2 (length 4), short 1-3 (length 2); CCW seen from +z
  rhombus.vertices = {Vec3(-2, 0, 0), Vec3(0, -1, 0), Vec3(2, 0, 0), Vec3(0, 1, 0)};
  rhombus.faces = {{0, 1, 2, 3}};
  const Decoded a = decode_glb(write_gltf_mesh(rhombus, nullptr, GltfWriteOptions{}));
  EXPECT_EQ(a.accessor<std::uint32_t>(a.doc["meshes"][0]["primitives"][0]["indices"]),
            (std::vector<std::uint32_t>{0, 1, 3, 1, 2, 3}));
  rhombus.faces = {{1, 2, 3, 0}};  // same quad, rotated: the short diagonal is now 0-2
  const Decoded b = decode_glb(write_gltf_mesh(rhombus, nullptr, GltfWriteOptions{}));
  EXPECT_EQ(b.accessor<std::uint32_t>(b.doc["meshes"][0]["primitives"][0]["indices"]),
            (std::vector<std::uint32_t>{1, 2, 3, 1, 3, 0}));
  PolyMesh hexagon;
  for (int k = 0; k < 6; ++k) hexagon.vertices.emplace_back(std::cos(k * M_PI / 3), std::sin(k * M_PI / 3), 0);
  hexagon.faces = {{0, 1, 2, 3, 4, 5}};
  const Decoded h = decode_glb(write_gltf_mesh(hexagon, nullptr, GltfWriteOptions{}));
  EXPECT_EQ(h.accessor<std::uint32_t>(h.doc["meshes"][0]["primitives"][0]["indices"]),
            (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5}));
}

TEST(GltfWriter, BadMeshesAreInvalidInput) {
  PolyMesh m = unit_cube();
  m.faces.push_back({0, 1});
  EXPECT_THROW(write_gltf_mesh(m, nullptr, GltfWriteOptions{}), InvalidInput);
  m = unit_cube();
  m.faces[2][1] = 8;
  EXPECT_THROW(write_gltf_mesh(m, nullptr, GltfWriteOptions{}), InvalidInput);
  m = unit_cube();
  m.vertices[3].x() = std::nan("");
  EXPECT_THROW(write_gltf_mesh(m, nullptr, GltfWriteOptions{}), InvalidInput);
  EXPECT_THROW(write_gltf_mesh(PolyMesh{}, nullptr, GltfWriteOptions{}), InvalidInput);
}

/// A tube of `rings` x `sides` quads along an L: up the y axis to (0, 1, 0), then along x to
/// (1, 1, 0); joint 0 at the origin, joint 1 at the bend; weights blend across the bend.
struct BentTube {
  PolyMesh mesh;
  std::vector<Vec2> uv;
  GltfSkinOutput skin;
  std::size_t quads = 0;
};

BentTube bent_tube(int rings = 9, int sides = 8, double radius = 0.1) {
  BentTube t;
  for (int r = 0; r < rings; ++r) {
    const double s = 2.0 * r / (rings - 1);  // arc parameter 0..2
    for (int k = 0; k < sides; ++k) {
      const double a = 2 * M_PI * k / sides;
      Vec3 p;
      if (s <= 1) p = Vec3(radius * std::cos(a), s, radius * std::sin(a));     // ring in xz-plane
      else p = Vec3(s, 1 + radius * std::cos(a), radius * std::sin(a));        // ring in yz-plane
      t.mesh.vertices.push_back(p);
      t.uv.emplace_back(static_cast<double>(k) / sides, s / 2);
      const double w1 = std::clamp((s - 0.75) / 0.5, 0.0, 1.0);
      t.skin.joints.emplace_back(0, 1, 0, 0);
      t.skin.weights.emplace_back(1 - w1, w1, 0, 0);
    }
  }
  for (int r = 0; r + 1 < rings; ++r)
    for (int k = 0; k < sides; ++k) {
      const int a = r * sides + k, b = r * sides + (k + 1) % sides;
      t.mesh.faces.push_back({a, b, b + sides, a + sides});
      ++t.quads;
    }
  t.skin.joint_names = {"root", "elbow"};
  t.skin.parents = {-1, 0};
  t.skin.bind_world = bind_world_from_positions({Vec3(0, 0, 0), Vec3(0, 1, 0)});
  return t;
}

TEST(GltfWriter, SkinnedTubeIsValidAndRoundTripsThroughTheReader) {
  const BentTube tube = bent_tube();
  GltfWriteOptions options;
  options.from_drawing_frame = true;
  options.uv = tube.uv;
  const std::string glb = write_gltf_mesh(tube.mesh, &tube.skin, options);
  expect_valid(glb, "tube.glb");

  const rig::Rig rig = read_rig_glb(glb, Limits{});
  ASSERT_EQ(rig.joints.size(), 2u);
  EXPECT_EQ(rig.joints[0].name, "root");
  EXPECT_EQ(rig.joints[1].name, "elbow");
  EXPECT_EQ(rig.joints[0].parent, -1);
  EXPECT_EQ(rig.joints[1].parent, 0);
  // The elbow at drawing (0, 1, 0) is at glTF (0, -1, 0).
  EXPECT_LT((rig.joints[1].rest.translation - Vec3(0, -1, 0)).norm(), 1e-12);
  for (int j = 0; j < 2; ++j) {
    const Eigen::Matrix4d world = j == 0 ? rig.joints[0].rest.matrix()
                                         : Eigen::Matrix4d(rig.joints[0].rest.matrix() * rig.joints[1].rest.matrix());
    EXPECT_LT((rig.inverse_bind[j] * world - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff(), 1e-6);
  }
  ASSERT_EQ(rig.meshes.size(), 1u);
  const auto& mesh = rig.meshes[0];
  EXPECT_EQ(mesh.triangles.size(), 2 * tube.quads);
  ASSERT_EQ(mesh.positions.size(), tube.mesh.vertices.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const Vec3 back(mesh.positions[v].x(), -mesh.positions[v].y(), -mesh.positions[v].z());  // inverse frame change
    EXPECT_LT((back - tube.mesh.vertices[v]).cwiseAbs().maxCoeff(), 1e-6) << v;
    const Eigen::Vector4d& w = tube.skin.weights[v];
    // Written largest first: compare as a map joint -> weight.
    double w0 = 0, w1 = 0;
    for (int k = 0; k < 4; ++k) (mesh.joints[v][k] == 0 ? w0 : w1) += mesh.weights[v][k];
    EXPECT_NEAR(w0, w[0], 1e-6);
    EXPECT_NEAR(w1, w[1], 1e-6);
  }
}

TEST(GltfWriter, SkinnedTubeAsGltfTextReadsLikeTheGlb) {
  const BentTube tube = bent_tube();
  GltfWriteOptions options;
  const rig::Rig from_glb = read_rig_glb(write_gltf_mesh(tube.mesh, &tube.skin, options), Limits{});
  options.binary = false;
  const std::string text = write_gltf_mesh(tube.mesh, &tube.skin, options);
  expect_valid(text, "tube.gltf");
  const rig::Rig from_text = read_rig_gltf_json(text, Limits{});
  EXPECT_EQ(from_text.meshes[0].positions, from_glb.meshes[0].positions);
  EXPECT_EQ(from_text.meshes[0].triangles, from_glb.meshes[0].triangles);
  EXPECT_EQ(from_text.inverse_bind, from_glb.inverse_bind);
}

TEST(GltfWriter, RotatedBindTransformsBecomeLocalTrs) {
  // Joint 1 rotated 90 degrees about z and placed at (1, 0, 0): its local TRS under joint 0
  // (at (0, 0, 0), unrotated) is exactly that.
  BentTube tube = bent_tube();
  Eigen::Matrix4d elbow = Eigen::Matrix4d::Identity();
  elbow.topLeftCorner<3, 3>() = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()).toRotationMatrix();
  elbow.topRightCorner<3, 1>() = Vec3(1, 0, 0);
  tube.skin.bind_world[1] = elbow;
  const std::string glb = write_gltf_mesh(tube.mesh, &tube.skin, GltfWriteOptions{});
  expect_valid(glb, "rotated.glb");
  const rig::Rig rig = read_rig_glb(glb, Limits{});
  EXPECT_LT((rig.joints[1].rest.matrix() - elbow).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((rig.inverse_bind[1] * elbow - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(GltfWriter, InconsistentSkinsAreInvalidInput) {
  BentTube tube = bent_tube();
  tube.skin.parents = {1, 0};  // a cycle
  EXPECT_THROW(write_gltf_mesh(tube.mesh, &tube.skin, GltfWriteOptions{}), InvalidInput);
  tube = bent_tube();
  tube.skin.weights.pop_back();
  EXPECT_THROW(write_gltf_mesh(tube.mesh, &tube.skin, GltfWriteOptions{}), InvalidInput);
  tube = bent_tube();
  tube.skin.weights[3] = Eigen::Vector4d::Zero();
  EXPECT_THROW(write_gltf_mesh(tube.mesh, &tube.skin, GltfWriteOptions{}), InvalidInput);
  tube = bent_tube();
  tube.skin.joints[32] = Eigen::Vector4i(0, 7, 0, 0);  // vertex 32 weighs both joints
  EXPECT_THROW(write_gltf_mesh(tube.mesh, &tube.skin, GltfWriteOptions{}), InvalidInput);
}

std::string rigged_simple() {
  return testing::shared_rig_bytes("RiggedSimple.glb");
}

TEST(GltfWriter, PosedRiggedSimpleIsValidAndCarriesThePose) {
  const std::string original = rigged_simple();
  const rig::Rig rest = read_rig_glb(original, Limits{});
  std::vector<rig::Transform> pose;
  for (const auto& j : rest.joints) pose.push_back(j.rest);
  pose[1].rotation = pose[1].rotation * Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Vec3::UnitX()));
  pose[0].translation += Vec3(0.25, 0, 0);
  const std::string posed = write_posed_rig(original, true, pose, GltfWriteOptions{});
  expect_valid(posed, "posed.glb");
  const rig::Rig back = read_rig_glb(posed, Limits{});
  ASSERT_EQ(back.joints.size(), 2u);
  for (int j = 0; j < 2; ++j)
    EXPECT_LT((back.joints[j].rest.matrix() - pose[j].matrix()).cwiseAbs().maxCoeff(), 1e-12) << j;
  // Everything else is intact: meshes, inverse binds, the non-joint ancestors, the BIN chunk.
  EXPECT_EQ(back.meshes[0].positions, rest.meshes[0].positions);
  EXPECT_EQ(back.meshes[0].triangles, rest.meshes[0].triangles);
  EXPECT_EQ(back.inverse_bind, rest.inverse_bind);
  EXPECT_EQ(back.joints[0].parent_world, rest.joints[0].parent_world);
  EXPECT_EQ(split_glb(posed).bin, split_glb(original).bin);
  const json before = json::parse(split_glb(original).json), after = json::parse(split_glb(posed).json);
  EXPECT_EQ(after["accessors"], before["accessors"]);
  EXPECT_EQ(after["animations"], before["animations"]);
  EXPECT_EQ(after["nodes"][0], before["nodes"][0]);
  EXPECT_EQ(after["nodes"][1], before["nodes"][1]);
}

TEST(GltfWriter, PosedRigAsGltfTextAndWrongJointCount) {
  const std::string original = rigged_simple();
  const rig::Rig rest = read_rig_glb(original, Limits{});
  std::vector<rig::Transform> pose{rest.joints[0].rest, rest.joints[1].rest};
  GltfWriteOptions text;
  text.binary = false;
  const std::string gltf = write_posed_rig(original, true, pose, text);
  expect_valid(gltf, "posed.gltf");
  const rig::Rig back = read_rig_gltf_json(gltf, Limits{});
  EXPECT_EQ(back.meshes[0].positions, rest.meshes[0].positions);
  // And from that glTF text back to GLB.
  const rig::Rig again = read_rig_glb(write_posed_rig(gltf, false, pose, GltfWriteOptions{}), Limits{});
  EXPECT_EQ(again.meshes[0].weights, rest.meshes[0].weights);
  pose.pop_back();
  EXPECT_THROW(write_posed_rig(original, true, pose, GltfWriteOptions{}), InvalidInput);
}


/// Per vertex, the sum of WEIGHTS_0 of every primitive of a GLB (float weights).
std::vector<double> weight_sums(const std::string& glb) {
  const GlbChunks chunks = split_glb(glb);
  const json doc = json::parse(chunks.json);
  std::vector<double> sums;
  for (const auto& mesh : doc["meshes"])
    for (const auto& prim : mesh["primitives"]) {
      if (!prim["attributes"].contains("WEIGHTS_0")) continue;
      const auto& a = doc["accessors"][prim["attributes"]["WEIGHTS_0"].get<int>()];
      const auto& view = doc["bufferViews"][a["bufferView"].get<int>()];
      const std::size_t stride = view.value("byteStride", 16);
      const std::size_t offset = view.value("byteOffset", 0) + a.value("byteOffset", 0);
      for (std::size_t v = 0; v < a["count"].get<std::size_t>(); ++v) {
        float w[4];
        std::memcpy(w, chunks.bin.data() + offset + v * stride, sizeof w);
        sums.push_back(double(w[0]) + w[1] + w[2] + w[3]);
      }
    }
  return sums;
}

// CesiumMan's, RiggedFigure's and RobotExpressive's own files carry weight sums from 0.34 to
// 1.09 (the validator reports 210, 31 and 752 errors); their posed rigs must pass.
TEST(GltfWriter, PosedRigsOfUnnormalizedFilesPassTheValidator) {
  for (const char* name : {"CesiumMan.glb", "RiggedFigure.glb", "RobotExpressive.glb"}) {
    SCOPED_TRACE(name);
    const std::string original = testing::shared_rig_bytes(name);
    const rig::Rig rest = read_rig_glb(original, Limits{});
    std::vector<rig::Transform> pose;
    for (const auto& j : rest.joints) pose.push_back(j.rest);
    pose.back().rotation = pose.back().rotation * Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Vec3::UnitZ()));
    const std::string posed = write_posed_rig(original, true, pose, GltfWriteOptions{});
    expect_valid(posed, "posed.glb");
    const std::vector<double> before = weight_sums(original), after = weight_sums(posed);
    ASSERT_EQ(before.size(), after.size());
    const double worst_before = *std::max_element(before.begin(), before.end(), [](double a, double b) {
      return std::abs(a - 1) < std::abs(b - 1);
    });
    EXPECT_GT(std::abs(worst_before - 1), 0.05);
    for (double s : after)
      if (s > 0) ASSERT_NEAR(s, 1.0, 1e-6);
    // The reader normalizes on read, so the rig it sees is the same one.
    const rig::Rig back = read_rig_glb(posed, Limits{});
    ASSERT_EQ(back.meshes.size(), rest.meshes.size());
    for (std::size_t m = 0; m < rest.meshes.size(); ++m)
      for (std::size_t v = 0; v < rest.meshes[m].weights.size(); ++v)
        ASSERT_LT((back.meshes[m].weights[v] - rest.meshes[m].weights[v]).cwiseAbs().maxCoeff(), 1e-6) << m << " " << v;
  }
}

// Normalized unsigned bytes over two sets: each vertex's weights are scaled to sum to 255
// exactly (the remainder on the largest); sums of 255 and of 0 are left as they are.
TEST(GltfWeights, NormalizedBytesOverTwoSetsSumToTheMaximum) {
  // Vertex 0: 100 + 50 | 50 = 200 -> 128 + 64 | 64 = 256 -> largest takes -1: 127, 64, 64.
  // Vertex 1: already 255. Vertex 2: all zero.
  const std::string set0 = std::string("\x64\x32\x00\x00" "\xff\x00\x00\x00" "\x00\x00\x00\x00", 12);
  const std::string set1 = std::string("\x32\x00\x00\x00" "\x00\x00\x00\x00" "\x00\x00\x00\x00", 12);
  nlohmann::ordered_json doc = nlohmann::ordered_json::parse(R"({
    "buffers": [{"byteLength": 24}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 12}, {"buffer": 0, "byteOffset": 12, "byteLength": 12}],
    "accessors": [
      {"bufferView": 0, "componentType": 5121, "normalized": true, "count": 3, "type": "VEC4", "min": [0,0,0,0], "max": [255,50,0,0]},
      {"bufferView": 1, "componentType": 5121, "normalized": true, "count": 3, "type": "VEC4"}],
    "meshes": [{"primitives": [{"attributes": {"WEIGHTS_0": 0, "WEIGHTS_1": 1}}]}]})");
  std::vector<std::string> buffers = buffer_bytes(doc, set0 + set1);
  ASSERT_EQ(buffers.size(), 1u);
  const std::vector<char> changed = normalize_joint_weights(doc, buffers);
  EXPECT_EQ(changed, std::vector<char>{1});
  const auto byte = [&](std::size_t i) { return static_cast<int>(static_cast<unsigned char>(buffers[0][i])); };
  EXPECT_EQ(byte(0) + byte(1) + byte(12), 255);
  EXPECT_EQ(byte(0), 127);
  EXPECT_EQ(byte(1), 64);
  EXPECT_EQ(byte(12), 64);
  EXPECT_EQ(byte(4), 255);
  for (int i = 8; i < 12; ++i) EXPECT_EQ(byte(i), 0);
  EXPECT_FALSE(doc["accessors"][0].contains("min"));
  // Already normalized: nothing changes.
  EXPECT_EQ(normalize_joint_weights(doc, buffers), std::vector<char>{0});
}

}  // namespace
}  // namespace sketchlift::api
