// api/gltf_constants.h — the glTF 2.0 enumeration values and JSON-pointer helper that the
// rig reader, the writer and the weight normaliser share.
#pragma once

#include <cstddef>
#include <string>

namespace sketchlift::api::gltf {

/// accessor.componentType values (glTF 2.0, 3.6.2.2).
inline constexpr int kUnsignedByte = 5121;
inline constexpr int kUnsignedShort = 5123;
inline constexpr int kUnsignedInt = 5125;
inline constexpr int kFloat = 5126;

/// bufferView.target values.
inline constexpr int kArrayBuffer = 34962;
inline constexpr int kElementArrayBuffer = 34963;

/// The JSON pointer of element `i` of the array at `prefix` ("/accessors" -> "/accessors/3").
inline std::string at(const std::string& prefix, std::size_t i) { return prefix + "/" + std::to_string(i); }

}  // namespace sketchlift::api::gltf
