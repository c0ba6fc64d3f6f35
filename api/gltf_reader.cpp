// api/gltf_reader.cpp — glTF 2.0 rig reader on top of Debian's shared tinygltf.
#include "api/gltf_reader.h"

#include <tiny_gltf.h>

#include <Eigen/Dense>
#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "api/errors.h"
#include "api/gltf_constants.h"
#include "api/gltf_writer.h"

namespace sketchlift::api {
namespace {

constexpr const char* kGlbPointer = "/rig/glb_base64";
constexpr const char* kGltfPointer = "/rig/gltf";

/// Turns a path inside the glTF JSON ("/buffers/0/uri") into an error location: a JSON
/// pointer under "/rig/gltf" for the JSON form; for GLB the pointer is the base64 field and
/// the glTF path goes into the message.
struct Locator {
  std::string base;
  bool json_form = false;

  std::string pointer(const std::string& path) const { return json_form ? base + path : base; }
  std::string message(const std::string& path, const std::string& text) const {
    return path.empty() ? text : "glTF " + path + ": " + text;
  }
  [[noreturn]] void invalid(const std::string& path, const std::string& text) const {
    throw InvalidInput(pointer(path), message(path, text));
  }
  [[noreturn]] void too_large(const std::string& path, const std::string& text) const {
    throw TooLarge(pointer(path), message(path, text));
  }
};

using gltf::at;

std::uint32_t read_u32(std::string_view bytes, std::size_t offset) {
  std::uint32_t v = 0;
  for (int k = 3; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(bytes[offset + k]);
  return v;
}

// ---------------------------------------------------------------------------------------------
// Security: no file, no URL. Every filesystem callback refuses; images are never decoded.

bool refuse_file_exists(const std::string&, void*) { return false; }
std::string keep_path(const std::string& path, void*) { return path; }
bool refuse_read(std::vector<unsigned char>*, std::string* err, const std::string& path, void*) {
  if (err) *err += "file access is disabled (\"" + path.substr(0, 80) + "\")\n";
  return false;
}
bool refuse_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "file access is disabled\n";
  return false;
}
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                const unsigned char*, int, void*) {
  return true;
}

bool starts_with(const std::string& s, std::string_view prefix) {
  return s.size() >= prefix.size() && s.compare(0, prefix.size(), prefix) == 0;
}

/// Rejects every buffer/image `uri` that is not an embedded data: URI (API.md: a rig may
/// never name a file or URL), and buffer data: URIs that tinygltf would not decode.
void check_uris(const nlohmann::json& doc, const Locator& loc) {
  for (const char* section : {"buffers", "images"}) {
    const auto it = doc.find(section);
    if (it == doc.end()) continue;
    const std::string path = std::string("/") + section;
    if (!it->is_array()) loc.invalid(path, "must be an array");
    for (std::size_t i = 0; i < it->size(); ++i) {
      const auto& entry = (*it)[i];
      if (!entry.is_object()) loc.invalid(at(path, i), "must be an object");
      const auto uri = entry.find("uri");
      if (uri == entry.end()) continue;
      const std::string uri_path = at(path, i) + "/uri";
      if (!uri->is_string()) loc.invalid(uri_path, "must be a string");
      const auto& text = uri->get_ref<const std::string&>();
      if (!starts_with(text, "data:"))
        loc.invalid(uri_path, "a rig may not reference a file or URL; embed the data as a "
                              "base64 data: URI");
      if (section == std::string_view("buffers") &&
          !starts_with(text, "data:application/octet-stream;base64,") &&
          !starts_with(text, "data:application/gltf-buffer;base64,"))
        loc.invalid(uri_path, "unsupported data: URI; a buffer must be "
                              "data:application/octet-stream;base64,...");
    }
  }
}

/// Rejects required extensions that change how geometry is stored (Draco, meshopt, ...):
/// reading such a file without them would give a silently wrong rig. Extensions that only
/// touch materials, textures or lights are harmless to a rig and accepted.
void check_required_extensions(const nlohmann::json& doc, const Locator& loc) {
  const auto it = doc.find("extensionsRequired");
  if (it == doc.end()) return;
  if (!it->is_array()) loc.invalid("/extensionsRequired", "must be an array");
  for (std::size_t i = 0; i < it->size(); ++i) {
    const auto& name = (*it)[i];
    if (!name.is_string()) loc.invalid(at("/extensionsRequired", i), "must be a string");
    const auto& text = name.get_ref<const std::string&>();
    const bool harmless = starts_with(text, "KHR_materials_") || text == "KHR_texture_transform" ||
                          text == "KHR_texture_basisu" || text == "EXT_texture_webp" ||
                          text == "KHR_lights_punctual";
    if (!harmless) loc.invalid(at("/extensionsRequired", i), "required extension " + text + " is not supported");
  }
}

/// Loads the checked document with tinygltf (images dropped: never decoded, never needed).
tinygltf::Model load_model(nlohmann::json doc, std::string_view bin, bool is_glb,
                           const Locator& loc) {
  doc.erase("images");
  const std::string text = doc.dump();
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({&refuse_file_exists, &keep_path, &refuse_read, &refuse_write, nullptr});
  loader.SetImageLoader(&skip_image, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  bool ok = false;
  try {
    if (is_glb) {
      const std::string glb = make_glb(text, bin);
      if (glb.size() > std::numeric_limits<unsigned int>::max())
        loc.too_large("", "GLB over 4 GiB");
      ok = loader.LoadBinaryFromMemory(&model, &err, &warn,
                                       reinterpret_cast<const unsigned char*>(glb.data()),
                                       static_cast<unsigned int>(glb.size()), "");
    } else {
      if (text.size() > std::numeric_limits<unsigned int>::max())
        loc.too_large("", "glTF JSON over 4 GiB");
      ok = loader.LoadASCIIFromString(&model, &err, &warn, text.c_str(),
                                      static_cast<unsigned int>(text.size()), "");
    }
  } catch (const std::exception& e) {  // tinygltf's JSON layer may throw on odd types
    err = e.what();
    ok = false;
  }
  if (!ok) {
    if (err.size() > 400) err = err.substr(0, 400) + "...";
    while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
    loc.invalid("", "not a usable glTF 2.0 document: " + err);
  }
  return model;
}

// ---------------------------------------------------------------------------------------------
// One accessor reader for everything: component types, normalisation, byteStride, matrix
// column padding, sparse substitution, and bounds checks against the buffers.

int component_count(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    case TINYGLTF_TYPE_MAT2: return 4;
    case TINYGLTF_TYPE_MAT3: return 9;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;
  }
}

int matrix_columns(int type) {
  switch (type) {
    case TINYGLTF_TYPE_MAT2: return 2;
    case TINYGLTF_TYPE_MAT3: return 3;
    case TINYGLTF_TYPE_MAT4: return 4;
    default: return 1;
  }
}

int component_size(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

double read_component(const unsigned char* p, int component_type, bool normalized) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      std::int8_t v;
      std::memcpy(&v, p, 1);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      std::uint8_t v;
      std::memcpy(&v, p, 1);
      return normalized ? v / 255.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    default: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

/// An accessor's elements as doubles: element i, component c at values[i * components + c]
/// (matrices column-major, as glTF stores them).
struct AccessorValues {
  std::size_t count = 0;
  int components = 0;
  std::vector<double> values;
  double get(std::size_t i, int c) const { return values[i * components + c]; }
};

/// The bytes of bufferView `view` after checking it lies inside its buffer.
std::string_view view_bytes(const tinygltf::Model& model, int view, const Locator& loc,
                            const std::string& used_at) {
  if (view < 0 || static_cast<std::size_t>(view) >= model.bufferViews.size())
    loc.invalid(used_at, "bufferView " + std::to_string(view) + " does not exist");
  const auto& bv = model.bufferViews[view];
  const std::string path = at("/bufferViews", view);
  if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= model.buffers.size())
    loc.invalid(path + "/buffer", "buffer " + std::to_string(bv.buffer) + " does not exist");
  const auto& data = model.buffers[bv.buffer].data;
  if (bv.byteOffset > data.size() || bv.byteLength > data.size() - bv.byteOffset)
    loc.invalid(path, "bufferView extends past the end of its buffer");
  return {reinterpret_cast<const char*>(data.data()) + bv.byteOffset, bv.byteLength};
}

AccessorValues read_accessor(const tinygltf::Model& model, int index, const Locator& loc,
                             const std::string& used_at, std::size_t max_count) {
  if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size())
    loc.invalid(used_at, "accessor " + std::to_string(index) + " does not exist");
  const auto& a = model.accessors[index];
  const std::string path = at("/accessors", index);
  const int ncomp = component_count(a.type);
  const int csize = component_size(a.componentType);
  if (ncomp == 0) loc.invalid(path + "/type", "unknown accessor type");
  if (csize == 0) loc.invalid(path + "/componentType", "unknown componentType");
  if (a.count > max_count)
    loc.too_large(path + "/count", std::to_string(a.count) + " elements, over the limit of " +
                                       std::to_string(max_count));
  const int columns = matrix_columns(a.type);
  const int rows = ncomp / columns;
  std::size_t column_bytes = static_cast<std::size_t>(rows) * csize;
  if (columns > 1) column_bytes = (column_bytes + 3) / 4 * 4;  // matrix columns are 4-aligned
  const std::size_t element_bytes = columns * column_bytes;

