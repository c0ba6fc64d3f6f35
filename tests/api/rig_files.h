// tests/api/rig_files.h — reading files, and the shared rigs, in tests.
#pragma once
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "api/gltf_reader.h"

namespace sketchlift::testing {

/// The whole file as bytes; fails the test when it cannot be opened.
inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << path;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The bytes of tests/data/rigs/<file>.
inline std::string shared_rig_bytes(const std::string& file) {
  return read_file(std::string(SKETCHLIFT_SHARED_DATA) + "/rigs/" + file);
}

inline rig::Rig shared_rig(const std::string& file) {
  return api::read_rig_glb(shared_rig_bytes(file), api::Limits{});
}

}  // namespace sketchlift::testing
