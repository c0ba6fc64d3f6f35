// tests/api/rig_files.h — reading the shared rig files in tests.
#pragma once
#include <fstream>
#include <sstream>
#include <string>

#include "api/gltf_reader.h"

namespace sketchlift::testing {

inline rig::Rig shared_rig(const std::string& file) {
  std::ifstream in(std::string(SKETCHLIFT_SHARED_DATA) + "/rigs/" + file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return api::read_rig_glb(s.str(), api::Limits{});
}

}  // namespace sketchlift::testing