  AccessorValues out;
  out.count = a.count;
  out.components = ncomp;
  out.values.assign(a.count * ncomp, 0.0);  // no bufferView: zeros (glTF 2.0 spec, 3.6.2.3)

  auto decode = [&](std::string_view bytes, std::size_t offset, std::size_t stride,
                    std::size_t element) {
    const auto* base = reinterpret_cast<const unsigned char*>(bytes.data()) + offset + stride * element;
    for (int c = 0; c < columns; ++c)
      for (int r = 0; r < rows; ++r)
        out.values[element * ncomp + c * rows + r] =
            read_component(base + c * column_bytes + r * csize, a.componentType, a.normalized);
  };

  if (a.bufferView >= 0 && a.count > 0) {
    const std::string_view bytes = view_bytes(model, a.bufferView, loc, path + "/bufferView");
    const std::size_t declared = model.bufferViews[a.bufferView].byteStride;
    if (declared != 0 && (declared < element_bytes || declared > 252))
      loc.invalid(at("/bufferViews", a.bufferView) + "/byteStride",
                  "byteStride " + std::to_string(declared) + " must be between the element size (" +
                      std::to_string(element_bytes) + ") and 252");
    const std::size_t stride = declared != 0 ? declared : element_bytes;
    if (a.byteOffset > bytes.size() ||
        stride * (a.count - 1) + element_bytes > bytes.size() - a.byteOffset)
      loc.invalid(path, "accessor extends past the end of its bufferView");
    for (std::size_t i = 0; i < a.count; ++i) decode(bytes, a.byteOffset, stride, i);
  }

