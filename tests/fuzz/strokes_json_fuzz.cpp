// The JSON stroke form of a drawing (api/strokes_json.h, build-canvas and pose-from-gesture
// `drawing.strokes`). What it accepts must keep the invariants of core/sketch/drawing.h.
#include <nlohmann/json.hpp>
#include <cstdlib>

#include "api/strokes_json.h"
#include "tests/fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sketchlift;
  // Syntax is nlohmann's (fuzzed by every JSON target); the reader starts from a value.
  const nlohmann::json doc = nlohmann::json::parse(fuzz::bytes(data, size), nullptr, false);
  if (doc.is_discarded()) return 0;
  const auto limits = fuzz::fuzz_limits();
  fuzz::expect_typed_errors_only([&] {
    const Drawing d = api::read_strokes_json(doc, limits);
    if (d.strokes.empty() || d.strokes.size() != d.closed.size()) std::abort();
    if (d.strokes.size() > limits.max_strokes || point_count(d) > limits.max_points) std::abort();
    for (const Polyline2& s : d.strokes) {
      if (s.size() < 2) std::abort();
      for (std::size_t i = 0; i < s.size(); ++i) {
        if (!s[i].allFinite()) std::abort();
        if (i > 0 && s[i] == s[i - 1]) std::abort();
      }
    }
  });
  return 0;
}
