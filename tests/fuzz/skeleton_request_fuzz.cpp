// The `skeleton` of POST /v1/build-canvas (API.md: {"joints": [{name, parent, position}]}),
// read as the endpoint reads it (api/canvas_request.h, canvas::make_skeleton) beside a fixed
// drawing, then its memory estimate (api/memory_estimate.h). An accepted skeleton must be a
// tree with one bone per non-root joint, and its estimate a positive number of bytes.
#include <cmath>
#include <cstdlib>
#include <string>

#include "api/canvas_request.h"
#include "api/memory_estimate.h"
#include "tests/fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sketchlift;
  const std::string body = R"({"drawing": {"strokes": [[[0,0],[100,0],[100,100],[0,100],[0,0]]]}, "skeleton": )" +
                           std::string(fuzz::bytes(data, size)) + "}";
  fuzz::expect_typed_errors_only([&] {
    const api::CanvasRequest r = api::parse_canvas_request(body, fuzz::fuzz_limits());
    const canvas::Skeleton& s = r.skeleton;
    if (s.bone_count() != s.joint_count() - 1) std::abort();
    int roots = 0;
    for (int j = 0; j < s.joint_count(); ++j) {
      roots += s.parents[static_cast<std::size_t>(j)] < 0;
      if (s.parents[static_cast<std::size_t>(j)] >= s.joint_count()) std::abort();
    }
    if (roots != 1) std::abort();
    for (const api::OutputFormat f : {api::OutputFormat::json, api::OutputFormat::gltf}) {
      const double bytes = api::estimate_canvas_memory(r, f).bytes;
      if (std::isnan(bytes) || bytes <= 0) std::abort();  // +inf: refused by any limit
    }
  });
  return 0;
}