  if (a.sparse.isSparse) {
    const std::string sparse_path = path + "/sparse";
    const int n = a.sparse.count;
    if (n < 1 || static_cast<std::size_t>(n) > a.count)
      loc.invalid(sparse_path + "/count", "must be between 1 and the accessor count");
    const int icsize = component_size(a.sparse.indices.componentType);
    if (a.sparse.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        a.sparse.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        a.sparse.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
      loc.invalid(sparse_path + "/indices/componentType", "must be an unsigned integer type");
    const std::string_view ibytes =
        view_bytes(model, a.sparse.indices.bufferView, loc, sparse_path + "/indices/bufferView");
    const std::string_view vbytes =
        view_bytes(model, a.sparse.values.bufferView, loc, sparse_path + "/values/bufferView");
    const auto ioffset = static_cast<std::size_t>(std::max(0, a.sparse.indices.byteOffset));
    const auto voffset = static_cast<std::size_t>(std::max(0, a.sparse.values.byteOffset));
    if (ioffset > ibytes.size() || static_cast<std::size_t>(n) * icsize > ibytes.size() - ioffset)
      loc.invalid(sparse_path + "/indices", "sparse indices extend past their bufferView");
    if (voffset > vbytes.size() || static_cast<std::size_t>(n) * element_bytes > vbytes.size() - voffset)
      loc.invalid(sparse_path + "/values", "sparse values extend past their bufferView");
    for (int k = 0; k < n; ++k) {
      const double target = read_component(
          reinterpret_cast<const unsigned char*>(ibytes.data()) + ioffset + k * icsize,
          a.sparse.indices.componentType, false);
      if (target >= static_cast<double>(a.count))
        loc.invalid(sparse_path + "/indices", "sparse index " + std::to_string(target) +
                                                  " is not below the accessor count");
      // Decode the substitute value straight into its target element.
      const auto element = static_cast<std::size_t>(target);
      const auto* base = reinterpret_cast<const unsigned char*>(vbytes.data()) + voffset + k * element_bytes;
      for (int c = 0; c < columns; ++c)
        for (int r = 0; r < rows; ++r)
          out.values[element * ncomp + c * rows + r] =
              read_component(base + c * column_bytes + r * csize, a.componentType, a.normalized);
    }
  }
  return out;
}

/// Checks an accessor's type and component type against what an attribute allows.
void expect_format(const tinygltf::Model& model, int index, int type,
                   std::initializer_list<int> component_types, const Locator& loc,
                   const std::string& what) {
  const auto& a = model.accessors[index];
  const std::string path = at("/accessors", index);
  if (a.type != type) loc.invalid(path + "/type", what + " has the wrong accessor type");
  if (std::find(component_types.begin(), component_types.end(), a.componentType) ==
      component_types.end())
    loc.invalid(path + "/componentType", what + " has an unsupported componentType " +
                                             std::to_string(a.componentType));
}

void expect_finite(const AccessorValues& v, int index, const Locator& loc, const std::string& what) {
  for (double x : v.values)
    if (!std::isfinite(x)) loc.invalid(at("/accessors", index), what + " contains NaN or Inf");
}

// ---------------------------------------------------------------------------------------------
// Nodes.

bool is_identity(const Eigen::Matrix4d& m) { return m == Eigen::Matrix4d::Identity(); }

void expect_finite(const std::vector<double>& v, std::size_t size, const Locator& loc,
                   const std::string& path) {
  if (!v.empty() && v.size() != size)
    loc.invalid(path, "must have " + std::to_string(size) + " numbers");
  for (double x : v)
    if (!std::isfinite(x)) loc.invalid(path, "contains NaN or Inf");
}

/// A node's local transform as TRS; a `matrix` is decomposed.
rig::Transform node_trs(const tinygltf::Node& node, int index, const Locator& loc) {
  const std::string path = at("/nodes", index);
  expect_finite(node.matrix, 16, loc, path + "/matrix");
  expect_finite(node.translation, 3, loc, path + "/translation");
  expect_finite(node.rotation, 4, loc, path + "/rotation");
  expect_finite(node.scale, 3, loc, path + "/scale");
  if (!node.matrix.empty())
    return decompose_transform(Eigen::Map<const Eigen::Matrix4d>(node.matrix.data()),
                               loc.pointer(path + "/matrix"));
  rig::Transform t;
  if (!node.translation.empty())
    t.translation = Vec3(node.translation[0], node.translation[1], node.translation[2]);
  if (!node.rotation.empty()) {
    t.rotation = Eigen::Quaterniond(node.rotation[3], node.rotation[0], node.rotation[1],
                                    node.rotation[2]);
    if (!(t.rotation.norm() > 1e-12)) loc.invalid(path + "/rotation", "is not a unit quaternion");
    t.rotation.normalize();
  }
  if (!node.scale.empty()) t.scale = Vec3(node.scale[0], node.scale[1], node.scale[2]);
  return t;
}

/// A node's local matrix: `matrix` verbatim when given, else T * R * S.
Eigen::Matrix4d node_matrix(const tinygltf::Node& node, int index, const Locator& loc) {
  const rig::Transform t = node_trs(node, index, loc);  // validates every field
  if (!node.matrix.empty()) return Eigen::Map<const Eigen::Matrix4d>(node.matrix.data());
  return t.matrix();
}

/// Parent of every node (-1 for roots); InvalidInput when the children lists do not form
/// a forest (out-of-range child, a node with two parents, a cycle).
std::vector<int> node_parents(const tinygltf::Model& model, const Locator& loc) {
  const std::size_t n = model.nodes.size();
  std::vector<int> parent(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& children = model.nodes[i].children;
    for (std::size_t k = 0; k < children.size(); ++k) {
      const int c = children[k];
      const std::string path = at(at("/nodes", i) + "/children", k);
      if (c < 0 || static_cast<std::size_t>(c) >= n)
        loc.invalid(path, "node " + std::to_string(c) + " does not exist");
      if (parent[c] != -1 || static_cast<std::size_t>(c) == i)
        loc.invalid(path, "node " + std::to_string(c) +
                              " has two parents; the node hierarchy is not a tree");
      parent[c] = static_cast<int>(i);
    }
  }
  // Defensive cycle check: walk up from every node, marking finished chains (O(n)).
  std::vector<char> state(n, 0);  // 0 new, 1 on the current walk, 2 known to reach a root
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<int> walk;
    int v = static_cast<int>(i);
    while (v >= 0 && state[v] == 0) {
      state[v] = 1;
      walk.push_back(v);
      v = parent[v];
    }
    if (v >= 0 && state[v] == 1)
      loc.invalid(at("/nodes", v), "the node hierarchy has a cycle; the skeleton is not a tree");
    for (int w : walk) state[w] = 2;
  }
  return parent;
}

