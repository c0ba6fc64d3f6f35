// tests/api/gltf_reader_test.cpp — read_rig_glb / read_rig_gltf_json on the shared rigs
// (ground truth from the files' own JSON) and on hostile or broken documents.
#include "api/gltf_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "api/errors.h"
#include "tests/api/rig_files.h"
#include "api/gltf_writer.h"
#include "core/rig/forward_kinematics.h"
#include "core/rig/skinning.h"

namespace sketchlift::api {
namespace {

using nlohmann::json;
using testing::read_file;

std::string rig_bytes(const std::string& name) { return testing::shared_rig_bytes(name + ".glb"); }

/// The GLB's JSON with its BIN chunk moved into buffers[0].uri as a data: URI.
json glb_to_gltf(const std::string& glb) {
  const GlbChunks chunks = split_glb(glb);
  json doc = json::parse(chunks.json);
  const std::size_t length = doc["buffers"][0]["byteLength"];
  doc["buffers"][0]["uri"] =
      "data:application/octet-stream;base64," + base64_encode(chunks.bin.substr(0, length));
  return doc;
}

/// World matrix of every joint in the bind pose: parent_world (roots) or the parent's world,
/// times the rest transform. Parents may follow their children in the list.
std::vector<Eigen::Matrix4d> bind_world(const rig::Rig& rig) {
  std::vector<Eigen::Matrix4d> world(rig.joints.size());
  std::vector<char> done(rig.joints.size(), 0);
  std::function<void(int)> visit = [&](int j) {
    if (done[j]) return;
    const auto& joint = rig.joints[j];
    Eigen::Matrix4d parent = joint.parent_world;
    if (joint.parent >= 0) {
      visit(joint.parent);
      parent = world[joint.parent];
    }
    world[j] = parent * joint.rest.matrix();
    done[j] = 1;
  };
  for (std::size_t j = 0; j < rig.joints.size(); ++j) visit(static_cast<int>(j));
  return world;
}

std::vector<int> parents_of(const rig::Rig& rig) {
  std::vector<int> p;
  for (const auto& j : rig.joints) p.push_back(j.parent);
  return p;
}

std::vector<int> child_counts(const rig::Rig& rig) {
  std::vector<int> c(rig.joints.size(), 0);
  for (const auto& j : rig.joints)
    if (j.parent >= 0) ++c[j.parent];
  return c;
}

/// Every vertex's weights are >= 0 and sum to 1; every joint index is in range.
void expect_valid_skin(const rig::Rig& rig) {
  const int nj = static_cast<int>(rig.joints.size());
  for (const auto& mesh : rig.meshes) {
    ASSERT_EQ(mesh.joints.size(), mesh.positions.size());
    ASSERT_EQ(mesh.weights.size(), mesh.positions.size());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      EXPECT_NEAR(mesh.weights[v].sum(), 1.0, 1e-6) << "vertex " << v;
      EXPECT_GE(mesh.weights[v].minCoeff(), 0.0);
      EXPECT_GE(mesh.joints[v].minCoeff(), 0);
      EXPECT_LT(mesh.joints[v].maxCoeff(), nj);
    }
    for (const auto& t : mesh.triangles) {
      EXPECT_GE(t.minCoeff(), 0);
      EXPECT_LT(t.maxCoeff(), static_cast<int>(mesh.positions.size()));
    }
  }
}

std::size_t triangle_count(const rig::Rig& rig) {
  std::size_t n = 0;
  for (const auto& m : rig.meshes) n += m.triangles.size();
  return n;
}

std::size_t vertex_count(const rig::Rig& rig) {
  std::size_t n = 0;
  for (const auto& m : rig.meshes) n += m.positions.size();
  return n;
}

/// Expects `f` to throw E at `pointer`, with `fragment` in the message.
template <typename E>
void expect_error(const std::function<void()>& f, const std::string& pointer, const std::string& fragment) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one at " << pointer;
  } catch (const E& e) {
    ASSERT_FALSE(e.where().empty());
    EXPECT_EQ(e.where()[0].pointer, pointer);
    EXPECT_THAT(e.what(), ::testing::HasSubstr(fragment));
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
  }
}

