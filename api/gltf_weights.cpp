// api/gltf_weights.cpp — a rig document's buffers and its joint weights rescaled in place.
#include "api/gltf_weights.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <utility>

#include "api/base64_decode.h"
#include "api/gltf_constants.h"

namespace sketchlift::api {
namespace {

using Json = nlohmann::ordered_json;

using gltf::at;
using gltf::kFloat;
using gltf::kUnsignedByte;
using gltf::kUnsignedShort;
constexpr std::string_view kBase64Marker = ";base64,";

template <typename T>
T read_raw(const char* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

template <typename T>
void write_raw(char* p, T v) {
  std::memcpy(p, &v, sizeof(T));
}

/// One WEIGHTS_n accessor's elements inside its buffer: where element v's component k is.
struct WeightView {
  std::string* bytes = nullptr;
  int buffer = -1;
  std::size_t offset = 0, stride = 0, count = 0;
  int component_type = kFloat;

  std::size_t component_size() const {
    return component_type == kFloat ? 4 : component_type == kUnsignedShort ? 2 : 1;
  }
  double full() const {
    return component_type == kFloat ? 1.0 : component_type == kUnsignedShort ? 65535.0 : 255.0;
  }
  std::size_t at(std::size_t v, int k) const { return offset + v * stride + k * component_size(); }
  double get(std::size_t v, int k) const {
    const char* p = bytes->data() + at(v, k);
    if (component_type == kFloat) return read_raw<float>(p);
    if (component_type == kUnsignedShort) return read_raw<std::uint16_t>(p);
    return static_cast<unsigned char>(*p);
  }
  void set(std::size_t v, int k, double w) {
    char* p = bytes->data() + at(v, k);
    if (component_type == kFloat)
      write_raw(p, static_cast<float>(w));
    else if (component_type == kUnsignedShort)
      write_raw(p, static_cast<std::uint16_t>(w));
    else
      *p = static_cast<char>(static_cast<unsigned char>(w));
  }
};

/// The view of a VEC4 float or normalized unsigned byte/short accessor that lies inside its
/// buffer view; nullopt for anything else (sparse, other types, out of range).
std::optional<WeightView> weight_view(const Json& doc, int index, std::vector<std::string>& buffers) {
  if (index < 0 || !doc.contains("accessors") || static_cast<std::size_t>(index) >= doc["accessors"].size())
    return std::nullopt;
  const auto& a = doc["accessors"][index];
  if (a.contains("sparse") || !a.contains("bufferView") || a.value("type", "") != "VEC4") return std::nullopt;
  WeightView w;
  w.component_type = a.value("componentType", 0);
  const bool normalized_int =
      a.value("normalized", false) && (w.component_type == kUnsignedShort || w.component_type == kUnsignedByte);
  if (w.component_type != kFloat && !normalized_int) return std::nullopt;
  const int view = a["bufferView"].get<int>();
  if (view < 0 || !doc.contains("bufferViews") || static_cast<std::size_t>(view) >= doc["bufferViews"].size())
    return std::nullopt;
  const auto& bv = doc["bufferViews"][view];
  w.buffer = bv.value("buffer", -1);
  if (w.buffer < 0 || static_cast<std::size_t>(w.buffer) >= buffers.size()) return std::nullopt;
  w.bytes = &buffers[w.buffer];
  w.count = a.value("count", std::size_t{0});
  w.stride = bv.value("byteStride", 4 * w.component_size());
  const std::size_t view_start = bv.value("byteOffset", std::size_t{0});
  w.offset = view_start + a.value("byteOffset", std::size_t{0});
  const std::size_t end = w.count == 0 ? w.offset : w.at(w.count - 1, 3) + w.component_size();
  if (end > w.bytes->size() || end > view_start + bv.value("byteLength", std::size_t{0})) return std::nullopt;
  return w;
}

/// Rescales vertex v's weights over all its sets to sum to 1 (normalized integers: to the
/// type's maximum exactly, the rounding remainder given to the largest weight). Returns
/// whether anything changed; a vertex whose weights sum to 0 is left as it is.
bool normalize_vertex(std::vector<WeightView>& sets, std::size_t v) {
  double sum = 0;
  for (const WeightView& s : sets)
    for (int k = 0; k < 4; ++k) sum += s.get(v, k);
  const double full = sets.front().full();
  const bool quantized = sets.front().component_type != kFloat;
  if (!(sum > 0) || (quantized ? sum == full : std::abs(sum - 1.0) <= 1e-6)) return false;
  double total = 0, largest = -1;
  std::pair<std::size_t, int> where{0, 0};
  for (std::size_t s = 0; s < sets.size(); ++s)
    for (int k = 0; k < 4; ++k) {
      double w = sets[s].get(v, k) * full / sum;
      if (quantized) w = std::round(w);
      if (w > largest) largest = w, where = {s, k};
      total += w;
      sets[s].set(v, k, w);
    }
  if (quantized) sets[where.first].set(v, where.second, largest + (full - total));
  return true;
}

/// The weight sets WEIGHTS_0, WEIGHTS_1, ... of one primitive with their accessor indices;
/// empty when any set cannot be rewritten in place or the sets disagree in type or count.
std::vector<std::pair<int, WeightView>> weight_sets(const Json& doc, const Json& prim,
                                                    std::vector<std::string>& buffers) {
  std::vector<std::pair<int, WeightView>> sets;
  if (!prim.contains("attributes")) return sets;
  const auto& attributes = prim["attributes"];
  for (int set = 0;; ++set) {
    const std::string name = "WEIGHTS_" + std::to_string(set);
    if (!attributes.contains(name) || !attributes[name].is_number_integer()) return sets;
    const int index = attributes[name].get<int>();
    const auto view = weight_view(doc, index, buffers);
    if (!view || (!sets.empty() && (view->component_type != sets[0].second.component_type ||
                                    view->count != sets[0].second.count)))
      return {};
    sets.emplace_back(index, *view);
  }
}

}  // namespace

std::vector<std::string> buffer_bytes(const Json& doc, std::string_view bin) {
  std::vector<std::string> out;
  if (!doc.contains("buffers")) return out;
  for (std::size_t b = 0; b < doc["buffers"].size(); ++b) {
    const auto& buffer = doc["buffers"][b];
    if (!buffer.contains("uri")) {
      out.emplace_back(bin);
      continue;
    }
    const std::string uri = buffer["uri"].get<std::string>();
    const std::size_t marker = uri.find(kBase64Marker);
    out.push_back(marker == std::string::npos
                      ? std::string()
                      : base64_decode(std::string_view(uri).substr(marker + kBase64Marker.size()),
                                      at("/buffers", b) + "/uri"));
  }
  return out;
}

std::vector<char> normalize_joint_weights(Json& doc, std::vector<std::string>& buffers) {
  std::vector<char> changed(buffers.size(), 0);
  if (!doc.contains("meshes")) return changed;
  for (const auto& mesh : doc["meshes"]) {
    if (!mesh.contains("primitives")) continue;
    for (const auto& prim : mesh["primitives"]) {
      auto sets = weight_sets(doc, prim, buffers);
      if (sets.empty()) continue;
      std::vector<WeightView> views;
      for (const auto& [index, view] : sets) views.push_back(view);
      std::size_t here = 0;
      for (std::size_t v = 0; v < views[0].count; ++v) here += normalize_vertex(views, v);
      if (here == 0) continue;
      for (const auto& [index, view] : sets) {
        changed[view.buffer] = 1;
        doc["accessors"][index].erase("min");
        doc["accessors"][index].erase("max");
      }
    }
  }
  return changed;
}

}  // namespace sketchlift::api