// ---------------------------------------------------------------------------------------------
// Meshes.

struct Budget {
  std::size_t triangles = 0;
  std::size_t vertices = 0;
};

/// A mesh that moves rigidly with one joint: every vertex gets that joint with weight 1,
/// its position mapped into the joint's bind space (`to_bind`).
struct RigidBinding {
  int joint = -1;
  Eigen::Matrix4d to_bind = Eigen::Matrix4d::Identity();
};

/// One TRIANGLES primitive -> SkinnedMesh (positions, triangles, 4 influences): from its
/// JOINTS_n/WEIGHTS_n, or bound to one joint when `rigid` is given (attributes ignored).
rig::SkinnedMesh read_primitive(const tinygltf::Model& model, int mesh, int prim,
                                std::size_t joint_count, const Limits& limits, Budget& budget,
                                const Locator& loc, const RigidBinding* rigid = nullptr) {
  const auto& p = model.meshes[mesh].primitives[prim];
  const std::string path = at(at("/meshes", mesh) + "/primitives", prim);
  if (p.mode != TINYGLTF_MODE_TRIANGLES)
    loc.invalid(path + "/mode", "mode " + std::to_string(p.mode) +
                                    " is not supported; only TRIANGLES (4) primitives are");
  const std::size_t max_vertices = 3 * limits.max_triangles;
  const auto attribute = [&](const std::string& name) {
    const auto it = p.attributes.find(name);
    return it == p.attributes.end() ? -1 : it->second;
  };

  rig::SkinnedMesh out;
  const int pos_index = attribute("POSITION");
  if (pos_index < 0) loc.invalid(path + "/attributes", "primitive has no POSITION");
  const std::string pos_at = path + "/attributes/POSITION";
  const AccessorValues pos =
      read_accessor(model, pos_index, loc, pos_at, max_vertices - budget.vertices);
  expect_format(model, pos_index, TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT}, loc, "POSITION");
  expect_finite(pos, pos_index, loc, "POSITION");
  const std::size_t nv = pos.count;
  budget.vertices += nv;
  out.positions.resize(nv);
  for (std::size_t v = 0; v < nv; ++v) out.positions[v] = Vec3(pos.get(v, 0), pos.get(v, 1), pos.get(v, 2));
  if (rigid) {
    const Eigen::Matrix3d a = rigid->to_bind.topLeftCorner<3, 3>();
    const Vec3 t = rigid->to_bind.topRightCorner<3, 1>();
    for (Vec3& q : out.positions) q = a * q + t;
    out.joints.assign(nv, Eigen::Vector4i(rigid->joint, 0, 0, 0));
    out.weights.assign(nv, Eigen::Vector4d(1, 0, 0, 0));
  }

  // Influences from every JOINTS_n/WEIGHTS_n set; the 4 largest per vertex are kept.
  std::vector<std::vector<std::pair<int, double>>> influences(rigid ? 0 : nv);
  for (int set = 0; !rigid; ++set) {
    const std::string jname = "JOINTS_" + std::to_string(set);
    const std::string wname = "WEIGHTS_" + std::to_string(set);
    const int ji = attribute(jname), wi = attribute(wname);
    if (ji < 0 && wi < 0) {
      if (set == 0)
        loc.invalid(path + "/attributes", "a primitive of a skinned mesh has no JOINTS_0/WEIGHTS_0");
      break;
    }
    if (ji < 0 || wi < 0)
      loc.invalid(path + "/attributes", jname + " and " + wname + " must come together");
    for (const auto& [index, name] : {std::pair{ji, jname}, std::pair{wi, wname}})
      if (static_cast<std::size_t>(index) < model.accessors.size() && model.accessors[index].count != nv)
        loc.invalid(at("/accessors", index) + "/count", name + " count differs from the POSITION count " +
                                                           std::to_string(nv));
    const AccessorValues joints = read_accessor(model, ji, loc, path + "/attributes/" + jname, nv);
    const AccessorValues weights = read_accessor(model, wi, loc, path + "/attributes/" + wname, nv);
    expect_format(model, ji, TINYGLTF_TYPE_VEC4,
                  {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT}, loc, jname);
    expect_format(model, wi, TINYGLTF_TYPE_VEC4,
                  {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                   TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT}, loc, wname);
    if (model.accessors[ji].normalized)
      loc.invalid(at("/accessors", ji) + "/normalized", jname + " must not be normalized");
    if (model.accessors[wi].componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !model.accessors[wi].normalized)
      loc.invalid(at("/accessors", wi) + "/normalized", "integer " + wname + " must be normalized");
    expect_finite(weights, wi, loc, wname);
    for (std::size_t v = 0; v < nv; ++v)
      for (int k = 0; k < 4; ++k) {
        const double w = weights.get(v, k);
        const double j = joints.get(v, k);
        if (w < 0) loc.invalid(at("/accessors", wi), wname + " has a negative weight at vertex " + std::to_string(v));
        if (j >= static_cast<double>(joint_count))
          loc.invalid(at("/accessors", ji), jname + " names joint " + std::to_string(static_cast<long>(j)) +
                                                " at vertex " + std::to_string(v) + "; the skin has " +
                                                std::to_string(joint_count));
        if (w == 0) continue;
        auto& list = influences[v];
        const auto same = std::find_if(list.begin(), list.end(),
                                       [&](const auto& e) { return e.first == static_cast<int>(j); });
        if (same != list.end()) same->second += w;
        else list.emplace_back(static_cast<int>(j), w);
      }
  }
  if (!rigid) {
    out.joints.resize(nv);
    out.weights.resize(nv);
  }
  for (std::size_t v = 0; v < influences.size(); ++v) {
    auto& list = influences[v];
    std::sort(list.begin(), list.end(), [](const auto& a, const auto& b) {
      return a.second != b.second ? a.second > b.second : a.first < b.first;
    });
    if (list.size() > 4) list.resize(4);
    double sum = 0;
    for (const auto& e : list) sum += e.second;
    if (!(sum > 0))
      loc.invalid(pos_at, "vertex " + std::to_string(v) + " has no joint with a positive weight");
    out.joints[v].setZero();
    out.weights[v].setZero();
    for (std::size_t k = 0; k < list.size(); ++k) {
      out.joints[v][k] = list[k].first;
      out.weights[v][k] = list[k].second / sum;
    }
  }

  // Triangles: indexed or not.
  std::size_t index_count = nv;
  if (p.indices >= 0) {
    if (static_cast<std::size_t>(p.indices) >= model.accessors.size())
      loc.invalid(path + "/indices", "accessor does not exist");
    index_count = model.accessors[p.indices].count;
  }
  if (index_count % 3 != 0)
    loc.invalid(p.indices >= 0 ? path + "/indices" : pos_at,
                std::to_string(index_count) + " indices is not a whole number of triangles");
  if (index_count / 3 > limits.max_triangles - budget.triangles)
    loc.too_large("/meshes", "the skinned meshes have more than " +
                                 std::to_string(limits.max_triangles) + " triangles");
  budget.triangles += index_count / 3;
  out.triangles.resize(index_count / 3);
  if (p.indices >= 0) {
    expect_format(model, p.indices, TINYGLTF_TYPE_SCALAR,
                  {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                   TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT}, loc, "indices");
    const AccessorValues idx = read_accessor(model, p.indices, loc, path + "/indices", index_count);
    for (std::size_t k = 0; k < index_count; ++k)
      if (idx.values[k] >= static_cast<double>(nv))
        loc.invalid(at("/accessors", p.indices), "index " + std::to_string(static_cast<long>(idx.values[k])) +
                                                     " is not below the vertex count " + std::to_string(nv));
    for (std::size_t t = 0; t < index_count / 3; ++t)
      out.triangles[t] = Eigen::Vector3i(static_cast<int>(idx.values[3 * t]), static_cast<int>(idx.values[3 * t + 1]),
                                         static_cast<int>(idx.values[3 * t + 2]));
  } else {
    for (std::size_t t = 0; t < index_count / 3; ++t)
      out.triangles[t] = Eigen::Vector3i(static_cast<int>(3 * t), static_cast<int>(3 * t + 1),
                                         static_cast<int>(3 * t + 2));
  }
  return out;
}

