// api/gltf_writer.cpp — deterministic glTF 2.0 encoder (nlohmann JSON + our own GLB packing).
#include "api/gltf_writer.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <string_view>
#include <utility>
#include <vector>

#include "api/gltf_constants.h"
#include "api/gltf_reader.h"
#include "api/gltf_weights.h"
#include "api/request_context.h"
#include "core/errors.h"

namespace sketchlift::api {
namespace {

using Json = nlohmann::json;

using gltf::at;
using gltf::kArrayBuffer;
using gltf::kElementArrayBuffer;
using gltf::kFloat;
using gltf::kUnsignedInt;
using gltf::kUnsignedShort;

void append_u32(std::string& out, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((v >> (8 * k)) & 0xFF));
}

template <typename T>
void append_raw(std::string& out, T v) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &v, sizeof(T));  // little-endian host (x86-64, aarch64)
  out.append(bytes, sizeof(T));
}

/// Binary buffer under construction plus the bufferViews/accessors that describe it.
class BufferBuilder {
 public:
  /// Appends `bytes` as a new bufferView (4-byte aligned) and returns its index.
  int add_view(const std::string& bytes, int target) {
    while (bin_.size() % 4 != 0) bin_.push_back('\0');
    Json view = {{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", bytes.size()}};
    if (target != 0) view["target"] = target;
    bin_ += bytes;
    views_.push_back(std::move(view));
    return static_cast<int>(views_.size()) - 1;
  }
  int add_accessor(Json accessor) {
    accessors_.push_back(std::move(accessor));
    return static_cast<int>(accessors_.size()) - 1;
  }
  /// A float accessor of `count` elements of `type` with `components` floats each.
  int add_floats(const std::vector<float>& values, int components, const char* type, int target,
                 bool with_bounds) {
    std::string bytes;
    bytes.reserve(values.size() * 4);
    for (float v : values) append_raw(bytes, v);
    const std::size_t count = values.size() / components;
    Json accessor = {{"bufferView", add_view(bytes, target)}, {"componentType", kFloat},
                     {"count", count}, {"type", type}};
    if (with_bounds) {
      std::vector<double> lo(components, std::numeric_limits<double>::infinity());
      std::vector<double> hi(components, -std::numeric_limits<double>::infinity());
      for (std::size_t i = 0; i < count; ++i)
        for (int c = 0; c < components; ++c) {
          lo[c] = std::min(lo[c], static_cast<double>(values[i * components + c]));
          hi[c] = std::max(hi[c], static_cast<double>(values[i * components + c]));
        }
      accessor["min"] = lo;
      accessor["max"] = hi;
    }
    return add_accessor(std::move(accessor));
  }
  void finish(Json& doc, bool binary) {
    while (bin_.size() % 4 != 0) bin_.push_back('\0');
    Json buffer = {{"byteLength", bin_.size()}};
    if (!binary) buffer["uri"] = "data:application/octet-stream;base64," + base64_encode(bin_);
    doc["buffers"] = Json::array({buffer});
    doc["bufferViews"] = views_;
    doc["accessors"] = accessors_;
  }
  const std::string& bin() const { return bin_; }

 private:
  std::string bin_;
  Json views_ = Json::array();
  Json accessors_ = Json::array();
};

/// Triangles of `mesh`: quads along the shorter diagonal (0-2 on a tie), n-gons fanned.
std::vector<std::array<int, 3>> triangulate(const PolyMesh& mesh) {
  const int nv = static_cast<int>(mesh.vertices.size());
  std::vector<std::array<int, 3>> out;
  out.reserve(mesh.faces.size() * 2);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& face = mesh.faces[f];
    const std::string path = at("/mesh/faces", f);
    if (face.size() < 3) throw InvalidInput(path, "a face needs at least 3 vertices");
    for (std::size_t k = 0; k < face.size(); ++k)
      if (face[k] < 0 || face[k] >= nv)
        throw InvalidInput(at(path, k), "vertex " + std::to_string(face[k]) + " does not exist");
    if (face.size() == 4) {
      const auto& v = mesh.vertices;
      const double d02 = (v[face[0]] - v[face[2]]).squaredNorm();
      const double d13 = (v[face[1]] - v[face[3]]).squaredNorm();
      if (d02 <= d13) {
        out.push_back({face[0], face[1], face[2]});
        out.push_back({face[0], face[2], face[3]});
      } else {
        out.push_back({face[0], face[1], face[3]});
        out.push_back({face[1], face[2], face[3]});
      }
    } else {
      for (std::size_t k = 1; k + 1 < face.size(); ++k) out.push_back({face[0], face[k], face[k + 1]});
    }
  }
  return out;
}

/// The frame change of API.md, as a 4x4 (a rotation by pi about x).
Eigen::Matrix4d frame_matrix(bool from_drawing_frame) {
  Eigen::Matrix4d f = Eigen::Matrix4d::Identity();
  if (from_drawing_frame) f.diagonal() << 1, -1, -1, 1;
  return f;
}

/// Inverse of an affine matrix with an exact (0 0 0 1) last row.
Eigen::Matrix4d affine_inverse(const Eigen::Matrix4d& m) {
  Eigen::Matrix4d inv = Eigen::Matrix4d::Identity();
  const Eigen::Matrix3d a = m.topLeftCorner<3, 3>().inverse();
  inv.topLeftCorner<3, 3>() = a;
  inv.topRightCorner<3, 1>() = -a * m.topRightCorner<3, 1>();
  return inv;
}

Json trs_json(const rig::Transform& t) {
  const Eigen::Quaterniond q = t.rotation.normalized();
  return {{"translation", {t.translation.x(), t.translation.y(), t.translation.z()}},
          {"rotation", {q.x(), q.y(), q.z(), q.w()}},
          {"scale", {t.scale.x(), t.scale.y(), t.scale.z()}}};
}

/// Checks the parent array is a forest over n joints.
void check_forest(const std::vector<int>& parents) {
  const int n = static_cast<int>(parents.size());
  for (int i = 0; i < n; ++i) {
    if (parents[i] < -1 || parents[i] >= n || parents[i] == i)
      throw InvalidInput(at("/skin/parents", i), "parent " + std::to_string(parents[i]) + " does not exist");
    int v = parents[i];
    for (int steps = 0; v >= 0; ++steps, v = parents[v])
      if (steps > n) throw InvalidInput(at("/skin/parents", i), "the joint parents form a cycle");
  }
}

/// Adds the skin: joint nodes (after the mesh node and the "armature" node), the
/// inverse bind matrices, JOINTS_0 and WEIGHTS_0. Returns the attributes to add.
Json add_skin(const GltfSkinOutput& skin, std::size_t vertex_count, const Eigen::Matrix4d& frame,
              BufferBuilder& buffers, Json& nodes, Json& doc) {
  const std::size_t nj = skin.joint_names.size();
  if (nj == 0) throw InvalidInput("/skin/joints", "a skin needs at least one joint");
  if (nj > 65535) throw InvalidInput("/skin/joints", "more than 65535 joints");
  if (skin.parents.size() != nj || skin.bind_world.size() != nj)
    throw InvalidInput("/skin", "joint_names, parents and bind_world differ in size");
  if (skin.joints.size() != vertex_count || skin.weights.size() != vertex_count)
    throw InvalidInput("/skin", "joints/weights must have one entry per mesh vertex");
  check_forest(skin.parents);

  std::vector<Eigen::Matrix4d> world(nj);
  for (std::size_t j = 0; j < nj; ++j) {
    if (!skin.bind_world[j].allFinite()) throw InvalidInput(at("/skin/bind_world", j), "NaN or Inf");
    world[j] = frame * skin.bind_world[j] * frame;  // frame is its own inverse
  }
  const int first_joint_node = 2;
  Json armature = {{"name", "armature"}, {"children", Json::array()}};
  std::vector<Json> joint_nodes(nj);
  for (std::size_t j = 0; j < nj; ++j) {
    const int p = skin.parents[j];
    const Eigen::Matrix4d local = p < 0 ? world[j] : affine_inverse(world[p]) * world[j];
    const rig::Transform t = decompose_transform(local, at("/skin/bind_world", j));
    joint_nodes[j] = trs_json(t);
    joint_nodes[j]["name"] = skin.joint_names[j];
    if (p < 0) armature["children"].push_back(first_joint_node + static_cast<int>(j));
  }
  for (std::size_t j = 0; j < nj; ++j)
    if (skin.parents[j] >= 0) {
      auto& parent = joint_nodes[skin.parents[j]];
      if (!parent.contains("children")) parent["children"] = Json::array();
      parent["children"].push_back(first_joint_node + static_cast<int>(j));
    }
  nodes.push_back(std::move(armature));
  for (auto& n : joint_nodes) nodes.push_back(std::move(n));

  std::vector<float> ibm;
  ibm.reserve(16 * nj);
  for (std::size_t j = 0; j < nj; ++j) {
    const Eigen::Matrix4d inv = affine_inverse(world[j]);
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) ibm.push_back(static_cast<float>(inv(r, c)));
  }
  Json joints_list = Json::array();
  for (std::size_t j = 0; j < nj; ++j) joints_list.push_back(first_joint_node + static_cast<int>(j));
  doc["skins"] = Json::array({{{"joints", joints_list}, {"skeleton", 1},
                               {"inverseBindMatrices", buffers.add_floats(ibm, 16, "MAT4", 0, false)}}});

