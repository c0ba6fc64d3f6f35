// Rigs as GLB bytes or glTF JSON text (api/gltf_reader.h): the first byte picks the form.
#include "api/gltf_reader.h"
#include "tests/fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sketchlift;
  if (size == 0) return 0;
  const bool glb = data[0] & 1;
  fuzz::expect_typed_errors_only(
      [&] { api::read_rig_nodes(fuzz::bytes(data + 1, size - 1), glb, fuzz::fuzz_limits()); });
  return 0;
}