/// Whether skins[k] binds like skins[0]: the same joint nodes in the same order and the
/// same inverse bind matrices (RobotExpressive's left hand has a skin of its own).
bool same_skin(const tinygltf::Model& model, int k, const Limits& limits, const Locator& loc) {
  const auto& a = model.skins[0];
  const auto& b = model.skins[k];
  if (a.joints != b.joints) return false;
  if (a.inverseBindMatrices == b.inverseBindMatrices) return true;
  if (a.inverseBindMatrices < 0 || b.inverseBindMatrices < 0) return false;
  const AccessorValues va = read_accessor(model, a.inverseBindMatrices, loc, "/skins/0/inverseBindMatrices",
                                          limits.max_joints);
  const AccessorValues vb = read_accessor(model, b.inverseBindMatrices, loc,
                                          at("/skins", k) + "/inverseBindMatrices", limits.max_joints);
  if (va.values.size() != vb.values.size()) return false;
  for (std::size_t i = 0; i < va.values.size(); ++i)
    if (std::abs(va.values[i] - vb.values[i]) > 1e-6 * std::max(1.0, std::abs(va.values[i]))) return false;
  return true;
}

GltfRigNodes build_rig(const tinygltf::Model& model, const Limits& limits, const Locator& loc) {
  if (model.skins.empty()) loc.invalid("/skins", "a rig without a skin: the glTF has no skins");
  const auto& skin = model.skins[0];
  const std::size_t nj = skin.joints.size();
  if (nj == 0) loc.invalid("/skins/0/joints", "a rig without a skin: skins[0] has no joints");
  if (nj > limits.max_joints)
    loc.too_large("/skins/0/joints", std::to_string(nj) + " joints, over the limit of " +
                                         std::to_string(limits.max_joints));
  const std::size_t nn = model.nodes.size();
  const std::vector<int> parent = node_parents(model, loc);
  std::vector<Eigen::Matrix4d> local(nn);
  for (std::size_t i = 0; i < nn; ++i) local[i] = node_matrix(model.nodes[i], static_cast<int>(i), loc);

  std::vector<int> joint_of_node(nn, -1);
  for (std::size_t j = 0; j < nj; ++j) {
    const int node = skin.joints[j];
    const std::string path = at("/skins/0/joints", j);
    if (node < 0 || static_cast<std::size_t>(node) >= nn)
      loc.invalid(path, "node " + std::to_string(node) + " does not exist");
    if (joint_of_node[node] != -1) loc.invalid(path, "node " + std::to_string(node) + " is listed twice");
    joint_of_node[node] = static_cast<int>(j);
  }

  GltfRigNodes out;
  rig::Rig& rig = out.rig;
  rig.joints.resize(nj);
  out.joint_offset.assign(nj, Eigen::Matrix4d::Identity());
  for (std::size_t j = 0; j < nj; ++j) {
    const int node = skin.joints[j];
    rig::Joint& joint = rig.joints[j];
    joint.node = node;
    joint.name = model.nodes[node].name.empty() ? "joint_" + std::to_string(j) : model.nodes[node].name;
    Eigen::Matrix4d between = Eigen::Matrix4d::Identity();  // non-joint ancestors up to a joint
    int p = parent[node];
    while (p >= 0 && joint_of_node[p] < 0) {
      between = local[p] * between;
      p = parent[p];
    }
    const rig::Transform trs = node_trs(model.nodes[node], node, loc);
    if (p < 0) {
      joint.parent = -1;
      joint.parent_world = between;
      joint.rest = trs;
    } else {
      joint.parent = joint_of_node[p];
      out.joint_offset[j] = between;
      joint.rest = is_identity(between)
                       ? trs
                       : decompose_transform(between * local[node], loc.pointer(at("/nodes", node)));
    }
  }

  rig.inverse_bind.assign(nj, Eigen::Matrix4d::Identity());
  if (skin.inverseBindMatrices >= 0) {
    const int index = skin.inverseBindMatrices;
    const AccessorValues ibm =
        read_accessor(model, index, loc, "/skins/0/inverseBindMatrices", limits.max_joints);
    expect_format(model, index, TINYGLTF_TYPE_MAT4, {TINYGLTF_COMPONENT_TYPE_FLOAT}, loc,
                  "inverseBindMatrices");
    if (ibm.count < nj)
      loc.invalid(at("/accessors", index) + "/count",
                  "fewer inverse bind matrices than joints (" + std::to_string(ibm.count) + " < " +
                      std::to_string(nj) + ")");
    expect_finite(ibm, index, loc, "inverseBindMatrices");
    for (std::size_t j = 0; j < nj; ++j)
      rig.inverse_bind[j] = Eigen::Map<const Eigen::Matrix4d>(ibm.values.data() + 16 * j);
  }

  // Every mesh instanced by a node with skin 0 or a skin equal to it (same joints, same
  // inverse bind matrices), in node order, each mesh once; then every mesh node without a
  // skin below a joint node, bound rigidly to that joint.
  std::vector<int> meshes;
  std::vector<std::pair<int, RigidBinding>> rigid;
  std::vector<char> seen(model.meshes.size(), 0);
  for (std::size_t i = 0; i < nn; ++i) {
    const auto& node = model.nodes[i];
    if (node.skin < -1 || node.skin >= static_cast<int>(model.skins.size()))
      loc.invalid(at("/nodes", i) + "/skin", "skin " + std::to_string(node.skin) + " does not exist");
    if (node.mesh == -1) continue;
    if (node.mesh < 0 || static_cast<std::size_t>(node.mesh) >= model.meshes.size())
      loc.invalid(at("/nodes", i) + "/mesh", "mesh " + std::to_string(node.mesh) + " does not exist");
    if (node.skin == -1) {
      RigidBinding b;
      b.to_bind = local[i];
      int p = parent[i];
      for (; p >= 0 && joint_of_node[p] < 0; p = parent[p]) b.to_bind = local[p] * b.to_bind;
      if (p < 0) continue;  // not below a joint: not part of the character
      b.joint = joint_of_node[p];
      b.to_bind = rig.inverse_bind[b.joint].inverse() * b.to_bind;
      rigid.emplace_back(node.mesh, b);
      continue;
    }
    if (node.skin != 0 && !same_skin(model, node.skin, limits, loc)) continue;
    if (!seen[node.mesh]) meshes.push_back(node.mesh);
    seen[node.mesh] = 1;
  }
  if (meshes.empty() && rigid.empty())
    loc.invalid("/skins/0", "a rig without a skin: no node has skin 0 and a mesh");
  Budget budget;
  for (int m : meshes)
    for (std::size_t k = 0; k < model.meshes[m].primitives.size(); ++k)
      rig.meshes.push_back(read_primitive(model, m, static_cast<int>(k), nj, limits, budget, loc));
  for (const auto& [m, b] : rigid)
    for (std::size_t k = 0; k < model.meshes[m].primitives.size(); ++k)
      rig.meshes.push_back(read_primitive(model, m, static_cast<int>(k), nj, limits, budget, loc, &b));
  if (rig.meshes.empty())
    loc.invalid("/skins/0", "a rig without a skin: the skinned meshes have no primitives");
  return out;
}

}  // namespace

