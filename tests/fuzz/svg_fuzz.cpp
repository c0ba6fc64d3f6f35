// SVG documents (api/svg_reader.h), with fill-only shapes read too (the first byte picks).
#include "api/svg_reader.h"
#include "tests/fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sketchlift;
  if (size == 0) return 0;
  api::SvgReadOptions options;
  options.include_filled = data[0] & 1;
  options.pointer = "/drawing/svg";
  fuzz::expect_typed_errors_only(
      [&] { api::read_svg(fuzz::bytes(data + 1, size - 1), options, fuzz::fuzz_limits()); });
  return 0;
}
