#include "api/request_context.h"

#include <array>
#include <utility>

#include "core/errors.h"

namespace sketchlift::api {
namespace {

constexpr std::array<std::pair<std::string_view, OutputFormat>, 4> kNames{{
    {"json", OutputFormat::json},
    {"obj", OutputFormat::obj},
    {"glb", OutputFormat::glb},
    {"gltf", OutputFormat::gltf},
}};

}  // namespace

std::string_view media_type(OutputFormat format) {
  switch (format) {
    case OutputFormat::json: return "application/json";
    case OutputFormat::obj: return "model/obj";
    case OutputFormat::glb: return "model/gltf-binary";
    case OutputFormat::gltf: return "model/gltf+json";
  }
  return "application/json";
}

OutputFormat negotiate_format(std::optional<std::string_view> format_param,
                              std::string_view accept_header) {
  if (format_param) {
    for (const auto& [name, format] : kNames)
      if (*format_param == name) return format;
    throw InvalidInput("/format", "format must be one of json, obj, glb, gltf; got \"" +
                                      std::string(*format_param) + "\"");
  }
  // First listed media type we produce wins; "*/*" or nothing means json.
  for (const auto& [name, format] : kNames) {
    (void)name;
    if (format == OutputFormat::json) continue;
    if (accept_header.find(media_type(format)) != std::string_view::npos) {
      const auto json_pos = accept_header.find("application/json");
      const auto this_pos = accept_header.find(media_type(format));
      if (json_pos == std::string_view::npos || this_pos < json_pos) return format;
    }
  }
  return OutputFormat::json;
}

}  // namespace sketchlift::api