GlbChunks split_glb(std::string_view bytes) {
  const auto fail = [](const std::string& what) -> GlbChunks {
    throw ParseError(kGlbPointer, "not a GLB file: " + what);
  };
  if (bytes.size() < 12) return fail("shorter than the 12-byte header");
  if (bytes.substr(0, 4) != "glTF") return fail("the magic is not \"glTF\"");
  const std::uint32_t version = read_u32(bytes, 4);
  if (version != 2)
    throw InvalidInput(kGlbPointer, "GLB version " + std::to_string(version) + " is not supported (2 is)");
  const std::uint32_t length = read_u32(bytes, 8);
  if (length > bytes.size()) return fail("the header length exceeds the data");
  if (length < 20) return fail("no JSON chunk");
  bytes = bytes.substr(0, length);
  GlbChunks out;
  std::size_t offset = 12;
  bool first = true, have_bin = false;
  while (offset < bytes.size()) {
    if (bytes.size() - offset < 8) return fail("truncated chunk header");
    const std::uint32_t chunk_length = read_u32(bytes, offset);
    const std::uint32_t chunk_type = read_u32(bytes, offset + 4);
    if (chunk_length > bytes.size() - offset - 8) return fail("a chunk extends past the end");
    const std::string_view data = bytes.substr(offset + 8, chunk_length);
    if (first) {
      if (chunk_type != 0x4E4F534Au) return fail("the first chunk is not JSON");
      out.json = data;
      // Padding is spaces by the spec; tolerate NUL padding from sloppy exporters.
      while (!out.json.empty() && (out.json.back() == '\0' || out.json.back() == ' '))
        out.json.remove_suffix(1);
      first = false;
    } else if (chunk_type == 0x004E4942u && !have_bin) {
      out.bin = data;
      have_bin = true;
    }  // other chunk types are ignored, as the spec says
    offset += 8 + chunk_length;
  }
  return out;
}

