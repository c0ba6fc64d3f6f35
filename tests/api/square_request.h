// tests/api/square_request.h — the unit-square /v1/quadrangulate request used by api tests.
#pragma once
#include <string>

namespace sketchlift::testing {

/// A unit square of four curves, each sampled every 0.05, edge_length 0.1. With
/// `with_cycles` the cycle bottom, right, -top, left is given; without it, it is found.
inline std::string square_request(bool with_cycles = true) {
  auto side = [](const char* id, double x0, double y0, double x1, double y1) {
    std::string pts;
    for (int i = 0; i <= 20; ++i) {
      const double t = i / 20.0;
      pts += (i ? "," : "") + std::string("[") + std::to_string(x0 + t * (x1 - x0)) + "," +
             std::to_string(y0 + t * (y1 - y0)) + ",0]";
    }
    return std::string("{\"id\":\"") + id + "\",\"points\":[" + pts + "]}";
  };
  std::string body = "{\"curves\":[" + side("bottom", 0, 0, 1, 0) + "," + side("right", 1, 0, 1, 1) +
                     "," + side("top", 0, 1, 1, 1) + "," + side("left", 0, 1, 0, 0) + "]";
  if (with_cycles) body += ",\"cycles\":[[\"bottom\",\"right\",\"-top\",\"left\"]]";
  body += ",\"options\":{\"edge_length\":0.1}}";
  return body;
}

}  // namespace sketchlift::testing