// The skeleton's ground truth below is computed from each file's node tree independently
// (nearest ancestor in skins[0].joints), not from this reader.

TEST(GltfReader, RiggedSimpleHasTwoJointsAndNinetySixVertices) {
  const rig::Rig rig = read_rig_glb(rig_bytes("RiggedSimple"), Limits{});
  ASSERT_EQ(rig.joints.size(), 2u);
  EXPECT_EQ(parents_of(rig), (std::vector<int>{-1, 0}));
  EXPECT_EQ(rig.joints[0].name, "joint_0");  // unnamed nodes get structural names
  EXPECT_EQ(rig.joints[1].name, "joint_1");
  EXPECT_EQ(rig.joints[0].node, 2);
  EXPECT_EQ(rig.joints[1].node, 3);
  ASSERT_EQ(rig.meshes.size(), 1u);
  EXPECT_EQ(vertex_count(rig), 96u);
  EXPECT_EQ(triangle_count(rig), 188u);
  expect_valid_skin(rig);
  // The root joint sits under node 4 (identity) under node 0 (Z-up -> Y-up matrix).
  Eigen::Matrix4d root = Eigen::Matrix4d::Identity();
  root.topLeftCorner<3, 3>() << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  EXPECT_LT((rig.joints[0].parent_world - root).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_TRUE(rig.joints[1].parent_world.isIdentity(0));
}

TEST(GltfReader, BindWorldTimesInverseBindIsTheSceneRootMatrix) {
  // Skinning maps a mesh vertex v to sum_j w_j * world_j * inverse_bind_j * v. These files'
  // inverse bind matrices invert the joint transforms *below* the scene root (node 0, whose
  // matrix turns Z-up into Y-up), so in the bind pose world_j * inverse_bind_j must be that
  // root matrix for every joint — a check of the hierarchy walk and of parent_world. In the
  // skeleton's own frame (parent_world removed) inverse_bind_j * world_j is the identity.
  Eigen::Matrix4d z_up_to_y_up = Eigen::Matrix4d::Identity();
  z_up_to_y_up.topLeftCorner<3, 3>() << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  for (const char* name : {"RiggedSimple", "RiggedFigure"}) {
    const rig::Rig rig = read_rig_glb(rig_bytes(name), Limits{});
    const auto world = bind_world(rig);
    int root = 0;
    while (rig.joints[root].parent >= 0) ++root;
    const Eigen::Matrix4d to_skeleton = rig.joints[root].parent_world.inverse();
    for (std::size_t j = 0; j < rig.joints.size(); ++j) {
      const Eigen::Matrix4d bind = world[j] * rig.inverse_bind[j];
      EXPECT_LT((bind - z_up_to_y_up).cwiseAbs().maxCoeff(), 1e-4) << name << " joint " << j << "\n" << bind;
      const Eigen::Matrix4d product = rig.inverse_bind[j] * to_skeleton * world[j];
      EXPECT_LT((product - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff(), 1e-4)
          << name << " joint " << j << "\n" << product;
    }
  }
}

TEST(GltfReader, RiggedFigureIsOneTreeOfNineteenJoints) {
  const rig::Rig rig = read_rig_glb(rig_bytes("RiggedFigure"), Limits{});
  ASSERT_EQ(rig.joints.size(), 19u);
  const std::vector<int> parents{-1, 0, 1, 2, 3, 2, 2, 5, 6, 7, 8, 0, 0, 11, 12, 13, 14, 15, 16};
  EXPECT_EQ(parents_of(rig), parents);
  EXPECT_EQ(std::count(parents.begin(), parents.end(), -1), 1);
  EXPECT_EQ(child_counts(rig), (std::vector<int>{3, 1, 3, 1, 0, 1, 1, 1, 1, 0, 0, 1, 1, 1, 1, 1, 1, 0, 0}));
  EXPECT_EQ(vertex_count(rig), 370u);
  EXPECT_EQ(triangle_count(rig), 256u);
  expect_valid_skin(rig);
}

TEST(GltfReader, CesiumManSharesRiggedFiguresSkeleton) {
  const rig::Rig man = read_rig_glb(rig_bytes("CesiumMan"), Limits{});
  const rig::Rig figure = read_rig_glb(rig_bytes("RiggedFigure"), Limits{});
  ASSERT_EQ(man.joints.size(), 19u);
  EXPECT_EQ(parents_of(man), parents_of(figure));
  EXPECT_EQ(vertex_count(man), 3273u);
  EXPECT_EQ(triangle_count(man), 4672u);
  expect_valid_skin(man);  // the file's own weights do not sum to 1: renormalised
}

TEST(GltfReader, RobotExpressiveHasFortyThreeNamedJoints) {
  const rig::Rig rig = read_rig_glb(rig_bytes("RobotExpressive"), Limits{});
  ASSERT_EQ(rig.joints.size(), 43u);
  EXPECT_EQ(rig.joints[0].name, "Bone");
  EXPECT_EQ(rig.joints[1].name, "Foot.L");
  EXPECT_EQ(rig.joints[7].name, "Head");
  for (const auto& j : rig.joints) EXPECT_EQ(j.name.rfind("joint_", 0), std::string::npos) << j.name;
  EXPECT_EQ(child_counts(rig)[0], 5);
  EXPECT_EQ(child_counts(rig)[10], 4);
  EXPECT_EQ(parents_of(rig)[36], 2);
  // skins[0] skins mesh 12 (node "Hand.R"), skins[1] (same joints and inverse binds) mesh 13
  // ("Hand.L"): two primitives each; the 12 meshes parented to joint nodes (15 primitives)
  // are bound rigidly, weight 1 to that joint.
  ASSERT_EQ(rig.meshes.size(), 19u);
  EXPECT_EQ(vertex_count(rig), 7214u);
  expect_valid_skin(rig);
  for (std::size_t m = 4; m < rig.meshes.size(); ++m)
    for (std::size_t v = 0; v < rig.meshes[m].weights.size(); ++v)
      ASSERT_EQ(rig.meshes[m].weights[v], Eigen::Vector4d(1, 0, 0, 0)) << m;
  EXPECT_EQ(rig.meshes[4].joints[0][0], 1);  // mesh 0 "Foot.L" under joint node "Foot.L"
  // Skinned in the bind pose, the whole body spans the box of the file's own node transforms
  // (computed independently from the glTF JSON).
  const TriangleMesh bind = rig::skin_rig(rig, rig::bind_world_transforms(rig));
  Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
  for (const Vec3& p : bind.vertices) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  EXPECT_LT((lo - Vec3(-1.52069, -0.02030, -1.26915)).norm(), 1e-4);
  EXPECT_LT((hi - Vec3(1.57876, 4.44092, 1.41604)).norm(), 1e-4);
  int roots = 0;
  for (const auto& j : rig.joints) roots += j.parent < 0;
  EXPECT_EQ(roots, 1);
}

TEST(GltfReader, GltfWithDataUrisReadsLikeTheGlb) {
  for (const char* name : {"RiggedSimple", "RiggedFigure", "RobotExpressive"}) {
    const std::string glb = rig_bytes(name);
    const rig::Rig a = read_rig_glb(glb, Limits{});
    const rig::Rig b = read_rig_gltf_json(glb_to_gltf(glb).dump(), Limits{});
    ASSERT_EQ(a.joints.size(), b.joints.size());
    for (std::size_t j = 0; j < a.joints.size(); ++j) {
      EXPECT_EQ(a.joints[j].name, b.joints[j].name);
      EXPECT_EQ(a.joints[j].parent, b.joints[j].parent);
      EXPECT_EQ(a.joints[j].rest.matrix(), b.joints[j].rest.matrix());
      EXPECT_EQ(a.joints[j].parent_world, b.joints[j].parent_world);
      EXPECT_EQ(a.inverse_bind[j], b.inverse_bind[j]);
    }
    ASSERT_EQ(a.meshes.size(), b.meshes.size());
    for (std::size_t m = 0; m < a.meshes.size(); ++m) {
      EXPECT_EQ(a.meshes[m].positions, b.meshes[m].positions);
      EXPECT_EQ(a.meshes[m].triangles, b.meshes[m].triangles);
      EXPECT_EQ(a.meshes[m].joints, b.meshes[m].joints);
      EXPECT_EQ(a.meshes[m].weights, b.meshes[m].weights);
    }
  }
}

// ----- hostile and broken input -------------------------------------------------------------

TEST(GltfReader, BufferUriThatIsAFileOrUrlIsRejected) {
  const json base = glb_to_gltf(rig_bytes("RiggedSimple"));
  for (const char* uri : {"file:///etc/passwd", "model.bin", "http://x", "/etc/passwd", "DATA:x"}) {
    json doc = base;
    doc["buffers"][0]["uri"] = uri;
    expect_error<InvalidInput>([&] { read_rig_gltf_json(doc.dump(), Limits{}); },
                               "/rig/gltf/buffers/0/uri", "may not reference a file or URL");
  }
  json doc = base;
  doc["buffers"][0]["uri"] = "data:text/plain;base64,AAAA";
  expect_error<InvalidInput>([&] { read_rig_gltf_json(doc.dump(), Limits{}); },
                             "/rig/gltf/buffers/0/uri", "unsupported data: URI");
}

TEST(GltfReader, ImageUriThatIsAFileIsRejectedAlsoInsideAGlb) {
  json doc = glb_to_gltf(rig_bytes("RiggedSimple"));
  doc["images"] = json::array({{{"uri", "texture.png"}}});
  expect_error<InvalidInput>([&] { read_rig_gltf_json(doc.dump(), Limits{}); },
                             "/rig/gltf/images/0/uri", "file or URL");
  // The same inside a GLB: pointer at the base64 field, glTF path in the message.
  const std::string original = rig_bytes("RiggedSimple");
  const GlbChunks chunks = split_glb(original);
  json inner = json::parse(chunks.json);
  inner["images"] = json::array({{{"uri", "/etc/passwd"}}});
  const std::string glb = make_glb(inner.dump(), chunks.bin);
  expect_error<InvalidInput>([&] { read_rig_glb(glb, Limits{}); }, "/rig/glb_base64",
                             "/images/0/uri");
}

TEST(GltfReader, GarbageIsAParseError) {
  expect_error<ParseError>([] { read_rig_glb("this is not a glb at all", Limits{}); },
                           "/rig/glb_base64", "not a GLB");
  expect_error<ParseError>([] { read_rig_glb(std::string("glTF\x02\0\0\0\xff\xff\0\0", 12), Limits{}); },
                           "/rig/glb_base64", "not a GLB");
  expect_error<ParseError>([] { read_rig_gltf_json("{\"asset\": {\"version\": ", Limits{}); },
                           "/rig/gltf", "syntax error");
  // A GLB whose JSON chunk is not JSON.
  expect_error<ParseError>([] { read_rig_glb(make_glb("{{{{", ""), Limits{}); }, "/rig/glb_base64",
                           "syntax error");
}

TEST(GltfReader, MeshWithoutSkinIsARigWithoutASkin) {
  PolyMesh tri;
  tri.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  tri.faces = {{0, 1, 2}};
  const std::string glb = write_gltf_mesh(tri, nullptr, GltfWriteOptions{});
  expect_error<InvalidInput>([&] { read_rig_glb(glb, Limits{}); }, "/rig/glb_base64", "a rig without a skin");
  // A skin that no mesh node uses.
  json doc = glb_to_gltf(rig_bytes("RiggedSimple"));
  doc["nodes"][1].erase("skin");
  expect_error<InvalidInput>([&] { read_rig_gltf_json(doc.dump(), Limits{}); }, "/rig/gltf/skins/0",
                             "a rig without a skin");
}

TEST(GltfReader, CountsOverLimitsAreTooLarge) {
  const std::string glb = rig_bytes("RiggedFigure");
  Limits joints;
  joints.max_joints = 18;
  expect_error<TooLarge>([&] { read_rig_glb(glb, joints); }, "/rig/glb_base64", "19 joints");
  Limits triangles;
  triangles.max_triangles = 255;
  expect_error<TooLarge>([&] { read_rig_glb(glb, triangles); }, "/rig/glb_base64", "255 triangles");
  triangles.max_triangles = 256;
  EXPECT_EQ(triangle_count(read_rig_glb(glb, triangles)), 256u);
}

TEST(GltfReader, NonFinitePositionIsInvalid) {
  std::string glb = rig_bytes("RiggedSimple");
  const GlbChunks chunks = split_glb(glb);
  const json doc = json::parse(chunks.json);
  const int accessor = doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"];
  const auto& a = doc["accessors"][accessor];
  const std::size_t offset = doc["bufferViews"][a["bufferView"].get<int>()]["byteOffset"].get<std::size_t>() +
                             a.value("byteOffset", std::size_t{0});
  const std::size_t bin_start = static_cast<std::size_t>(chunks.bin.data() - glb.data());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(glb.data() + bin_start + offset + 4 * 7, &nan, 4);  // vertex 2, y
  expect_error<InvalidInput>([&] { read_rig_glb(glb, Limits{}); }, "/rig/glb_base64", "NaN or Inf");
  // Same through the JSON form: the pointer names the accessor.
  expect_error<InvalidInput>([&] { read_rig_gltf_json(glb_to_gltf(glb).dump(), Limits{}); },
                             "/rig/gltf/accessors/" + std::to_string(accessor), "NaN or Inf");
}

TEST(GltfReader, OnlyTrianglesModeIsSupported) {
  json doc = glb_to_gltf(rig_bytes("RiggedSimple"));
  doc["meshes"][0]["primitives"][0]["mode"] = 5;  // TRIANGLE_STRIP
  expect_error<InvalidInput>([&] { read_rig_gltf_json(doc.dump(), Limits{}); },
                             "/rig/gltf/meshes/0/primitives/0/mode", "only TRIANGLES");
}

TEST(GltfReader, NodeCycleIsRejected) {
  json doc = glb_to_gltf(rig_bytes("RiggedSimple"));
  doc["nodes"][4]["children"] = json::array();  // detach joint 0's chain
  doc["nodes"][3]["children"] = json::array({2});  // 2 -> 3 -> 2
  expect_error<InvalidInput>([&] { read_rig_gltf_json(doc.dump(), Limits{}); }, "/rig/gltf/nodes/2",
                             "cycle");
  json two_parents = glb_to_gltf(rig_bytes("RiggedSimple"));
  two_parents["nodes"][0]["children"].push_back(3);
  expect_error<InvalidInput>([&] { read_rig_gltf_json(two_parents.dump(), Limits{}); },
                             "/rig/gltf/nodes/2/children/0", "two parents");
}

TEST(GltfReader, OutOfRangeReferencesAreInvalid) {
  json doc = glb_to_gltf(rig_bytes("RiggedSimple"));
  doc["skins"][0]["joints"][1] = 99;
  expect_error<InvalidInput>([&] { read_rig_gltf_json(doc.dump(), Limits{}); }, "/rig/gltf/skins/0/joints/1",
                             "does not exist");
  json view = glb_to_gltf(rig_bytes("RiggedSimple"));
  const int accessor = view["meshes"][0]["primitives"][0]["attributes"]["POSITION"];
  view["accessors"][accessor]["byteOffset"] = 6000;
  expect_error<InvalidInput>([&] { read_rig_gltf_json(view.dump(), Limits{}); },
                             "/rig/gltf/accessors/" + std::to_string(accessor), "past the end");
}

TEST(GltfReader, AttributeCountMismatchIsInvalid) {
  json doc = glb_to_gltf(rig_bytes("RiggedSimple"));
  const int accessor = doc["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"];
  doc["accessors"][accessor]["count"] = 95;
  expect_error<InvalidInput>([&] { read_rig_gltf_json(doc.dump(), Limits{}); },
                             "/rig/gltf/accessors/" + std::to_string(accessor) + "/count",
                             "differs from the POSITION count 96");
}

TEST(GltfReader, GeometryCompressionExtensionsAreUnsupported) {
  json doc = glb_to_gltf(rig_bytes("RiggedSimple"));
  doc["extensionsUsed"] = {"KHR_materials_unlit", "KHR_draco_mesh_compression"};
  doc["extensionsRequired"] = {"KHR_materials_unlit", "KHR_draco_mesh_compression"};
  expect_error<InvalidInput>([&] { read_rig_gltf_json(doc.dump(), Limits{}); }, "/rig/gltf/extensionsRequired/1",
                             "KHR_draco_mesh_compression is not supported");
  doc["extensionsRequired"] = {"KHR_materials_unlit"};
  EXPECT_EQ(read_rig_gltf_json(doc.dump(), Limits{}).joints.size(), 2u);
}

TEST(GltfReader, NulPaddedJsonChunkIsAccepted) {
  const std::string original = rig_bytes("RiggedSimple");
  const GlbChunks chunks = split_glb(original);
  const std::string glb = make_glb(std::string(chunks.json) + std::string(3, '\0'), chunks.bin);
  EXPECT_EQ(read_rig_glb(glb, Limits{}).meshes[0].positions,
            read_rig_glb(original, Limits{}).meshes[0].positions);
}

// A second buffer holding extra data, appended as a data: URI; returns its bufferView index.
int add_view(json& doc, const std::string& bytes) {
  doc["buffers"].push_back({{"byteLength", bytes.size()},
                            {"uri", "data:application/octet-stream;base64," + base64_encode(bytes)}});
  doc["bufferViews"].push_back({{"buffer", doc["buffers"].size() - 1}, {"byteLength", bytes.size()}});
  return static_cast<int>(doc["bufferViews"].size()) - 1;
}

TEST(GltfReader, SparseAccessorSubstitutesValues) {
  const std::string glb = rig_bytes("RiggedSimple");
  const rig::Rig plain = read_rig_glb(glb, Limits{});
  json doc = glb_to_gltf(glb);
  const int accessor = doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"];
  const std::uint16_t indices[2] = {5, 90};
  const float values[6] = {1, 2, 3, -4, -5, -6};
  const int iv = add_view(doc, std::string(reinterpret_cast<const char*>(indices), sizeof indices));
  const int vv = add_view(doc, std::string(reinterpret_cast<const char*>(values), sizeof values));
  doc["accessors"][accessor]["sparse"] = {{"count", 2},
                                          {"indices", {{"bufferView", iv}, {"componentType", 5123}}},
                                          {"values", {{"bufferView", vv}}}};
  const rig::Rig sparse = read_rig_gltf_json(doc.dump(), Limits{});
  const auto& p = sparse.meshes[0].positions;
  EXPECT_EQ(p[5], Vec3(1, 2, 3));
  EXPECT_EQ(p[90], Vec3(-4, -5, -6));
  for (std::size_t v = 0; v < p.size(); ++v)
    if (v != 5 && v != 90) EXPECT_EQ(p[v], plain.meshes[0].positions[v]) << v;
}

TEST(GltfReader, ByteStrideIsHonoured) {
  const std::string glb = rig_bytes("RiggedSimple");
  const rig::Rig plain = read_rig_glb(glb, Limits{});
  json doc = glb_to_gltf(glb);
  const int accessor = doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"];
  // Interleave: 3 position floats then 2 padding floats (stride 20), starting 8 bytes in.
  std::string bytes(8, '\x7f');
  for (const Vec3& v : plain.meshes[0].positions) {
    const float f[5] = {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z()), 1e30f, -1e30f};
    bytes.append(reinterpret_cast<const char*>(f), sizeof f);
  }
  const int view = add_view(doc, bytes);
  doc["bufferViews"][view]["byteStride"] = 20;
  doc["accessors"][accessor]["bufferView"] = view;
  doc["accessors"][accessor]["byteOffset"] = 8;
  const rig::Rig strided = read_rig_gltf_json(doc.dump(), Limits{});
  EXPECT_EQ(strided.meshes[0].positions, plain.meshes[0].positions);
}

TEST(GltfReader, NonIndexedPrimitiveUsesConsecutiveVertices) {
  json doc = glb_to_gltf(rig_bytes("RiggedSimple"));
  doc["meshes"][0]["primitives"][0].erase("indices");
  const rig::Rig rig = read_rig_gltf_json(doc.dump(), Limits{});
  ASSERT_EQ(rig.meshes[0].triangles.size(), 32u);  // 96 vertices
  EXPECT_EQ(rig.meshes[0].triangles[7], Eigen::Vector3i(21, 22, 23));
}

TEST(GltfReader, MatrixNodeIsDecomposed) {
  // Joint 1 of RiggedSimple given as a matrix instead of TRS reads back the same rest pose.
  const std::string glb = rig_bytes("RiggedSimple");
  const rig::Rig plain = read_rig_glb(glb, Limits{});
  json doc = glb_to_gltf(glb);
  const Eigen::Matrix4d m = plain.joints[1].rest.matrix();
  doc["nodes"][3].erase("translation");
  doc["nodes"][3].erase("rotation");
  doc["nodes"][3].erase("scale");
  doc["nodes"][3]["matrix"] = std::vector<double>(m.data(), m.data() + 16);
  const rig::Rig rig = read_rig_gltf_json(doc.dump(), Limits{});
  EXPECT_LT((rig.joints[1].rest.matrix() - m).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((rig.joints[1].rest.translation - plain.joints[1].rest.translation).norm(), 1e-12);
  // A sheared matrix is not a TRS.
  doc["nodes"][3]["matrix"] = {1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  expect_error<InvalidInput>([&] { read_rig_gltf_json(doc.dump(), Limits{}); }, "/rig/gltf/nodes/3/matrix",
                             "shear");
}

TEST(GltfReader, JointIndexOutOfRangeIsInvalid) {
  std::string glb = rig_bytes("RiggedSimple");
  const GlbChunks chunks = split_glb(glb);
  const json doc = json::parse(chunks.json);
  const int accessor = doc["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"];
  const auto& a = doc["accessors"][accessor];
  const std::size_t offset = doc["bufferViews"][a["bufferView"].get<int>()]["byteOffset"].get<std::size_t>();
  const std::size_t bin_start = static_cast<std::size_t>(chunks.bin.data() - glb.data());
  const std::uint16_t bad = 2;  // the skin has joints 0 and 1
  std::memcpy(glb.data() + bin_start + offset, &bad, 2);
  expect_error<InvalidInput>([&] { read_rig_glb(glb, Limits{}); }, "/rig/glb_base64", "names joint 2");
}

}  // namespace
}  // namespace sketchlift::api

namespace sketchlift::api {
namespace {

// Bad input must never crash or escape as anything but a typed error: flip bytes of the
// GLB (header, JSON and BIN) and of the glTF JSON text with a fixed seed.
TEST(GltfReader, MutatedInputOnlyEverRaisesTypedErrors) {
  const std::string glb = rig_bytes("RiggedSimple");
  const std::string text = glb_to_gltf(glb).dump();
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  const auto next = [&] {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return state;
  };
  int read = 0, rejected = 0;
  for (int round = 0; round < 400; ++round) {
    const bool binary = round % 2 == 0;
    std::string bytes = binary ? glb : text;
    const int flips = 1 + static_cast<int>(next() % 4);
    for (int k = 0; k < flips; ++k) {
      const std::size_t at = next() % bytes.size();
      bytes[at] = binary ? static_cast<char>(next() & 0xFF) : "0123456789{}[],:\"-e."[next() % 20];
    }
    try {
      const rig::Rig rig = binary ? read_rig_glb(bytes, Limits{}) : read_rig_gltf_json(bytes, Limits{});
      expect_valid_skin(rig);
      ++read;
    } catch (const sketchlift::Error&) {
      ++rejected;
    }
  }
  EXPECT_EQ(read + rejected, 400);
  EXPECT_GT(rejected, 0);
}

}  // namespace
}  // namespace sketchlift::api
