// POST /v1/pose-from-gesture bodies (api/pose_from_gesture_endpoint.h), JSON or multipart
// (the first byte picks), and the rig they carry (api/gltf_reader.h), as the endpoint reads it.
#include "api/gltf_reader.h"
#include "api/pose_from_gesture_endpoint.h"
#include "tests/fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sketchlift;
  if (size == 0) return 0;
  const bool multipart = data[0] & 1;
  const auto body = fuzz::bytes(data + 1, size - 1);
  const auto limits = fuzz::fuzz_limits();
  fuzz::expect_typed_errors_only([&] {
    const auto request = api::parse_pose_request(
        body, multipart ? "multipart/form-data; boundary=b" : "application/json", limits);
    api::read_rig_nodes(request.rig_bytes, request.rig_is_glb, limits);
  });
  return 0;
}
