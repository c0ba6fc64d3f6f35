// model/obj bodies of POST /v1/quadrangulate (api/obj_polylines.h, api/curves_request.h).
#include "api/curves_request.h"
#include "api/obj_polylines.h"
#include "tests/fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sketchlift;
  fuzz::expect_typed_errors_only(
      [&] { api::parse_curves_body(fuzz::bytes(data, size), "model/obj", fuzz::fuzz_limits()); });
  return 0;
}
