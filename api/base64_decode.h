// api/base64_decode.h — RFC 4648 base64 text -> bytes (the `rig.glb_base64` form).
#pragma once
#include <string>
#include <string_view>

namespace sketchlift::api {

/// Decodes standard base64 (padding optional; ASCII whitespace ignored). A character
/// outside the alphabet, or a length that cannot be base64: InvalidInput at `pointer`
/// naming the offset. O(n).
std::string base64_decode(std::string_view text, const std::string& pointer);

}  // namespace sketchlift::api