rig::Transform decompose_transform(const Eigen::Matrix4d& m, const std::string& pointer) {
  if (!m.allFinite()) throw InvalidInput(pointer, "transform contains NaN or Inf");
  const double size = std::max(1.0, m.cwiseAbs().maxCoeff());
  if ((m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-9 * size)
    throw InvalidInput(pointer, "transform is not affine (last row is not 0 0 0 1)");
  const Eigen::Matrix3d a = m.topLeftCorner<3, 3>();
  rig::Transform t;
  t.translation = m.topRightCorner<3, 1>();
  Vec3 s = a.colwise().norm();
  if (s.minCoeff() <= 1e-12 * std::max(1.0, s.maxCoeff()))
    throw InvalidInput(pointer, "transform has a zero scale; it has no rotation");
  if (a.determinant() < 0) s.x() = -s.x();
  const Eigen::Matrix3d r = a * s.cwiseInverse().asDiagonal();
  if ((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-4)
    throw InvalidInput(pointer, "transform has shear; it is not a translation * rotation * scale");
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Quaterniond q(Eigen::Matrix3d(svd.matrixU() * svd.matrixV().transpose()));
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  t.rotation = q;
  t.scale = s;
  return t;
}

GltfRigNodes read_rig_nodes(std::string_view bytes, bool is_glb, const Limits& limits) {
  const Locator loc{is_glb ? kGlbPointer : kGltfPointer, !is_glb};
  std::string_view json_text = bytes, bin;
  if (is_glb) {
    const GlbChunks chunks = split_glb(bytes);
    json_text = chunks.json;
    bin = chunks.bin;
  }
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(json_text.begin(), json_text.end());
  } catch (const nlohmann::json::exception& e) {
    throw ParseError(loc.base, std::string("glTF JSON syntax error: ") + e.what());
  }
  if (!doc.is_object()) loc.invalid("", "a glTF document must be a JSON object");
  check_uris(doc, loc);
  check_required_extensions(doc, loc);
  const tinygltf::Model model = load_model(std::move(doc), bin, is_glb, loc);
  return build_rig(model, limits, loc);
}

rig::Rig read_rig_glb(std::string_view bytes, const Limits& limits) {
  return read_rig_nodes(bytes, true, limits).rig;
}

rig::Rig read_rig_gltf_json(std::string_view json_text, const Limits& limits) {
  return read_rig_nodes(json_text, false, limits).rig;
}

}  // namespace sketchlift::api
