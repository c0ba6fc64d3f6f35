// multipart/form-data framing (api/multipart.h): the first line is the Content-Type, the
// rest the body.
#include "api/multipart.h"
#include "tests/fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sketchlift;
  const auto input = fuzz::bytes(data, size);
  const auto eol = input.find('\n');
  if (eol == std::string_view::npos) return 0;
  const auto content_type = input.substr(0, eol);
  const auto body = input.substr(eol + 1);
  fuzz::expect_typed_errors_only([&] {
    const std::string boundary = api::multipart_boundary(content_type);
    for (const auto& part : api::parse_multipart(body, boundary)) {
      // Every part's body is a view into the request body.
      if (part.body.data() < body.data() || part.body.data() + part.body.size() > body.data() + body.size())
        __builtin_trap();
    }
  });
  return 0;
}