  // Influences: merge repeated joints, largest first, renormalised so the float sum is 1.
  std::string joint_bytes;
  std::vector<float> weights;
  weights.reserve(4 * vertex_count);
  for (std::size_t v = 0; v < vertex_count; ++v) {
    std::vector<std::pair<int, double>> list;
    for (int k = 0; k < 4; ++k) {
      const double w = skin.weights[v][k];
      const int j = skin.joints[v][k];
      if (!std::isfinite(w) || w < 0)
        throw InvalidInput(at(at("/skin/weights", v), k), "weights must be finite and >= 0");
      if (w == 0) continue;
      if (j < 0 || static_cast<std::size_t>(j) >= nj)
        throw InvalidInput(at(at("/skin/joints", v), k), "joint " + std::to_string(j) + " does not exist");
      auto same = std::find_if(list.begin(), list.end(), [&](const auto& e) { return e.first == j; });
      if (same != list.end()) same->second += w;
      else list.emplace_back(j, w);
    }
    std::sort(list.begin(), list.end(), [](const auto& a, const auto& b) {
      return a.second != b.second ? a.second > b.second : a.first < b.first;
    });
    double sum = 0;
    for (const auto& e : list) sum += e.second;
    if (!(sum > 0)) throw InvalidInput(at("/skin/weights", v), "vertex has no positive weight");
    std::array<float, 4> w{0, 0, 0, 0};
    std::array<std::uint16_t, 4> j{0, 0, 0, 0};
    float rest = 0;
    for (std::size_t k = 0; k < list.size(); ++k) {
      j[k] = static_cast<std::uint16_t>(list[k].first);
      w[k] = static_cast<float>(list[k].second / sum);
      if (k > 0) rest += w[k];
    }
    w[0] = 1.0f - rest;  // the largest weight absorbs the rounding
    for (int k = 0; k < 4; ++k) {
      append_raw(joint_bytes, j[k]);
      weights.push_back(w[k]);
    }
  }
  const int joints_accessor = buffers.add_accessor(
      {{"bufferView", buffers.add_view(joint_bytes, kArrayBuffer)}, {"componentType", kUnsignedShort},
       {"count", vertex_count}, {"type", "VEC4"}});
  const int weights_accessor = buffers.add_floats(weights, 4, "VEC4", kArrayBuffer, false);
  return {{"JOINTS_0", joints_accessor}, {"WEIGHTS_0", weights_accessor}};
}

