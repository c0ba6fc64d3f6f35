// POST /v1/build-canvas bodies (api/canvas_request.h): drawing (SVG or strokes), skeleton
// joints, options.
#include "api/canvas_request.h"
#include "tests/fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sketchlift;
  fuzz::expect_typed_errors_only(
      [&] { api::parse_canvas_request(fuzz::bytes(data, size), fuzz::fuzz_limits()); });
  return 0;
}
