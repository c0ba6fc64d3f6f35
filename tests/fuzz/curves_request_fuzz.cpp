// POST /v1/quadrangulate bodies: JSON (api/curves_request.h). OBJ bodies: obj_fuzz.cpp.
#include "api/curves_request.h"
#include "tests/fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sketchlift;
  fuzz::expect_typed_errors_only(
      [&] { api::parse_curves_body(fuzz::bytes(data, size), "application/json", fuzz::fuzz_limits()); });
  return 0;
}