std::string encode(const Json& doc, const std::string& bin, bool binary) {
  const std::string text = doc.dump();
  return binary ? make_glb(text, bin) : text;
}



}  // namespace

std::vector<Eigen::Matrix4d> bind_world_from_positions(const std::vector<Vec3>& positions) {
  std::vector<Eigen::Matrix4d> out(positions.size(), Eigen::Matrix4d::Identity());
  for (std::size_t j = 0; j < positions.size(); ++j) out[j].topRightCorner<3, 1>() = positions[j];
  return out;
}

std::string base64_encode(std::string_view bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t v = (static_cast<unsigned char>(bytes[i]) << 16) |
                            (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                            static_cast<unsigned char>(bytes[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out.push_back(kAlphabet[(v >> s) & 63]);
  }
  if (i < bytes.size()) {
    std::uint32_t v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out.push_back(kAlphabet[(v >> 18) & 63]);
    out.push_back(kAlphabet[(v >> 12) & 63]);
    out.push_back(i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=');
    out.push_back('=');
  }
  return out;
}

std::string make_glb(std::string_view json, std::string_view bin) {
  const std::size_t json_padded = (json.size() + 3) / 4 * 4;
  const std::size_t bin_padded = (bin.size() + 3) / 4 * 4;
  const std::size_t total = 12 + 8 + json_padded + (bin.empty() ? 0 : 8 + bin_padded);
  std::string out;
  out.reserve(total);
  out += "glTF";
  append_u32(out, 2);
  append_u32(out, static_cast<std::uint32_t>(total));
  append_u32(out, static_cast<std::uint32_t>(json_padded));
  append_u32(out, 0x4E4F534Au);  // "JSON"
  out += json;
  out.append(json_padded - json.size(), ' ');
  if (!bin.empty()) {
    append_u32(out, static_cast<std::uint32_t>(bin_padded));
    append_u32(out, 0x004E4942u);  // "BIN\0"
    out += bin;
    out.append(bin_padded - bin.size(), '\0');
  }
  return out;
}

std::string write_gltf_mesh(const PolyMesh& mesh, const GltfSkinOutput* skin,
                            const GltfWriteOptions& options) {
  const std::size_t nv = mesh.vertices.size();
  if (nv == 0 || mesh.faces.empty()) throw InvalidInput("/mesh", "an empty mesh cannot be written as glTF");
  if (nv > static_cast<std::size_t>(std::numeric_limits<std::uint32_t>::max()))
    throw InvalidInput("/mesh/vertices", "too many vertices for 32-bit indices");
  for (std::size_t v = 0; v < nv; ++v)
    if (!mesh.vertices[v].allFinite()) throw InvalidInput(at("/mesh/vertices", v), "NaN or Inf");
  if (!options.uv.empty() && options.uv.size() != nv)
    throw InvalidInput("/mesh/uv", "uv must have one entry per vertex");
  for (std::size_t v = 0; v < options.uv.size(); ++v)
    if (!options.uv[v].allFinite()) throw InvalidInput(at("/mesh/uv", v), "NaN or Inf");

  const auto triangles = triangulate(mesh);
  const Eigen::Matrix4d frame = frame_matrix(options.from_drawing_frame);
  const Eigen::Matrix3d rotation = frame.topLeftCorner<3, 3>();
  std::vector<Vec3> p(nv);
  for (std::size_t v = 0; v < nv; ++v) p[v] = rotation * mesh.vertices[v];
  // Area-weighted vertex normals: sum of the (unnormalised) triangle normals, 2 * area * n.
  std::vector<Vec3> n(nv, Vec3::Zero());
  for (const auto& t : triangles) {
    const Vec3 a = (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]);
    for (int k = 0; k < 3; ++k) n[t[k]] += a;
  }

  std::vector<float> positions, normals, uvs;
  positions.reserve(3 * nv);
  normals.reserve(3 * nv);
  for (std::size_t v = 0; v < nv; ++v) {
    const double len = n[v].norm();
    const Vec3 unit = len > 0 && std::isfinite(len) ? Vec3(n[v] / len) : Vec3(0, 0, 1);
    for (int c = 0; c < 3; ++c) {
      positions.push_back(static_cast<float>(p[v][c]));
      normals.push_back(static_cast<float>(unit[c]));
    }
  }
  for (const Vec2& t : options.uv) {
    uvs.push_back(static_cast<float>(t.x()));
    uvs.push_back(static_cast<float>(t.y()));
  }

  BufferBuilder buffers;
  Json doc = {{"asset", {{"version", "2.0"}, {"generator", "sketchlift"}}}, {"scene", 0}};
  Json attributes = {{"POSITION", buffers.add_floats(positions, 3, "VEC3", kArrayBuffer, true)},
                     {"NORMAL", buffers.add_floats(normals, 3, "VEC3", kArrayBuffer, false)}};
  if (!uvs.empty()) attributes["TEXCOORD_0"] = buffers.add_floats(uvs, 2, "VEC2", kArrayBuffer, false);
  Json nodes = Json::array({{{"name", options.name}, {"mesh", 0}}});
  Json scene_nodes = Json::array({0});
  if (skin) {
    const Json skin_attributes = add_skin(*skin, nv, frame, buffers, nodes, doc);
    attributes["JOINTS_0"] = skin_attributes.at("JOINTS_0");
    attributes["WEIGHTS_0"] = skin_attributes.at("WEIGHTS_0");
    nodes[0]["skin"] = 0;
    scene_nodes.push_back(1);
  }
  std::string index_bytes;
  index_bytes.reserve(12 * triangles.size());
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) append_raw(index_bytes, static_cast<std::uint32_t>(t[k]));
  const int indices = buffers.add_accessor(
      {{"bufferView", buffers.add_view(index_bytes, kElementArrayBuffer)}, {"componentType", kUnsignedInt},
       {"count", 3 * triangles.size()}, {"type", "SCALAR"}});
  doc["meshes"] = Json::array(
      {{{"name", options.name}, {"primitives", Json::array({{{"attributes", attributes}, {"indices", indices}, {"mode", 4}}})}}});
  doc["nodes"] = nodes;
  doc["scenes"] = Json::array({{{"nodes", scene_nodes}}});
  buffers.finish(doc, options.binary);
  return encode(doc, buffers.bin(), options.binary);
}

std::string write_posed_rig(std::string_view original, bool input_is_glb,
                            const std::vector<rig::Transform>& joint_local,
                            const GltfWriteOptions& options) {
  const GltfRigNodes read = read_rig_nodes(original, input_is_glb, Limits{});
  const auto& joints = read.rig.joints;
  if (joint_local.size() != joints.size())
    throw InvalidInput("/joints", "the pose has " + std::to_string(joint_local.size()) +
                                      " joints; the rig has " + std::to_string(joints.size()));
  std::string_view json_text = original, bin;
  if (input_is_glb) {
    const GlbChunks chunks = split_glb(original);
    json_text = chunks.json;
    bin = chunks.bin;
  }
  // ordered_json keeps the document's own key order; the reader already proved it parses.
  nlohmann::ordered_json doc = nlohmann::ordered_json::parse(json_text.begin(), json_text.end());
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const rig::Transform& t = joint_local[j];
    const std::string pointer = at("/joints", j);
    if (!t.translation.allFinite() || !t.rotation.coeffs().allFinite() || !t.scale.allFinite())
      throw InvalidInput(pointer, "NaN or Inf in the joint transform");
    if (!(t.rotation.norm() > 1e-12)) throw InvalidInput(pointer + "/rotation", "not a rotation");
    const Eigen::Matrix4d& offset = read.joint_offset[j];
    const rig::Transform node_local =
        offset == Eigen::Matrix4d::Identity() ? t : decompose_transform(affine_inverse(offset) * t.matrix(), pointer);
    auto& node = doc["nodes"][joints[j].node];
    node.erase("matrix");
    const Json trs = trs_json(node_local);
    for (const char* key : {"translation", "rotation", "scale"}) node[key] = trs[key];
  }
  std::vector<std::string> buffers = buffer_bytes(doc, bin);
  const std::vector<char> changed = normalize_joint_weights(doc, buffers);
  std::string bin_out;
  for (std::size_t b = 0; b < buffers.size(); ++b) {
    auto& buffer = doc["buffers"][b];
    const bool embedded = !buffer.contains("uri");
    if (embedded && options.binary) {
      bin_out = buffers[b];
    } else if (embedded || changed[b]) {
      // Text output turns the GLB-stored buffer into a data: URI of byteLength bytes.
      const std::string data = buffers[b].substr(0, buffer["byteLength"].get<std::size_t>());
      buffer["uri"] = "data:application/octet-stream;base64," + base64_encode(data);
    }
  }
  const std::string text = doc.dump();
  return options.binary ? make_glb(text, bin_out) : text;
}

}  // namespace sketchlift::api
